// The compiled multibody model and its walks: the one joint transform against Eigen's AngleAxis
// and translations (±z fast path and general axes, revolute and prismatic), the tree a URDF
// compiles to (fixed links folded, inertias merged, followers), path walks against whole-tree
// walks, and the CRBA mass matrix against columns of RNEA (M e_i = ID(q, 0, e_i) − ID(q, 0, 0)),
// symmetric and positive definite, on a branched tree with general and negative axes.

#include "core/model/multibody_model.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "core/dynamics/multibody_dynamics.h"
#include "core/errors.h"
#include "core/kinematics/multibody_kinematics.h"
#include "core/math/pose.h"
#include "core/model/multibody_data.h"
#include "core/model/robot_model.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

// base -(spin, z)-> l1; l1 -(tilt, general axis)-> l2 -(fixed)-> l2_tip (with mass);
// l1 -(slide, prismatic along x+y)-> l3 -(twist, −z)-> l4. Every moving link has mass.
// (urdfdom lists l1's children by name: slide's subtree comes before tilt in q.)
constexpr const char* kTreeUrdf = R"(<robot name="tree">
  <link name="base">
    <inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="spin" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0.1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.05 0 0.1" rpy="0.2 0.1 0"/>
      <mass value="2"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.025"/>
    </inertial>
  </link>
  <joint name="tilt" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 0.7"/>
    <axis xyz="0.3 -0.5 0.8"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0 0.1 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.015"/>
    </inertial>
  </link>
  <joint name="tip_mount" type="fixed">
    <parent link="l2"/><child link="l2_tip"/>
    <origin xyz="0 0.3 0.05" rpy="0 0.5 0"/>
  </joint>
  <link name="l2_tip">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0.3"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="l1"/><child link="l3"/>
    <origin xyz="-0.1 0 0.2" rpy="0 0.4 0"/>
    <axis xyz="1 1 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="1"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="twist" type="continuous">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0.1 0.1" rpy="0 0 0.2"/>
    <axis xyz="0 0 -1"/>
  </joint>
  <link name="l4">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
  </link>
</robot>
)";

RobotModel Tree() { return RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf"); }

Isometry3d RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return MakePose(Vector3d(u(rng), u(rng), u(rng)), Vector3d(kPi * u(rng), 0.5 * kPi * u(rng), kPi * u(rng)));
}

VectorXd RandomVector(int n, double max_abs, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-max_abs, max_abs);
  VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = u(rng);
  return x;
}

TEST(MultibodyModelTest, JointTransformMatchesAngleAxisAndTranslation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi);
  const std::vector<Vector3d> axes = {Vector3d::UnitZ(), -Vector3d::UnitZ(), Vector3d(0.3, -0.5, 0.8).normalized(),
                                      Vector3d::UnitX(), Vector3d(-1, 2, 0.5).normalized()};
  for (const Vector3d& axis : axes) {
    for (int trial = 0; trial < 20; ++trial) {
      const Isometry3d X_PJ = RandomPose(rng);
      const double theta = angle(rng);
      const BodyJoint revolute(BodyJointType::kRevolute, X_PJ, axis);
      const Isometry3d expected_revolute = X_PJ * Eigen::AngleAxisd(theta, axis);
      EXPECT_LT((revolute.X_PC(theta).matrix() - expected_revolute.matrix()).cwiseAbs().maxCoeff(), 1e-14)
          << "axis " << axis.transpose() << " theta " << theta;
      const BodyJoint prismatic(BodyJointType::kPrismatic, X_PJ, axis);
      const Isometry3d expected_prismatic = X_PJ * Eigen::Translation3d(theta * axis);
      EXPECT_LT((prismatic.X_PC(theta).matrix() - expected_prismatic.matrix()).cwiseAbs().maxCoeff(), 1e-14);
      // The axis read off a frame: the fast path's column against the rotated vector.
      const Matrix3d R_AC = RandomPose(rng).linear();
      EXPECT_LT((revolute.AxisIn(R_AC) - R_AC * axis).norm(), 1e-15);
    }
  }
}

TEST(MultibodyModelTest, UrdfCompilesToBodiesWithFixedLinksFoldedAndMassesMerged) {
  const RobotModel robot = Tree();
  const MultibodyModel& bodies = robot.multibody();
  ASSERT_EQ(bodies.num_bodies(), 4);
  // Body k moves q entry k; the joints' q order is RobotModel's tree order.
  const auto body_of = [&](const char* joint) { return BodyIndex(robot.joints()[robot.GetJointIndex(joint)].q_index); };
  const BodyIndex spin = body_of("spin"), tilt = body_of("tilt"), slide = body_of("slide"), twist = body_of("twist");
  EXPECT_FALSE(bodies.body(spin).parent.valid());
  EXPECT_EQ(bodies.body(tilt).parent, spin);
  EXPECT_EQ(bodies.body(slide).parent, spin);
  EXPECT_EQ(bodies.body(twist).parent, slide);
  for (int b = 0; b < 4; ++b) {
    EXPECT_EQ(bodies.body(BodyIndex(b)).q.value, b);
    EXPECT_EQ(bodies.body_of_q(QIndex(b)).value, b);
  }
  EXPECT_FALSE(bodies.body_of_link(LinkIndex(robot.GetLinkIndex("base"))).valid());
  const LinkIndex tip(robot.GetLinkIndex("l2_tip"));
  EXPECT_EQ(bodies.body_of_link(tip), tilt);
  // The fixed joint's placement, folded: the tip in l2's frame.
  const Joint& mount = robot.joints()[robot.GetJointIndex("tip_mount")];
  EXPECT_TRUE(bodies.X_BL(tip).isApprox(mount.X_PJ, 1e-15));
  // Masses: l2 carries the tip; the base keeps its own; nothing is lost.
  EXPECT_DOUBLE_EQ(bodies.body(tilt).inertia.mass_kg, 1.5 + 0.4);
  EXPECT_DOUBLE_EQ(bodies.base_inertia().mass_kg, 5.0);
  // The merged first moment is the mass-weighted centre of both links, in l2's frame.
  const Vector3d c_tip = mount.X_PJ * Vector3d(0.02, 0, 0);
  EXPECT_LT((bodies.body(tilt).inertia.h_kgm - (1.5 * Vector3d(0, 0.1, 0) + 0.4 * c_tip)).norm(), 1e-15);
}

TEST(MultibodyModelTest, FollowersTrackTheirLeaderInKinematicsAndTheirOwnEntryInDynamics) {
  constexpr const char* kUrdf = R"(<robot name="pair">
    <link name="base"/>
    <joint name="lead" type="revolute">
      <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" velocity="1" effort="1"/>
    </joint>
    <link name="a"/>
    <joint name="geared" type="revolute">
      <parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" velocity="1" effort="1"/>
      <mimic joint="lead" multiplier="-0.5" offset="0.1"/>
    </joint>
    <link name="b"/>
  </robot>)";
  const RobotModel robot = RobotModel::FromUrdfString(kUrdf, "pair.urdf");
  const MultibodyModel& bodies = robot.multibody();
  ASSERT_TRUE(bodies.has_followers());
  const MultibodyBody& follower = bodies.body(BodyIndex(1));
  ASSERT_TRUE(follower.follows.has_value());
  const VectorXd q = (VectorXd(2) << 0.8, -2.0).finished();
  EXPECT_DOUBLE_EQ(BodyPosition(follower, q, Followers::kTrackLeader), -0.5 * 0.8 + 0.1);
  EXPECT_DOUBLE_EQ(BodyPosition(follower, q, Followers::kOwnEntry), -2.0);
  EXPECT_DOUBLE_EQ(BodyRate(follower, q, Followers::kTrackLeader), -0.5 * 0.8);
  // As RobotModel's own rule says.
  const Joint& geared = robot.joints()[robot.GetJointIndex("geared")];
  EXPECT_EQ(BodyPosition(follower, q, Followers::kTrackLeader), JointPosition(geared, q));
}

TEST(MultibodyModelTest, PathWalksAgreeWithTheWholeTreeWalkAndTheUpwardWalk) {
  const RobotModel robot = Tree();
  const MultibodyModel& bodies = robot.multibody();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = RandomVector(4, 2.0, rng);
    const Isometry3d X_WB = RandomPose(rng);
    MultibodyData all(bodies);
    UpdatePoses(bodies, q, Followers::kTrackLeader, X_WB, bodies.all_bodies(), all);
    for (int b = 0; b < 4; ++b) {
      MultibodyData one;
      bodies.PathTo(BodyIndex(b), one.path);
      ASSERT_EQ(one.path.back().value, b);
      UpdatePoses(bodies, q, Followers::kTrackLeader, X_WB, one.path, one);
      EXPECT_TRUE(one.X_WC[b].isApprox(all.X_WC[b], 0.0)) << b;  // the same products, bit for bit
      const Isometry3d up = X_WB * BodyPoseInBase(bodies, q, Followers::kTrackLeader, BodyIndex(b));
      EXPECT_LT((up.matrix() - all.X_WC[b].matrix()).cwiseAbs().maxCoeff(), 1e-14) << b;
    }
  }
}

TEST(MultibodyModelTest, MassMatrixIsSymmetricPositiveDefiniteAndEqualsRneaColumns) {
  const RobotModel robot = Tree();
  const MultibodyModel& bodies = robot.multibody();
  const int n = bodies.num_positions();
  std::mt19937 rng(11);
  MultibodyData data(bodies);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = RandomVector(n, 2.0, rng);
    const Vector3d dv_base_B = RandomVector(3, 10.0, rng);  // gravity from anywhere
    UpdateJointTransforms(bodies, q, Followers::kOwnEntry, bodies.all_bodies(), data);
    MatrixXd M(n, n);
    CompositeRigidBodyMassMatrix(bodies, data, M);
    VectorXd bias(n);
    RecursiveNewtonEuler(bodies, q, VectorXd::Zero(n), VectorXd::Zero(n), dv_base_B, data, bias);
    for (int i = 0; i < n; ++i) {
      VectorXd tau(n);
      RecursiveNewtonEuler(bodies, q, VectorXd::Zero(n), VectorXd::Unit(n, i), dv_base_B, data, tau);
      EXPECT_LT((M.col(i) - (tau - bias)).cwiseAbs().maxCoeff(), 1e-12) << "column " << i;
    }
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    EXPECT_EQ(M.llt().info(), Eigen::Success);
  }
}

TEST(MultibodyModelTest, RejectsATreeOutOfOrderOrWithBadEntries) {
  std::vector<MultibodyBody> bodies(2);
  bodies[0].q = QIndex(0);
  bodies[1].q = QIndex(1);
  bodies[0].parent = BodyIndex(1);  // a parent after its body
  EXPECT_THROW(MultibodyModel{bodies}, InputError);
  bodies[0].parent = BodyIndex();
  bodies[1].q = QIndex(0);  // two bodies on one entry
  EXPECT_THROW(MultibodyModel{bodies}, InputError);
  bodies[1].q = QIndex(1);
  bodies[1].follows = BodyFollows{QIndex(1)};  // following itself, a follower
  EXPECT_THROW(MultibodyModel{bodies}, InputError);
  bodies[1].follows = BodyFollows{QIndex(0), 2.0, 0.0};
  EXPECT_TRUE(MultibodyModel(bodies).has_followers());
}

}  // namespace
}  // namespace ringtoss
