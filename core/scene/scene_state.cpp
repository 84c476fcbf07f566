#include "core/scene/scene_state.h"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "core/math/pose.h"
#include "core/text/closest_word.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"

namespace ringtoss {
namespace {

constexpr double kLimitTolerance = 1e-12;

}  // namespace

void CheckPoseFinite(const Eigen::Isometry3d& X, const char* what) {
  if (!IsFinite(X)) throw InputError(std::string(what) + " pose must be finite");
  const Eigen::Vector3d p = X.translation();
  // The components first: the norm of 1e300s overflows.
  if (p.cwiseAbs().maxCoeff() > kMaxSceneDistance_m || p.norm() > kMaxSceneDistance_m) {
    throw InputError(std::string(what) + " position (" + ShortestText(p.x()) + ", " + ShortestText(p.y()) + ", " +
                     ShortestText(p.z()) + ") m is farther than " + ShortestText(kMaxSceneDistance_m) +
                     " m from the origin, outside the simulated world");
  }
}

void CheckPositionLimits(const RobotModel& robot, const Eigen::VectorXd& q) {
  if (q.size() != robot.num_positions()) {
    std::ostringstream msg;
    msg << "expected " << robot.num_positions() << " joint positions, got " << q.size();
    throw InputError(msg.str());
  }
  for (int i = 0; i < robot.num_positions(); ++i) {
    const Joint& joint = robot.joints()[robot.movable_joints()[i]];
    if (!std::isfinite(q(i))) throw InputError("joint " + joint.name + " position must be finite");
    if (q(i) < joint.limits.lower - kLimitTolerance || q(i) > joint.limits.upper + kLimitTolerance) {
      std::ostringstream msg;
      msg.precision(6);
      // A value of 1e308 is said as such, not as 309 digits (nor its degrees as inf).
      const bool huge = !(std::abs(q(i)) < 1e9);
      msg << std::fixed << "joint " << joint.name << " = " << (huge ? ShortestText(q(i)) : FixedText(q(i), 6));
      if (joint.type == JointType::kPrismatic) {
        msg << " m is outside its limits [" << joint.limits.lower << ", " << joint.limits.upper << "] m";
      } else {
        // Degrees beside radians: users often type degrees.
        constexpr double kDegPerRad = 180.0 / std::numbers::pi;
        msg << " rad";
        if (!huge) msg << " (" << FixedText(q(i) * kDegPerRad, 2) << " deg)";
        msg << " is outside its limits [" << joint.limits.lower << ", " << joint.limits.upper << "] rad ("
            << std::setprecision(2) << joint.limits.lower * kDegPerRad << " to " << joint.limits.upper * kDegPerRad
            << " deg)";
      }
      throw LimitError(msg.str());
    }
  }
}

Eigen::VectorXd InitialPositions(const Scene& scene, const RobotModel& robot) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_positions());
  for (const auto& [name, position] : scene.robot.initial_positions) {
    q(robot.joints()[robot.GetJointIndex(name)].q_index) = position;
  }
  robot.ApplyMimic(q);
  return q;
}

void CheckMimicPositions(const RobotModel& robot, const Eigen::VectorXd& q) {
  // The same tolerance as the limits: a value read back from printed text must pass.
  constexpr double kMimicTolerance = 1e-9;
  for (const int j : robot.movable_joints()) {
    const Joint& joint = robot.joints()[j];
    if (!joint.mimic) continue;
    const double follows = JointPosition(joint, q);
    if (!(std::abs(q(joint.q_index) - follows) <= kMimicTolerance)) {
      const Mimic& mimic = *joint.mimic;
      const char* unit = joint.type == JointType::kPrismatic ? " m" : " rad";
      throw InputError("joint " + joint.name + " follows " + robot.joints()[mimic.leader_joint].name + " (<mimic>: " +
                       ShortestText(mimic.multiplier) + " * " + robot.joints()[mimic.leader_joint].name + " + " +
                       ShortestText(mimic.offset) + " = " + FixedText(follows, 6) + unit + "), got " +
                       FixedText(q(joint.q_index), 6) + unit + "; set its leader instead");
    }
  }
}

SceneState::SceneState(LoadedScene loaded)
    : scene_(std::move(loaded.scene)), robot_(std::move(loaded.robot)), q_(InitialPositions(scene_, robot_)) {
  CheckPositionLimits(robot_, q_);
}

void SceneState::SetPositions(const Eigen::VectorXd& q) {
  CheckPositionLimits(robot_, q);
  CheckMimicPositions(robot_, q);
  if (q.size() == q_.size() && q == q_) return;
  q_ = q;
  ++revision_;
}

const Joint& SceneState::SettableJoint(std::string_view joint_name) const {
  const std::optional<int> index = robot_.FindJoint(joint_name);
  if (!index) {
    // Only the joints one can set: the fixed ones are no help here.
    const std::vector<std::string> names = robot_.position_names();
    std::string list;
    for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
    const auto near = ClosestWord(joint_name, names);
    throw InputError("unknown joint " + QuotedWord(joint_name) + (near ? " (did you mean " + *near + "?" : " (") +
                     (near ? " movable joints: " : "movable joints: ") + list + ")");
  }
  return robot_.joints()[*index];
}

void SceneState::SetJointPosition(std::string_view joint_name, double position) {
  const Joint& joint = SettableJoint(joint_name);
  if (joint.q_index < 0) throw InputError("joint " + joint.name + " is fixed");
  if (joint.mimic) {
    throw InputError("joint " + joint.name + " follows " + robot_.joints()[joint.mimic->leader_joint].name +
                     " (<mimic>); set " + robot_.joints()[joint.mimic->leader_joint].name + " instead");
  }
  if (!std::isfinite(position)) throw InputError("joint " + joint.name + " position must be finite");
  Eigen::VectorXd q = q_;
  q(joint.q_index) = position;
  robot_.ApplyMimic(q);  // its followers move with it
  SetPositions(q);
}

void SceneState::SetPose(Eigen::Isometry3d& X_now, const Eigen::Isometry3d& X_new) {
  if (X_now.matrix() == X_new.matrix()) return;
  X_now = X_new;
  ++revision_;
}

void SceneState::SetRingPose(const Eigen::Isometry3d& X_WRing) {
  CheckPoseFinite(X_WRing, "ring");
  SetPose(scene_.ring.X_WRing, X_WRing);
}

void SceneState::SetPegPose(const Eigen::Isometry3d& X_WPeg) {
  CheckPoseFinite(X_WPeg, "peg");
  SetPose(scene_.peg.X_WCylinder, X_WPeg);
}

void SceneState::SetPlatformPose(const Eigen::Isometry3d& X_WPlatform) {
  CheckPoseFinite(X_WPlatform, "platform");
  SetPose(scene_.platform.X_WBox, X_WPlatform);
}

void SceneState::SetSimulation(const SimulationSettings& settings) {
  CheckSimulationSettings(settings);
  scene_.simulation = settings;
}

}  // namespace ringtoss
