#pragma once
// Free-flight validation (the study's §V-A check): the ring is put in a state, free of the
// gripper, and simulated until it rests. Reports where its centre crossed the peg-top height
// (measured, and predicted by the integrator's exact discrete flight: in vacuum its closed form,
// with the scene's air on the flight through air step for step), the landing error there,
// and whether it came to rest over the peg (kOverPegDefinition).

#include <Eigen/Core>
#include <optional>

#include "core/flight/flight.h"
#include "core/physics/physics_world.h"
#include "core/physics/run_until.h"

namespace ringtoss {

struct LaunchReport {
  BodyState start;
  std::optional<HeightCrossing> predicted_crossing;  // discrete-time flight (through air if on), no contact
  std::optional<HeightCrossing> crossing;            // from the simulated trajectory
  double predicted_landing_error_m = 0.0;            // NaN without a crossing
  double landing_error_m = 0.0;                      // NaN without a crossing
  bool rested = false;
  double end_time_s = 0.0;  // world time at rest (or at the timeout)
  BodyState final_state;
  PegEncirclement over_peg;
};

// The ring keeps the orientation of `start.X_WB`. Crossing times are relative to the launch.
// Throws InputError for a non-finite start, a bad timeout or a scene of game peg_into_ring (its
// ring is static), SimulationError from the world.
LaunchReport LaunchRing(PhysicsWorld& world, const Scene& scene, const BodyState& start, double timeout_s);

}  // namespace ringtoss
