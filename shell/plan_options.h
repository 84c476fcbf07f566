#pragma once
// The plan options that plan, plan throw, toss, sweep and trials share: their specs, their help
// text, and the TossPlanOptions they make together with the session's settings.

#include <vector>

#include "core/planning/toss_plan.h"
#include "shell/command_table.h"
#include "shell/session.h"

namespace ringtoss::shell {

// --strategy, --joint, --travel, --grasp, --ignore-limits.
std::vector<OptionSpec> PlanOptionSpecs();
extern const char* const kPlanOptionsHelp;
// The options given, on the session's time step and gripper speed. Throws InputError for a bad
// value. Needs a loaded scene.
TossPlanOptions OptionsFromArgs(const Session& session, const Args& args);

}  // namespace ringtoss::shell
