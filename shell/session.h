#pragma once
// What one run of the shell works on: the scene state, the command table, where output goes,
// and where relative paths resolve.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/analysis/slip_analysis.h"
#include "core/analysis/reach_map.h"
#include "core/execution/run_recording.h"
#include "core/execution/toss_execution.h"
#include "core/experiments/sweep.h"
#include "core/experiments/trials.h"
#include "core/physics/physics_world.h"
#include "core/physics/world_setup.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_state.h"
#include "shell/command_table.h"

namespace ringtoss::shell {

// A command's result with what it was computed from: the load (the session counts them), the
// scene state's revision then, and the plan made last (the session counts grasps and plans).
// A result is never cleared by hand: Session's accessors hand it out only while it is current.
template <class T>
struct Derived {
  T value;
  std::uint64_t load = 0;
  std::uint64_t scene_revision = 0;
  std::uint64_t plan = 0;
};

struct Session {
  Session(const CommandTable& table, std::ostream& output) : commands(table), out(output) {}

  const CommandTable& commands;
  std::ostream& out;
  std::unique_ptr<SceneState> scene;  // null until a scene is loaded
  // The physics world, built from the scene on first use; `reset` and `load` rebuild it.
  std::unique_ptr<PhysicsWorld> world;
  // Settings that outlive a reset (set solver ..., set control ...).
  PhysicsSettings physics_settings;
  // `set timestep`: the scene's time step (Scene::simulation, shared by the planner and the world)
  // is set to it, now and in every scene loaded later.
  std::optional<double> time_step_override_s;
  // `set friction` values, applied again after every rebuild.
  using FrictionOverride = ringtoss::FrictionOverride;
  std::map<SceneBody, FrictionOverride> friction_overrides;
  // Scenes loaded, and grasps and plans made, so far: the keys of the results below.
  std::uint64_t loads = 0;
  std::uint64_t plans = 0;
  // The planner's results: a grasp (plan grasp), the whole toss (plan throw / plan), the last
  // execution of it with its steps (export log, export replay). A plan made before the scene or
  // the joints changed is refused rather than run on the wrong scene.
  std::optional<Derived<GraspPlan>> grasp;
  std::optional<Derived<TossPlan>> plan;
  std::optional<Derived<ExecutionReport>> execution;
  std::optional<Derived<RunRecording>> run_recording;
  // The last `analyze slip` (for `export slip` and plots of the margin over time).
  std::optional<Derived<SlipAnalysis>> slip;
  // The last reach map (analyze reach), `sweep` and `trials` (complete, or the part done before an
  // interrupt), for later commands (plot ...) to draw against the scene they ran on.
  std::optional<Derived<ReachMap>> reach;
  std::optional<Derived<SweepResult>> sweep;
  std::optional<Derived<TrialsResult>> trials;

  // Stamps a result with the state it is computed from now.
  template <class T>
  Derived<T> Stamp(T value) const {
    return {std::move(value), loads, scene ? scene->revision() : 0, plans};
  }
  // Computed from the scene and joints as they are now.
  template <class T>
  const T* OfThisScene(const std::optional<Derived<T>>& r) const {
    return r && r->load == loads && scene && r->scene_revision == scene->revision() ? &r->value : nullptr;
  }
  // Computed from the plan (or grasp) made last, on the scene loaded now.
  template <class T>
  const T* OfLastPlan(const std::optional<Derived<T>>& r) const {
    return r && r->load == loads && r->plan == plans ? &r->value : nullptr;
  }
  // Computed on the scene loaded now (joints and poses may have moved since).
  template <class T>
  const T* OfThisLoad(const std::optional<Derived<T>>& r) const {
    return r && r->load == loads ? &r->value : nullptr;
  }
  // Relative paths in commands resolve against the folder of the file being run (empty: cwd).
  std::filesystem::path base_dir;
  int source_depth = 0;
  bool interactive = false;
  bool quit_requested = false;

  // Throws InputError when no scene is loaded.
  SceneState& RequireScene();
  // The world, built from the scene if there is none yet. Throws InputError without a scene.
  PhysicsWorld& RequireWorld();
  // The world settings as they stand: the physics settings and the friction overrides (the time
  // step is the scene's).
  WorldSetup CurrentWorldSetup() const;
  // Rebuilds the world from the scene (time 0, robot at the scene's joint positions).
  void ResetWorld();
  std::filesystem::path ResolvePath(const std::string& path) const;
  // Writes a file the user named (resolved as above) atomically: on failure the old file stays and
  // InputError says why, located at `file` as typed.
  void WriteOutputFile(const std::string& file, std::string_view text, std::string_view what) const;
};

}  // namespace ringtoss::shell
