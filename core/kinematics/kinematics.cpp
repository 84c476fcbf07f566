#include "core/kinematics/kinematics.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

void CheckPositions(const RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.num_positions()) {
    throw InputError("expected " + std::to_string(model.num_positions()) + " joint positions, got " +
                     std::to_string(q.size()));
  }
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q(i))) {
      throw InputError("joint " + model.joints()[model.movable_joints()[i]].name + " position must be finite");
    }
  }
}

void CheckLink(const RobotModel& model, int link) {
  if (link < 0 || link >= static_cast<int>(model.links().size())) {
    throw InputError("link index " + std::to_string(link) + " out of range (the model has " +
                     std::to_string(model.links().size()) + " links)");
  }
}

void CheckBasePose(const Isometry3d& X_WB) {
  if (!X_WB.matrix().allFinite()) throw InputError("base pose must be finite");
}

// Pose of a joint's child link C in its parent link P: X_PC = X_PJ · motion(q). The child link
// frame is the joint frame after the motion (URDF), so the axis is also axis_J in C. A follower
// moves with its leader's entry of q (JointPosition).
Isometry3d ChildInParent(const Joint& joint, const Eigen::VectorXd& q) {
  switch (joint.type) {
    case JointType::kFixed:
      return joint.X_PJ;
    case JointType::kPrismatic: {
      Isometry3d X_PC = joint.X_PJ;
      X_PC.translation() += joint.X_PJ.linear() * (JointPosition(joint, q) * joint.axis_J);
      return X_PC;
    }
    case JointType::kRevolute:
    case JointType::kContinuous:
      break;
  }
  const double theta = JointPosition(joint, q);
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const Vector3d& a = joint.axis_J;
  const Matrix3d& R_PJ = joint.X_PJ.linear();
  Isometry3d X_PC;
  X_PC.translation() = joint.X_PJ.translation();
  if (a.x() == 0.0 && a.y() == 0.0) {
    // Axis ±z (every iiwa joint): R_JC only mixes the first two columns of R_PJ.
    const double sz = a.z() > 0.0 ? s : -s;
    X_PC.linear().col(0) = c * R_PJ.col(0) + sz * R_PJ.col(1);
    X_PC.linear().col(1) = c * R_PJ.col(1) - sz * R_PJ.col(0);
    X_PC.linear().col(2) = R_PJ.col(2);
  } else {
    // Rodrigues: R = c I + s [a]x + (1 - c) a aᵀ.
    const double v = 1.0 - c;
    Matrix3d R_JC;
    R_JC << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,  //
        a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,      //
        a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
    X_PC.linear().noalias() = R_PJ * R_JC;
  }
  X_PC.makeAffine();
  return X_PC;
}

}  // namespace

std::vector<Isometry3d> ComputeLinkPoses(const RobotModel& model, const Eigen::VectorXd& q, const Isometry3d& X_WB) {
  CheckPositions(model, q);
  CheckBasePose(X_WB);
  const std::vector<Link>& links = model.links();
  std::vector<Isometry3d> X_WL(links.size());
  if (links.empty()) return X_WL;
  X_WL[model.root_link()] = X_WB;
  // joints() is in tree order: a joint's parent link is posed before its child.
  for (const Joint& joint : model.joints()) {
    X_WL[joint.child_link] = X_WL[joint.parent_link] * ChildInParent(joint, q);
  }
  return X_WL;
}

Isometry3d ComputeLinkPose(const RobotModel& model, const Eigen::VectorXd& q, int link, const Isometry3d& X_WB) {
  CheckPositions(model, q);
  CheckLink(model, link);
  CheckBasePose(X_WB);
  // Walk up to the root: X_CL accumulates the link's pose in the current ancestor C.
  Isometry3d X_CL = Isometry3d::Identity();
  for (int j = model.links()[link].parent_joint; j >= 0;) {
    const Joint& joint = model.joints()[j];
    X_CL = ChildInParent(joint, q) * X_CL;
    j = model.links()[joint.parent_link].parent_joint;
  }
  return X_WB * X_CL;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ComputeGeometricJacobian(const RobotModel& model, const Eigen::VectorXd& q,
                                                                  int link, const Vector3d& p_LF,
                                                                  const Isometry3d& X_WB) {
  CheckPositions(model, q);
  CheckLink(model, link);
  CheckBasePose(X_WB);
  if (!p_LF.allFinite()) throw InputError("point p_LF must be finite");

  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.num_positions());
  J.setZero();
  // Walk up from the link, building each column in the link frame L (the world pose is known
  // only at the root); then rotate all columns into W.
  Isometry3d X_CL = Isometry3d::Identity();  // link L in the current ancestor C
  for (int j = model.links()[link].parent_joint; j >= 0;) {
    const Joint& joint = model.joints()[j];
    if (joint.q_index >= 0) {
      // C is the joint's child link: the axis is axis_J in C and the joint origin is C's origin.
      const Matrix3d R_LC = X_CL.linear().transpose();
      const Vector3d a_L = R_LC * joint.axis_J;
      // A follower's motion is its leader's, scaled: it adds to the leader's column (a leader
      // may also move the link itself). Without followers, plain assignment as always.
      const int column = joint.mimic ? joint.mimic->leader_q_index : joint.q_index;
      const double scale = joint.mimic ? joint.mimic->multiplier : 1.0;
      Eigen::Matrix<double, 6, 1> motion = Eigen::Matrix<double, 6, 1>::Zero();
      if (joint.type == JointType::kPrismatic) {
        motion.head<3>() = a_L;
      } else {
        const Vector3d p_LC = -(R_LC * X_CL.translation());
        motion.head<3>() = a_L.cross(p_LF - p_LC);
        motion.tail<3>() = a_L;
      }
      if (model.has_mimic_joints()) {
        J.col(column) += scale * motion;
      } else {
        J.col(column) = motion;
      }
    }
    X_CL = ChildInParent(joint, q) * X_CL;
    j = model.links()[joint.parent_link].parent_joint;
  }
  const Matrix3d R_WL = X_WB.linear() * X_CL.linear();
  for (Eigen::Index i = 0; i < J.cols(); ++i) {
    const Vector3d v = R_WL * J.col(i).head<3>();
    const Vector3d w = R_WL * J.col(i).tail<3>();
    J.col(i).head<3>() = v;
    J.col(i).tail<3>() = w;
  }
  return J;
}

}  // namespace ringtoss
