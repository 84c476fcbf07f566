#pragma once
// The session's plan, only if it was made from the scene and joint positions as they are now
// (shared by the plan and plot commands).

#include "core/planning/toss_plan.h"
#include "shell/session.h"

namespace ringtoss::shell {

// Throws InputError without a scene, without a plan, or when the scene or joints changed since.
const TossPlan& RequireCurrentPlan(Session& session);

}  // namespace ringtoss::shell
