#pragma once
// Reads back the JSON trajectory that WriteTrajectoryJson writes (docs/trajectory-csv.md, JSON):
// a ROS trajectory_msgs/JointTrajectory with the optional "gripper", "phases" and "release_time"
// beside it, so that `follow` takes either file.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/model/robot_model.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

struct TrajectoryJson {
  JointTrajectory trajectory;            // starts at t = 0 (time_from_start)
  std::optional<double> release_time_s;  // "release_time", when present
};

// Throws InputError "FILE:LINE: MESSAGE" for malformed JSON, a missing or mistyped member, an
// unknown or fixed joint, a point with the wrong number of entries, times that do not increase, a
// position outside its joint's limits, or a gripper command or phase at a time no point has.
TrajectoryJson ParseTrajectoryJson(std::string_view json_text, const std::string& source_name, const RobotModel& robot);
TrajectoryJson ReadTrajectoryJson(const std::filesystem::path& json_path, const RobotModel& robot);

}  // namespace ringtoss
