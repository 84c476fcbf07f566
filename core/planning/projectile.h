#pragma once
// The ring's flight from release to goal (the study's §III-B), world frame W, SI units.
//   v0 = (p_goal − p_init)/T − ½ g T                        (any flight time T > 0)
//   level release (v0_z = 0): T = √(2 Δz / |g|), Δz = height of the release above the goal.
// The simulator's symplectic Euler flight lands g·h·t/2 below the parabola (core/flight/flight.h),
// so the *Discrete* variants solve for the release velocity whose discrete flight (step h) passes
// exactly through the goal at a step boundary count that need not be whole: p(t) = p0 + v0 t +
// ½ g t² + ½ g h t, i.e. the parabola with g·h/2 added to v0.

#include <Eigen/Core>
#include <optional>

#include "core/flight/air_flight.h"
#include "core/flight/flight.h"
#include "core/scene/scene.h"

namespace ringtoss {

// v0 of the exact parabola through p_goal after T. Throws InputError unless T > 0 and all finite.
Eigen::Vector3d ReleaseVelocity(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                                const Eigen::Vector3d& g_W, double flight_time_s);

// v0 whose discrete flight at step h_s (the simulator's) passes through p_goal after T: the
// parabola's v0 minus ½ g h.
Eigen::Vector3d DiscreteReleaseVelocity(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                                        const Eigen::Vector3d& g_W, double flight_time_s, double h_s);

// Flight time of a level release (zero velocity along g) from p_init down to p_goal's height,
// exact parabola: T = √(2 Δz / |g|). Throws PlanError when the release is not above the goal
// (Δz <= 0), InputError for g = 0 or non-finite input.
double LevelReleaseFlightTime(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                              const Eigen::Vector3d& g_W);

// The same for the discrete flight: the root of ½|g| T² + ½|g| h T = Δz (a level release falls
// ½ g h t further than the parabola, so it arrives a little earlier).
double DiscreteLevelReleaseFlightTime(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                                      const Eigen::Vector3d& g_W, double h_s);

// Where the thrown object released at (p0, v0) is predicted to cross the goal's height in the
// simulator (its discrete flight, no contact), and the landing error there (distance to the goal:
// ThrowGoal, the peg-top centre or the ring-top centre).
struct LandingPrediction {
  std::optional<HeightCrossing> crossing;  // nullopt: never descends through the peg-top height
  double landing_error_m = 0.0;            // NaN without a crossing
  // With the scene's air on (thrown_flight.h): the air's terms from the release to the crossing.
  std::optional<AirFlightTerms> air;
};
LandingPrediction PredictLanding(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W, const Eigen::Vector3d& g_W,
                                 double h_s, const Eigen::Vector3d& p_goal_W, double max_time_s = 10.0);

}  // namespace ringtoss
