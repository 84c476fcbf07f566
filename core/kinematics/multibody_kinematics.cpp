#include "core/kinematics/multibody_kinematics.h"

// Spatial vectors are pairs of 3-vectors in the body frame (Featherstone): motion [ω; v] with v
// the velocity of the frame's origin. A body frame is its joint's frame after the motion, so the
// joint axis is the same vector in both.

namespace ringtoss {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

double BodyPosition(const MultibodyBody& body, const Eigen::VectorXd& q, Followers followers) {
  if (followers == Followers::kTrackLeader && body.follows) {
    return body.follows->multiplier * q(body.follows->leader.value) + body.follows->offset;
  }
  return q(body.q.value);
}

double BodyRate(const MultibodyBody& body, const Eigen::VectorXd& qd, Followers followers) {
  if (followers == Followers::kTrackLeader && body.follows) return body.follows->multiplier * qd(body.follows->leader.value);
  return qd(body.q.value);
}

void UpdateJointTransforms(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers,
                           std::span<const BodyIndex> bodies, MultibodyData& data) {
  data.FitPoses(model);
  for (const BodyIndex b : bodies) {
    const MultibodyBody& body = model.body(b);
    data.X_PC[b.value] = body.joint.X_PC(BodyPosition(body, q, followers));
  }
}

void UpdatePoses(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers, const Isometry3d& X_WB,
                 std::span<const BodyIndex> bodies, MultibodyData& data) {
  UpdateJointTransforms(model, q, followers, bodies, data);
  for (const BodyIndex b : bodies) {
    const BodyIndex parent = model.body(b).parent;
    data.X_WC[b.value] = (parent.valid() ? data.X_WC[parent.value] : X_WB) * data.X_PC[b.value];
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

Eigen::Matrix<double, 6, 1> JointMotion_W(const MultibodyModel& model, const MultibodyData& data, BodyIndex b,
                                          const Vector3d& p_WF) {
  const BodyJoint& joint = model.body(b).joint;
  const Isometry3d& X_WC = data.X_WC[b.value];
  const Vector3d a_W = joint.AxisIn(X_WC.linear());
  Eigen::Matrix<double, 6, 1> motion;
  if (joint.type() == BodyJointType::kPrismatic) {
    motion << a_W, Vector3d::Zero();
  } else {
    // The body's origin lies on the axis.
    motion << a_W.cross(p_WF - X_WC.translation()), a_W;
  }
  return motion;
}

void AddJacobianColumns(const MultibodyModel& model, const MultibodyData& data, std::span<const BodyIndex> path,
                        const Vector3d& p_WF, Followers followers,
                        Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  for (const BodyIndex b : path) {
    const MultibodyBody& body = model.body(b);
    // A follower's motion is its leader's, scaled (a leader may also move the point itself).
    if (followers == Followers::kTrackLeader && body.follows) {
      J.col(body.follows->leader.value) += body.follows->multiplier * JointMotion_W(model, data, b, p_WF);
    } else {
      J.col(body.q.value) += JointMotion_W(model, data, b, p_WF);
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
    Vector3d& w = data.w[i];
    Vector3d& v = data.v[i];
    Vector3d& dw = data.dw[i];
    Vector3d& dv = data.dv[i];
    if (!body.parent.valid()) {
      w.setZero();
      v.setZero();
      dw.setZero();
      dv.noalias() = R_PC.transpose() * dv_base_B;
    } else {
      const int p = body.parent.value;
      w.noalias() = R_PC.transpose() * data.w[p];
      v.noalias() = R_PC.transpose() * (data.v[p] + data.w[p].cross(p_PC));
      dw.noalias() = R_PC.transpose() * data.dw[p];
      dv.noalias() = R_PC.transpose() * (data.dv[p] + data.dw[p].cross(p_PC));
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
