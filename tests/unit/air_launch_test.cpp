// The air in the real PhysicsWorld: `launch ring` (LaunchRing) in scenes/ring_toss_air.yaml lands
// where the flight through air (core/flight/air_flight.h) predicts at the world's step, and the
// thrown peg of peg_into_ring flies as predicted too. The launches start far from the robot, the
// platform and the peg, so nothing but the air and gravity acts before the crossing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/analysis/launch.h"
#include "core/flight/air_flight.h"
#include "core/flight/flight.h"
#include "core/math/pose.h"
#include "core/physics/air_wrench.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
const std::string kScenes = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/";

// A launch 1.5-2.5 m behind the robot (-x), 1-2 m up, moving away from it, tumbling.
BodyState RandomLaunch(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  BodyState s;
  s.X_WB = MakePose(Vector3d(-2.0 + 0.5 * unit(rng), unit(rng), 1.5 + 0.5 * unit(rng)),
                       Vector3d(kPi * unit(rng), kPi * unit(rng), kPi * unit(rng)));
  s.v_WB = Vector3d(-1.5 + 1.5 * unit(rng), 2.0 * unit(rng), 0.5 + 1.5 * unit(rng));
  s.w_WB = 20.0 * Vector3d(unit(rng), unit(rng), unit(rng));
  return s;
}

TEST(AirLaunch, LaunchRingCrossesWhereTheAirFlightPredicts) {
  const SceneState state = SceneState::LoadFile(kScenes + "ring_toss_air.yaml");
  const Scene& scene = state.scene();
  ASSERT_TRUE(scene.air.enabled);
  const double z_top = PegTopCentre(scene.peg).z();
  std::mt19937 rng(1313);
  double worst_m = 0.0, least_air_effect_m = 1e9;
  for (int launch = 0; launch < 50; ++launch) {
    const BodyState start = RandomLaunch(rng);
    PhysicsWorld world(scene, state.robot(), state.q(), PhysicsSettings{});
    const LaunchReport report = LaunchRing(world, scene, start, /*timeout_s=*/1.0);
    ASSERT_TRUE(report.crossing && report.predicted_crossing) << "launch " << launch;
    const double gap_m = (report.crossing->p_W - report.predicted_crossing->p_W).norm();
    worst_m = std::max(worst_m, gap_m);
    EXPECT_LT(gap_m, 1e-6) << "launch " << launch;
    EXPECT_EQ(report.crossing->step, report.predicted_crossing->step) << "launch " << launch;
    // The same launch in vacuum (closed form): the air must have moved it, or the test proves nothing.
    const auto vacuum = PredictDescendingCrossing(start.X_WB.translation(), start.v_WB, scene.gravity_W,
                                                  world.time_step_s(), z_top, 1.0);
    ASSERT_TRUE(vacuum);
    least_air_effect_m = std::min(least_air_effect_m, (report.crossing->p_W - vacuum->p_W).norm());
  }
  RecordProperty("worst_gap_m", std::to_string(worst_m));
  RecordProperty("least_air_effect_m", std::to_string(least_air_effect_m));
  std::printf("launch ring in air, 50 launches: worst |measured - predicted| crossing %.3g m, "
              "least air effect (vs vacuum) %.3g m\n", worst_m, least_air_effect_m);
  EXPECT_LT(worst_m, 1e-6);
  EXPECT_GT(least_air_effect_m, 1e-3);
}

TEST(AirLaunch, ThrownPegFliesThroughAirAsPredicted) {
  SceneState state = SceneState::LoadFile(kScenes + "inverted_toss.yaml");
  Scene scene = state.scene();
  ASSERT_EQ(scene.game, Game::kPegIntoRing);
  scene.air.enabled = true;
  const AirBody peg = PegAirBody(scene.peg);
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_m = 0.0, least_air_effect_m = 1e9;
  for (int launch = 0; launch < 10; ++launch) {
    BodyState start;
    start.X_WB = MakePose(Vector3d(-2.0 + 0.5 * unit(rng), unit(rng), 1.5 + 0.3 * unit(rng)),
                          Vector3d(kPi * unit(rng), kPi * unit(rng), kPi * unit(rng)));
    start.v_WB = Vector3d(-1.5 + 1.5 * unit(rng), 2.0 * unit(rng), 0.5 + 1.5 * unit(rng));
    start.w_WB = 20.0 * Vector3d(unit(rng), unit(rng), unit(rng));
    PhysicsWorld world(scene, state.robot(), state.q(), PhysicsSettings{});
    world.SetBodyState(world.roles().thrown, start);
    constexpr int kSteps = 400;  // 0.4 s: still well above the ground
    const std::vector<FreeBodyState> predicted = AirFlightStates(
        scene.air, peg, FreeBodyState{start.X_WB, start.v_WB, start.w_WB}, scene.gravity_W, world.time_step_s(), kSteps);
    for (int k = 1; k <= kSteps; ++k) {
      world.Step();
      const double gap_m = (world.body_state(world.roles().thrown).X_WB.translation() - predicted[k].X_WB.translation()).norm();
      worst_m = std::max(worst_m, gap_m);
      ASSERT_LT(gap_m, 1e-6) << "launch " << launch << " step " << k;
    }
    const Vector3d vacuum = DiscreteFlightPosition(start.X_WB.translation(), start.v_WB, scene.gravity_W,
                                                   world.time_step_s(), kSteps);
    least_air_effect_m = std::min(least_air_effect_m, (predicted.back().X_WB.translation() - vacuum).norm());
  }
  std::printf("thrown peg in air, 10 launches x 400 steps: worst gap %.3g m, least air effect %.3g m\n", worst_m,
              least_air_effect_m);
  EXPECT_GT(least_air_effect_m, 1e-4);
}

}  // namespace
}  // namespace ringtoss
