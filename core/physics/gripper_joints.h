#pragma once
// Which of the robot's joints are its gripper's fingers, and the gripper's geometry from them.
// The one place fingers are identified: the world and the controller take them from here.

#include <Eigen/Core>
#include <optional>

#include "core/model/robot_model.h"

namespace ringtoss {

struct GripperJoints {
  int left = -1;  // q indices
  int right = -1;
  double closed_gap_m = 0.0;  // pad gap at q = 0
  double max_travel_m = 0.0;  // per finger
  double effort_limit_N = 0.0;
  double pad_width_m = 0.0;  // the first pad's face across the finger (the length of its contact line)

  double min_width_m() const { return closed_gap_m; }
  double max_width_m() const { return closed_gap_m + 2 * max_travel_m; }
  double width_m(const Eigen::VectorXd& q) const { return closed_gap_m + q(left) + q(right); }
  // The fingers' mean position (each q is that finger's distance from the centre).
  double mean_q(const Eigen::VectorXd& q) const { return 0.5 * (q(left) + q(right)); }
};

// The robot's two prismatic joints on one parent link, opening in opposite directions, with box
// pads; nullopt when the robot has no such pair.
std::optional<GripperJoints> FindGripper(const RobotModel& robot);

}  // namespace ringtoss
