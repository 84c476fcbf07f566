// The world keeps its own robot model: the shell's `load` replaces the scene state (and its
// RobotModel) while a world built from the old one may still be stepped or destroyed. Here the
// model a world was built from is destroyed and another robot takes its storage; the world must
// step exactly as a world whose model stayed.

#include <gtest/gtest.h>

#include <optional>

#include "core/physics/physics_world.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

// Another robot: one revolute joint, so reading it as the iiwa would index past its joints.
constexpr const char* kPendulumUrdf = R"(<robot name="pendulum">
  <link name="base"/>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="swing" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>)";

TEST(WorldLifetimeTest, TheWorldOutlivesTheModelItWasBuiltFrom) {
  const SceneState state = SceneState::LoadFile(kScene);
  std::optional<RobotModel> model(state.robot());
  PhysicsWorld world(state.scene(), *model, state.q(), PhysicsSettings{});
  PhysicsWorld reference(state.scene(), state.robot(), state.q(), PhysicsSettings{});
  model.reset();  // as `load` destroys the old scene state ...
  model.emplace(RobotModel::FromUrdfString(kPendulumUrdf, "pendulum"));  // ... and puts another in its place
  Eigen::VectorXd q_hold = state.q();
  q_hold(0) += 0.2;  // a move, so the controller and the multibody both work
  world.HoldArm(q_hold);
  reference.HoldArm(q_hold);
  world.Step(300);
  reference.Step(300);
  EXPECT_EQ(world.q(), reference.q());
  EXPECT_EQ(world.applied_efforts(), reference.applied_efforts());
  EXPECT_EQ(world.body_state(world.roles().thrown).X_WB.matrix(), reference.body_state(reference.roles().thrown).X_WB.matrix());
  EXPECT_GT(world.q()(0) - state.q()(0), 0.1);  // it moved
}

}  // namespace
}  // namespace ringtoss
