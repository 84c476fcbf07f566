#pragma once
// Stepping a world until something happens to the thrown object (the ring, or the peg in
// peg_into_ring).
//   rest:   its speed stays below 5 mm/s and its angular speed below 0.05 rad/s for 0.2 s.
//   landed: it, after flying free (touching nothing), touches its target (the peg, or the ring),
//           the platform or the ground, and not the robot.

#include <atomic>
#include <string>

#include "core/physics/physics_world.h"

namespace ringtoss {

enum class StopCondition { kRest, kLanded };
const char* StopConditionName(StopCondition condition);

struct RestCriteria {
  double max_speed_mps = 0.005;
  double max_angular_speed_rad_s = 0.05;
  double hold_s = 0.2;
};

bool BodyIsSlow(const BodyState& body, const RestCriteria& criteria);

// The most steps one command may ask for (at the default 1 ms, 2.8 hours of simulated time).
inline constexpr long long kMaxStepsPerRun = 10'000'000;

// round(duration_s / time_step_s) as a step count (0 <= n <= kMaxStepsPerRun). Throws InputError
// naming `what` and the count otherwise (also for NaN), so no float-to-int conversion overflows.
long long StepCountFor(double duration_s, double time_step_s, const std::string& what);

struct RunResult {
  bool reached = false;
  bool interrupted = false;  // *cancel was set: stopped after the last whole step
  double t_s = 0.0;     // world time when reached (or when the timeout stopped it)
  long long steps = 0;  // steps taken
};

// Steps until the condition holds, timeout_s of simulated time has passed, or *cancel is set
// (checked before every step). Throws InputError for a bad timeout, SimulationError from the world.
RunResult RunUntil(PhysicsWorld& world, StopCondition condition, double timeout_s,
                   const RestCriteria& criteria = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace ringtoss
