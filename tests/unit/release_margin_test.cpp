// The release margin against hand-computed cases: a level ballistic release at constant velocity
// (timing sensitivity |v_h|, velocity sensitivity the largest singular value of [T I | v_h / g]),
// an accelerating release (v + a T), the tilt's narrowing of the hole, and a plan's own margin
// whose release state at δ = 0 is the planned one.

#include <gtest/gtest.h>

#include <cmath>

#include "core/planning/projectile.h"
#include "core/planning/release_margin.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

// A level release aimed (in the discrete flight) at the goal.
struct Level {
  Scene scene;
  Eigen::Vector3d p0, v0, goal;
  double T = 0.0;
};

Level LevelRelease(double h_s) {
  Level l;
  l.scene = LoadSceneFile(kScenePath).scene;
  l.scene.simulation.time_step_s = h_s;
  l.goal = {0.0, 0.7, 0.25};
  l.p0 = {0.4, 0.1, 0.85};
  l.T = DiscreteLevelReleaseFlightTime(l.p0, l.goal, l.scene.gravity_W, h_s);
  l.v0 = (l.goal - l.p0) / l.T;
  l.v0.z() = 0.0;
  return l;
}

TEST(ReleaseMarginTest, LevelBallisticReleaseAtConstantVelocity) {
  const Level l = LevelRelease(1e-3);
  auto state_at = [&](double dt) { return ReleaseSample{.p_W = l.p0 + l.v0 * dt, .v_W = l.v0}; };
  const ReleaseMargin m = ComputeReleaseMargin(l.scene, state_at, l.goal);
  EXPECT_NEAR(m.hole_clearance_m, 0.10 - 0.03 - 0.02, 1e-15);
  EXPECT_EQ(m.tilt_rad, 0.0);
  EXPECT_NEAR(m.tolerance_m, 0.05, 1e-15);
  EXPECT_LT(m.planned_error_m, 1e-6);  // the crossing is interpolated between steps
  const double speed = l.v0.norm();
  EXPECT_NEAR(m.timing_sensitivity_m_per_s, speed, 1e-6 * speed);
  EXPECT_NEAR(m.timing_margin_s, m.landing_margin_m / speed, 1e-6 * m.timing_margin_s);
  // dL/dv: T along the horizontal, v_h dT/dv_z with dT/dv_z = 1/g for the parabola (the discrete
  // flight: T / (g T + g h / 2)); singular values sqrt(T^2 + |v_h|^2 (dT/dv_z)^2) and T.
  const double g = l.scene.gravity_W.norm();
  const double dT_dvz = l.T / (g * l.T + 0.5 * g * 1e-3);
  const double sigma = std::sqrt(l.T * l.T + speed * speed * dT_dvz * dT_dvz);
  EXPECT_NEAR(m.velocity_sensitivity_s, sigma, 2e-3 * sigma);
  EXPECT_NEAR(std::abs(dT_dvz - 1.0 / g), 0.0, 2e-3 / g);
  EXPECT_NEAR(m.velocity_margin_mps, m.landing_margin_m / m.velocity_sensitivity_s, 1e-12);
}

TEST(ReleaseMarginTest, AnAcceleratingReleaseLandsFurtherByAT) {
  const Level l = LevelRelease(1e-4);
  const Eigen::Vector3d a(2.0, 1.0, 0.0);  // horizontal: the flight time stays T
  auto state_at = [&](double dt) { return ReleaseSample{.p_W = l.p0 + l.v0 * dt + 0.5 * a * dt * dt, .v_W = l.v0 + a * dt}; };
  const ReleaseMargin m = ComputeReleaseMargin(l.scene, state_at, l.goal);
  const double expected = (l.v0 + a * l.T).norm();
  // One-sided over 1 ms: off by a/2 * 1 ms at most.
  EXPECT_NEAR(m.timing_sensitivity_m_per_s, expected, 0.5 * a.norm() * kMarginTimeStep_s + 1e-6);
}

TEST(ReleaseMarginTest, TiltNarrowsTheHole) {
  const Scene scene = LoadSceneFile(kScenePath).scene;
  EXPECT_NEAR(TiltedTolerance(scene, 0.0), 0.05, 1e-15);
  const double t = 0.3;
  EXPECT_NEAR(TiltedTolerance(scene, t), 0.07 * std::cos(t) - 0.03 * std::sin(t) - 0.02, 1e-15);
  EXPECT_EQ(TiltedTolerance(scene, 1.5), 0.0);
  const Level l = LevelRelease(1e-3);
  // A ring spinning about a horizontal axis at w tilts by w T by the crossing.
  const Eigen::Vector3d w(0.4, 0.0, 0.0);
  auto state_at = [&](double dt) { return ReleaseSample{.p_W = l.p0 + l.v0 * dt, .v_W = l.v0, .w_W = w}; };
  const ReleaseMargin m = ComputeReleaseMargin(l.scene, state_at, l.goal);
  EXPECT_NEAR(m.tilt_rad, 0.4 * l.T, 1e-6);
  EXPECT_NEAR(m.tolerance_m, TiltedTolerance(l.scene, 0.4 * l.T), 1e-7);
}

TEST(ReleaseMarginTest, APlansMarginStartsFromItsPlannedRelease) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const TossPlan plan = PlanToss(loaded.scene, loaded.robot, q, TossPlanOptions{});
  const ReleaseMargin m = PlanReleaseMargin(loaded.scene, loaded.robot, plan);
  EXPECT_NEAR(m.planned_error_m, plan.predicted.landing_error_m, 1e-9);
  EXPECT_NEAR(m.landing_margin_m, 0.05 - plan.predicted.landing_error_m, 1e-9);
  // A level release: the timing slope is at least the horizontal release speed (the hand also
  // accelerates, before the release and after it).
  const Eigen::Vector3d v = plan.throw_plan.v_release_W;
  EXPECT_GE(m.timing_sensitivity_m_per_s, 0.99 * std::hypot(v.x(), v.y()));
  EXPECT_LT(m.timing_sensitivity_m_per_s, 3.0 * v.norm());
  EXPECT_GT(m.timing_margin_s, 0.0);
}

// In air the margin starts from the plan's own air-aimed landing, not the vacuum's (which lands
// about 1.4 mm off there: air_plan_test).
TEST(ReleaseMarginTest, InAirTheMarginUsesThePlannersAirFlight) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss_air.yaml");
  ASSERT_TRUE(loaded.scene.air.enabled);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const TossPlan plan = PlanToss(loaded.scene, loaded.robot, q, TossPlanOptions{});
  const ReleaseMargin m = PlanReleaseMargin(loaded.scene, loaded.robot, plan);
  EXPECT_NEAR(m.planned_error_m, plan.predicted.landing_error_m, 1e-9);
  EXPECT_LT(m.planned_error_m, 1e-5);
}

}  // namespace
}  // namespace ringtoss
