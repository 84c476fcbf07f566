// Differential IK (core/ik/diff_ik.h): achieved twist = J q̇ and = the desired one when feasible,
// velocity limits (uniform scaling keeps the direction), joints held at position limits, dt,
// position-only, and bad inputs.

#include "core/ik/diff_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/math/pose.h"

namespace ringtoss {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

const RobotModel& Iiwa() {
  static const RobotModel model = RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf");
  return model;
}

// A well-conditioned configuration (elbow and wrist bent).
VectorXd Bent() {
  VectorXd q = Iiwa().nominal_positions();
  q.head<7>() << 0.3, 0.6, -0.2, -1.4, 0.4, 0.9, 0.1;
  return q;
}

Twist MakeTwist(double vx, double vy, double vz, double wx, double wy, double wz) {
  Twist V;
  V << vx, vy, vz, wx, wy, wz;
  return V;
}

TEST(DiffIkTest, AchievesAFeasibleTwistExactlyWithoutDamping) {
  const RobotModel& model = Iiwa();
  const IkFrame frame{.link = model.GetLinkIndex("wsg_grasp_frame")};
  DiffIkOptions options;
  options.damping = 0.0;
  const Twist V = MakeTwist(0.05, -0.02, 0.03, 0.1, -0.05, 0.2);
  const DiffIkResult r = SolveDiffIk(model, frame, Bent(), V, options);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.blocked_joints, 0);
  EXPECT_LT((r.V_WF_achieved - V).norm(), 1e-12);
  // The achieved twist is J q̇ with the library's Jacobian.
  const auto J = ComputeGeometricJacobian(model, Bent(), frame.link);
  EXPECT_LT((J * r.qd - r.V_WF_achieved).norm(), 1e-12);
  EXPECT_EQ(r.qd(7), 0.0);  // fingers: off the chain
  EXPECT_EQ(r.qd(8), 0.0);
}

TEST(DiffIkTest, DefaultDampingIsCloseAwayFromSingularities) {
  const RobotModel& model = Iiwa();
  const Twist V = MakeTwist(0.05, -0.02, 0.03, 0.1, -0.05, 0.2);
  const DiffIkResult r = SolveDiffIk(model, {.link = model.GetLinkIndex("iiwa_link_7")}, Bent(), V);
  EXPECT_LT((r.V_WF_achieved - V).norm(), 1e-4 * V.norm());
}

TEST(DiffIkTest, StaysBoundedAtTheSingularNominalPose) {
  // q = 0: joints 1, 3, 5, 7 share an axis. Damping keeps q̇ finite and within the limits.
  const RobotModel& model = Iiwa();
  const DiffIkResult r = SolveDiffIk(model, {.link = model.GetLinkIndex("iiwa_link_7")}, model.nominal_positions(),
                                     MakeTwist(0.0, 0.1, 0.0, 0.0, 0.0, 0.0));
  EXPECT_TRUE(r.qd.allFinite());
  EXPECT_TRUE((r.qd.cwiseAbs().array() <= model.velocity_limits().array()).all());
}

TEST(DiffIkTest, VelocityLimitsScaleTheWholeMotion) {
  const RobotModel& model = Iiwa();
  const Twist V = MakeTwist(5.0, 0.0, -3.0, 0.0, 0.0, 4.0);
  const DiffIkResult r = SolveDiffIk(model, {.link = model.GetLinkIndex("wsg_grasp_frame")}, Bent(), V);
  EXPECT_LT(r.scale, 1.0);
  EXPECT_GT(r.scale, 0.0);
  const VectorXd vmax = model.velocity_limits();
  for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(r.qd(i)), vmax(i) * (1 + 1e-12)) << i;
  // One joint at its limit, and the achieved twist in the desired direction.
  EXPECT_NEAR((r.qd.head<7>().cwiseAbs().array() / vmax.head<7>().array()).maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(r.V_WF_achieved.normalized().dot(V.normalized()), 1.0, 1e-6);
}

TEST(DiffIkTest, PositionOnlyLeavesRotationFree) {
  const RobotModel& model = Iiwa();
  DiffIkOptions options;
  options.position_only = true;
  options.damping = 0.0;
  const Twist V = MakeTwist(0.02, 0.03, -0.01, 9.0, 9.0, 9.0);  // the ω part is ignored
  const DiffIkResult r = SolveDiffIk(model, {.link = model.GetLinkIndex("iiwa_link_7")}, Bent(), V, options);
  EXPECT_LT((r.V_WF_achieved.head<3>() - V.head<3>()).norm(), 1e-12);
  EXPECT_GT((r.V_WF_achieved.tail<3>() - V.tail<3>()).norm(), 1.0);
}

TEST(DiffIkTest, JointAtAPositionLimitIsHeld) {
  const RobotModel& model = Iiwa();
  const IkFrame frame{.link = model.GetLinkIndex("iiwa_link_7")};
  VectorXd q = Bent();
  q(3) = model.upper_limits()(3);
  // The twist that joint 4 alone, moving up (beyond its limit), would give.
  const auto J = ComputeGeometricJacobian(model, q, frame.link);
  const Twist V = 0.1 * J.col(3);
  const DiffIkResult r = SolveDiffIk(model, frame, q, V);
  EXPECT_GE(r.blocked_joints, 1);
  EXPECT_LE(r.qd(3), 0.0);
  EXPECT_TRUE(r.qd.allFinite());
  EXPECT_LT((J * r.qd - r.V_WF_achieved).norm(), 1e-12);
  // Without the limit in the way the same twist is achieved.
  q(3) = 1.0;
  const auto J_free = ComputeGeometricJacobian(model, q, frame.link);
  const DiffIkResult free_result = SolveDiffIk(model, frame, q, Twist(0.1 * J_free.col(3)));
  EXPECT_EQ(free_result.blocked_joints, 0);
  EXPECT_GT(free_result.qd(3), 0.0);
}

TEST(DiffIkTest, DtKeepsTheNextStepInsideTheLimits) {
  const RobotModel& model = Iiwa();
  std::mt19937_64 rng(3);
  DiffIkOptions options;
  options.dt_s = 0.05;
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd q = model.nominal_positions();
    for (int i = 0; i < 7; ++i) {
      q(i) = std::uniform_real_distribution<double>(model.lower_limits()(i), model.upper_limits()(i))(rng);
    }
    const Twist V = Twist::Random();
    const DiffIkResult r = SolveDiffIk(model, {.link = model.GetLinkIndex("wsg_grasp_frame")}, q, V, options);
    const VectorXd next = q + r.qd * options.dt_s;
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(next(i), model.lower_limits()(i) - 1e-12) << trial;
      EXPECT_LE(next(i), model.upper_limits()(i) + 1e-12) << trial;
      EXPECT_LE(std::abs(r.qd(i)), model.velocity_limits()(i) * (1 + 1e-12));
    }
    const auto J = ComputeGeometricJacobian(model, q, model.GetLinkIndex("wsg_grasp_frame"));
    EXPECT_LT((J * r.qd - r.V_WF_achieved).norm(), 1e-12);
  }
}

TEST(DiffIkTest, BadInputsThrow) {
  const RobotModel& model = Iiwa();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const IkFrame frame{.link = model.GetLinkIndex("iiwa_link_7")};
  EXPECT_THROW(SolveDiffIk(model, frame, Bent(), MakeTwist(nan, 0, 0, 0, 0, 0)), InputError);
  EXPECT_THROW(SolveDiffIk(model, frame, VectorXd::Zero(2), Twist::Zero()), InputError);
  VectorXd q = Bent();
  q(0) = nan;
  EXPECT_THROW(SolveDiffIk(model, frame, q, Twist::Zero()), InputError);
  EXPECT_THROW(SolveDiffIk(model, {.link = -1}, Bent(), Twist::Zero()), InputError);
  DiffIkOptions options;
  options.damping = -1;
  EXPECT_THROW(SolveDiffIk(model, frame, Bent(), Twist::Zero(), options), InputError);
  options = {};
  options.weights(2) = -1;
  EXPECT_THROW(SolveDiffIk(model, frame, Bent(), Twist::Zero(), options), InputError);
  // A zero twist gives zero joint velocities.
  const DiffIkResult r = SolveDiffIk(model, frame, Bent(), Twist::Zero());
  EXPECT_EQ(r.qd.norm(), 0.0);
}

}  // namespace
}  // namespace ringtoss
