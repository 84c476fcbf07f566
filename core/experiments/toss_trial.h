#pragma once
// One whole toss (plan, then execute) in a world of its own, reduced to the numbers experiments
// compare: the unit of work of sweeps and trials. It touches nothing shared, so any number of
// them can run at once on different threads.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/execution/miss_reason.h"
#include "core/execution/toss_execution.h"
#include "core/experiments/perturbation.h"
#include "core/model/robot_model.h"
#include "core/physics/world_setup.h"
#include "core/planning/robust_release.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

struct TossTrialSetup {
  WorldSetup world;                       // physics settings and friction overrides
  std::optional<double> gripper_force_N;  // the fingers' force limit; nullopt: the scene's
  TossPlanOptions plan;                   // the time step is the scene's (Scene::simulation)
  ExecutionOptions execution;             // ideal_grasp, landing timeout
  bool robust = false;  // plan with PlanRobustToss (the largest release margin) instead of PlanToss
  // The world's errors after planning (perturbation.h): the plan is made without them.
  Perturbation perturbation;
};

enum class TrialStatus {
  kRan,            // planned and executed
  kPlanFailed,     // the planner refused (PlanError): error says why
  kSimulationFailed,  // the world blew up (SimulationError): error says why
};
const char* TrialStatusName(TrialStatus status);  // "ran" | "plan_failed" | "simulation_failed"

struct TossTrialResult {
  TrialStatus status = TrialStatus::kRan;
  std::string error;  // the PlanError's or SimulationError's message
  // The plan (when planned).
  std::string strategy;     // ThrowStrategyName
  std::string grasp_style;  // GraspStyleName
  double planned_landing_error_m = 0.0;
  double planned_release_time_s = 0.0;
  Eigen::Vector3d planned_release_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d planned_release_velocity_mps = Eigen::Vector3d::Zero();
  double throw_joint_acceleration_rad_s2 = 0.0;  // |constant joint acceleration| of a circular throw; 0 otherwise
  double throw_travel_rad = 0.0;                 // its joint travel; 0 otherwise
  double min_clearance_m = 0.0;                  // the plan's (TossPlan::clearance)
  // The execution (when it ran): the report's keys (report --json).
  bool released = false;
  double release_time_s = 0.0;
  Eigen::Vector3d release_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d release_velocity_mps = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> landing_point_m;  // where it came down through the goal's height
  double landing_error_m = 0.0;  // NaN when it never came down through the goal's height
  bool on_target = false;        // over the peg (or in the ring)
  bool success = false;          // on target and no robot contact (ExecutionReport::success)
  bool robot_scene_contact = false;
  bool robot_self_contact = false;
  double max_robot_scene_force_N = 0.0;
  double max_slip_m = 0.0;
  double max_slip_rotation_rad = 0.0;
  bool robot_touched_after_release = false;
  bool dropped_early = false;
  bool rested = false;
  Eigen::Vector3d final_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d final_rpy_rad = Eigen::Vector3d::Zero();
  std::string target_reason;         // the game's test, in words
  MissCode miss_code = MissCode::kNone;
  std::string miss_reason;  // "" on success (MissReason)
};

// Plans the toss from q_start on the scene and executes it in a fresh world (perturbed by
// setup.perturbation: the miss is classified against the nominal plan). PlanError and
// SimulationError become the result's status; InputError (bad settings) is thrown.
TossTrialResult RunTossTrial(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                             const TossTrialSetup& setup);

}  // namespace ringtoss
