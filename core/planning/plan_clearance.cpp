#include "core/planning/plan_clearance.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace ringtoss {

std::vector<std::pair<double, double>> FingerPath(const RobotModel& robot, const TossPlan& plan,
                                                  const Eigen::VectorXd& q_start) {
  const std::vector<int>& fingers = plan.grasp.finger_q_indices;
  if (fingers.empty()) return {};
  const JointLimits& lim = robot.joints()[robot.movable_joints()[fingers.front()]].limits;
  const GraspPlan& g = plan.grasp;
  // The pad gap is closed_width + 2 q.
  auto q_of_width = [&](double w) { return std::clamp(0.5 * (w - g.closed_width_m), lim.lower, lim.upper); };
  const double q_on_held = q_of_width(g.held_width_m);
  double grasp_start_s = 0.0;
  for (const PlanSegment& s : plan.segments) {
    if (s.phase == PlanPhase::kClose) grasp_start_s = s.start_time_s;
  }
  std::vector<std::pair<double, double>> path{{plan.knots.front().t_s, q_start(fingers.front())}};
  double q = q_start(fingers.front());
  double t = plan.knots.front().t_s;
  double target = q, speed = 0.0;
  auto advance_to = [&](double t_next) {
    if (speed > 0.0 && q != target) {
      const double reach_s = std::abs(target - q) / speed;
      if (t + reach_s <= t_next) {
        t += reach_s;
        q = target;
        path.push_back({t, q});
      } else {
        q += (target > q ? 1.0 : -1.0) * speed * (t_next - t);
        path.push_back({t_next, q});
      }
    }
    t = t_next;
  };
  for (const TrajectoryKnot& k : plan.knots) {
    if (!std::isfinite(k.gripper_width_m)) continue;
    advance_to(k.t_s);
    if (path.back().first < t) path.push_back({t, q});
    target = q_of_width(k.gripper_width_m);
    const bool holding = t >= grasp_start_s - 1e-12 && t < plan.release_command_time_s - 1e-12;
    if (holding) target = std::max(target, q_on_held);
    speed = target < q ? plan.simulation.gripper_speed_mps : plan.simulation.gripper_open_speed_mps;
  }
  advance_to(std::max(t, plan.end_time_s) + 10.0);
  return path;
}

MotionToCheck TossPlanMotion(const Scene& scene, const RobotModel& robot, const TossPlan& plan,
                             const JointTrajectory& trajectory, const Eigen::VectorXd& q_start, double threshold_m) {
  MotionToCheck m;
  m.arm = &trajectory;
  m.q_other = q_start;
  m.finger_q_indices = plan.grasp.finger_q_indices;
  m.finger_q_path = FingerPath(robot, plan, q_start);
  HeldObjectSchedule held;
  held.hand_link = plan.grasp.held_in_hand.link;
  held.X_LH = plan.grasp.held_in_hand.X_LF;
  for (const PlanSegment& s : plan.segments) {
    if (s.phase == PlanPhase::kGrasp) {
      held.approach_s = s.start_time_s;
    } else if (s.phase == PlanPhase::kClose) {
      held.grasp_start_s = s.start_time_s;
      held.attached_s = s.end_time_s;
    } else if (s.phase == PlanPhase::kLift) {
      held.lifted_s = s.end_time_s;
    }
  }
  held.release_s = plan.release_time_s;
  m.held = held;
  for (const PlanSegment& s : plan.segments) m.segments.push_back({PlanPhaseName(s.phase), s.start_time_s, s.end_time_s});
  m.X_WBase = scene.robot.X_WBase;
  m.time_step_s = plan.simulation.time_step_s;
  m.threshold_m = threshold_m;
  return m;
}

}  // namespace ringtoss
