#pragma once
// The thrown body's free flight through air at the simulator's step, as PhysicsWorld::Step makes
// it once the air wrench is applied (core/physics/air_wrench.h), and the release velocity that
// flies it through a goal (shooting). World frame W, SI units, B the body frame at its centre of
// mass.
//
// One step of h, from the state at the step's start (p, v, R, L = I_W(R)·ω):
//   (F, τ) = ComputeAirWrench(state)              the wrench from the start state
//   v' = v + (g + F/m)·h,  p' = p + v'·h          Bullet's solver adds F·h/m with gravity's
//   L' = L + τ·h                                   impulse, then moves the body with v'; the
//   R' = RotateFreely(R, L', I_B, h)               world's free turn (free_rotation.h) takes the
//   ω' = I_W(R')⁻¹·L'                              torque's impulse as a change of L
// With the air off (or F = τ = 0) the translation is flight.h's discrete flight exactly.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "core/flight/air_model.h"
#include "core/flight/flight.h"

namespace ringtoss {

// One step. Throws InputError for h_s <= 0 or what ComputeAirWrench refuses.
FreeBodyState StepAirFlight(const AirSettings& air, const AirBody& body, const FreeBodyState& state,
                            const Eigen::Vector3d& g_W, double h_s);

// The states after 0, 1, ..., steps steps.
std::vector<FreeBodyState> AirFlightStates(const AirSettings& air, const AirBody& body, const FreeBodyState& start,
                                           const Eigen::Vector3d& g_W, double h_s, int steps);

// The first descending crossing of height z_m by the centre of mass, within max_time_s
// (max_time_s / h_s <= 1e7), as PredictDescendingCrossing defines it; nullopt if none.
std::optional<HeightCrossing> PredictAirCrossing(const AirSettings& air, const AirBody& body,
                                                 const FreeBodyState& start, const Eigen::Vector3d& g_W, double h_s,
                                                 double z_m, double max_time_s);

// Where the centre of mass is at time t_s (between steps: on the straight path of the step).
Eigen::Vector3d AirFlightPositionAt(const AirSettings& air, const AirBody& body, const FreeBodyState& start,
                                    const Eigen::Vector3d& g_W, double h_s, double t_s);

// The air's force along a flight, split by what it does: buoyancy (−ρ V g, ComputeAirWrench's
// own term), and the rest (drag, lift, added mass) along the centre of mass's velocity (drag:
// against it) and across it (lift). Magnitudes in N (drag signed: > 0 slows the body), torque about
// the centre of mass in N·m; "peak" is the largest over the states given.
struct AirFlightTerms {
  double buoyancy_N = 0.0;
  double drag_at_release_N = 0.0;
  double lift_at_release_N = 0.0;
  double torque_at_release_Nm = 0.0;
  double peak_drag_N = 0.0;
  double peak_lift_N = 0.0;
  double peak_torque_Nm = 0.0;
};
// From the states of a flight, the first the release. Throws InputError for no states.
AirFlightTerms SummarizeAirFlight(const AirSettings& air, const AirBody& body, const std::vector<FreeBodyState>& states,
                                  const Eigen::Vector3d& g_W);

// Newton's method on a shooting miss: finds u with |miss(u)| <= tolerance (miss has as many
// components as u), the Jacobian by central differences (step 1e-6·max(1, |u|)), each Newton step
// halved until the miss shrinks (a kink where the flight's step count changes can overshoot).
// `miss` may throw (PlanError: the release is out of reach); converged false when max_iterations
// Newton steps did not bring the miss within the tolerance.
struct NewtonShooting {
  Eigen::VectorXd u;
  Eigen::VectorXd miss;
  int iterations = 0;
  bool converged = false;
};
NewtonShooting SolveShooting(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& miss, Eigen::VectorXd u0,
                             double tolerance, int max_iterations);

// How the release velocity is constrained while shooting solves the rest:
//   kLevel: no velocity along g (a level release); solves its two other components so the
//     crossing of the goal's height is at the goal.
//   kFixedDirection: along `direction_W`; solves the speed so the crossing is at the goal's range
//     along the direction's horizontal part (any sideways miss is reported, not solved).
//   kFixedFlightTime: solves all three components so the body is at the goal after flight_time_s.
enum class ReleaseRule { kLevel, kFixedDirection, kFixedFlightTime };

struct ShootingProblem {
  FreeBodyState release;  // pose and angular velocity at the release; v_WB is ignored
  Eigen::Vector3d p_goal_W = Eigen::Vector3d::Zero();
  ReleaseRule rule = ReleaseRule::kLevel;
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();  // kFixedDirection
  double flight_time_s = 0.0;                               // kFixedFlightTime
  double max_speed_mps = 30.0;  // a release faster than this is out of reach
  double max_time_s = 10.0;     // of flight
  double tolerance_m = 1e-9;    // on the solved components of the miss
  int max_iterations = 40;
};

struct ShootingSolution {
  Eigen::Vector3d v0_W = Eigen::Vector3d::Zero();
  HeightCrossing crossing;  // of the goal's height (kFixedFlightTime: the point at flight_time_s)
  double miss_m = 0.0;      // crossing to goal
  int iterations = 0;
};

// Newton on the crossing point (SolveShooting), started from the vacuum's solution. Throws PlanError saying why when the air makes the goal
// unreachable (the body does not come down through the goal's height, or would need more than
// max_speed_mps), or Newton does not converge; InputError for bad input.
ShootingSolution SolveReleaseThroughAir(const AirSettings& air, const AirBody& body, const ShootingProblem& problem,
                                        const Eigen::Vector3d& g_W, double h_s);

}  // namespace ringtoss
