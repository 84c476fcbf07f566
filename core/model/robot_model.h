#pragma once
// A robot's kinematic tree, built from a URDF through urdfdom: links, joints, limits,
// inertials, collision and visual primitives. Frames: every URDF link is a frame (links attached
// by fixed joints are the "fixed frames"). Kinematics lives in core/kinematics/.
//
// Positions q: one entry per movable joint (revolute, continuous, prismatic), in tree
// order (depth-first from the root link; sibling joints in the order urdfdom lists a
// link's child joints). Units: m, rad, kg, N, N·m.
// links() and joints() follow the same tree order (root link first; a joint's parent link
// always comes before its child link), which kinematics relies on.
//
// Mimic joints (URDF <mimic>, e.g. a hand's second finger): a follower keeps its own entry in q,
// because physics and dynamics move it as a joint of its own (Drake's and MuJoCo's choice), but
// that entry is not free: q(follower) = multiplier · q(leader) + offset. Kinematics (FK,
// Jacobians, link motion) reads the leader, so a Jacobian's leader column carries its followers'
// motion and the follower's column is zero; setters (ApplyMimic) write the follower's entry;
// the physics controller drives it to follow its leader's reference. A leader moves freely (no
// chains of mimics).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/multibody_model.h"

namespace ringtoss {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

const char* JointTypeName(JointType type);

struct JointLimits {
  // Position limits (rad or m). A continuous joint has -inf/+inf.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();      // rad/s or m/s
  double effort = std::numeric_limits<double>::infinity();        // N·m or N
  double acceleration = std::numeric_limits<double>::infinity();  // rad/s² or m/s²; set by the scene
};

// <mimic>: this joint's position is multiplier · (leader's position) + offset.
struct Mimic {
  int leader_joint = -1;    // index into RobotModel::joints()
  int leader_q_index = -1;  // the leader's entry in q
  double multiplier = 1.0;  // (m or rad) per (m or rad) of the leader
  double offset = 0.0;      // m or rad
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;                          // index into RobotModel::links()
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame J in parent link P (URDF <origin>)
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       // unit axis in J (URDF <axis>)
  JointLimits limits;
  int q_index = -1;                              // index into q, or -1 for a fixed joint
  std::optional<Mimic> mimic;                    // set for a follower (see the top of this file)
};

// A movable joint's position (rad or m) in q, a follower's from its leader.
inline double JointPosition(const Joint& joint, const Eigen::VectorXd& q) {
  return joint.mimic ? joint.mimic->multiplier * q(joint.mimic->leader_q_index) + joint.mimic->offset
                     : q(joint.q_index);
}
// Its rate (or acceleration) in qd (or qdd): the offset drops out.
inline double JointRate(const Joint& joint, const Eigen::VectorXd& qd) {
  return joint.mimic ? joint.mimic->multiplier * qd(joint.mimic->leader_q_index) : qd(joint.q_index);
}

struct Inertial {
  double mass_kg = 0.0;
  Eigen::Isometry3d X_LCm = Eigen::Isometry3d::Identity();  // inertial frame in the link frame
  Eigen::Matrix3d I_Cm_kgm2 = Eigen::Matrix3d::Zero();      // about Cm, expressed in the inertial frame
};

enum class ShapeType { kBox, kCylinder, kSphere, kCapsule };

const char* ShapeTypeName(ShapeType type);

// A collision primitive. Cylinder and capsule axes run along the shape frame's z.
struct CollisionShape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // box: full extents x, y, z
  double radius_m = 0.0;                                 // sphere, cylinder, capsule
  double length_m = 0.0;                                 // cylinder, capsule: length of the straight part
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // shape frame in the link frame
};

// A visual primitive: the geometry (the collision primitives' types) and its colour.
struct VisualShape {
  CollisionShape shape;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};  // red, green, blue, alpha in [0, 1]
  bool has_color = false;                    // the URDF gave a <material> colour
};

struct Link {
  std::string name;
  int parent_joint = -1;          // -1 for the root link
  std::vector<int> child_joints;  // indices into RobotModel::joints()
  std::optional<Inertial> inertial;
  std::vector<CollisionShape> collisions;
  std::vector<VisualShape> visuals;       // <visual> primitives
  std::vector<std::string> mesh_visuals;  // <visual> meshes (not read): their file names
};

class RobotModel {
 public:
  // Parses a URDF file. Relative mesh paths are never opened (meshes are skipped with a note).
  // Throws ModelError ("FILE: message", with a line where one is known).
  static RobotModel FromUrdfFile(const std::filesystem::path& urdf_path);
  // Parses URDF text; `source_name` names it in error messages.
  static RobotModel FromUrdfString(std::string_view urdf_xml, const std::string& source_name);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  int root_link() const { return root_link_; }

  int num_positions() const { return static_cast<int>(movable_joints_.size()); }
  // Joint index of each entry of q.
  const std::vector<int>& movable_joints() const { return movable_joints_; }
  std::vector<std::string> position_names() const;

  // nullopt when there is no such link / joint.
  std::optional<int> FindLink(std::string_view name) const;
  std::optional<int> FindJoint(std::string_view name) const;
  // Throws InputError "unknown link 'x' (links: a, b, ...)".
  int GetLinkIndex(std::string_view name) const;
  int GetJointIndex(std::string_view name) const;

  // Limits of q, one entry per movable joint.
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd effort_limits() const;
  Eigen::VectorXd acceleration_limits() const;
  // Mid-limits (0 for an unbounded joint).
  Eigen::VectorXd nominal_positions() const;

  // Sets a movable joint's acceleration limit (the scene file carries them). Throws InputError.
  void SetAccelerationLimit(std::string_view joint_name, double acceleration_limit);

  // True when some joint mimics another.
  bool has_mimic_joints() const { return has_mimic_joints_; }
  // Writes every follower's entry of q from its leader (q: one entry per movable joint).
  void ApplyMimic(Eigen::VectorXd& q) const;
  // The same for rates or accelerations (no offset).
  void ApplyMimicToRates(Eigen::VectorXd& qd) const;

  // The moving bodies compiled for the kinematics and dynamics (multibody_model.h), built with
  // the model.
  const MultibodyModel& multibody() const { return multibody_; }

  // Notes about what the parser skipped (meshes, transmissions, gazebo tags, radius-0 spheres,
  // ...), one per item.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  friend class RobotModelBuilder;
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> movable_joints_;
  int root_link_ = -1;
  bool has_mimic_joints_ = false;
  std::vector<std::string> notes_;
  MultibodyModel multibody_;
};

}  // namespace ringtoss
