#include "core/planning/throw_plan.h"

#include "core/errors.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {

const char* ThrowStrategyName(ThrowStrategy strategy) {
  switch (strategy) {
    case ThrowStrategy::kCircular: return "circular";
    case ThrowStrategy::kSampled: return "sampled";
  }
  return "?";
}

ThrowStrategy ParseThrowStrategy(const std::string& name) {
  if (name == "circular") return ThrowStrategy::kCircular;
  if (name == "sampled") return ThrowStrategy::kSampled;
  throw InputError("unknown throw strategy '" + name + "' (expected circular or sampled)");
}

const char* GraspStyleName(GraspStyle style) {
  switch (style) {
    case GraspStyle::kPush: return "push";
    case GraspStyle::kSling: return "sling";
  }
  return "?";
}

GraspStyle ParseGraspStyle(const std::string& name) {
  if (name == "push") return GraspStyle::kPush;
  if (name == "sling") return GraspStyle::kSling;
  throw InputError("unknown grasp style '" + name + "' (expected push or sling)");
}

Eigen::Isometry3d HeldPoseInHand(const ThrowContext& context, const Eigen::VectorXd& q) {
  return ComputeLinkPose(*context.robot, q, context.held_in_hand.link, context.scene->robot.X_WBase) *
         context.held_in_hand.X_LF;
}

FrameVelocity HeldVelocityInHand(const ThrowContext& context, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      ComputeGeometricJacobian(*context.robot, q, context.held_in_hand.link, context.held_in_hand.X_LF.translation(),
                               context.scene->robot.X_WBase);
  const Eigen::Matrix<double, 6, 1> V = J * qd;
  return FrameVelocity{V.head<3>(), V.tail<3>()};
}

}  // namespace ringtoss
