#pragma once
// Why a toss missed: a stable code for programs (trials' JSONL, report --json) and the words for
// people. The first of the robot contact, grasp, release, touch, slip and landing problems that
// the execution report shows, then the target test's own reason.

#include <span>
#include <string>

#include "core/execution/toss_execution.h"
#include "core/planning/toss_plan.h"

namespace ringtoss {

// Slip in the grasp beyond this counts as the reason for a miss (when nothing worse happened).
inline constexpr double kMissSlipThreshold_m = 0.005;

enum class MissCode {
  kNone,                 // a success
  kRobotHitScene,        // the robot touched the platform, the target or the ground
  kRobotHitItself,       // two robot links touched (not an allowed pair)
  kNeverReleased,        // the thrown object never left the fingers
  kDroppedEarly,         // it left the grasp before the release command
  kTouchedAfterRelease,  // the robot touched it in flight
  kSlidInGrasp,          // it slid more than kMissSlipThreshold_m before the release
  kNeverCameDown,        // it never came down through the goal's height
  kOffTarget,            // it crossed the goal's height, but not on target
};
// The code's stable name: "none", "robot_hit_scene", ..., "off_target".
const char* MissCodeName(MissCode code);
// Every code, in the order above (for parsing and documentation).
std::span<const MissCode> AllMissCodes();

struct Miss {
  MissCode code = MissCode::kNone;
  std::string text;  // "" on success
};
Miss ClassifyMiss(const TossPlan& plan, const ExecutionReport& report);

// ClassifyMiss(...).text: "" when the toss was a success.
std::string MissReason(const TossPlan& plan, const ExecutionReport& report);

}  // namespace ringtoss
