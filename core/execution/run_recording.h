#pragma once
// The executed run step by step, as ExecuteTossPlan's after_step sees it: every joint's q, q̇ and
// applied effort, the gripper, the thrown object's state and the contacts. For the run log
// (run_log.h) and the replay page (core/plot/replay_html.h). One RunStep is ~0.5 kB with a few
// contacts, so a default toss (~25 k steps) records ~12 MB: kept only where asked for.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "core/physics/physics_world.h"
#include "core/planning/toss_plan.h"

namespace ringtoss {

struct RecordedContact {
  SceneBody body_a = SceneBody::kRobot;
  SceneBody body_b = SceneBody::kRobot;
  int link_a = -1;  // the robot link, or -1 for another body
  int link_b = -1;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // unit, from b towards a
  double normal_force_N = 0.0;
  Eigen::Vector3d friction_force_W = Eigen::Vector3d::Zero();  // on a
  // The whole contact force on a, N.
  Eigen::Vector3d force_W() const { return normal_force_N * normal_W + friction_force_W; }
};

struct RunStep {
  double t_s = 0.0;               // plan time (world time − the run's start)
  Eigen::VectorXd q, qd, effort;  // every movable joint, in the robot's q order (rad or m, /s, N·m or N)
  double gripper_width_m = 0.0;   // 0 without a gripper
  double gripper_force_N = 0.0;
  BodyState thrown;                       // the ring (ring_over_peg) or the peg (peg_into_ring)
  std::vector<RecordedContact> contacts;  // every contact of the step
};

struct RunRecording {
  SceneBody thrown_body = SceneBody::kRing;
  double time_step_s = 0.0;
  std::vector<RunStep> steps;  // the state before the first step, then one per step
};

// Records a run from the world's time at construction (the plan's t = 0). Pass Record as
// ExecutionOptions::after_step.
class RunRecorder {
 public:
  RunRecorder(const PhysicsWorld& world, const RobotModel& robot);
  void Record(const PhysicsWorld& world);
  RunRecording Take() { return std::move(recording_); }

 private:
  const RobotModel& robot_;
  double t0_s_ = 0.0;
  RunRecording recording_;
};

// The plan's phase at plan time t_s (the segment holding it; the later one at a boundary), or
// "after" once the plan has ended, "before" ahead of its start.
std::string PlanPhaseAt(const TossPlan& plan, double t_s);

// Index of the recorded step nearest t_s (steps are time ordered; the recording is not empty).
std::size_t NearestStep(const RunRecording& recording, double t_s);

}  // namespace ringtoss
