// The joint controller on its own, on cases whose answer is known: a still arm held against
// gravity needs the gravity torques (checked against the potential energy's gradient), a joint
// error is corrected through M(q)·Kp·e, and the fingers' reference moves at the set speeds and
// saturates at the force limit.

#include "core/physics/joint_controller.h"

#include <gtest/gtest.h>

#include "core/dynamics/inverse_dynamics.h"
#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

// V(q) = Σ m_i |g| height_i: the robot's potential energy.
double PotentialEnergy_J(const RobotModel& robot, const Scene& scene, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(robot, q, scene.robot.X_WBase);
  double V = 0.0;
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const auto& inertial = robot.links()[i].inertial;
    if (!inertial) continue;
    V -= inertial->mass_kg * scene.gravity_W.dot(X_WL[i] * inertial->X_LCm.translation());
  }
  return V;
}

class JointControllerTest : public ::testing::Test {
 protected:
  JointControllerTest() : state_(SceneState::LoadFile(kScene)) {}
  JointController Make(const Eigen::VectorXd& q) const {
    return JointController(state_.robot(), state_.scene().robot.X_WBase, state_.scene().gravity_W, gains_,
                           state_.scene().robot.gripper_force_limit_N, q);
  }
  Eigen::VectorXd Gravity(const Eigen::VectorXd& q) const {
    InverseDynamics dynamics(state_.robot());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    return dynamics.Compute(q, zero, zero, state_.scene().gravity_W, state_.scene().robot.X_WBase);
  }
  SceneState state_;
  ControllerGains gains_;
  static constexpr double h = 0.001;
};

TEST_F(JointControllerTest, HoldingAStillArmGivesTheGravityTorques) {
  Eigen::VectorXd q = state_.q();
  q(1) = 0.6;  // an arm leaning out, so gravity loads it
  q(3) = -1.1;
  JointController controller = Make(q);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const Eigen::VectorXd tau = controller.Efforts(q, zero, 0.0, h);
  EXPECT_EQ(tau, Gravity(q));  // computed torque with no error is ID(q, 0, 0), fingers included
  // ... which is the potential energy's gradient (an independent truth).
  const double eps = 1e-6;
  for (int k = 0; k < q.size(); ++k) {
    Eigen::VectorXd up = q, down = q;
    up(k) += eps;
    down(k) -= eps;
    const double dV_dq = (PotentialEnergy_J(state_.robot(), state_.scene(), up) -
                          PotentialEnergy_J(state_.robot(), state_.scene(), down)) / (2 * eps);
    EXPECT_NEAR(tau(k), dV_dq, 1e-6) << "joint " << k;
  }
  EXPECT_GT(std::abs(tau(1)), 10.0);  // the case is not trivial
}

TEST_F(JointControllerTest, AJointErrorIsCorrectedThroughTheMassMatrix) {
  const Eigen::VectorXd q = state_.q();
  JointController controller = Make(q);
  Eigen::VectorXd q_off = q;
  q_off(2) += 0.001;  // the arm is 1 mrad past its held position
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const Eigen::VectorXd tau = controller.Efforts(q_off, zero, 0.0, h);
  InverseDynamics dynamics(state_.robot());
  const Eigen::MatrixXd M = dynamics.MassMatrix(q_off);
  const double kp = gains_.frequency_rad_s * gains_.frequency_rad_s;
  const Eigen::VectorXd expected = Gravity(q_off) + M.col(2) * (-kp * 0.001);
  for (int k = 0; k < q.size(); ++k) {
    if (!controller.arm_joints()[k]) continue;
    EXPECT_NEAR(tau(k), expected(k), 1e-9) << "joint " << k;
  }
}

TEST_F(JointControllerTest, FingersMoveTheirReferenceAtTheSetSpeedsAndSaturateAtTheForceLimit) {
  const std::optional<GripperJoints> found = FindGripper(state_.robot());
  ASSERT_TRUE(found);
  const GripperJoints g = *found;
  Eigen::VectorXd q = state_.q();
  q(g.left) = q(g.right) = 0.02;
  JointController controller = Make(q);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const Eigen::VectorXd gravity = Gravity(q);
  // Holding its width: the fingers only carry their weight.
  Eigen::VectorXd tau = controller.Efforts(q, zero, 0.0, h);
  EXPECT_NEAR(tau(g.left), gravity(g.left), 1e-12);
  // Told to close, the reference moves gripper_speed_mps · h in one step: that much spring force.
  controller.CommandGripperWidth(g.min_width_m());
  tau = controller.Efforts(q, zero, 0.0, h);
  const double k = gains_.finger_stiffness_N_per_m;
  EXPECT_NEAR(tau(g.left), gravity(g.left) - k * gains_.gripper_speed_mps * h, 1e-12);
  EXPECT_NEAR(tau(g.right), gravity(g.right) - k * gains_.gripper_speed_mps * h, 1e-12);
  // Told to open, it lets go at once (the reference restarts from the fingers) and opens faster.
  controller.CommandGripperWidth(g.max_width_m());
  tau = controller.Efforts(q, zero, 0.0, h);
  // Opening, the loop is implicit in the step (finger_loop.h): k Δr / (1 + (c h + k h²) / m),
  // m the WSG 50 finger's 0.05 kg.
  const double c = gains_.finger_damping_Ns_per_m, m = 0.05;
  EXPECT_NEAR(tau(g.left), gravity(g.left) + k * gains_.gripper_open_speed_mps * h / (1 + (c * h + k * h * h) / m), 1e-12);
  // Blocked (by the ring) while told to close, the reference runs on to the command and the
  // squeeze stops at the force limit: 0.02 m of reference at 2000 N/m would be 40 N.
  controller.Reset(q);
  controller.SetGripperForceLimit(20.0);
  controller.CommandGripperWidth(g.min_width_m());
  for (int step = 0; step < 1000; ++step) tau = controller.Efforts(q, zero, step * h, h);
  EXPECT_EQ(tau(g.left), -20.0);
  EXPECT_EQ(tau(g.right), -20.0);
}

TEST_F(JointControllerTest, BadGripperCommandsAreRefusedAndChangeNothing) {
  JointController controller = Make(state_.q());
  const double before = controller.gripper_command_width_m();
  EXPECT_THROW(controller.CommandGripperWidth(1.0), InputError);
  EXPECT_THROW(controller.CommandGripperWidth(std::nan("")), InputError);
  EXPECT_THROW(controller.SetGripperForceLimit(0.0), InputError);
  EXPECT_EQ(controller.gripper_command_width_m(), before);
}

}  // namespace
}  // namespace ringtoss
