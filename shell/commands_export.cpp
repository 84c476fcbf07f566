// export trajectory, export log, export replay: the plan and the executed run as files.

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/errors.h"
#include "core/text/quote_text.h"
#include "core/execution/run_log.h"
#include "core/physics/world_setup.h"
#include "core/plot/replay_html.h"
#include "core/trajectory/trajectory_csv.h"
#include "shell/commands.h"
#include "shell/current_plan.h"
#include "shell/format.h"
#include "shell/session.h"

#ifndef RINGTOSS_THREE_JS
#define RINGTOSS_THREE_JS "/usr/share/javascript/three/three.min.js"
#endif

namespace ringtoss::shell {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// --every S, or the default.
double EveryFromArgs(const Args& args, double default_s, double min_s) {
  if (!args.has("--every")) return default_s;
  const double every_s = args.number("--every");
  if (!(every_s >= min_s) || every_s > 3600.0) {
    throw InputError("--every must be >= " + Fixed(min_s) + " and <= 3600 s, got " + Fixed(every_s));
  }
  return every_s;
}

const ExecutionReport& RequireExecution(Session& session) {
  RequireCurrentPlan(session);
  const ExecutionReport* report = session.OfLastPlan(session.execution);
  if (!report || !session.OfLastPlan(session.run_recording)) {
    throw InputError("nothing executed yet: run 'execute' or 'toss' first");
  }
  return *report;
}

std::string SceneFileName(Session& session) { return session.scene->scene().source_path.filename().string(); }

void ExportTrajectoryCommand(CommandContext& c) {
  const TossPlan& plan = RequireCurrentPlan(c.session);
  const std::string& file = c.args.word("FILE");
  const bool csv = EndsWith(file, ".csv");
  if (!csv && !EndsWith(file, ".json")) throw InputError("FILE must end in .csv or .json, got " + QuotedWord(file));
  const double period_s = EveryFromArgs(c.args, plan.simulation.time_step_s, 1e-6);
  const std::filesystem::path path = c.session.ResolvePath(file);
  const JointTrajectory trajectory = plan.Trajectory(c.session.scene->robot());
  if (csv) {
    WriteTrajectoryCsv(path, trajectory, SceneFileName(c.session), period_s);
  } else {
    WriteTrajectoryJson(path, trajectory, period_s, plan.release_time_s);
  }
  c.session.out << "exported " << trajectory.knots().size() << " knots, " << Fixed(trajectory.duration_s())
                << " s, sampled every " << Fixed(period_s) << " s to " << file << "\n";
}

void ExportLogCommand(CommandContext& c) {
  const ExecutionReport& report = RequireExecution(c.session);
  const std::string& file = c.args.word("FILE");
  if (!EndsWith(file, ".csv") && !EndsWith(file, ".json")) {
    throw InputError("FILE must end in .csv or .json, got " + QuotedWord(file));
  }
  const RunRecording& recording = c.session.run_recording->value;
  const TossPlan& plan = c.session.plan->value;
  const double every_s = EveryFromArgs(c.args, recording.time_step_s, 1e-6);
  const RunLogInput input{c.session.scene->robot(), plan, report, recording, SceneFileName(c.session)};
  const std::size_t rows = SelectRunSteps(recording, plan, report, every_s).size();
  WriteRunLog(c.session.ResolvePath(file), input, every_s);
  c.session.out << "exported " << rows << " of " << recording.steps.size() << " steps (every " << Fixed(every_s)
                << " s and both release instants), " << Fixed(recording.steps.back().t_s) << " s, to " << file << "\n";
}

std::string ReadThreeJs(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, std::string("cannot read three.js: ") + std::strerror(errno) +
                               " (Debian's libjs-three has it: bash scripts/setup.sh; or give --three FILE)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void ExportReplayCommand(CommandContext& c) {
  Session& session = c.session;
  const TossPlan& plan = RequireCurrentPlan(session);
  const std::string& file = c.args.word("FILE");
  if (!EndsWith(file, ".html")) throw InputError("FILE must end in .html, got " + QuotedWord(file));
  const double every_s = EveryFromArgs(c.args, 0.005, 0.001);
  if (every_s > 0.1) throw InputError("--every must be <= 0.1 s for a replay, got " + Fixed(every_s));
  const std::string three_path =
      c.args.has("--three") ? session.ResolvePath(c.args.word("--three")).string() : std::string(RINGTOSS_THREE_JS);
  const SceneState& state = session.RequireScene();
  const ExecutionReport* report = session.OfLastPlan(session.execution);
  const RunRecording* recording = session.OfLastPlan(session.run_recording);
  const bool executed = report && recording;
  plot::ReplayInput input{.scene = state.scene(), .robot = state.robot(), .plan = plan, .q_start = state.q()};
  input.three_js = ReadThreeJs(three_path);
  input.frame_period_s = every_s;
  if (executed) {
    input.report = report;
    input.recording = recording;
  } else {
    // The pads' gap at q = 0, from the session's world or (leaving the session as it is) a new one.
    input.gripper_closed_gap_m =
        session.world
            ? session.world->gripper_min_width_m()
            : BuildWorld(state.scene(), state.robot(), state.q(), session.CurrentWorldSetup())->gripper_min_width_m();
    input.gripper_close_speed_mps = plan.simulation.gripper_speed_mps;
    input.gripper_open_speed_mps = plan.simulation.gripper_open_speed_mps;
  }
  const std::string what =
      executed ? std::string("the executed run (") + (report->ideal_grasp ? "ideal" : "real") + " grasp)"
               : std::string("the plan (not executed)");
  input.title = "ringtoss: " + SceneFileName(session) + ", " + what;
  const plot::ReplayPage page = plot::BuildReplayPage(input);
  plot::WriteReplayPage(session.ResolvePath(file), page);
  std::ostream& out = session.out;
  for (const std::string& note : page.notes) out << "note: " << note << "\n";
  out << "exported the replay of " << what << ": " << page.frames << " frames over " << Fixed(page.duration_s, 3)
      << " s, release at " << Fixed(page.release_time_s, 3) << " s, " << Fixed(page.html.size() / 1e6, 2) << " MB to "
      << file << "\n";
}

}  // namespace

void RegisterExportCommands(CommandTable& table) {
  const OptionSpec every{.name = "--every", .kind = ArgKind::kNumber, .value_name = "S"};
  table.Add({.name = "export trajectory",
             .args = {{.name = "FILE", .kind = ArgKind::kPath}},
             .options = {every},
             .summary = "write the plan's joint trajectory (.csv or .json)",
             .help = "Sampled every time step, or every S seconds (--every S; every knot is kept either way).\n"
                     ".csv: docs/trajectory-csv.md (a # header with units and scene, time_s, phase, each arm\n"
                     "joint's position, velocity and acceleration, the gripper command); .json: shaped like a\n"
                     "ROS trajectory_msgs/JointTrajectory, with the gripper commands, phase labels and the\n"
                     "release instant beside it. 'follow' reads either back.",
             .handler = ExportTrajectoryCommand});
  table.Add({.name = "export log",
             .args = {{.name = "FILE", .kind = ArgKind::kPath}},
             .options = {every},
             .summary = "write the last execution step by step (.csv or .json)",
             .help = "docs/run-log.md. One row per time step (or the first step of every S seconds with\n"
                     "--every S, and always the steps at the planned and the measured release): time, phase,\n"
                     "every joint's q, qd and applied effort, the gripper's width and force, the thrown\n"
                     "object's pose and velocity, and the robot-scene, robot-object and object-scene contacts\n"
                     "(count, summed normal force, robot links).",
             .handler = ExportLogCommand});
  table.Add(
      {.name = "export replay",
       .args = {{.name = "FILE", .kind = ArgKind::kPath}},
       .options = {every, {.name = "--three", .kind = ArgKind::kPath, .value_name = "FILE"}},
       .summary = "write a 3D replay of the toss: one HTML file that opens offline",
       .help = std::string("The last execution (after 'execute' or 'toss'), else the plan alone with its predicted\n"
                           "flight. One self-contained page (three.js inlined; no server, no network): the robot\n"
                           "from its URDF visuals (links without, or with meshes, as their collision shapes), ring,\n"
                           "peg, platform and ground; play, pause, speed, a timeline with the plan's segments and\n"
                           "the release, orbit and zoom; the planned and simulated flights, contacts with force\n"
                           "arrows, the report's figures. Frames every S seconds (--every S, default 0.005 s, at\n"
                           "most 0.1) with the release step kept exactly. three.js: --three FILE, default ") +
               RINGTOSS_THREE_JS + " (Debian's libjs-three).",
       .handler = ExportReplayCommand});
}

}  // namespace ringtoss::shell
