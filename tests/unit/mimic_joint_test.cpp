// Mimic joints (URDF <mimic>): a follower's entry of q is dependent. FK, Jacobians and link motion
// read the leader; IK moves followers through their leader; the scene's setters refuse a follower
// and move it with its leader; the physics controller drives it after its leader's reference.
// The reference for FK and link motion is the same robot without <mimic>, evaluated at the q
// whose follower entries are set by hand.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "core/errors.h"
#include "core/ik/diff_ik.h"
#include "core/ik/pose_ik.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/link_motion.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// base -(lead, z)-> arm -(geared: -0.5 lead + 0.1, y)-> forearm -(slide, x)-> hand;
// arm -(twin: 2 slide, prismatic z)-> pad. The geared follower lies between its leader and the
// hand (its motion adds to the leader's Jacobian column); twin follows a joint on another branch.
// q order (tree order, siblings by name): lead, geared, slide, twin.
constexpr const char* kCoupledUrdf = R"(<robot name="coupled">
  <link name="base"/>
  <joint name="lead" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <link name="arm"/>
  <joint name="geared" type="revolute">
    <parent link="arm"/><child link="forearm"/>
    <origin xyz="0.3 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
    <mimic joint="lead" multiplier="-0.5" offset="0.1"/>
  </joint>
  <link name="forearm"/>
  <joint name="slide" type="prismatic">
    <parent link="forearm"/><child link="hand"/>
    <origin xyz="0.2 0 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="hand"/>
  <joint name="twin" type="prismatic">
    <parent link="arm"/><child link="pad"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/>
    <mimic joint="slide" multiplier="2"/>
  </joint>
  <link name="pad"/>
</robot>
)";

RobotModel Coupled() { return RobotModel::FromUrdfString(kCoupledUrdf, "coupled.urdf"); }

// The same robot with the <mimic> elements removed: every joint free.
RobotModel Uncoupled() {
  std::string text = kCoupledUrdf;
  for (std::size_t at; (at = text.find("<mimic")) != std::string::npos;) text.erase(at, text.find("/>", at) + 2 - at);
  return RobotModel::FromUrdfString(text, "uncoupled.urdf");
}

constexpr int kLead = 0, kGeared = 1, kSlide = 2, kTwin = 3;

// q with its followers' entries as their <mimic> says.
VectorXd Followed(const VectorXd& q) {
  VectorXd out = q;
  out(kGeared) = -0.5 * q(kLead) + 0.1;
  out(kTwin) = 2.0 * q(kSlide);
  return out;
}

TEST(MimicJointTest, ForwardKinematicsPosesFollowersFromTheirLeaders) {
  const RobotModel coupled = Coupled(), uncoupled = Uncoupled();
  ASSERT_EQ(coupled.num_positions(), 4);
  const Isometry3d X_WB = Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.5, Vector3d::UnitZ());
  // The followers' own entries (0.9 and -1.5) are not theirs to choose.
  const VectorXd q = (VectorXd(4) << 0.7, 0.9, 0.25, -1.5).finished();
  const auto X_WL = ComputeLinkPoses(coupled, q, X_WB);
  const auto X_WL_reference = ComputeLinkPoses(uncoupled, Followed(q), X_WB);
  for (std::size_t l = 0; l < X_WL.size(); ++l) {
    EXPECT_TRUE(X_WL[l].isApprox(X_WL_reference[l], 1e-14)) << coupled.links()[l].name;
    EXPECT_TRUE(ComputeLinkPose(coupled, q, static_cast<int>(l), X_WB).isApprox(X_WL_reference[l], 1e-14));
  }
  // The pad slides 2 · 0.25 m along z.
  EXPECT_NEAR((X_WL[coupled.GetLinkIndex("pad")].translation() - X_WL[coupled.GetLinkIndex("arm")].translation()).z(),
              0.5, 1e-15);
}

TEST(MimicJointTest, JacobianColumnsOfLeadersCarryTheirFollowers) {
  const RobotModel coupled = Coupled(), uncoupled = Uncoupled();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd q = (VectorXd(4) << 2 * u(rng), u(rng), 0.5 * u(rng), u(rng)).finished();
    const Vector3d p_LF(u(rng), u(rng), u(rng));
    for (const char* name : {"hand", "pad", "forearm"}) {
      const int link = coupled.GetLinkIndex(name);
      const auto J = ComputeGeometricJacobian(coupled, q, link, p_LF);
      // The chain rule on the uncoupled robot: d/dlead = J_lead - 0.5 J_geared, d/dslide = J_slide + 2 J_twin.
      const auto J_free = ComputeGeometricJacobian(uncoupled, Followed(q), link, p_LF);
      EXPECT_LT((J.col(kLead) - (J_free.col(kLead) - 0.5 * J_free.col(kGeared))).cwiseAbs().maxCoeff(), 1e-14) << name;
      EXPECT_LT((J.col(kSlide) - (J_free.col(kSlide) + 2.0 * J_free.col(kTwin))).cwiseAbs().maxCoeff(), 1e-14) << name;
      EXPECT_TRUE(J.col(kGeared).isZero(0.0)) << name;
      EXPECT_TRUE(J.col(kTwin).isZero(0.0)) << name;
      // And against finite differences of FK in the leader's entry.
      const double h = 1e-6;
      VectorXd q_plus = q, q_minus = q;
      q_plus(kLead) += h;
      q_minus(kLead) -= h;
      const Vector3d v_fd =
          (ComputeLinkPose(coupled, q_plus, link) * p_LF - ComputeLinkPose(coupled, q_minus, link) * p_LF) / (2 * h);
      EXPECT_LT((J.col(kLead).head<3>() - v_fd).norm(), 1e-8) << name;
    }
  }
}

TEST(MimicJointTest, LinkMotionMovesFollowersAtTheirLeadersRates) {
  const RobotModel coupled = Coupled(), uncoupled = Uncoupled();
  const VectorXd q = (VectorXd(4) << 0.3, 0.0, 0.1, 0.0).finished();
  const VectorXd qd = (VectorXd(4) << 0.8, 5.0, -0.4, 7.0).finished();  // followers' rates: not theirs
  const VectorXd qdd = (VectorXd(4) << -1.2, 3.0, 0.6, -9.0).finished();
  VectorXd qd_followed = qd, qdd_followed = qdd;
  qd_followed(kGeared) = -0.5 * qd(kLead);
  qd_followed(kTwin) = 2.0 * qd(kSlide);
  qdd_followed(kGeared) = -0.5 * qdd(kLead);
  qdd_followed(kTwin) = 2.0 * qdd(kSlide);
  for (const char* name : {"hand", "pad"}) {
    const int link = coupled.GetLinkIndex(name);
    const LinkMotion m = ComputeLinkMotion(coupled, q, qd, qdd, link);
    const LinkMotion reference = ComputeLinkMotion(uncoupled, Followed(q), qd_followed, qdd_followed, link);
    EXPECT_LT((m.v_W - reference.v_W).norm(), 1e-14) << name;
    EXPECT_LT((m.w_W - reference.w_W).norm(), 1e-14) << name;
    EXPECT_LT((m.a_W - reference.a_W).norm(), 1e-13) << name;
    EXPECT_LT((m.alpha_W - reference.alpha_W).norm(), 1e-13) << name;
  }
}

TEST(MimicJointTest, DiffIkMovesFollowersThroughTheirLeaders) {
  const RobotModel coupled = Coupled();
  const VectorXd q = (VectorXd(4) << 0.3, 0.0, 0.1, 0.0).finished();
  Twist V_WF = Twist::Zero();
  V_WF.head<3>() = Vector3d(0.01, 0.02, -0.01);
  DiffIkOptions options;
  options.position_only = true;
  const DiffIkResult result = SolveDiffIk(coupled, {.link = coupled.GetLinkIndex("hand")}, Followed(q), V_WF, options);
  EXPECT_NE(result.qd(kLead), 0.0);
  EXPECT_DOUBLE_EQ(result.qd(kGeared), -0.5 * result.qd(kLead));
  EXPECT_DOUBLE_EQ(result.qd(kTwin), 2.0 * result.qd(kSlide));
}

TEST(MimicJointTest, PoseIkRefusesAChainThroughAFollower) {
  const RobotModel coupled = Coupled();
  try {
    PoseIkSolver solver(coupled, {.link = coupled.GetLinkIndex("hand")});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "pose IK does not solve through mimic joint geared (it follows lead), which moves link hand");
  }
}

// The golden tests' hand: finger_b = finger_a, finger_c = 0.5 finger_a + 0.01 (q: wrist, a, b, c).
const std::string kHandScene = std::string(RINGTOSS_SOURCE_DIR) + "/tests/golden/include/mimic_hand.yaml";

TEST(MimicJointTest, SceneSettersMoveFollowersWithTheirLeader) {
  SceneState state = SceneState::LoadFile(kHandScene);
  EXPECT_TRUE(state.q().isApprox((VectorXd(4) << 0, 0.01, 0.01, 0.015).finished(), 1e-15)) << state.q().transpose();
  state.SetJointPosition("finger_a", 0.016);
  EXPECT_TRUE(state.q().isApprox((VectorXd(4) << 0, 0.016, 0.016, 0.018).finished(), 1e-15)) << state.q().transpose();
  const VectorXd before = state.q();
  try {
    state.SetJointPosition("finger_b", 0.02);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "joint finger_b follows finger_a (<mimic>); set finger_a instead");
  }
  try {
    state.SetPositions((VectorXd(4) << 0, 0.02, 0.02, 0.015).finished());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "joint finger_c follows finger_a (<mimic>: 0.5 * finger_a + 0.01 = 0.020000 m), got 0.015000 m; "
                 "set its leader instead");
  }
  // A leader position that takes a follower past its limit (0.5 · 0.03 + 0.01 > 0.02) is refused.
  EXPECT_THROW(state.SetJointPosition("finger_a", 0.03), LimitError);
  EXPECT_EQ(state.q(), before);
  state.SetPositions((VectorXd(4) << 0.5, 0.02, 0.02, 0.02).finished());
  EXPECT_EQ(state.q()(3), 0.02);
}

TEST(MimicJointTest, PhysicsDrivesFollowersAfterTheirLeader) {
  const SceneState state = SceneState::LoadFile(kHandScene);
  PhysicsSettings settings;
  PhysicsWorld world(state.scene(), state.robot(), state.q(), settings);
  // A reference that leaves the followers where they were: they follow finger_a's anyway.
  world.HoldArm((VectorXd(4) << 0.2, 0.016, 0.01, 0.015).finished());
  world.Step(500);
  const VectorXd q = world.q();
  EXPECT_NEAR(q(1), 0.016, 1e-4) << q.transpose();
  EXPECT_NEAR(q(2), q(1), 1e-4) << q.transpose();
  EXPECT_NEAR(q(3), 0.5 * q(1) + 0.01, 1e-4) << q.transpose();
}

}  // namespace
}  // namespace ringtoss
