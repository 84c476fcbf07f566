#include "core/planning/thrown_flight.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/physics/air_wrench.h"
#include "core/physics/ring_shape.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// Faster than this the explicit air flight has gone unstable (the throws here are ~1 m/s).
constexpr double kBlownUpSpeed_mps = 1000.0;

// Steps within max_time_s, as launch counts them.
long long StepsWithin(const ThrownFlight& flight, double max_time_s) {
  if (!std::isfinite(max_time_s) || max_time_s < 0.0 || max_time_s / flight.h_s > 1e7) {
    throw InputError("thrown flight: max time must be >= 0 and at most 1e7 steps, got " + ShortestText(max_time_s) + " s");
  }
  return static_cast<long long>(std::ceil(max_time_s / flight.h_s - 1e-9));
}

// One step through air; a state the explicit air wrench has blown up (h·ρ C A |v| / m far above 1,
// docs/air.md "Stiffness") is a flight the world cannot fly either.
FreeBodyState Step(const ThrownFlight& flight, const FreeBodyState& state) {
  FreeBodyState next = StepAirFlight(flight.air, flight.body, state, flight.g_W, flight.h_s);
  if (!next.v_WB.allFinite() || !next.w_WB.allFinite() || !next.X_WB.matrix().allFinite() ||
      next.v_WB.norm() > kBlownUpSpeed_mps) {
    throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: the flight through air blows up at the " +
                    ShortestText(flight.h_s) + " s step (released at " + FixedText(state.v_WB.norm(), 3) +
                    " m/s the air's force changes the velocity by more than it within a step)");
  }
  return next;
}

}  // namespace

ThrownFlight MakeThrownFlight(const Scene& scene) {
  ThrownFlight flight;
  flight.g_W = scene.gravity_W;
  flight.h_s = scene.simulation.time_step_s;
  flight.air = scene.air;
  if (!scene.air.enabled) return flight;
  ValidateAirSettings(scene.air);
  if (scene.game == Game::kPegIntoRing) {
    flight.body = PegAirBody(scene.peg);
  } else {
    const RingShapeOptions options;  // the world's ring (PhysicsSettings::ring_segments' default)
    flight.body = RingAirBody(scene.ring, options);
    flight.p_HCm_m = ComputeRingMassProperties(scene.ring, options).p_RCm_m;
  }
  return flight;
}

ReleaseState PlannedRelease(const ThrowPlan& plan) {
  ReleaseState release;
  release.X_WH = plan.X_WHeld_release;
  release.v_W = plan.v_release_W;
  release.w_W = plan.w_release_W;
  return release;
}

FreeBodyState BodyAtRelease(const ThrownFlight& flight, const ReleaseState& release) {
  FreeBodyState state;
  state.X_WB = release.X_WH * Eigen::Translation3d(flight.p_HCm_m);
  state.v_WB = release.v_W + release.w_W.cross(Eigen::Vector3d(release.X_WH.linear() * flight.p_HCm_m));
  state.w_WB = release.w_W;
  return state;
}

Eigen::Vector3d HeldOrigin(const ThrownFlight& flight, const FreeBodyState& state) {
  return state.X_WB * Eigen::Vector3d(-flight.p_HCm_m);
}

std::optional<HeightCrossing> PredictThrownCrossing(const ThrownFlight& flight, const ReleaseState& release, double z_m,
                                                    double max_time_s) {
  if (!flight.air.enabled) {
    return PredictDescendingCrossing(release.X_WH.translation(), release.v_W, flight.g_W, flight.h_s, z_m, max_time_s);
  }
  const long long max_steps = StepsWithin(flight, max_time_s);
  FreeBodyState state = BodyAtRelease(flight, release);
  TrajectorySample before{0.0, HeldOrigin(flight, state)};
  for (long long step = 1; step <= max_steps; ++step) {
    state = Step(flight, state);
    const TrajectorySample after{static_cast<double>(step) * flight.h_s, HeldOrigin(flight, state)};
    if (auto crossing = FindDescendingCrossing({before, after}, z_m)) {
      crossing->step = static_cast<int>(step);
      return crossing;
    }
    before = after;
  }
  return std::nullopt;
}

Eigen::Vector3d ThrownPositionAt(const ThrownFlight& flight, const ReleaseState& release, double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0) throw InputError("thrown flight: time must be >= 0, got " + ShortestText(t_s));
  const int n = static_cast<int>(std::floor(t_s / flight.h_s));
  if (!flight.air.enabled) {
    // The discrete flight's straight path within step n + 1.
    const double alpha = t_s / flight.h_s - n;
    return DiscreteFlightPosition(release.X_WH.translation(), release.v_W, flight.g_W, flight.h_s, n) +
           (alpha * flight.h_s) * DiscreteFlightVelocity(release.v_W, flight.g_W, flight.h_s, n + 1);
  }
  const std::vector<FreeBodyState> states = ThrownAirStates(flight, release, n + 1);
  const double alpha = t_s / flight.h_s - n;
  const Eigen::Vector3d a = HeldOrigin(flight, states[n]);
  return a + alpha * (HeldOrigin(flight, states[n + 1]) - a);
}

std::vector<FreeBodyState> ThrownAirStates(const ThrownFlight& flight, const ReleaseState& release, int steps) {
  if (!flight.air.enabled) {
    return AirFlightStates(flight.air, flight.body, BodyAtRelease(flight, release), flight.g_W, flight.h_s, steps);
  }
  if (steps < 0 || steps > 10000000) throw InputError("thrown flight: steps must be in [0, 1e7], got " + std::to_string(steps));
  std::vector<FreeBodyState> states{BodyAtRelease(flight, release)};
  states.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k < steps; ++k) states.push_back(Step(flight, states.back()));
  return states;
}

LandingPrediction PredictThrownLanding(const ThrownFlight& flight, const ReleaseState& release,
                                       const Eigen::Vector3d& p_goal_W, double max_time_s) {
  if (!flight.air.enabled) {
    return PredictLanding(release.X_WH.translation(), release.v_W, flight.g_W, flight.h_s, p_goal_W, max_time_s);
  }
  LandingPrediction prediction;
  prediction.crossing = PredictThrownCrossing(flight, release, p_goal_W.z(), max_time_s);
  prediction.landing_error_m = prediction.crossing ? (prediction.crossing->p_W - p_goal_W).norm()
                                                   : std::numeric_limits<double>::quiet_NaN();
  // The air's terms up to the crossing (or over the whole time looked at).
  const int steps = prediction.crossing ? prediction.crossing->step : static_cast<int>(StepsWithin(flight, max_time_s));
  prediction.air = SummarizeAirFlight(flight.air, flight.body, ThrownAirStates(flight, release, steps), flight.g_W);
  return prediction;
}

}  // namespace ringtoss
