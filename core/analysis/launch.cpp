#include "core/analysis/launch.h"

#include <cmath>
#include <limits>
#include <vector>

#include "core/errors.h"
#include "core/flight/air_flight.h"
#include "core/physics/air_wrench.h"
#include "core/physics/run_until.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// The ring centre's first descending crossing of z_m as the world flies it through its air: the
// centre of mass stepped by StepAirFlight (what Step does with the air wrench), the centre
// followed from it, the crossing interpolated as FindDescendingCrossing does the measured one.
std::optional<HeightCrossing> PredictAirLaunchCrossing(const PhysicsWorld& world, const Scene& scene,
                                                       const BodyState& start, double z_m, long long max_steps) {
  RingShapeOptions options;  // the world's ring, as PhysicsWorld builds it and its air body
  options.segments = world.settings().ring_segments;
  const AirBody body = RingAirBody(scene.ring, options);
  const Eigen::Vector3d p_RCm = ComputeRingMassProperties(scene.ring, options).p_RCm_m;
  const double h = world.time_step_s();
  FreeBodyState state;
  state.X_WB = start.X_WB * Eigen::Translation3d(p_RCm);
  state.v_WB = start.v_WB + start.w_WB.cross(Eigen::Vector3d(start.X_WB.linear() * p_RCm));
  state.w_WB = start.w_WB;
  auto centre = [&](const FreeBodyState& s) { return Eigen::Vector3d(s.X_WB * Eigen::Vector3d(-p_RCm)); };
  TrajectorySample before{0.0, centre(state)};
  for (long long step = 1; step <= max_steps; ++step) {
    state = StepAirFlight(scene.air, body, state, scene.gravity_W, h);
    const TrajectorySample after{static_cast<double>(step) * h, centre(state)};
    if (auto crossing = FindDescendingCrossing({before, after}, z_m)) {
      crossing->step = static_cast<int>(step);
      return crossing;
    }
    before = after;
  }
  return std::nullopt;
}

}  // namespace

LaunchReport LaunchRing(PhysicsWorld& world, const Scene& scene, const BodyState& start, double timeout_s) {
  if (!std::isfinite(timeout_s) || timeout_s <= 0 || timeout_s > 3600) {
    throw InputError("timeout must be > 0 and <= 3600 s, got " + ShortestText(timeout_s));
  }
  if (scene.game != Game::kRingOverPeg) {
    throw InputError("the ring lies static in game peg_into_ring: there is no ring to launch");
  }
  const double h_s = world.time_step_s();
  StepCountFor(timeout_s, h_s, "timeout");  // at most kMaxStepsPerRun steps: throws before anything moves
  world.SetBodyState(SceneBody::kRing, start);  // validates
  LaunchReport report;
  report.start = start;
  const double h = world.time_step_s();
  const double z_top = PegTopCentre(scene.peg).z();
  const double t0 = world.time_s();
  const long long max_steps = static_cast<long long>(std::ceil(timeout_s / h - 1e-9));
  report.predicted_crossing =
      scene.air.enabled
          ? PredictAirLaunchCrossing(world, scene, start, z_top, max_steps)
          : PredictDescendingCrossing(start.X_WB.translation(), start.v_WB, scene.gravity_W, h, z_top, timeout_s);

  std::vector<TrajectorySample> samples{{0.0, start.X_WB.translation()}};
  const RestCriteria rest;
  const long long hold_steps = static_cast<long long>(std::ceil(rest.hold_s / h - 1e-9));
  long long slow_steps = 0;
  for (long long step = 0; step < max_steps; ++step) {
    world.Step();
    const BodyState ring = world.body_state(SceneBody::kRing);
    samples.push_back({world.time_s() - t0, ring.X_WB.translation()});
    slow_steps = BodyIsSlow(ring, rest) ? slow_steps + 1 : 0;
    if (slow_steps >= hold_steps) {
      report.rested = true;
      break;
    }
  }
  report.crossing = FindDescendingCrossing(samples, z_top);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  report.predicted_landing_error_m =
      report.predicted_crossing ? LandingError(report.predicted_crossing->p_W, scene.peg) : nan;
  report.landing_error_m = report.crossing ? LandingError(report.crossing->p_W, scene.peg) : nan;
  report.end_time_s = world.time_s();
  report.final_state = world.body_state(SceneBody::kRing);
  report.over_peg = EvaluateRingOverPeg(report.final_state.X_WB, scene.ring, scene.peg);
  return report;
}

}  // namespace ringtoss
