#pragma once
// Every execution the shell runs goes through here, so that the session's execution report and
// its step-by-step recording (for export log and export replay) always belong to the same run.

#include "core/execution/toss_execution.h"
#include "shell/session.h"

namespace ringtoss::shell {

// Rebuilds the world from the scene, runs the plan, and keeps the report and the recording.
void ExecuteAndRecord(Session& session, const TossPlan& plan, ExecutionOptions options);

}  // namespace ringtoss::shell
