// Forward kinematics and geometric Jacobians: hand-computed poses, and Jacobians against central
// finite differences of the forward kinematics.

#include "core/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/math/pose.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

// base -(a_rev, z)-> arm -(b_prism, x)-> slider -(c_fixed)-> tip; base -(d_cont, tilted)-> wheel.
constexpr const char* kChainUrdf = R"(<robot name="chain">
  <link name="base"/>
  <joint name="a_rev" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <link name="arm"/>
  <joint name="b_prism" type="prismatic">
    <parent link="arm"/><child link="slider"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="slider"/>
  <joint name="c_fixed" type="fixed">
    <parent link="slider"/><child link="tip"/>
    <origin xyz="0 0.2 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tip"/>
  <joint name="d_cont" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 0.7"/>
    <axis xyz="1 2 -0.5"/>
  </joint>
  <link name="wheel"/>
</robot>
)";

RobotModel Chain() { return RobotModel::FromUrdfString(kChainUrdf, "chain.urdf"); }
RobotModel Iiwa() { return RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf"); }

VectorXd RandomPositions(const RobotModel& model, std::mt19937& rng) {
  VectorXd q(model.num_positions());
  for (int i = 0; i < q.size(); ++i) {
    const double lo = std::isfinite(model.lower_limits()(i)) ? model.lower_limits()(i) : -kPi;
    const double hi = std::isfinite(model.upper_limits()(i)) ? model.upper_limits()(i) : kPi;
    q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

Isometry3d RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return MakePose(Vector3d(u(rng), u(rng), u(rng)), Vector3d(kPi * u(rng), 0.5 * kPi * u(rng), kPi * u(rng)));
}

// Rotation vector (axis · angle) of R.
Vector3d Log(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Central differences: linear rows from p_WF, angular rows from log(R(q + h) R(q - h)ᵀ) / 2h.
Eigen::Matrix<double, 6, Eigen::Dynamic> NumericJacobian(const RobotModel& model, const VectorXd& q, int link,
                                                         const Vector3d& p_LF, const Isometry3d& X_WB) {
  const double h = 1e-6;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, q.size());
  for (int i = 0; i < q.size(); ++i) {
    VectorXd q_plus = q;
    VectorXd q_minus = q;
    q_plus(i) += h;
    q_minus(i) -= h;
    const Isometry3d X_plus = ComputeLinkPose(model, q_plus, link, X_WB);
    const Isometry3d X_minus = ComputeLinkPose(model, q_minus, link, X_WB);
    J.col(i).head<3>() = (X_plus * p_LF - X_minus * p_LF) / (2 * h);
    J.col(i).tail<3>() = Log(X_plus.linear() * X_minus.linear().transpose()) / (2 * h);
  }
  return J;
}

// ------------------------------------------------------------------------------------------------
// Hand-computed poses

TEST(KinematicsTest, ChainAtKnownConfigurations) {
  const RobotModel model = Chain();
  const int arm = model.GetLinkIndex("arm");
  const int slider = model.GetLinkIndex("slider");
  const int tip = model.GetLinkIndex("tip");
  ASSERT_EQ(model.position_names(), (std::vector<std::string>{"a_rev", "b_prism", "d_cont"}));

  VectorXd q = VectorXd::Zero(3);
  std::vector<Isometry3d> X_WL = ComputeLinkPoses(model, q);
  ASSERT_EQ(X_WL.size(), model.links().size());
  EXPECT_TRUE(X_WL[0].isApprox(Isometry3d::Identity()));
  EXPECT_TRUE(X_WL[arm].translation().isApprox(Vector3d(0, 0, 1)));
  EXPECT_TRUE(X_WL[slider].translation().isApprox(Vector3d(0.5, 0, 1)));
  EXPECT_TRUE(X_WL[tip].translation().isApprox(Vector3d(0.5, 0.2, 1)));

  // a_rev = 90° turns the arm's x onto world y; the slider then moves 0.3 m along it.
  q << kPi / 2, 0.3, 0;
  X_WL = ComputeLinkPoses(model, q);
  EXPECT_TRUE(X_WL[arm].translation().isApprox(Vector3d(0, 0, 1)));
  EXPECT_TRUE(X_WL[slider].translation().isApprox(Vector3d(0, 0.8, 1), 1e-15));
  EXPECT_TRUE(X_WL[tip].translation().isApprox(Vector3d(-0.2, 0.8, 1), 1e-15));
  Matrix3d R_WTip;  // yaw 90° (a_rev) then yaw 90° (c_fixed): yaw 180°
  R_WTip << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  EXPECT_TRUE(X_WL[tip].linear().isApprox(R_WTip, 1e-15));

  // A prismatic joint's displacement alone.
  q << 0, -0.75, 0;
  EXPECT_TRUE(ComputeLinkPose(model, q, slider).translation().isApprox(Vector3d(-0.25, 0, 1), 1e-15));
}

TEST(KinematicsTest, ContinuousJointRotatesAboutItsAxis) {
  const RobotModel model = Chain();
  const Joint& joint = model.joints()[model.GetJointIndex("d_cont")];
  const int wheel = model.GetLinkIndex("wheel");
  VectorXd q = VectorXd::Zero(3);
  q(2) = 5.0;  // beyond ±π: no limits
  const Isometry3d X_WWheel = ComputeLinkPose(model, q, wheel);
  const Matrix3d R_JC = Eigen::AngleAxisd(5.0, joint.axis_J).toRotationMatrix();
  EXPECT_TRUE(X_WWheel.linear().isApprox(joint.X_PJ.linear() * R_JC, 1e-14));
  EXPECT_TRUE(X_WWheel.translation().isApprox(joint.X_PJ.translation(), 1e-15));
}

TEST(KinematicsTest, IiwaAtZero) {
  const RobotModel model = Iiwa();
  const VectorXd q = VectorXd::Zero(model.num_positions());
  const std::vector<Isometry3d> X_WL = ComputeLinkPoses(model, q);
  // Straight up: 0.1575 + 0.2025 + 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081 = 1.261 m.
  const Isometry3d& X_W7 = X_WL[model.GetLinkIndex("iiwa_link_7")];
  EXPECT_TRUE(X_W7.translation().isApprox(Vector3d(0, 0, 1.261), 1e-14));
  EXPECT_TRUE(X_W7.linear().isIdentity(1e-14));  // link 7's axes line up with link 0's at q = 0
  EXPECT_NEAR((X_WL[model.GetLinkIndex("iiwa_link_ee")].translation() - Vector3d(0, 0, 1.306)).norm(), 0, 1e-14);
  EXPECT_NEAR((X_WL[model.GetLinkIndex("wsg_body")].translation() - Vector3d(0, 0, 1.375)).norm(), 0, 1e-14);
  EXPECT_NEAR((X_WL[model.GetLinkIndex("wsg_grasp_frame")].translation() - Vector3d(0, 0, 1.475)).norm(), 0, 1e-14);
  EXPECT_NEAR(X_WL[model.GetLinkIndex("iiwa_link_4")].translation().z(), 0.78, 1e-15);
}

TEST(KinematicsTest, IiwaJoint2At90Degrees) {
  // Joint 2 sits 0.36 m up with rpy (π/2, 0, π): link 2's x, y, z are world -x, +z, +y. The rest of
  // the straight arm (1.261 - 0.36 = 0.901 m) lies along link 2's +y; +90° about z2 takes y2 to
  // -x2 = world +x.
  const RobotModel model = Iiwa();
  VectorXd q = VectorXd::Zero(model.num_positions());
  q(1) = kPi / 2;
  const Isometry3d X_W7 = ComputeLinkPose(model, q, model.GetLinkIndex("iiwa_link_7"));
  EXPECT_TRUE(X_W7.translation().isApprox(Vector3d(0.901, 0, 0.36), 1e-14)) << X_W7.translation().transpose();
  EXPECT_TRUE((X_W7.linear() * Vector3d::UnitZ()).isApprox(Vector3d::UnitX(), 1e-14));  // the flange faces +x
  const Isometry3d X_WEe = ComputeLinkPose(model, q, model.GetLinkIndex("iiwa_link_ee"));
  EXPECT_TRUE(X_WEe.translation().isApprox(Vector3d(0.946, 0, 0.36), 1e-14));
}

TEST(KinematicsTest, IiwaJoint4At90Degrees) {
  // Link 3 has the world's axes at q = 0; joint 4 (rpy (π/2, 0, 0), 0.78 m up) has z4 = world -y
  // and the remaining 0.481 m along y4 = world +z; +90° about z4 takes y4 to -x4 = world -x.
  const RobotModel model = Iiwa();
  VectorXd q = VectorXd::Zero(model.num_positions());
  q(3) = kPi / 2;
  const Isometry3d X_W7 = ComputeLinkPose(model, q, model.GetLinkIndex("iiwa_link_7"));
  EXPECT_TRUE(X_W7.translation().isApprox(Vector3d(-0.481, 0, 0.78), 1e-14)) << X_W7.translation().transpose();
}

TEST(KinematicsTest, IiwaFingersSlideAlongTheGripperX) {
  // wsg_body: rpy (π/2, 0, π/2) on link 7, so its x is world +y at q = 0. The left finger opens
  // toward the body's -x, the right toward +x.
  const RobotModel model = Iiwa();
  VectorXd q = VectorXd::Zero(model.num_positions());
  q(7) = 0.03;
  q(8) = 0.05;
  const std::vector<Isometry3d> X_WL = ComputeLinkPoses(model, q);
  EXPECT_NEAR((X_WL[model.GetLinkIndex("wsg_finger_left")].translation() - Vector3d(0, -0.03, 1.375)).norm(), 0, 1e-14);
  EXPECT_NEAR((X_WL[model.GetLinkIndex("wsg_finger_right")].translation() - Vector3d(0, 0.05, 1.375)).norm(), 0, 1e-14);
  // Sliding does not turn the fingers.
  EXPECT_TRUE(X_WL[model.GetLinkIndex("wsg_finger_left")].linear().isApprox(X_WL[model.GetLinkIndex("wsg_body")].linear()));
}

// ------------------------------------------------------------------------------------------------
// Consistency

TEST(KinematicsTest, LinkPoseMatchesLinkPosesAndBasePose) {
  std::mt19937 rng(11);
  for (const RobotModel& model : {Chain(), Iiwa()}) {
    for (int trial = 0; trial < 50; ++trial) {
      const VectorXd q = RandomPositions(model, rng);
      const Isometry3d X_WB = RandomPose(rng);
      const std::vector<Isometry3d> X_BL = ComputeLinkPoses(model, q);
      const std::vector<Isometry3d> X_WL = ComputeLinkPoses(model, q, X_WB);
      for (int link = 0; link < static_cast<int>(model.links().size()); ++link) {
        EXPECT_TRUE(X_WL[link].isApprox(X_WB * X_BL[link], 1e-13));
        EXPECT_TRUE(ComputeLinkPose(model, q, link, X_WB).isApprox(X_WL[link], 1e-13));
        EXPECT_TRUE((X_WL[link].linear().transpose() * X_WL[link].linear()).isIdentity(1e-13));
      }
    }
  }
}

TEST(KinematicsTest, InputsAreValidated) {
  const RobotModel model = Iiwa();
  const VectorXd q = VectorXd::Zero(9);
  EXPECT_THROW(ComputeLinkPoses(model, VectorXd::Zero(7)), InputError);
  EXPECT_THROW(ComputeLinkPose(model, VectorXd::Zero(10), 1), InputError);
  EXPECT_THROW(ComputeGeometricJacobian(model, VectorXd::Zero(0), 1), InputError);
  VectorXd q_nan = q;
  q_nan(3) = std::nan("");
  try {
    ComputeLinkPoses(model, q_nan);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "joint iiwa_joint_4 position must be finite");
  }
  VectorXd q_inf = q;
  q_inf(8) = INFINITY;
  EXPECT_THROW(ComputeGeometricJacobian(model, q_inf, 1), InputError);
  EXPECT_THROW(ComputeLinkPose(model, q, -1), InputError);
  EXPECT_THROW(ComputeLinkPose(model, q, 13), InputError);
  EXPECT_THROW(ComputeGeometricJacobian(model, q, 13), InputError);
  EXPECT_THROW(ComputeGeometricJacobian(model, q, 3, Vector3d(0, NAN, 0)), InputError);
  Isometry3d X_bad = Isometry3d::Identity();
  X_bad.translation().x() = NAN;
  EXPECT_THROW(ComputeLinkPoses(model, q, X_bad), InputError);
  EXPECT_THROW(ComputeLinkPose(model, q, 2, X_bad), InputError);
  EXPECT_THROW(ComputeGeometricJacobian(model, q, 2, Vector3d::Zero(), X_bad), InputError);
  EXPECT_TRUE(ComputeLinkPoses(RobotModel(), VectorXd()).empty());  // an empty model
}

// ------------------------------------------------------------------------------------------------
// Jacobians

void ExpectJacobianMatchesFiniteDifferences(const RobotModel& model, std::uint32_t seed, int trials) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  double max_error = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    const VectorXd q = RandomPositions(model, rng);
    const Isometry3d X_WB = trial % 2 == 0 ? Isometry3d::Identity() : RandomPose(rng);
    for (int link = 0; link < static_cast<int>(model.links().size()); ++link) {
      for (const Vector3d& p_LF : {Vector3d::Zero().eval(), Vector3d(u(rng), u(rng), u(rng))}) {
        const Eigen::Matrix<double, 6, Eigen::Dynamic> J = ComputeGeometricJacobian(model, q, link, p_LF, X_WB);
        ASSERT_EQ(J.cols(), model.num_positions());
        const Eigen::Matrix<double, 6, Eigen::Dynamic> J_numeric = NumericJacobian(model, q, link, p_LF, X_WB);
        const double error = (J - J_numeric).cwiseAbs().maxCoeff();
        max_error = std::max(max_error, error);
        EXPECT_LT(error, 1e-7) << model.links()[link].name << " trial " << trial << "\n"
                               << J << "\n\n"
                               << J_numeric;
      }
    }
  }
  std::ostringstream max_text;
  max_text << max_error;
  testing::Test::RecordProperty("max_jacobian_error", max_text.str());
}

TEST(KinematicsJacobianTest, ChainMatchesFiniteDifferences) { ExpectJacobianMatchesFiniteDifferences(Chain(), 1, 40); }

TEST(KinematicsJacobianTest, IiwaMatchesFiniteDifferences) { ExpectJacobianMatchesFiniteDifferences(Iiwa(), 2, 40); }

TEST(KinematicsJacobianTest, ColumnsOffThePathAreZero) {
  const RobotModel model = Iiwa();
  std::mt19937 rng(3);
  const VectorXd q = RandomPositions(model, rng);
  const auto J7 = ComputeGeometricJacobian(model, q, model.GetLinkIndex("iiwa_link_7"));
  EXPECT_TRUE(J7.rightCols<2>().isZero(0));  // the fingers do not move link 7
  EXPECT_FALSE(J7.col(6).isZero(0));
  const auto J_left = ComputeGeometricJacobian(model, q, model.GetLinkIndex("wsg_finger_left"));
  EXPECT_TRUE(J_left.col(8).isZero(0));
  // A prismatic column: the axis in the world, no rotation.
  const Isometry3d X_WBody = ComputeLinkPose(model, q, model.GetLinkIndex("wsg_body"));
  EXPECT_TRUE(J_left.col(7).head<3>().isApprox(X_WBody.linear() * -Vector3d::UnitX(), 1e-14));
  EXPECT_TRUE(J_left.col(7).tail<3>().isZero(0));
  EXPECT_TRUE(ComputeGeometricJacobian(model, q, model.root_link()).isZero(0));
}

TEST(KinematicsJacobianTest, KnownColumnsAtZero) {
  // At q = 0 the arm is straight up; joint 1 turns about world z through the origin, joint 2
  // about world +y through (0, 0, 0.36).
  const RobotModel model = Iiwa();
  const auto J = ComputeGeometricJacobian(model, VectorXd::Zero(9), model.GetLinkIndex("iiwa_link_7"),
                                          Vector3d(0.1, 0, 0));
  // F is at (0.1, 0, 1.261).
  Eigen::Matrix<double, 6, 1> col1;
  col1 << 0, 0.1, 0, 0, 0, 1;  // z × (0.1, 0, 1.261)
  Eigen::Matrix<double, 6, 1> col2;
  col2 << 0.901, 0, -0.1, 0, 1, 0;  // y × (0.1, 0, 0.901)
  EXPECT_TRUE(J.col(0).isApprox(col1, 1e-14)) << J.col(0).transpose();
  EXPECT_TRUE(J.col(1).isApprox(col2, 1e-14)) << J.col(1).transpose();
}

}  // namespace
}  // namespace ringtoss
