// The Bullet world against physics: free flight, resting contact forces, the peg drop, holding a
// pose, holding the ring in the gripper, determinism and blow-ups.

#include "core/physics/physics_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/flight/flight.h"
#include "core/kinematics/kinematics.h"
#include "core/grasp/grasp_geometry.h"
#include "core/physics/run_until.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

class PhysicsWorldTest : public ::testing::Test {
 protected:
  PhysicsWorldTest() : state_(SceneState::LoadFile(kScene)) {}
  std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsSettings& settings = {}) {
    PhysicsSettings s = settings;
    return std::make_unique<PhysicsWorld>(state_.scene(), state_.robot(), state_.q(), s);
  }
  SceneState state_;
};

TEST_F(PhysicsWorldTest, FreeFlightMatchesTheDiscreteSolutionAndTheParabola) {
  auto world = MakeWorld();
  BodyState start;
  start.X_WB.translation() = Eigen::Vector3d(-3.0, -3.0, 5.0);  // far from everything
  start.v_WB = Eigen::Vector3d(1.0, 0.5, 2.0);
  world->SetBodyState(SceneBody::kRing, start);
  const Eigen::Vector3d g = state_.scene().gravity_W;
  const double h = world->time_step_s();
  const int steps = 500;
  world->Step(steps);
  const Eigen::Vector3d p = world->body_state(SceneBody::kRing).X_WB.translation();
  const Eigen::Vector3d p_discrete = DiscreteFlightPosition(start.X_WB.translation(), start.v_WB, g, h, steps);
  const Eigen::Vector3d p_analytic = AnalyticFlightPosition(start.X_WB.translation(), start.v_WB, g, steps * h);
  EXPECT_LT((p - p_discrete).norm(), 1e-9);
  // Symplectic Euler runs ahead of the parabola by g·h·t/2 = 2.45 mm after 0.5 s.
  const double offset = 0.5 * g.norm() * h * steps * h;
  EXPECT_NEAR((p - p_analytic).norm(), offset, 1e-9);
  EXPECT_NEAR(offset, 0.00245, 1e-5);
}

TEST_F(PhysicsWorldTest, RestingRingNormalForcesSumToItsWeight) {
  auto world = MakeWorld();
  world->Step(500);
  double sum_N = 0.0;
  for (const ContactReport& contact : world->Contacts(SceneBody::kRing)) {
    // Only the vertical component carries the weight.
    sum_N += contact.normal_force_N * std::abs(contact.normal_W.z());
  }
  const double weight_N = state_.scene().ring.mass_kg * state_.scene().gravity_W.norm();
  EXPECT_NEAR(sum_N, weight_N, 0.01 * weight_N);
  EXPECT_TRUE(world->Touches(SceneBody::kRing, SceneBody::kPlatform));
}

TEST_F(PhysicsWorldTest, RingDroppedCentredOverThePegEndsAroundIt) {
  const CylinderSpec& peg = state_.scene().peg;
  const Eigen::Vector3d p_top = peg.X_WCylinder * Eigen::Vector3d(0, 0, peg.length_m / 2);
  for (const double offset_m : {0.0, 0.10}) {
    auto world = MakeWorld();
    BodyState start;
    start.X_WB.translation() = p_top + Eigen::Vector3d(offset_m, 0, 0.15);
    world->SetBodyState(SceneBody::kRing, start);
    const RunResult rest = RunUntil(*world, StopCondition::kRest, 10.0);
    EXPECT_TRUE(rest.reached) << offset_m;
    const PegEncirclement over = EvaluateRingOverPeg(world->body_state(SceneBody::kRing).X_WB, state_.scene().ring, peg);
    EXPECT_EQ(over.over_peg, offset_m == 0.0) << "offset " << offset_m << ": " << over.reason;
  }
}

TEST_F(PhysicsWorldTest, ArmHoldsItsPoseUnderGravity) {
  for (const ControlMode mode : {ControlMode::kComputedTorque, ControlMode::kJointMotors}) {
    PhysicsSettings settings;
    settings.control = mode;
    auto world = MakeWorld(settings);
    double worst_rad = 0;
    for (int i = 0; i < 20; ++i) {
      world->Step(100);
      worst_rad = std::max(worst_rad, (world->q() - state_.q()).head(7).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst_rad, 1e-3) << ControlModeName(mode);
  }
}

// The arm turned away from the platform (joint 1 at -90°), the fingers just open around the tube.
Eigen::VectorXd GraspPose(const SceneState& state) {
  Eigen::VectorXd q = state.q();
  q(0) = -M_PI / 2;
  q(7) = q(8) = 0.0255;
  return q;
}

TEST_F(PhysicsWorldTest, ClosedGripperHoldsTheRingAgainstGravity) {
  const RobotModel& robot = state_.robot();
  const Eigen::VectorXd q = GraspPose(state_);
  state_.SetPositions(q);
  auto world = MakeWorld();
  world->SetBodyPose(SceneBody::kRing, RingPoseBetweenPads(robot, q, state_.scene().robot.X_WBase, state_.scene().ring));
  world->CloseGripper();
  world->Step(700);  // close at the grasp speed (0.5 s for the reference to reach the command) and settle
  const int hand = robot.GetLinkIndex("wsg_body");
  auto held_in_hand = [&]() -> Eigen::Vector3d {
    return (world->LinkPose(hand).inverse() * world->body_state(SceneBody::kRing).X_WB).translation();
  };
  const Eigen::Vector3d before = held_in_hand();
  EXPECT_NEAR(world->gripper_force_N(), world->gripper_force_limit_N(), 1e-6);
  EXPECT_DOUBLE_EQ(world->gripper_force_limit_N(), 40.0);
  world->Step(2000);
  EXPECT_LT((held_in_hand() - before).norm(), 1e-3);
  EXPECT_TRUE(world->Touches(SceneBody::kRing, SceneBody::kRobot));
  EXPECT_FALSE(world->Touches(SceneBody::kRing, SceneBody::kGround));
}

TEST_F(PhysicsWorldTest, DirectContactSolverHoldsTheRingWithoutSinking) {
  const RobotModel& robot = state_.robot();
  const Eigen::VectorXd q = GraspPose(state_);
  state_.SetPositions(q);
  PhysicsSettings settings;
  settings.direct_contact_solver = true;
  PhysicsWorld world(state_.scene(), robot, state_.q(), settings);
  world.SetBodyPose(SceneBody::kRing, RingPoseBetweenPads(robot, q, state_.scene().robot.X_WBase, state_.scene().ring));
  world.CloseGripper();
  world.Step(700);
  const int hand = robot.GetLinkIndex("wsg_body");
  auto held_in_hand = [&]() -> Eigen::Vector3d {
    return (world.LinkPose(hand).inverse() * world.body_state(SceneBody::kRing).X_WB).translation();
  };
  const Eigen::Vector3d before = held_in_hand();
  world.Step(2000);
  EXPECT_LT((held_in_hand() - before).norm(), 1e-4);
  EXPECT_NEAR(world.gripper_force_N(), 40.0, 1e-6);
  // Exact contact impulses: the pads stand on the 60 mm tube instead of sinking ~0.5 mm into it.
  EXPECT_NEAR(world.gripper_width_m(), 2 * state_.scene().ring.minor_radius_m, 1e-4);
  EXPECT_NEAR(world.q()(7), world.q()(8), 1e-6);
  EXPECT_FALSE(world.Touches(SceneBody::kRing, SceneBody::kGround));
}

TEST_F(PhysicsWorldTest, FingersStaySymmetric) {
  const Eigen::VectorXd q = GraspPose(state_);
  state_.SetPositions(q);
  auto world = MakeWorld();
  world->SetBodyPose(SceneBody::kRing, RingPoseBetweenPads(state_.robot(), q, state_.scene().robot.X_WBase, state_.scene().ring));
  world->CloseGripper();
  world->Step(500);
  const Eigen::VectorXd q_now = world->q();
  EXPECT_NEAR(q_now(7), q_now(8), 1e-4);
  // The pads close on the 60 mm tube (less the penetration the solver leaves at 40 N).
  EXPECT_NEAR(world->gripper_width_m(), 2 * state_.scene().ring.minor_radius_m, 2e-3);
}

TEST_F(PhysicsWorldTest, LinkPosesAgreeWithOurKinematics) {
  auto world = MakeWorld();
  world->Step(10);
  const auto X_WL = ComputeLinkPoses(state_.robot(), world->q(), state_.scene().robot.X_WBase);
  for (std::size_t l = 0; l < X_WL.size(); ++l) {
    EXPECT_LT((world->LinkPose(static_cast<int>(l)).matrix() - X_WL[l].matrix()).norm(), 1e-9) << l;
  }
}

TEST_F(PhysicsWorldTest, SameCommandsGiveTheSameNumbers) {
  auto run = [&] {
    auto world = MakeWorld();
    BodyState start;
    const CylinderSpec& peg = state_.scene().peg;
    start.X_WB.translation() = peg.X_WCylinder * Eigen::Vector3d(0.03, 0, peg.length_m / 2 + 0.2);
    start.w_WB = Eigen::Vector3d(1, 2, 3);
    world->SetBodyState(SceneBody::kRing, start);
    world->Step(1500);
    return world->body_state(SceneBody::kRing).X_WB.matrix();
  };
  EXPECT_EQ(run(), run());
}

TEST_F(PhysicsWorldTest, BlowUpsStopWithTheLastGoodState) {
  auto world = MakeWorld();
  world->Step(5);
  // Beyond the bounds at once is refused (below); just inside, the first step takes it past 1000 m.
  BodyState wild = world->body_state(SceneBody::kRing);
  wild.X_WB.translation() = Eigen::Vector3d(999.95, 0, 1);
  wild.v_WB = Eigen::Vector3d(99, 0, 0);
  world->SetBodyState(SceneBody::kRing, wild);
  EXPECT_THROW(world->Step(1), SimulationError);
  EXPECT_DOUBLE_EQ(world->time_s(), 0.005);
  EXPECT_TRUE(world->body_state(SceneBody::kRing).X_WB.isApprox(wild.X_WB));
}

TEST_F(PhysicsWorldTest, BadInputIsRejectedAndChangesNothing) {
  auto world = MakeWorld();
  BodyState bad;
  bad.v_WB = Eigen::Vector3d(NAN, 0, 0);
  const BodyState before = world->body_state(SceneBody::kRing);
  EXPECT_THROW(world->SetBodyState(SceneBody::kRing, bad), InputError);
  EXPECT_TRUE(world->body_state(SceneBody::kRing).X_WB.isApprox(before.X_WB));
  EXPECT_THROW(world->SetTimeStep(0.0), InputError);
  EXPECT_THROW(world->SetTimeStep(-1e-3), InputError);
  EXPECT_THROW(world->SetTimeStep(1e-12), InputError);  // below 1e-5 s
  BodyState fast = world->body_state(SceneBody::kRing);
  fast.v_WB = Eigen::Vector3d(0, 0, 150);  // beyond the 100 m/s the step calls absurd
  EXPECT_THROW(world->SetBodyState(SceneBody::kRing, fast), InputError);
  fast = world->body_state(SceneBody::kRing);
  fast.X_WB.translation() = Eigen::Vector3d(1e300, 1e300, 1e300);
  EXPECT_THROW(world->SetBodyState(SceneBody::kRing, fast), InputError);
  EXPECT_TRUE(world->body_state(SceneBody::kRing).X_WB.isApprox(before.X_WB));
  EXPECT_NO_THROW(world->Step(1));
  EXPECT_THROW(world->SetFriction(SceneBody::kRing, -0.5, std::nullopt, std::nullopt), InputError);
  EXPECT_THROW(world->SetGripperForceLimit(500.0), InputError);
  EXPECT_THROW(world->CommandGripperWidth(1.0), InputError);
  EXPECT_THROW(world->FindBody("table"), InputError);
  EXPECT_THROW(world->SetFriction(SceneBody("table"), 0.5, std::nullopt, std::nullopt), InputError);
  EXPECT_DOUBLE_EQ(world->time_step_s(), 0.001);
}

}  // namespace
}  // namespace ringtoss
