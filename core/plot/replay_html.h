#pragma once
// The replay page: one self-contained HTML file (no server, no network) that plays a toss in 3D
// with three.js inlined — the robot from its URDF visuals (else its collision shapes), the ring,
// peg, platform and ground; the executed run (or the plan alone, with its predicted flight) at
// frame_period_s with the release instant kept exactly; the planned and simulated flights; the
// contacts with force arrows; the plan's segments on the timeline; the report's figures. The
// page's code is replay_page.h; its test interface (window.ringtoss) is described there.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/execution/run_recording.h"
#include "core/execution/toss_execution.h"
#include "core/model/robot_model.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss::plot {

struct ReplayInput {
  const Scene& scene;
  const RobotModel& robot;
  const TossPlan& plan;
  Eigen::VectorXd q_start;  // every movable joint, where the plan starts
  // The executed run; both null: the plan alone (its motion and predicted flight).
  const ExecutionReport* report = nullptr;
  const RunRecording* recording = nullptr;
  std::string three_js{};  // the three.js library (a classic script defining THREE), inlined as is
  std::string title{};
  double frame_period_s = 0.005;
  // The plan alone: the fingers' pad gap at q = 0 and their speeds (PhysicsWorld, PhysicsSettings).
  double gripper_closed_gap_m = 0.0;
  double gripper_close_speed_mps = 0.05;
  double gripper_open_speed_mps = 0.42;
};

struct ReplayPage {
  std::string html;
  std::vector<std::string> notes;  // what is drawn otherwise than the input says (mesh visuals, ...)
  std::size_t frames = 0;
  double duration_s = 0.0;
  double release_time_s = 0.0;  // the frame kept exactly: measured (executed) or planned
};

// Throws InputError for an executed run without its recording (or the reverse), an empty
// recording, a frame period not in [0.001, 0.1] s, or three_js without THREE in it.
ReplayPage BuildReplayPage(const ReplayInput& input);

// Writes the page; throws InputError (FILE: cannot write the replay page: REASON).
void WriteReplayPage(const std::filesystem::path& path, const ReplayPage& page);

}  // namespace ringtoss::plot
