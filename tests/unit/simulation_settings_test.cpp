// One settings value for the planner and the world: the scene's time step and finger speeds are
// checked once, and the world steps with the scene's.

#include "core/scene/simulation_settings.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

TEST(SimulationSettingsTest, OutOfRangeValuesAreRefused) {
  EXPECT_NO_THROW(CheckSimulationSettings(SimulationSettings{}));
  for (const double h : {0.0, -0.001, 1e-12, 0.02, std::nan("")}) {
    SimulationSettings s;
    s.time_step_s = h;
    EXPECT_THROW(CheckSimulationSettings(s), InputError) << h;
  }
  SimulationSettings slow;
  slow.gripper_open_speed_mps = 0.0;
  EXPECT_THROW(CheckSimulationSettings(slow), InputError);
}

TEST(SimulationSettingsTest, TheSceneStateRefusesBadSettingsAndKeepsItsOwn) {
  SceneState state = SceneState::LoadFile(kScene);
  SimulationSettings bad = state.scene().simulation;
  bad.time_step_s = 1.0;
  EXPECT_THROW(state.SetSimulation(bad), InputError);
  EXPECT_EQ(state.scene().simulation.time_step_s, 0.001);
}

TEST(SimulationSettingsTest, TheWorldStepsWithTheScenesTimeStep) {
  SceneState state = SceneState::LoadFile(kScene);
  SimulationSettings coarse = state.scene().simulation;
  coarse.time_step_s = 0.002;
  state.SetSimulation(coarse);
  PhysicsWorld world(state.scene(), state.robot(), state.q(), PhysicsSettings{});
  EXPECT_EQ(world.time_step_s(), 0.002);
  // A ring far from everything falls by the discrete solution of that step: after n steps of
  // semi-implicit Euler, z drops by g h² n (n + 1) / 2.
  BodyState start;
  start.X_WB.translation() = Eigen::Vector3d(-3.0, -3.0, 5.0);
  world.SetBodyState(SceneBody::kRing, start);
  const int n = 50;
  world.Step(n);
  EXPECT_NEAR(world.time_s(), n * 0.002, 1e-15);
  const double drop_m = -state.scene().gravity_W.z() * 0.002 * 0.002 * n * (n + 1) / 2;
  EXPECT_NEAR(5.0 - world.body_state(SceneBody::kRing).X_WB.translation().z(), drop_m, 1e-9);
  world.SetTimeStep(0.0005);
  EXPECT_EQ(world.simulation().time_step_s, 0.0005);
  EXPECT_THROW(world.SetTimeStep(0.5), InputError);
  EXPECT_EQ(world.time_step_s(), 0.0005);
}

}  // namespace
}  // namespace ringtoss
