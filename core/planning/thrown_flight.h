#pragma once
// The thrown object's flight from its release as the world flies it, for the planner's landing
// predictions and its aim: in vacuum the closed-form discrete flight (core/flight/flight.h); with
// the scene's air on, the flight through air step by step (core/flight/air_flight.h) of the centre
// of mass, the held frame's origin (the ring's centre, the peg's centre of mass) followed from it
// as `launch` follows it (core/analysis/launch.cpp), so the two predictions are the same numbers.
// World frame W, SI units; H the held frame (throw_plan.h), B the body frame at the centre of mass.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/flight/air_flight.h"
#include "core/planning/projectile.h"
#include "core/planning/throw_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

struct ThrownFlight {
  Eigen::Vector3d g_W = Eigen::Vector3d(0.0, 0.0, -9.81);
  double h_s = 0.001;
  AirSettings air;                                    // enabled false: vacuum
  AirBody body;                                       // the thrown body as the air sees it (air on)
  Eigen::Vector3d p_HCm_m = Eigen::Vector3d::Zero();  // its centre of mass in H (the dented ring's is off centre)
};

// The scene's thrown object (the ring with the world's default 16 segments, or the peg in
// peg_into_ring) at the scene's time step, gravity and air.
ThrownFlight MakeThrownFlight(const Scene& scene);

// The held frame's state at release: its pose, its origin's velocity, the angular velocity.
struct ReleaseState {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();
};

// The throw plan's planned release state.
ReleaseState PlannedRelease(const ThrowPlan& plan);

// The centre of mass's state at release (air flight's start).
FreeBodyState BodyAtRelease(const ThrownFlight& flight, const ReleaseState& release);
// H's origin where the body is.
Eigen::Vector3d HeldOrigin(const ThrownFlight& flight, const FreeBodyState& state);

// H origin's first descending crossing of height z_m within max_time_s (PredictDescendingCrossing
// in vacuum; with air the samples after each step, as launch interpolates them); nullopt if none.
std::optional<HeightCrossing> PredictThrownCrossing(const ThrownFlight& flight, const ReleaseState& release, double z_m,
                                                    double max_time_s);

// H origin at t_s (air on: between steps on the straight line of its samples). t_s >= 0.
Eigen::Vector3d ThrownPositionAt(const ThrownFlight& flight, const ReleaseState& release, double t_s);

// The centre of mass's states through air after 0, 1, ..., steps steps (air on or off).
// With air on, these and the functions above throw PlanError (kAirUnreachable) when the explicit
// flight blows up (docs/air.md, "Stiffness"): the world could not fly it either.
std::vector<FreeBodyState> ThrownAirStates(const ThrownFlight& flight, const ReleaseState& release, int steps);

// The landing the planner predicts (PredictLanding of projectile.h in vacuum, bit for bit), with the
// air's terms from the release to the crossing when the air is on.
LandingPrediction PredictThrownLanding(const ThrownFlight& flight, const ReleaseState& release,
                                       const Eigen::Vector3d& p_goal_W, double max_time_s = 10.0);

}  // namespace ringtoss
