// The release-velocity formulas against the exact parabola and the integrator's discrete flight.

#include <gtest/gtest.h>

#include <cmath>

#include "core/flight/flight.h"
#include "core/errors.h"
#include "core/planning/projectile.h"

namespace ringtoss {
namespace {

const Eigen::Vector3d kG(0, 0, -9.81);

TEST(ProjectileTest, ReleaseVelocityLandsOnTheGoalAlongTheParabola) {
  const Eigen::Vector3d p0(-0.3, 0.5, 1.0), goal(0.1, 0.7, 0.25);
  for (double T : {0.2, 0.39, 0.8}) {
    const Eigen::Vector3d v0 = ReleaseVelocity(p0, goal, kG, T);
    EXPECT_LT((AnalyticFlightPosition(p0, v0, kG, T) - goal).norm(), 1e-12) << T;
  }
}

TEST(ProjectileTest, DiscreteReleaseVelocityLandsOnTheGoalInTheSimulatorsFlight) {
  const Eigen::Vector3d p0(-0.3, 0.5, 1.0), goal(0.1, 0.7, 0.25);
  const double h = 0.001;
  const int steps = 390;  // T a whole number of steps: the discrete flight is there exactly
  const Eigen::Vector3d v0 = DiscreteReleaseVelocity(p0, goal, kG, steps * h, h);
  EXPECT_LT((DiscreteFlightPosition(p0, v0, kG, h, steps) - goal).norm(), 1e-12);
  // The parabola's v0 would land g h T / 2 (1.9 mm) off.
  const Eigen::Vector3d v_parabola = ReleaseVelocity(p0, goal, kG, steps * h);
  EXPECT_NEAR((DiscreteFlightPosition(p0, v_parabola, kG, h, steps) - goal).norm(), 0.5 * 9.81 * h * steps * h, 1e-12);
}

TEST(ProjectileTest, LevelReleaseTimes) {
  const Eigen::Vector3d p0(0.3, 0.2, 1.0), goal(0, 0.7, 0.25);
  EXPECT_NEAR(LevelReleaseFlightTime(p0, goal, kG), std::sqrt(2 * 0.75 / 9.81), 1e-15);
  const double h = 0.001;
  const double T = DiscreteLevelReleaseFlightTime(p0, goal, kG, h);
  // The discrete flight falls ½ g h t further, so it gets there sooner: ½ g T² + ½ g h T = Δz.
  EXPECT_NEAR(0.5 * 9.81 * T * T + 0.5 * 9.81 * h * T, 0.75, 1e-12);
  EXPECT_LT(T, LevelReleaseFlightTime(p0, goal, kG));
  // A level release at that T crosses the goal's height at the goal (PredictLanding).
  const Eigen::Vector3d v0 = (goal - p0) / T;
  const LandingPrediction landing = PredictLanding(p0, Eigen::Vector3d(v0.x(), v0.y(), 0.0), kG, h, goal);
  ASSERT_TRUE(landing.crossing.has_value());
  EXPECT_LT(landing.landing_error_m, 2e-6);  // the path between steps is straight, not the curve
}

TEST(ProjectileTest, BadInput) {
  const Eigen::Vector3d p0(0, 0, 1), goal(0, 0.7, 0.25);
  EXPECT_THROW(LevelReleaseFlightTime(Eigen::Vector3d(0, 0, 0.1), goal, kG), PlanError);
  EXPECT_THROW(LevelReleaseFlightTime(p0, goal, Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(ReleaseVelocity(p0, goal, kG, 0.0), InputError);
  EXPECT_THROW(ReleaseVelocity(p0, goal, kG, std::nan("")), InputError);
  EXPECT_THROW(DiscreteReleaseVelocity(p0, goal, kG, 0.3, -1.0), InputError);
  EXPECT_THROW(ReleaseVelocity(Eigen::Vector3d(std::nan(""), 0, 0), goal, kG, 0.3), InputError);
}

}  // namespace
}  // namespace ringtoss
