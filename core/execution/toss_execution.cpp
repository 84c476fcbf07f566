#include "core/execution/toss_execution.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/physics/run_until.h"

namespace ringtoss {
namespace {

double SegmentEnd(const TossPlan& plan, PlanPhase phase) {
  for (const PlanSegment& s : plan.segments) {
    if (s.phase == phase) return s.end_time_s;
  }
  throw InputError(std::string("the plan has no '") + PlanPhaseName(phase) + "' segment");
}

double RotationAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

// A contact-free gap this long after the command counts as the ring having left the pads.
constexpr double kReleaseWindow_s = 0.2;
// While held, this long without touching the robot means the ring has dropped out.
constexpr double kLostGrasp_s = 0.02;

}  // namespace

ExecutionReport ExecuteTossPlan(PhysicsWorld& world, const Scene& scene, const RobotModel& robot, const TossPlan& plan,
                                const ExecutionOptions& options) {
  if (!(options.landing_timeout_s > 0.0) || options.landing_timeout_s > 3600.0) {
    throw InputError("landing timeout must be > 0 and <= 3600 s");
  }
  ExecutionReport report;
  report.game = scene.game;
  report.ideal_grasp = options.ideal_grasp;
  const double h = world.time_step_s();
  const double t0 = world.time_s();
  report.start_time_s = t0;
  auto plan_time = [&] { return world.time_s() - t0; };
  RobotContactWatch watch(scene, robot);
  auto step = [&] {
    world.Step();
    watch.Observe(world);
    if (options.after_step) options.after_step(world);
  };
  // Steps until plan time reaches t (to within roundoff of the step grid).
  auto step_until = [&](double t_s, auto&& each_step) {
    while (plan_time() < t_s - 0.5 * h) {
      step();
      each_step();
    }
  };

  // Ideal grasp: the fingers open once the ring is welded (at the lift), so that no pad touches
  // it when the weld lets go.
  std::vector<TrajectoryKnot> knots = plan.knots;
  if (options.ideal_grasp) {
    for (TrajectoryKnot& k : knots) {
      if (k.phase == PlanPhaseName(PlanPhase::kLift)) k.gripper_width_m = plan.grasp.open_width_m;
    }
  }
  world.FollowTrajectory(JointTrajectory(robot, plan.joint_names, knots));
  if (options.after_step) options.after_step(world);
  const int hand = plan.grasp.hand_link;
  const double grasped_at_s = SegmentEnd(plan, PlanPhase::kClose);
  step_until(grasped_at_s, [] {});
  if (options.ideal_grasp) world.WeldThrownToLink(hand);

  // Held: measure the ring against the hand until it is told to go.
  const Eigen::Isometry3d X_LB0 = world.ThrownPoseInLink(hand);
  const double hold_until_s = options.ideal_grasp ? plan.release_time_s : plan.release_command_time_s;
  const long long lost_steps_limit = static_cast<long long>(std::ceil(kLostGrasp_s / h - 1e-9));
  long long untouched_steps = 0;
  step_until(hold_until_s, [&] {
    const Eigen::Isometry3d X_LB = world.ThrownPoseInLink(hand);
    const GraspSlipSample slip{plan_time(), (X_LB.translation() - X_LB0.translation()).norm(),
                               RotationAngle(X_LB0.linear().transpose() * X_LB.linear())};
    report.grasp_slip.push_back(slip);
    report.max_slip_m = std::max(report.max_slip_m, slip.slip_m);
    report.max_slip_rotation_rad = std::max(report.max_slip_rotation_rad, slip.slip_rotation_rad);
    if (!options.ideal_grasp) {
      untouched_steps = world.ThrownTouches(SceneBody::kRobot) ? 0 : untouched_steps + 1;
      if (untouched_steps >= lost_steps_limit && !report.dropped_early) {
        report.dropped_early = true;
        report.release_time_s = plan_time() - kLostGrasp_s;
      }
    }
  });

  // Release: the weld lets go now; real fingers let go when the last contact ends.
  if (options.ideal_grasp) {
    world.ReleaseThrownWeld();
    report.released = true;
    report.release_time_s = plan_time();
    report.release_state = world.body_state(world.roles().thrown);
  } else if (report.dropped_early) {
    report.released = true;
    report.release_state = world.body_state(world.roles().thrown);
  } else {
    const double give_up_s = plan_time() + kReleaseWindow_s;
    while (plan_time() < give_up_s - 0.5 * h) {
      step();
      if (!world.ThrownTouches(SceneBody::kRobot)) {
        report.released = true;
        report.release_time_s = plan_time() - h;  // touched during the previous step, not this one
        report.release_state = world.body_state(world.roles().thrown);
        break;
      }
    }
    if (!report.released) report.release_time_s = plan_time();
  }

  // Flight and landing: until the ring rests (or the timeout), watching for the robot.
  const RestCriteria rest;
  const long long hold_steps = static_cast<long long>(std::ceil(rest.hold_s / h - 1e-9));
  const long long max_steps = static_cast<long long>(std::ceil(options.landing_timeout_s / h - 1e-9));
  std::vector<TrajectorySample> samples{{plan_time(), world.body_state(world.roles().thrown).X_WB.translation()}};
  report.flight.push_back({plan_time(), world.body_state(world.roles().thrown)});
  long long slow_steps = 0;
  for (long long k = 0; k < max_steps; ++k) {
    step();
    const BodyState thrown = world.body_state(world.roles().thrown);
    report.flight.push_back({plan_time(), thrown});
    samples.push_back({plan_time(), thrown.X_WB.translation()});
    if (report.released && !report.robot_touched_after_release && world.ThrownTouches(SceneBody::kRobot)) {
      report.robot_touched_after_release = true;
      report.robot_touch_time_s = plan_time();
      for (const auto& c : world.Contacts(world.roles().thrown)) {
        if (c.body_a == "robot" || c.body_b == "robot") report.robot_touch_link = c.body_a == "robot" ? c.link_a : c.link_b;
      }
    }
    slow_steps = BodyIsSlow(thrown, rest) ? slow_steps + 1 : 0;
    if (slow_steps >= hold_steps) {
      report.rested = true;
      break;
    }
  }
  const Eigen::Vector3d p_goal_W = ThrowGoal(scene);
  report.crossing = FindDescendingCrossing(samples, p_goal_W.z());
  report.landing_error_m = report.crossing ? (report.crossing->p_W - p_goal_W).norm()
                                           : std::numeric_limits<double>::quiet_NaN();
  report.final_state = world.body_state(world.roles().thrown);
  if (scene.game == Game::kPegIntoRing) {
    report.in_ring = EvaluatePegInRing(report.final_state.X_WB, scene.peg, scene.ring.X_WRing, scene.ring);
  } else {
    report.over_peg = EvaluateRingOverPeg(report.final_state.X_WB, scene.ring, scene.peg);
  }
  // The follow-through may end after the ring rests: run the plan out, still watching the robot.
  step_until(plan.end_time_s, [] {});
  report.robot_contacts = watch.summary();
  report.robot_contacts.first_scene_time_s -= t0;
  report.robot_contacts.first_self_time_s -= t0;
  report.end_time_s = plan_time();
  return report;
}

}  // namespace ringtoss
