#pragma once
// Why a toss missed, in words: the first of the grasp, release, touch, slip and landing problems
// that the execution report shows, then the target test's own reason.

#include <string>

#include "core/execution/toss_execution.h"
#include "core/planning/toss_plan.h"

namespace ringtoss {

// Slip in the grasp beyond this counts as the reason for a miss (when nothing worse happened).
inline constexpr double kMissSlipThreshold_m = 0.005;

// "" when the toss landed on target (over the peg, or in the ring).
std::string MissReason(const TossPlan& plan, const ExecutionReport& report);

}  // namespace ringtoss
