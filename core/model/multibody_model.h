#pragma once
// A robot's moving bodies compiled once for the algorithms that walk them (FK, Jacobians, link
// motion, RNEA, CRBA, pose IK, the contact solver's mass matrix): Pinocchio's Model, with
// MultibodyData (multibody_data.h) as each caller's scratch.
//
// One body per movable joint, in topological order (a parent before its children), each with its
// joint placement (the fixed joints before it folded in), its joint axis, the entry of q it moves
// and its inertia with every link fixed to it merged in. Body frame C = the joint frame after the
// motion (URDF's child link frame), so the axis is the same vector in J and in C.
// BodyJoint::Move, through X_PC and X_AC, is the one joint transform every walk uses.
// Units: m, rad, kg.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "core/model/typed_index.h"

namespace ringtoss {

class RobotModel;

// Mass, first moment h = m·c and rotational inertia about the body frame's origin, in body axes.
struct BodyInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d h_kgm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Lo_kgm2 = Eigen::Matrix3d::Zero();

  // Adds a rigid part of mass m whose centre-of-mass frame is X_BCm, with inertia I_Cm about its
  // centre in its own axes.
  void Add(double part_mass_kg, const Eigen::Isometry3d& X_BCm, const Eigen::Matrix3d& I_Cm_kgm2);
};

enum class BodyJointType { kRevolute, kPrismatic };  // a continuous joint is revolute here

class BodyJoint {
 public:
  BodyJoint() = default;
  // X_PJ: the joint frame in the parent body's frame; axis_J: unit, in J.
  BodyJoint(BodyJointType type, const Eigen::Isometry3d& X_PJ, const Eigen::Vector3d& axis_J);

  BodyJointType type() const { return type_; }
  const Eigen::Isometry3d& X_PJ() const { return X_PJ_; }
  const Eigen::Vector3d& axis_J() const { return axis_J_; }

  // The body frame C in its parent P at joint position `position` (rad or m): X_PJ · motion.
  Eigen::Isometry3d X_PC(double position) const {
    Eigen::Isometry3d X_PC;
    Move(X_PJ_.linear(), X_PJ_.translation(), position, X_PC.linear(), X_PC.translation());
    return X_PC;
  }
  // The same into a rotation and a translation.
  void X_PC(double position, Eigen::Matrix3d& R_PC, Eigen::Vector3d& p_PC) const {
    Move(X_PJ_.linear(), X_PJ_.translation(), position, R_PC, p_PC);
  }
  // C in any frame A, from P's pose X_AP there, into X_AC: X_AP · X_PJ · motion, the motion
  // applied to A's copy of J, so that a walk down the tree composes one product per body.
  void X_AC(const Eigen::Isometry3d& X_AP, double position, Eigen::Isometry3d& X_AC) const {
    Move(X_AP.linear() * X_PJ_.linear(), X_AP * X_PJ_.translation(), position, X_AC.linear(), X_AC.translation());
  }
  // The axis in a frame A, from the body's orientation R_AC there.
  Eigen::Vector3d AxisIn(const Eigen::Matrix3d& R_AC) const {
    if (z_sign_ > 0) return R_AC.col(2);
    if (z_sign_ < 0) return -R_AC.col(2);
    return R_AC * axis_J_;
  }

 private:
  BodyJointType type_ = BodyJointType::kRevolute;
  Eigen::Isometry3d X_PJ_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_J_ = Eigen::Vector3d::UnitZ();
  int z_sign_ = 1;  // +1 / -1: the axis is ±z; 0: any other

  // The joint transform itself: the joint frame J, given in some frame A (R_AJ, p_AJ), after the
  // motion: C in A, into R_AC and p_AC (a Matrix3d and a Vector3d, or an Isometry3d's blocks; not
  // R_AJ's storage). An axis of ±z (every iiwa joint) only mixes two columns. Always inline: the
  // walks' hot loop (measured: GCC 12 left it a call, RNEA 8 % and CRBA 7 % slower).
  template <class Rotation, class Translation>
  [[gnu::always_inline]] void Move(const Eigen::Matrix3d& R_AJ, const Eigen::Vector3d& p_AJ, double position,
                                   Rotation&& R_AC, Translation&& p_AC) const;
  // Move's rotation about an axis other than ±z (Rodrigues), out of line to keep Move small.
  Eigen::Matrix3d TurnAboutAxis(const Eigen::Matrix3d& R_AJ, double c, double s) const;
};

template <class Rotation, class Translation>
inline void BodyJoint::Move(const Eigen::Matrix3d& R_AJ, const Eigen::Vector3d& p_AJ, double position,
                            Rotation&& R_AC, Translation&& p_AC) const {
  p_AC = p_AJ;
  if (type_ == BodyJointType::kPrismatic) {
    R_AC = R_AJ;
    p_AC.noalias() += R_AJ * (position * axis_J_);
  } else {
    const double s = std::sin(position);
    const double c = std::cos(position);
    if (z_sign_ != 0) {
      const double sz = z_sign_ > 0 ? s : -s;
      R_AC.col(0) = c * R_AJ.col(0) + sz * R_AJ.col(1);
      R_AC.col(1) = c * R_AJ.col(1) - sz * R_AJ.col(0);
      R_AC.col(2) = R_AJ.col(2);
    } else {
      R_AC = TurnAboutAxis(R_AJ, c, s);
    }
  }
}

// A follower (URDF <mimic>) as kinematics moves it: multiplier · q(leader) + offset.
struct BodyFollows {
  QIndex leader;
  double multiplier = 1.0;
  double offset = 0.0;
};

struct MultibodyBody {
  BodyIndex parent;  // invalid: it hangs from the fixed base
  BodyJoint joint;
  QIndex q;          // its own entry of q (dynamics moves a follower by it, as physics does)
  std::optional<BodyFollows> follows;
  BodyInertia inertia;
};

class MultibodyModel {
 public:
  MultibodyModel() = default;
  // Any tree of one-dof bodies (the contact solver builds Bullet's). Throws InputError when a
  // parent does not come before its body, the q entries are not 0 .. n−1 each once, or a leader
  // is out of range or a follower itself.
  explicit MultibodyModel(std::vector<MultibodyBody> bodies);
  // A RobotModel's: body k moves q entry k (RobotModel's tree order); links attached by fixed
  // joints merge into the body they hang from, or into the base.
  static MultibodyModel FromRobot(const RobotModel& robot);

  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int num_positions() const { return num_bodies(); }
  const std::vector<MultibodyBody>& bodies() const { return bodies_; }
  const MultibodyBody& body(BodyIndex b) const { return bodies_[b.value]; }
  // Every body, parents first: the range the whole-tree walks take.
  std::span<const BodyIndex> all_bodies() const { return all_bodies_; }
  BodyIndex body_of_q(QIndex q) const { return body_of_q_[q.value]; }
  bool has_followers() const { return has_followers_; }
  // The bodies from the base to b, b last (empty for an invalid b): a path for the walks.
  void PathTo(BodyIndex b, std::vector<BodyIndex>& path) const;

  // From a RobotModel (none otherwise): the body each link rides on (invalid: the base) and the
  // link's frame in that body's frame (in the root link's for the base).
  int num_links() const { return static_cast<int>(body_of_link_.size()); }
  BodyIndex body_of_link(LinkIndex l) const { return body_of_link_[l.value]; }
  const Eigen::Isometry3d& X_BL(LinkIndex l) const { return X_BL_[l.value]; }
  // Whether l's frame is its body's frame (X_BL = 1): the root link and each joint's child link.
  bool is_body_frame(LinkIndex l) const { return is_body_frame_[l.value]; }
  // What the base carries (the links no joint moves), in the root link's frame.
  const BodyInertia& base_inertia() const { return base_inertia_; }

 private:
  std::vector<MultibodyBody> bodies_;
  std::vector<BodyIndex> all_bodies_;
  std::vector<BodyIndex> body_of_q_;
  bool has_followers_ = false;
  std::vector<BodyIndex> body_of_link_;
  std::vector<Eigen::Isometry3d> X_BL_;
  std::vector<bool> is_body_frame_;
  BodyInertia base_inertia_;
};

}  // namespace ringtoss
