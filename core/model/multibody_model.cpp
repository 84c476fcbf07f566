#include "core/model/multibody_model.h"

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "core/model/robot_model.h"

namespace ringtoss {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

void BodyInertia::Add(double mass, const Isometry3d& X_BCm, const Matrix3d& I_Cm) {
  const Vector3d& p = X_BCm.translation();
  const Matrix3d& R = X_BCm.linear();
  mass_kg += mass;
  h_kgm += mass * p;
  // Into body axes, then from the centre to the origin (parallel axes: m (|p|² 1 − p pᵀ)).
  I_Lo_kgm2 += R * I_Cm * R.transpose() + mass * (p.squaredNorm() * Matrix3d::Identity() - p * p.transpose());
}

BodyJoint::BodyJoint(BodyJointType type, const Isometry3d& X_PJ, const Vector3d& axis_J)
    : type_(type), X_PJ_(X_PJ), axis_J_(axis_J) {
  z_sign_ = axis_J.x() == 0.0 && axis_J.y() == 0.0 ? (axis_J.z() > 0.0 ? 1 : -1) : 0;
}

Matrix3d BodyJoint::TurnAboutAxis(const Matrix3d& R_AJ, double c, double s) const {
  // R_JC = c 1 + s [a]× + (1 − c) a aᵀ.
  const Vector3d& a = axis_J_;
  const double v = 1.0 - c;
  Matrix3d R_JC;
  R_JC << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,  //
      a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,      //
      a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
  return R_AJ * R_JC;
}

MultibodyModel::MultibodyModel(std::vector<MultibodyBody> bodies) : bodies_(std::move(bodies)) {
  const int n = num_bodies();
  body_of_q_.assign(n, BodyIndex());
  all_bodies_.clear();
  for (int b = 0; b < n; ++b) {
    const MultibodyBody& body = bodies_[b];
    const std::string where = "multibody body " + std::to_string(b);
    if (body.parent.value >= b) throw InputError(where + ": its parent must come before it");
    if (body.q.value < 0 || body.q.value >= n || body_of_q_[body.q.value].valid()) {
      throw InputError(where + ": its q entry must be one of 0 .. " + std::to_string(n - 1) + ", each once");
    }
    body_of_q_[body.q.value] = BodyIndex(b);
    all_bodies_.emplace_back(b);
  }
  for (int b = 0; b < n; ++b) {
    if (!bodies_[b].follows) continue;
    const QIndex leader = bodies_[b].follows->leader;
    if (leader.value < 0 || leader.value >= n || bodies_[body_of_q_[leader.value].value].follows) {
      throw InputError("multibody body " + std::to_string(b) + ": its leader must be a q entry that follows nothing");
    }
    has_followers_ = true;
  }
}

MultibodyModel MultibodyModel::FromRobot(const RobotModel& robot) {
  const std::vector<Link>& links = robot.links();
  std::vector<BodyIndex> body_of_link(links.size());
  std::vector<Isometry3d> X_BL(links.size(), Isometry3d::Identity());
  std::vector<bool> is_body_frame(links.size(), true);
  std::vector<MultibodyBody> bodies(robot.num_positions());
  // joints() is in tree order: a joint's parent link is placed before its child.
  for (const Joint& joint : robot.joints()) {
    const Isometry3d X_BJ = X_BL[joint.parent_link] * joint.X_PJ;
    if (joint.type == JointType::kFixed) {
      body_of_link[joint.child_link] = body_of_link[joint.parent_link];
      X_BL[joint.child_link] = X_BJ;
      is_body_frame[joint.child_link] = false;
      continue;
    }
    MultibodyBody& body = bodies[joint.q_index];
    body.parent = body_of_link[joint.parent_link];
    body.joint = BodyJoint(joint.type == JointType::kPrismatic ? BodyJointType::kPrismatic : BodyJointType::kRevolute,
                           X_BJ, joint.axis_J);
    body.q = QIndex(joint.q_index);
    if (joint.mimic) body.follows = BodyFollows{QIndex(joint.mimic->leader_q_index), joint.mimic->multiplier, joint.mimic->offset};
    body_of_link[joint.child_link] = BodyIndex(joint.q_index);
  }
  BodyInertia base;
  for (std::size_t l = 0; l < links.size(); ++l) {
    if (!links[l].inertial) continue;
    const Inertial& in = *links[l].inertial;
    BodyInertia& target = body_of_link[l].valid() ? bodies[body_of_link[l].value].inertia : base;
    target.Add(in.mass_kg, X_BL[l] * in.X_LCm, in.I_Cm_kgm2);
  }
  MultibodyModel model(std::move(bodies));
  model.body_of_link_ = std::move(body_of_link);
  model.X_BL_ = std::move(X_BL);
  model.is_body_frame_ = std::move(is_body_frame);
  model.base_inertia_ = base;
  return model;
}

void MultibodyModel::PathTo(BodyIndex b, std::vector<BodyIndex>& path) const {
  path.clear();
  path.reserve(bodies_.size());
  for (; b.valid(); b = bodies_[b.value].parent) path.push_back(b);
  std::reverse(path.begin(), path.end());
}

}  // namespace ringtoss
