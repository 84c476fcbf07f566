#pragma once
// The executed run as a file (docs/run-log.md): one row per recorded step (or per --every S),
// CSV or JSON, with every joint's q, q̇ and applied effort, the gripper, the thrown object's pose
// and velocity, contact summaries and the plan's phase. Numbers: 9 decimals, locale-independent.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/execution/run_recording.h"
#include "core/execution/toss_execution.h"
#include "core/model/robot_model.h"
#include "core/planning/toss_plan.h"

namespace ringtoss {

struct RunLogInput {
  const RobotModel& robot;
  const TossPlan& plan;
  const ExecutionReport& report;
  const RunRecording& recording;
  std::string scene_name;  // one line
};

// The steps to write: the first and last, the first step in every every_s interval from t = 0,
// and the steps at the planned and the measured release instants. every_s <= the time step: all.
// Throws InputError unless every_s > 0 and finite.
std::vector<std::size_t> SelectRunSteps(const RunRecording& recording, const TossPlan& plan,
                                        const ExecutionReport& report, double every_s);

std::string FormatRunLogCsv(const RunLogInput& input, double every_s);
std::string FormatRunLogJson(const RunLogInput& input, double every_s);
// By the extension: .csv or .json. Throws InputError for another extension or when the file
// cannot be written (FILE: cannot write run log: REASON).
void WriteRunLog(const std::filesystem::path& path, const RunLogInput& input, double every_s);

// A run log CSV read back: the header's column names and each row's cells (comments skipped).
struct RunLogTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  // Index of a column; throws InputError when there is none.
  std::size_t Column(std::string_view name) const;
  // A cell as a number; throws InputError naming the row and column when it is not one.
  double Number(std::size_t row, std::string_view column) const;
};
// Throws InputError (FILE:LINE) for a row whose cell count differs from the header's.
RunLogTable ParseRunLogCsv(std::string_view text, const std::string& source_name);
RunLogTable ReadRunLogCsv(const std::filesystem::path& path);

}  // namespace ringtoss
