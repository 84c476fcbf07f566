#pragma once
// Stepping a world until something happens to the thrown object (the ring, or the peg in
// peg_into_ring).
//   rest:   its speed stays below 5 mm/s and its angular speed below 0.05 rad/s for 0.2 s.
//   landed: it, after flying free (touching nothing), touches its target (the peg, or the ring),
//           the platform or the ground, and not the robot.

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

bool RingIsSlow(const RingState& ring, const RestCriteria& criteria);
bool BodyIsSlow(const BodyState& body, const RestCriteria& criteria);

struct RunResult {
  bool reached = false;
  double t_s = 0.0;     // world time when reached (or when the timeout stopped it)
  long long steps = 0;  // steps taken
};

// Steps until the condition holds or timeout_s of simulated time has passed.
// Throws InputError for a bad timeout, SimulationError from the world.
RunResult RunUntil(PhysicsWorld& world, StopCondition condition, double timeout_s,
                   const RestCriteria& criteria = {});

}  // namespace ringtoss
