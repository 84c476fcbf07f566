#include "core/kinematics/multibody_kinematics.h"

// Spatial vectors are pairs of 3-vectors in the body frame (Featherstone): motion [ω; v] with v
// the velocity of the frame's origin. A body frame is its joint's frame after the motion, so the
// joint axis is the same vector in both.

namespace ringtoss {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

void UpdateJointTransforms(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers,
                           std::span<const BodyIndex> bodies, MultibodyData& data) {
  data.FitJointTransforms(model);
  for (const BodyIndex b : bodies) {
    const MultibodyBody& body = model.body(b);
    body.joint.X_PC(BodyPosition(body, q, followers), data.R_PC[b.value], data.p_PC[b.value]);
  }
}

void UpdatePoses(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers, const Isometry3d& X_WB,
                 std::span<const BodyIndex> bodies, std::span<Isometry3d> X_WC) {
  for (const BodyIndex b : bodies) {
    const MultibodyBody& body = model.body(b);
    const Isometry3d& X_WP = body.parent.valid() ? X_WC[body.parent.value] : X_WB;
    body.joint.X_AC(X_WP, BodyPosition(body, q, followers), X_WC[b.value]);
  }
}

Isometry3d BodyPoseInBase(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers, BodyIndex b) {
  Isometry3d X_AB = Isometry3d::Identity();  // b in its current ancestor A
  for (; b.valid(); b = model.body(b).parent) {
    const MultibodyBody& body = model.body(b);
    X_AB = body.joint.X_PC(BodyPosition(body, q, followers)) * X_AB;
  }
  return X_AB;
}

void AddJacobianColumns(const MultibodyModel& model, const MultibodyData& data, std::span<const BodyIndex> path,
                        const Vector3d& p_WF, Followers followers,
                        Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  Eigen::Matrix<double, 6, 1> motion;
  for (const BodyIndex b : path) {
    const MultibodyBody& body = model.body(b);
    JointMotion_W(model, data, b, p_WF, motion);
    // A follower's motion is its leader's, scaled (a leader may also move the point itself).
    if (followers == Followers::kTrackLeader && body.follows) {
      J.col(body.follows->leader.value) += body.follows->multiplier * motion;
    } else {
      J.col(body.q.value) += motion;
    }
  }
}

}  // namespace ringtoss
