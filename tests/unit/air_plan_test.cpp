// The planner aims through air (docs/air.md, "How the planner aims"): in scenes/ring_toss_air.yaml
// both strategies solve the release by shooting through the air flight, the plan's predicted
// landing is on the goal, and it agrees with `launch` of the planned release state: with launch's
// own prediction and with the bare Bullet flight that launch measures (< 1e-6 m). A ring the air
// keeps from the goal is refused with kAirUnreachable.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/analysis/launch.h"
#include "core/errors.h"
#include "core/physics/physics_world.h"
#include "core/planning/thrown_flight.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScenes = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/";

void ExpectPlanFliesAsLaunched(const SceneState& state, ThrowStrategy strategy) {
  const Scene& scene = state.scene();
  TossPlanOptions options;
  options.strategy = strategy;
  const TossPlan plan = PlanToss(scene, state.robot(), state.q(), options);
  const char* name = ThrowStrategyName(strategy);
  ASSERT_TRUE(plan.throw_plan.air) << name;
  ASSERT_TRUE(plan.predicted.crossing && plan.predicted.air) << name;
  // Aimed: the predicted crossing is on the goal, to the release's precision (the circular
  // throw's IK to 1e-9 m; the sampled one's trajectory meets its release pose within 1e-6 m).
  EXPECT_LT(plan.predicted.landing_error_m, strategy == ThrowStrategy::kCircular ? 1e-6 : 1e-5) << name;
  // The vacuum's aim flown through this air lands off by ten times the agreement tested below, so
  // this is not the comparison of two vacuum flights (measured: circular 1.4e-3 m, sampled 7.7e-5 m).
  EXPECT_GT(plan.throw_plan.air->vacuum_landing_error_m, 1e-5) << name;

  PhysicsWorld world(scene, state.robot(), state.q(), PhysicsSettings{});
  BodyState start;
  start.X_WB = plan.throw_plan.X_WHeld_release;
  start.v_WB = plan.throw_plan.v_release_W;
  start.w_WB = plan.throw_plan.w_release_W;
  const LaunchReport launch = LaunchRing(world, scene, start, /*timeout_s=*/2.0);
  ASSERT_TRUE(launch.crossing && launch.predicted_crossing) << name;
  const double to_prediction_m = (plan.predicted.crossing->p_W - launch.predicted_crossing->p_W).norm();
  const double to_bullet_m = (plan.predicted.crossing->p_W - launch.crossing->p_W).norm();
  std::printf("%s in air: planned landing error %.3g m, vacuum aim's %.3g m; plan vs launch prediction %.3g m, "
              "vs Bullet %.3g m; %d Newton steps\n",
              name, plan.predicted.landing_error_m, plan.throw_plan.air->vacuum_landing_error_m, to_prediction_m,
              to_bullet_m, plan.throw_plan.air->iterations);
  EXPECT_LT(to_prediction_m, 1e-6) << name;
  EXPECT_LT(to_bullet_m, 1e-6) << name;
  EXPECT_EQ(plan.predicted.crossing->step, launch.crossing->step) << name;
  EXPECT_NEAR(plan.predicted.crossing->t_s, launch.crossing->t_s, 1e-9) << name;
  // The forces are there: buoyancy ρ V g (V = 2π²Rr²), drag below the weight.
  const double weight_N = scene.ring.mass_kg * scene.gravity_W.norm();
  EXPECT_NEAR(plan.predicted.air->buoyancy_N, scene.air.density_kg_m3 * 2.0 * M_PI * M_PI * 0.10 * 0.03 * 0.03 * 9.81,
              1e-4 * weight_N);
  EXPECT_GT(plan.predicted.air->peak_drag_N, 0.0);
  EXPECT_GT(plan.predicted.air->drag_at_release_N, 0.0);
  EXPECT_LT(plan.predicted.air->peak_drag_N, 0.5 * weight_N);  // falling face-on at ~3 m/s: a third of it
}

TEST(AirPlan, CircularThrowAimsThroughAirAndLaunchAgrees) {
  ExpectPlanFliesAsLaunched(SceneState::LoadFile(kScenes + "ring_toss_air.yaml"), ThrowStrategy::kCircular);
}

TEST(AirPlan, SampledThrowAimsThroughAirAndLaunchAgrees) {
  ExpectPlanFliesAsLaunched(SceneState::LoadFile(kScenes + "ring_toss_air.yaml"), ThrowStrategy::kSampled);
}

TEST(AirPlan, VacuumPlanHasNoAirTerms) {
  const SceneState state = SceneState::LoadFile(kScenes + "ring_toss.yaml");
  const TossPlan plan = PlanToss(state.scene(), state.robot(), state.q(), TossPlanOptions{});
  EXPECT_FALSE(plan.throw_plan.air);
  EXPECT_FALSE(plan.predicted.air);
}

// Thick air and the largest drag coefficients: ρ C A / m = 20 · 10 · 0.075 / 0.107 ≈ 140 per metre,
// so the ring's speed falls e-fold every 7 mm and no release speed carries it the 0.75 m to the peg.
TEST(AirPlan, GoalBeyondTheAirsReachIsRefused) {
  SceneState state = SceneState::LoadFile(kScenes + "ring_toss_air.yaml");
  Scene scene = state.scene();
  scene.air.coefficients.blunt_drag = 10.0;
  scene.air.coefficients.slender_drag = 10.0;
  scene.air.density_kg_m3 = 20.0;
  for (ThrowStrategy strategy : {ThrowStrategy::kCircular, ThrowStrategy::kSampled}) {
    TossPlanOptions options;
    options.strategy = strategy;
    options.sampled.max_samples = 20;
    try {
      PlanToss(scene, state.robot(), state.q(), options);
      ADD_FAILURE() << ThrowStrategyName(strategy) << ": planned a throw the air cannot carry";
    } catch (const PlanError& e) {
      EXPECT_EQ(e.failure(), PlanFailure::kAirUnreachable) << ThrowStrategyName(strategy) << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("the air makes the goal unreachable"), std::string::npos) << e.what();
      std::printf("%s: %s\n", ThrowStrategyName(strategy), e.what());
    }
  }
}

// The study's 1 g ring is lighter than the air it displaces: it never comes down.
TEST(AirPlan, FloatingRingIsRefused) {
  SceneState state = SceneState::LoadFile(kScenes + "ring_toss_air.yaml");
  Scene scene = state.scene();
  scene.ring.mass_kg = 0.001;
  try {
    PlanToss(scene, state.robot(), state.q(), TossPlanOptions{});
    ADD_FAILURE() << "planned a throw of a ring that floats";
  } catch (const PlanError& e) {
    EXPECT_EQ(e.failure(), PlanFailure::kAirUnreachable) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not come down"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ringtoss
