#include "shell/recorded_execution.h"

#include <utility>

#include "core/execution/run_recording.h"

namespace ringtoss::shell {

void ExecuteAndRecord(Session& session, const TossPlan& plan, ExecutionOptions options) {
  session.ResetWorld();  // the plan starts from the scene
  const SceneState& state = session.RequireScene();
  RunRecorder recorder(*session.world, state.robot());
  options.after_step = [&recorder](const PhysicsWorld& world) { recorder.Record(world); };
  ExecutionReport report = ExecuteTossPlan(*session.world, state.scene(), state.robot(), plan, options);
  // Both or neither: a failed run keeps the previous pair.
  session.execution = session.Stamp(std::move(report));
  session.run_recording = session.Stamp(recorder.Take());
}

}  // namespace ringtoss::shell
