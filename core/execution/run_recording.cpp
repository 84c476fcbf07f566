#include "core/execution/run_recording.h"

#include <algorithm>
#include <cmath>

namespace ringtoss {
namespace {

int RecordedLinkIndex(const RobotModel& robot, const std::string& body, const std::string& link) {
  if (body != "robot" || link.empty()) return -1;
  return robot.FindLink(link).value_or(-1);
}

}  // namespace

RunRecorder::RunRecorder(const PhysicsWorld& world, const RobotModel& robot) : robot_(robot), t0_s_(world.time_s()) {
  recording_.thrown_body = world.roles().thrown;
  recording_.time_step_s = world.time_step_s();
}

void RunRecorder::Record(const PhysicsWorld& world) {
  RunStep step;
  step.t_s = world.time_s() - t0_s_;
  step.q = world.q();
  step.qd = world.qd();
  step.effort = world.applied_efforts();
  if (step.effort.size() != step.q.size()) step.effort = Eigen::VectorXd::Zero(step.q.size());  // before any step
  if (world.has_gripper()) {
    step.gripper_width_m = world.gripper_width_m();
    step.gripper_force_N = world.gripper_force_N();
  }
  step.thrown = world.body_state(world.roles().thrown);
  for (const ContactReport& c : world.Contacts()) {
    RecordedContact r;
    r.body_a = SceneBody(c.body_a);
    r.body_b = SceneBody(c.body_b);
    r.link_a = RecordedLinkIndex(robot_, c.body_a, c.link_a);
    r.link_b = RecordedLinkIndex(robot_, c.body_b, c.link_b);
    r.p_W = c.p_W;
    r.normal_W = c.normal_W;
    r.normal_force_N = c.normal_force_N;
    r.friction_force_W = c.friction_force_W;
    step.contacts.push_back(r);
  }
  recording_.steps.push_back(std::move(step));
}

std::string PlanPhaseAt(const TossPlan& plan, double t_s) {
  if (plan.segments.empty() || t_s < plan.segments.front().start_time_s) return "before";
  for (auto it = plan.segments.rbegin(); it != plan.segments.rend(); ++it) {
    if (t_s >= it->start_time_s && t_s < it->end_time_s) return PlanPhaseName(it->phase);
  }
  return t_s >= plan.segments.back().end_time_s ? "after" : PlanPhaseName(plan.segments.front().phase);
}

std::size_t NearestStep(const RunRecording& recording, double t_s) {
  const auto& steps = recording.steps;
  const auto it =
      std::lower_bound(steps.begin(), steps.end(), t_s, [](const RunStep& s, double t) { return s.t_s < t; });
  if (it == steps.begin()) return 0;
  if (it == steps.end()) return steps.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - steps.begin());
  return (t_s - steps[i - 1].t_s) <= (steps[i].t_s - t_s) ? i - 1 : i;
}

}  // namespace ringtoss
