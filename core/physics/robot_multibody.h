#pragma once
// The robot as a Bullet btMultiBody (Featherstone), built from a RobotModel.
//
// Bodies: one btMultiBody link per movable joint (its index equals the joint's q index), plus
// the fixed base. URDF links attached by fixed joints merge rigidly into the body they hang
// from (mass, inertia and colliders), so the multibody has no massless links. Bullet wants
// each body frame at its centre of mass with principal axes; X_BL (a URDF link L in its body
// frame B) maps between the two. No hidden damping, self-collision off, joint limits as limit
// constraints.

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

// Mass properties of one merged body, in the frame of its primary URDF link Lb.
struct MergedBodyInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d p_LbCm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Cm_Lb = Eigen::Matrix3d::Zero();  // about Cm, expressed in Lb
};

class RobotMultibody {
 public:
  // Adds the robot to `world` (collision group/mask as given); removes it again on destruction.
  RobotMultibody(const RobotModel& model, const Eigen::Isometry3d& X_WBase, btMultiBodyDynamicsWorld& world,
                 double friction, int collision_group, int collision_mask);
  ~RobotMultibody();
  RobotMultibody(const RobotMultibody&) = delete;
  RobotMultibody& operator=(const RobotMultibody&) = delete;

  btMultiBody& multibody() { return *multibody_; }
  const btMultiBody& multibody() const { return *multibody_; }
  const RobotModel& model() const { return model_; }

  Eigen::VectorXd q() const;
  Eigen::VectorXd qd() const;
  // Teleports the robot: positions and velocities, then refreshes the colliders.
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  void AddJointEfforts(const Eigen::VectorXd& tau);

  // The body a URDF link belongs to: -1 for the base, else the multibody link (= q index).
  int BodyOfLink(int link) const { return body_of_link_[link]; }
  // World pose of a URDF link from the simulated state.
  Eigen::Isometry3d LinkPose(int link) const;
  // A URDF link's frame in its body's (centre-of-mass, principal-axes) frame.
  const Eigen::Isometry3d& X_BL(int link) const { return X_BL_[link]; }
  // The URDF link that names a collider (its body's primary link).
  int PrimaryLinkOfBody(int body) const { return body < 0 ? model_.root_link() : primary_link_[body]; }
  // Identifies a collision object of this robot: the body index, or nullopt if not ours.
  std::optional<int> BodyOfCollider(const btCollisionObject* object) const;

  void SetFriction(double friction, double spinning_friction_m, double rolling_friction_m);

  // Mass properties as built (for tests against the URDF).
  const MergedBodyInertia& body_inertia(int body) const { return inertias_[body + 1]; }

 private:
  btMultiBodyLinkCollider* MakeCollider(int body, const std::vector<int>& links);

  const RobotModel& model_;
  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBody> multibody_;
  std::vector<int> body_of_link_;             // per URDF link
  std::vector<int> primary_link_;             // per multibody link: the child link of its joint
  std::vector<Eigen::Isometry3d> X_BL_;       // per URDF link: link frame in its body frame
  std::vector<MergedBodyInertia> inertias_;   // per body, base first
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
};

}  // namespace ringtoss
