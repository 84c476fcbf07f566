#pragma once
// The live scene the shell works on: the loaded scene, its robot model and the current
// configuration (joint positions, ring/peg/platform poses). Every setter validates first and
// changes nothing when it throws.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "core/model/robot_model.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

namespace ringtoss {

class SceneState {
 public:
  explicit SceneState(LoadedScene loaded);
  static SceneState LoadFile(const std::filesystem::path& scene_path) {
    return SceneState(LoadSceneFile(scene_path));
  }

  // The scene as currently posed (ring/peg/platform poses reflect the setters below).
  const Scene& scene() const { return scene_; }
  const RobotModel& robot() const { return robot_; }
  // Current joint positions, one per movable joint.
  const Eigen::VectorXd& q() const { return q_; }
  // Counts the changes since the load (a setter that changes a value adds one; one that sets the
  // same value, none): results computed from the state carry it, and are stale once it moves on.
  std::uint64_t revision() const { return revision_; }

  // Throws LimitError naming the first joint outside its limits, InputError for a wrong size or NaN,
  // or for a follower's entry that is not its leader's image (CheckMimicPositions).
  void SetPositions(const Eigen::VectorXd& q);
  // Throws InputError for an unknown, fixed or mimic joint, LimitError outside the limits (its
  // followers' included). The followers move with it.
  void SetJointPosition(std::string_view joint_name, double position);
  // The joint of that name; InputError for an unknown one, listing the movable joints (and the
  // nearest name).
  const Joint& SettableJoint(std::string_view joint_name) const;

  // Throws InputError when the pose is not finite.
  void SetRingPose(const Eigen::Isometry3d& X_WRing);
  void SetPegPose(const Eigen::Isometry3d& X_WPeg);
  void SetPlatformPose(const Eigen::Isometry3d& X_WPlatform);
  // The time step and finger speeds the planner and the world use (CheckSimulationSettings).
  void SetSimulation(const SimulationSettings& settings);

 private:
  void SetPose(Eigen::Isometry3d& X_now, const Eigen::Isometry3d& X_new);

  Scene scene_;
  RobotModel robot_;
  Eigen::VectorXd q_;
  std::uint64_t revision_ = 0;
};

// The scene's initial joint positions (robot.initial_positions; unlisted joints 0, followers
// from their leaders), one per movable joint of `robot`. Throws InputError for a joint the robot
// does not have.
Eigen::VectorXd InitialPositions(const Scene& scene, const RobotModel& robot);

// Throws InputError when a follower's entry of q is not multiplier · leader + offset (within 1e-9).
void CheckMimicPositions(const RobotModel& robot, const Eigen::VectorXd& q);
// Throws LimitError when q(i) lies outside joint i's position limits (tolerance 1e-12).
void CheckPositionLimits(const RobotModel& robot, const Eigen::VectorXd& q);
// Throws InputError unless the pose is finite and within kMaxSceneDistance_m of the origin.
void CheckPoseFinite(const Eigen::Isometry3d& X, const char* what);

}  // namespace ringtoss
