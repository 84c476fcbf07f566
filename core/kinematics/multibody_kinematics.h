#pragma once
// The kinematic walks over a MultibodyModel, writing into a MultibodyData: joint transforms,
// world poses, Jacobian columns, and the forward pass of velocities and accelerations that RNEA
// and link motion share. Every one takes the joint transform from BodyJoint (X_PC, X_AC). No input
// checks here (the callers' public functions check): sizes must match the model.
// q, qd, qdd: one entry per q entry of the model. X_WB: the base frame in the world.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "core/model/multibody_data.h"
#include "core/model/multibody_model.h"

namespace ringtoss {

// Where a follower (<mimic>) takes its position from (see core/model/robot_model.h).
enum class Followers {
  kTrackLeader,  // kinematics: multiplier · q(leader) + offset, as RobotModel's JointPosition
  kOwnEntry,     // dynamics: its own entry of q, as physics moves it
};

inline double BodyPosition(const MultibodyBody& body, const Eigen::VectorXd& q, Followers followers) {
  if (followers == Followers::kTrackLeader && body.follows) {
    return body.follows->multiplier * q(body.follows->leader.value) + body.follows->offset;
  }
  return q(body.q.value);
}
// A rate or an acceleration: the offset drops out.
inline double BodyRate(const MultibodyBody& body, const Eigen::VectorXd& qd, Followers followers) {
  if (followers == Followers::kTrackLeader && body.follows) return body.follows->multiplier * qd(body.follows->leader.value);
  return qd(body.q.value);
}

// The joint transforms data.R_PC, p_PC of `bodies`.
void UpdateJointTransforms(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers,
                           std::span<const BodyIndex> bodies, MultibodyData& data);
// The world poses X_WC (one per body of the model) of `bodies`: parents first, each one's parent
// among them (or the base): all_bodies() or a path (MultibodyModel::PathTo).
void UpdatePoses(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers,
                 const Eigen::Isometry3d& X_WB, std::span<const BodyIndex> bodies, std::span<Eigen::Isometry3d> X_WC);
// The same into data.X_WC.
inline void UpdatePoses(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers,
                        const Eigen::Isometry3d& X_WB, std::span<const BodyIndex> bodies, MultibodyData& data) {
  data.FitPoses(model);
  UpdatePoses(model, q, followers, X_WB, bodies, data.X_WC);
}
// Body b's world pose after UpdatePoses; X_WB for the base (an invalid b).
inline const Eigen::Isometry3d& WorldPose(std::span<const Eigen::Isometry3d> X_WC, const Eigen::Isometry3d& X_WB,
                                          BodyIndex b) {
  return b.valid() ? X_WC[b.value] : X_WB;
}
// Body b's frame in the base frame, composed walking up from b (no scratch).
Eigen::Isometry3d BodyPoseInBase(const MultibodyModel& model, const Eigen::VectorXd& q, Followers followers,
                                 BodyIndex b);

// Body b's joint moving at unit rate, seen at the world point p_WF, into `motion`: rows 0..2 the
// point's velocity, 3..5 the angular velocity, in the world (from data.X_WC).
inline void JointMotion_W(const MultibodyModel& model, const MultibodyData& data, BodyIndex b,
                          const Eigen::Vector3d& p_WF, Eigen::Ref<Eigen::Matrix<double, 6, 1>> motion) {
  const BodyJoint& joint = model.body(b).joint;
  const Eigen::Isometry3d& X_WC = data.X_WC[b.value];
  const Eigen::Vector3d a_W = joint.AxisIn(X_WC.linear());
  if (joint.type() == BodyJointType::kPrismatic) {
    motion.head<3>() = a_W;
    motion.tail<3>().setZero();
  } else {
    motion.head<3>() = a_W.cross(p_WF - X_WC.translation());  // the body's origin lies on the axis
    motion.tail<3>() = a_W;
  }
}
// Adds `path`'s joint motions (JointMotion_W) to J's columns, 6 × num_positions: a follower's to
// its leader's column, scaled, under kTrackLeader.
void AddJacobianColumns(const MultibodyModel& model, const MultibodyData& data, std::span<const BodyIndex> path,
                        const Eigen::Vector3d& p_WF, Followers followers,
                        Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

// The forward pass: data.motion of every body from data.R_PC, p_PC (UpdateJointTransforms at q
// first), the base at rest with its frame accelerating at dv_base_B (base frame; RNEA's gravity
// enters as −g). Calls after_body(b, motion) as soon as body b's motion is known (RNEA takes the
// body's force there, while the motion is at hand: measured, a second loop costs it 2-4 %).
template <class AfterBody>
void UpdateMotions(const MultibodyModel& model, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                   Followers followers, const Eigen::Vector3d& dv_base_B, MultibodyData& data,
                   AfterBody&& after_body) {
  data.FitMotions(model);
  for (const BodyIndex b : model.all_bodies()) {
    const MultibodyBody& body = model.body(b);
    const int i = b.value;
    const Eigen::Matrix3d& R_PC = data.R_PC[i];
    const Eigen::Vector3d& p_PC = data.p_PC[i];
    BodyMotion& m = data.motion[i];
    if (!body.parent.valid()) {
      m.w.setZero();
      m.v.setZero();
      m.dw.setZero();
      m.dv.noalias() = R_PC.transpose() * dv_base_B;
    } else {
      const BodyMotion& p = data.motion[body.parent.value];
      m.w.noalias() = R_PC.transpose() * p.w;
      m.v.noalias() = R_PC.transpose() * (p.v + p.w.cross(p_PC));
      m.dw.noalias() = R_PC.transpose() * p.dw;
      m.dv.noalias() = R_PC.transpose() * (p.dv + p.dw.cross(p_PC));
    }
    const Eigen::Vector3d& axis = body.joint.axis_J();
    const Eigen::Vector3d s_qd = axis * BodyRate(body, qd, followers);
    const Eigen::Vector3d s_qdd = axis * BodyRate(body, qdd, followers);
    if (body.joint.type() == BodyJointType::kRevolute) {
      m.w += s_qd;
      m.dw += s_qdd + m.w.cross(s_qd);
      m.dv += m.v.cross(s_qd);
    } else {
      m.v += s_qd;
      m.dv += s_qdd + m.w.cross(s_qd);
    }
    after_body(b, m);
  }
}

inline void UpdateMotions(const MultibodyModel& model, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          Followers followers, const Eigen::Vector3d& dv_base_B, MultibodyData& data) {
  UpdateMotions(model, qd, qdd, followers, dv_base_B, data, [](BodyIndex, const BodyMotion&) {});
}

}  // namespace ringtoss
