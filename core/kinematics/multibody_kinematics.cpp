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
    data.X_PC[b.value] = body.joint.X_PC(BodyPosition(body, q, followers));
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

void UpdateMotions(const MultibodyModel& model, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                   Followers followers, const Vector3d& dv_base_B, MultibodyData& data) {
  data.FitMotions(model);
  for (const BodyIndex b : model.all_bodies()) {
    const MultibodyBody& body = model.body(b);
    const int i = b.value;
    const Matrix3d& R_PC = data.X_PC[i].linear();
    const Vector3d& p_PC = data.X_PC[i].translation();
    BodyMotion& m = data.motion[i];
    Vector3d& w = m.w;
    Vector3d& v = m.v;
    Vector3d& dw = m.dw;
    Vector3d& dv = m.dv;
    if (!body.parent.valid()) {
      w.setZero();
      v.setZero();
      dw.setZero();
      dv.noalias() = R_PC.transpose() * dv_base_B;
    } else {
      const BodyMotion& p = data.motion[body.parent.value];
      w.noalias() = R_PC.transpose() * p.w;
      v.noalias() = R_PC.transpose() * (p.v + p.w.cross(p_PC));
      dw.noalias() = R_PC.transpose() * p.dw;
      dv.noalias() = R_PC.transpose() * (p.dv + p.dw.cross(p_PC));
    }
    const Vector3d& axis = body.joint.axis_J();
    const Vector3d s_qd = axis * BodyRate(body, qd, followers);
    const Vector3d s_qdd = axis * BodyRate(body, qdd, followers);
    if (body.joint.type() == BodyJointType::kRevolute) {
      w += s_qd;
      dw += s_qdd + w.cross(s_qd);
      dv += v.cross(s_qd);
    } else {
      v += s_qd;
      dv += s_qdd + w.cross(s_qd);
    }
  }
}

}  // namespace ringtoss
