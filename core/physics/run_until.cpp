#include "core/physics/run_until.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/text/number_text.h"

namespace ringtoss {

const char* StopConditionName(StopCondition condition) {
  return condition == StopCondition::kRest ? "rest" : "landed";
}

bool BodyIsSlow(const BodyState& body, const RestCriteria& criteria) {
  return body.v_WB.norm() < criteria.max_speed_mps && body.w_WB.norm() < criteria.max_angular_speed_rad_s;
}

long long StepCountFor(double duration_s, double time_step_s, const std::string& what) {
  const double steps = std::round(duration_s / time_step_s);
  // Compared as doubles: only a count known to fit is converted.
  if (!(steps >= 0.0 && steps <= static_cast<double>(kMaxStepsPerRun))) {
    throw InputError(what + " " + ShortestText(duration_s) + " s at a time step of " + ShortestText(time_step_s) +
                     " s is " + ShortestText(steps) + " steps; at most " + std::to_string(kMaxStepsPerRun) +
                     " in one command");
  }
  return static_cast<long long>(steps);
}

RunResult RunUntil(PhysicsWorld& world, StopCondition condition, double timeout_s, const RestCriteria& criteria,
                   const std::atomic<bool>* cancel) {
  if (!std::isfinite(timeout_s) || timeout_s <= 0 || timeout_s > 3600) {
    throw InputError("timeout must be > 0 and <= 3600 s, got " + ShortestText(timeout_s));
  }
  const double h = world.time_step_s();
  const double max_steps_d = std::ceil(timeout_s / h - 1e-9);
  if (!(max_steps_d <= static_cast<double>(kMaxStepsPerRun))) StepCountFor(timeout_s, h, "timeout");  // throws
  const long long max_steps = static_cast<long long>(max_steps_d);
  // A hold longer than the timeout cannot be reached anyway: bounded before the conversion.
  const double hold_steps_d = std::ceil(criteria.hold_s / h - 1e-9);
  const long long hold_steps = static_cast<long long>(std::clamp(hold_steps_d, 0.0, max_steps_d + 1.0));
  RunResult result;
  long long slow_steps = 0;
  bool flew_free = false;
  // The thrown object lands on the other one (its target), the platform or the ground.
  const SceneBody supports[] = {world.roles().target, SceneBody::kPlatform, SceneBody::kGround};
  while (result.steps < max_steps) {
    if (cancel && cancel->load()) {
      result.interrupted = true;
      break;
    }
    world.Step();
    ++result.steps;
    if (condition == StopCondition::kRest) {
      slow_steps = BodyIsSlow(world.body_state(world.roles().thrown), criteria) ? slow_steps + 1 : 0;
      if (slow_steps >= hold_steps) {
        result.reached = true;
        break;
      }
      continue;
    }
    bool touches_support = false;
    for (const SceneBody& body : supports) touches_support = touches_support || world.ThrownTouches(body);
    const bool touches_robot = world.ThrownTouches(SceneBody::kRobot);
    if (!touches_support && !touches_robot) flew_free = true;
    if (flew_free && touches_support && !touches_robot) {
      result.reached = true;
      break;
    }
  }
  result.t_s = world.time_s();
  return result;
}

}  // namespace ringtoss
