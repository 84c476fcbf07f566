#pragma once
// Joint trajectories as files: CSV (read and write, docs/trajectory-csv.md) and JSON shaped like a
// ROS trajectory_msgs/JointTrajectory (written here, read by trajectory_json.h). Numbers are
// written with 9 decimals by std::to_chars (locale-independent; the same trajectory gives the same
// bytes).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/model/robot_model.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

// Reads a trajectory CSV. Errors are InputError with where = "FILE:LINE" (or "FILE" when the file
// cannot be read or has no header) and a message naming the column: unknown or fixed joint,
// missing time_s, wrong column count, non-number, NaN/inf, non-increasing time, position outside
// the joint's limits, empty file, duplicate column.
JointTrajectory ReadTrajectoryCsv(const std::filesystem::path& csv_path, const RobotModel& robot);
// The same on text; `source_name` names it in messages.
JointTrajectory ParseTrajectoryCsv(std::string_view csv_text, const std::string& source_name,
                                   const RobotModel& robot);

// Samples the trajectory from its first to its last knot every sample_period_s and at every knot
// (a grid time within 1 µs of a knot gives way to the knot), writing q, qd and qdd of each sample,
// so reading the file back gives a quintic trajectory through the same samples. Knot phase labels
// and gripper commands appear on their knot's row; the phase and gripper_width_m columns are
// written only when the trajectory has any. Throws InputError for sample_period_s < 1e-6 s or not
// finite, a scene name with a line break, or a file that cannot be written.
void WriteTrajectoryCsv(const std::filesystem::path& csv_path, const JointTrajectory& trajectory,
                        const std::string& scene_name, double sample_period_s);
std::string FormatTrajectoryCsv(const JointTrajectory& trajectory, const std::string& scene_name,
                                double sample_period_s);

// {"joint_names": [...], "points": [{"positions": [...], "velocities": [...], "accelerations":
// [...], "time_from_start": {"sec": S, "nanosec": N}}, ...]} at the same sample times as the CSV;
// time_from_start is t_s − start_time_s() (following starts at the first knot, as the physics
// world's FollowTrajectory does), rounded to the nanosecond. Beside that ROS message, what it has
// no place for: "gripper" [{"width_m", "time_from_start"}] and "phases" [{"phase",
// "time_from_start"}] at their knots (each only when the trajectory has any), and "release_time"
// (a Duration from the start) when release_time_s is given. ReadTrajectoryJson
// (trajectory_json.h) reads it back.
void WriteTrajectoryJson(const std::filesystem::path& json_path, const JointTrajectory& trajectory,
                         double sample_period_s, std::optional<double> release_time_s = std::nullopt);
std::string FormatTrajectoryJson(const JointTrajectory& trajectory, double sample_period_s,
                                 std::optional<double> release_time_s = std::nullopt);

}  // namespace ringtoss
