#include "core/experiments/toss_trial.h"

#include <cmath>

#include "core/errors.h"
#include "core/execution/miss_reason.h"
#include "core/math/pose.h"

namespace ringtoss {

const char* TrialStatusName(TrialStatus status) {
  switch (status) {
    case TrialStatus::kRan:
      return "ran";
    case TrialStatus::kPlanFailed:
      return "plan_failed";
    case TrialStatus::kSimulationFailed:
      return "simulation_failed";
  }
  return "?";
}

TossTrialResult RunTossTrial(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                             const TossTrialSetup& setup) {
  TossTrialResult result;
  TossPlan plan;
  try {
    plan = setup.robust ? PlanRobustToss(scene, robot, q_start, setup.plan) : PlanToss(scene, robot, q_start, setup.plan);
  } catch (const PlanError& e) {
    result.status = TrialStatus::kPlanFailed;
    result.error = e.what();
    return result;
  }
  result.strategy = ThrowStrategyName(plan.throw_plan.strategy);
  result.grasp_style = GraspStyleName(plan.throw_plan.grasp_style);
  result.planned_landing_error_m = plan.predicted.landing_error_m;
  result.planned_release_time_s = plan.release_time_s;
  result.planned_release_position_m = plan.throw_plan.X_WHeld_release.translation();
  result.planned_release_velocity_mps = plan.throw_plan.v_release_W;
  result.min_clearance_m = plan.clearance.min.distance_m;
  if (plan.throw_plan.circle) {
    result.throw_joint_acceleration_rad_s2 = std::abs(plan.throw_plan.circle->joint_acceleration_rad_s2);
    result.throw_travel_rad = plan.throw_plan.circle->travel_rad;
  }
  // The world as it is after planning: the nominal one unless perturbed.
  Scene world_scene = scene;
  WorldSetup world_setup = setup.world;
  std::optional<double> gripper_force_N = setup.gripper_force_N;
  TossPlan executed_plan;
  const bool perturbed = !setup.perturbation.identity();
  if (perturbed) {
    PerturbWorld(setup.perturbation, robot, world_scene, world_setup, gripper_force_N);
    executed_plan = PerturbPlan(plan, robot, setup.perturbation);
  }
  try {
    const std::unique_ptr<PhysicsWorld> world = BuildWorld(world_scene, robot, q_start, world_setup);
    if (gripper_force_N) world->SetGripperForceLimit(*gripper_force_N);
    const ExecutionReport report =
        ExecuteTossPlan(*world, world_scene, robot, perturbed ? executed_plan : plan, setup.execution);
    result.released = report.released;
    result.release_time_s = report.release_time_s;
    result.release_position_m = report.release_state.X_WB.translation();
    result.release_velocity_mps = report.release_state.v_WB;
    if (report.crossing) result.landing_point_m = report.crossing->p_W;
    result.landing_error_m = report.landing_error_m;
    result.on_target = report.on_target();
    result.success = report.success();
    result.robot_scene_contact = report.robot_contacts.scene_contact;
    result.robot_self_contact = report.robot_contacts.self_contact;
    result.max_robot_scene_force_N = report.robot_contacts.max_scene_force_N;
    result.max_slip_m = report.max_slip_m;
    result.max_slip_rotation_rad = report.max_slip_rotation_rad;
    result.robot_touched_after_release = report.robot_touched_after_release;
    result.dropped_early = report.dropped_early;
    result.rested = report.rested;
    result.final_position_m = report.final_state.X_WB.translation();
    result.final_rpy_rad = RpyFromRotation(report.final_state.X_WB.rotation());
    result.target_reason = report.target_reason();
    Miss miss = ClassifyMiss(plan, report);
    result.miss_code = miss.code;
    result.miss_reason = std::move(miss.text);
  } catch (const SimulationError& e) {
    result.status = TrialStatus::kSimulationFailed;
    result.error = e.what();
  }
  return result;
}

}  // namespace ringtoss
