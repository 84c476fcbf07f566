// The world's controller seam: a controller that gives no effort lets a double pendulum fall
// freely. Its first step matches forward dynamics from our own RNEA and CRBA (q̈ = −M⁻¹ g(q)),
// and its energy is conserved while it swings; the joint controller's commands are refused once
// it is replaced.

#include <gtest/gtest.h>

#include <memory>

#include "core/dynamics/inverse_dynamics.h"
#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/physics_world.h"
#include "core/physics/robot_controller.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

// Two 0.5 m links swinging about x, each a 1 kg rod with its centre of mass 0.25 m down its
// length; no collision shapes, so nothing touches it.
constexpr const char* kDoublePendulumUrdf = R"(<robot name="double_pendulum">
  <link name="base"/>
  <link name="upper">
    <inertial><origin xyz="0 0 -0.25"/><mass value="1"/>
      <inertia ixx="0.021" iyy="0.021" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="lower">
    <inertial><origin xyz="0 0 -0.25"/><mass value="1"/>
      <inertia ixx="0.021" iyy="0.021" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="20"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/><origin xyz="0 0 -0.5"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="20"/>
  </joint>
</robot>)";

class ZeroEffort : public RobotController {
 public:
  explicit ZeroEffort(int n) : zero_(Eigen::VectorXd::Zero(n)) {}
  const Eigen::VectorXd& Efforts(const Eigen::VectorXd&, const Eigen::VectorXd&, double, double) override {
    ++calls;
    return zero_;
  }
  void Reset(const Eigen::VectorXd&) override {}
  int calls = 0;

 private:
  Eigen::VectorXd zero_;
};

// Kinetic plus potential energy (J) of the pendulum at (q, qd).
double Energy(const RobotModel& robot, InverseDynamics& dynamics, const Eigen::Isometry3d& X_WBase,
              const Eigen::Vector3d& g_W, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  double energy = 0.5 * qd.dot(dynamics.MassMatrix(q) * qd);
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const auto& inertial = robot.links()[l].inertial;
    if (!inertial) continue;
    const Eigen::Vector3d p_WCm = ComputeLinkPose(robot, q, static_cast<int>(l), X_WBase) * inertial->X_LCm.translation();
    energy -= inertial->mass_kg * g_W.dot(p_WCm);
  }
  return energy;
}

TEST(RobotControllerTest, AZeroEffortControllerLetsThePendulumFallFreely) {
  SceneState state = SceneState::LoadFile(kScene);
  Scene scene = state.scene();
  scene.robot.X_WBase = Eigen::Isometry3d(Eigen::Translation3d(-2.0, -2.0, 1.5));  // away from the scene's bodies
  const RobotModel robot = RobotModel::FromUrdfString(kDoublePendulumUrdf, "double_pendulum");
  const Eigen::VectorXd q0 = Eigen::Vector2d(0.9, -0.4);
  PhysicsWorld world(scene, robot, q0, PhysicsSettings{});
  auto controller = std::make_unique<ZeroEffort>(2);
  ZeroEffort* zero = controller.get();
  world.SetController(std::move(controller));
  EXPECT_THROW(world.HoldArm(q0), InputError);  // a joint controller's command

  InverseDynamics dynamics(robot);
  const double h = world.time_step_s();
  const Eigen::VectorXd qdd0 =
      -dynamics.MassMatrix(q0).ldlt().solve(dynamics.GravityTorques(q0, scene.gravity_W, scene.robot.X_WBase));
  world.Step();
  EXPECT_EQ(zero->calls, 1);
  EXPECT_EQ(world.applied_efforts(), Eigen::VectorXd::Zero(2));
  // Featherstone's step: q̇ = h·q̈(q0) from rest (semi-implicit Euler).
  EXPECT_LT((world.qd() - h * qdd0).norm(), 1e-9 * (h * qdd0).norm()) << world.qd().transpose();
  EXPECT_GT((h * qdd0).norm(), 1e-3);  // it does fall

  const double E0 = Energy(robot, dynamics, scene.robot.X_WBase, scene.gravity_W, q0, Eigen::VectorXd::Zero(2));
  double worst_J = 0.0;
  double max_speed = 0.0;
  for (int i = 0; i < 1000; ++i) {  // 1 s of swinging
    world.Step();
    worst_J = std::max(worst_J, std::abs(Energy(robot, dynamics, scene.robot.X_WBase, scene.gravity_W, world.q(),
                                                world.qd()) -
                                         E0));
    max_speed = std::max(max_speed, world.qd().norm());
  }
  EXPECT_GT(max_speed, 2.0);  // a real swing (rad/s)
  // Semi-implicit Euler keeps the energy within O(h) of its start: here under 1 % of the drop
  // m g L of one link (4.9 J).
  EXPECT_LT(worst_J, 0.01 * 1.0 * 9.81 * 0.5) << worst_J;
}

TEST(RobotControllerTest, TheJointControllerHoldsWhatTheZeroControllerDrops) {
  SceneState state = SceneState::LoadFile(kScene);
  Scene scene = state.scene();
  scene.robot.X_WBase = Eigen::Isometry3d(Eigen::Translation3d(-2.0, -2.0, 1.5));
  const RobotModel robot = RobotModel::FromUrdfString(kDoublePendulumUrdf, "double_pendulum");
  const Eigen::VectorXd q0 = Eigen::Vector2d(0.9, -0.4);
  PhysicsWorld held(scene, robot, q0, PhysicsSettings{});
  PhysicsWorld dropped(scene, robot, q0, PhysicsSettings{});
  dropped.SetController(std::make_unique<ZeroEffort>(2));
  held.Step(300);
  dropped.Step(300);
  EXPECT_LT((held.q() - q0).norm(), 1e-6);
  EXPECT_GT((dropped.q() - q0).norm(), 0.1);
}

}  // namespace
}  // namespace ringtoss
