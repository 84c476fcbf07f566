// Inverse dynamics against independent truths: hand-derived single pendulum, prismatic lift and
// planar two-link arm; on the iiwa, the mass matrix's symmetry and definiteness, agreement of the
// CRBA with RNEA columns, power balance q̇ᵀ(τ − g) = d/dt ½ q̇ᵀ M q̇ along a motion, and g(q) as the
// gradient of the potential energy computed through forward kinematics.

#include "core/dynamics/inverse_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/math/pose.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

// Pendulum about y: massless link `arm` carries, by a fixed joint, a bob at (0, 0, −0.7) whose
// inertial frame is turned 90° about z, so the bob's ixx (0.04) is the moment about the joint axis.
// (The other two moments differ so that the turn matters; all three obey the triangle inequality,
// which the loader requires.)
constexpr double kPendulumMass = 2.5;
constexpr double kPendulumLength = 0.7;
constexpr double kPendulumIyy = 0.04;
constexpr const char* kPendulumUrdf = R"(<robot name="pendulum">
  <link name="base"/>
  <joint name="swing" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0.1 0.2 1.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="10" effort="100"/>
  </joint>
  <link name="arm"/>
  <joint name="bob_mount" type="fixed">
    <parent link="arm"/><child link="bob"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -0.35" rpy="0 0 1.5707963267948966"/>
      <mass value="2.5"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.055" iyz="0" izz="0.02"/>
    </inertial>
  </link>
</robot>
)";

// A vertical slider lifting 3 kg (plus a massless stage).
constexpr double kLiftMass = 3.0;
constexpr const char* kLiftUrdf = R"(<robot name="lift">
  <link name="base">
    <inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="stage"/>
    <origin xyz="0.3 0 0.2" rpy="0 0 0.4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="100"/>
  </joint>
  <link name="stage">
    <inertial>
      <origin xyz="0.2 -0.1 0.05" rpy="0.3 0.2 0.1"/>
      <mass value="3"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.015"/>
    </inertial>
  </link>
</robot>
)";

// Planar two-link arm about z (Spong, Hutchinson & Vidyasagar, "Robot Modeling and Control" §7.4).
constexpr double kM1 = 2.0, kL1 = 0.8, kLc1 = 0.35, kI1 = 0.11;
constexpr double kM2 = 1.3, kLc2 = 0.25, kI2 = 0.07;
constexpr const char* kTwoLinkUrdf = R"(<robot name="two_link">
  <link name="base"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.11"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="fore">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.07"/>
    </inertial>
  </link>
</robot>
)";

RobotModel Iiwa() { return RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf"); }

VectorXd Uniform(const VectorXd& lower, const VectorXd& upper, std::mt19937& rng) {
  VectorXd x(lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = std::uniform_real_distribution<double>(lower(i), upper(i))(rng);
  return x;
}

VectorXd RandomPositions(const RobotModel& model, std::mt19937& rng) {
  return Uniform(model.lower_limits(), model.upper_limits(), rng);
}

VectorXd RandomVelocities(const RobotModel& model, std::mt19937& rng) {
  return Uniform(-model.velocity_limits(), model.velocity_limits(), rng);
}

VectorXd RandomAccelerations(int n, double max_abs, std::mt19937& rng) {
  return Uniform(VectorXd::Constant(n, -max_abs), VectorXd::Constant(n, max_abs), rng);
}

Isometry3d RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> offset(-2.0, 2.0);
  return MakePose(Vector3d(offset(rng), offset(rng), offset(rng)), Vector3d(angle(rng), angle(rng) / 2, angle(rng)));
}

std::string Sci(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Fourth-order central difference of f at 0.
double Derivative(const std::function<double(double)>& f, double h) {
  return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

TEST(InverseDynamicsTest, PendulumMatchesHandDerivation) {
  const RobotModel model = RobotModel::FromUrdfString(kPendulumUrdf, "pendulum.urdf");
  InverseDynamics dynamics(model);
  const Vector3d gravity_W(0, 0, -kG);
  const double I_joint = kPendulumIyy + kPendulumMass * kPendulumLength * kPendulumLength;
  for (const double theta : {0.0, 0.3, -1.2, 2.5}) {
    for (const double theta_dd : {0.0, 1.7, -4.0}) {
      for (const double theta_d : {0.0, 3.0}) {  // centripetal load is along the rod: no torque
        const double expected = kPendulumMass * kG * kPendulumLength * std::sin(theta) + I_joint * theta_dd;
        const VectorXd& tau = dynamics.Compute(VectorXd::Constant(1, theta), VectorXd::Constant(1, theta_d),
                                               VectorXd::Constant(1, theta_dd), gravity_W);
        EXPECT_NEAR(tau(0), expected, 1e-12) << theta << " " << theta_d << " " << theta_dd;
      }
    }
  }
  // Tilting the base by φ about the joint axis adds φ to the angle from the vertical.
  const double phi = 0.45;
  const Isometry3d X_WB = MakePose(Vector3d(1, 2, 3), Vector3d(0, phi, 0));
  const double theta = 0.2;
  const VectorXd& tau =
      dynamics.Compute(VectorXd::Constant(1, theta), VectorXd::Zero(1), VectorXd::Zero(1), gravity_W, X_WB);
  EXPECT_NEAR(tau(0), kPendulumMass * kG * kPendulumLength * std::sin(theta + phi), 1e-12);
  EXPECT_NEAR(dynamics.MassMatrix(VectorXd::Constant(1, 1.0))(0, 0), I_joint, 1e-14);
}

TEST(InverseDynamicsTest, PrismaticLiftCarriesWeightPlusInertia) {
  const RobotModel model = RobotModel::FromUrdfString(kLiftUrdf, "lift.urdf");
  InverseDynamics dynamics(model);
  const Vector3d gravity_W(0, 0, -kG);
  for (const double a : {0.0, 2.0, -9.81, 5.5}) {
    const VectorXd& tau = dynamics.Compute(VectorXd::Constant(1, 0.4), VectorXd::Constant(1, 0.8),
                                           VectorXd::Constant(1, a), gravity_W);
    EXPECT_NEAR(tau(0), kLiftMass * (kG + a), 1e-12) << a;
  }
  // Axis tilted by α from the vertical: only g cos α acts along it.
  const double alpha = 0.6;
  const Isometry3d X_WB = MakePose(Vector3d::Zero(), Vector3d(alpha, 0, 0));
  const VectorXd& tau = dynamics.Compute(VectorXd::Zero(1), VectorXd::Zero(1), VectorXd::Constant(1, 1.5), gravity_W, X_WB);
  EXPECT_NEAR(tau(0), kLiftMass * (kG * std::cos(alpha) + 1.5), 1e-12);
  EXPECT_NEAR(dynamics.GravityTorques(VectorXd::Zero(1), gravity_W)(0), kLiftMass * kG, 1e-12);
  EXPECT_NEAR(dynamics.MassMatrix(VectorXd::Zero(1))(0, 0), kLiftMass, 1e-14);
}

TEST(InverseDynamicsTest, TwoLinkArmMatchesTextbookEquations) {
  const RobotModel model = RobotModel::FromUrdfString(kTwoLinkUrdf, "two_link.urdf");
  InverseDynamics dynamics(model);
  const Vector3d gravity_W(0, -kG, 0);  // in the plane of motion, along −y
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 50; ++trial) {
    const VectorXd q = Eigen::Vector2d(u(rng), u(rng));
    const VectorXd qd = Eigen::Vector2d(u(rng), u(rng));
    const VectorXd qdd = Eigen::Vector2d(u(rng), u(rng));
    const double c2 = std::cos(q(1));
    Eigen::Matrix2d M;
    M(0, 0) = kM1 * kLc1 * kLc1 + kM2 * (kL1 * kL1 + kLc2 * kLc2 + 2 * kL1 * kLc2 * c2) + kI1 + kI2;
    M(0, 1) = M(1, 0) = kM2 * (kLc2 * kLc2 + kL1 * kLc2 * c2) + kI2;
    M(1, 1) = kM2 * kLc2 * kLc2 + kI2;
    const double h = -kM2 * kL1 * kLc2 * std::sin(q(1));
    const Eigen::Vector2d coriolis(h * qd(1) * qd(1) + 2 * h * qd(0) * qd(1), -h * qd(0) * qd(0));
    const Eigen::Vector2d gravity((kM1 * kLc1 + kM2 * kL1) * kG * std::cos(q(0)) + kM2 * kLc2 * kG * std::cos(q(0) + q(1)),
                                  kM2 * kLc2 * kG * std::cos(q(0) + q(1)));
    const VectorXd expected = M * qdd + coriolis + gravity;
    EXPECT_LT((dynamics.Compute(q, qd, qdd, gravity_W) - expected).cwiseAbs().maxCoeff(), 1e-12) << trial;
    EXPECT_LT((dynamics.MassMatrix(q) - M).cwiseAbs().maxCoeff(), 1e-14) << trial;
    EXPECT_LT((dynamics.GravityTorques(q, gravity_W) - gravity).cwiseAbs().maxCoeff(), 1e-12) << trial;
  }
}

TEST(InverseDynamicsTest, FixedLinksMergeIntoTheirBody) {
  const RobotModel model = Iiwa();
  const InverseDynamics dynamics(model);
  // Link 7's body carries the flange (1.2 kg), the massless iiwa_link_ee and the gripper body (0.99 kg).
  const int q7 = model.joints()[model.GetJointIndex("iiwa_joint_7")].q_index;
  EXPECT_NEAR(dynamics.body_inertia(q7).mass_kg, 1.2 + 0.99, 1e-15);
  const int left = model.joints()[model.GetJointIndex("wsg_finger_left_joint")].q_index;
  EXPECT_NEAR(dynamics.body_inertia(left).mass_kg, 0.05, 1e-15);
}

TEST(InverseDynamicsTest, IiwaMassMatrixIsSymmetricPositiveDefiniteAndMatchesRnea) {
  const RobotModel model = Iiwa();
  InverseDynamics dynamics(model);
  const int n = model.num_positions();
  std::mt19937 rng(11);
  double min_eigenvalue = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd q = RandomPositions(model, rng);
    const MatrixXd M = dynamics.MassMatrix(q);
    ASSERT_EQ(M.rows(), n);
    ASSERT_EQ(M.cols(), n);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(Eigen::LLT<MatrixXd>(M).info(), Eigen::Success) << trial;
    min_eigenvalue = std::min(min_eigenvalue, Eigen::SelfAdjointEigenSolver<MatrixXd>(M).eigenvalues().minCoeff());
    // Column i of M is τ(q, 0, e_i) without gravity: CRBA against RNEA.
    for (int i = 0; i < n; ++i) {
      const VectorXd& tau = dynamics.Compute(q, VectorXd::Zero(n), VectorXd::Unit(n, i), Vector3d::Zero());
      EXPECT_LT((tau - M.col(i)).cwiseAbs().maxCoeff(), 1e-13) << trial << " column " << i;
    }
  }
  EXPECT_GT(min_eigenvalue, 0.0);
  // The fingers' diagonal is their own mass: nothing outboard of a prismatic finger.
  const int left = model.joints()[model.GetJointIndex("wsg_finger_left_joint")].q_index;
  EXPECT_NEAR(dynamics.MassMatrix(model.nominal_positions())(left, left), 0.05, 1e-15);
}

// Power balance: q̇ᵀ(τ − g(q)) = q̇ᵀ M q̈ + ½ q̇ᵀ Ṁ q̇ = d/dt [½ q̇ᵀ M(q) q̇] along
// q(t) = q + q̇ t + ½ q̈ t². The kinetic energy comes from the CRBA mass matrix, τ from RNEA.
TEST(InverseDynamicsTest, IiwaPowerEqualsRateOfKineticEnergy) {
  const RobotModel model = Iiwa();
  InverseDynamics dynamics(model);
  const Vector3d gravity_W(0, 0, -kG);
  std::mt19937 rng(12);
  double max_relative = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const VectorXd q = RandomPositions(model, rng);
    const VectorXd qd = RandomVelocities(model, rng);
    const VectorXd qdd = RandomAccelerations(model.num_positions(), 10.0, rng);
    const Isometry3d X_WB = RandomPose(rng);
    const VectorXd tau = dynamics.Compute(q, qd, qdd, gravity_W, X_WB);
    const double power = qd.dot(tau - dynamics.GravityTorques(q, gravity_W, X_WB));
    const auto kinetic_energy = [&](double t) {
      const VectorXd q_t = q + qd * t + 0.5 * qdd * t * t;
      const VectorXd qd_t = qd + qdd * t;
      return 0.5 * qd_t.dot(dynamics.MassMatrix(q_t) * qd_t);
    };
    const double dKE_dt = Derivative(kinetic_energy, 1e-3);
    // Scale: the two terms of the power, which may cancel.
    const double scale = std::abs(qd.dot(dynamics.MassMatrix(q) * qdd)) + std::abs(power) + 1e-3;
    const double relative = std::abs(power - dKE_dt) / scale;
    max_relative = std::max(max_relative, relative);
    EXPECT_LT(relative, 1e-6) << trial << ": power " << power << " W, dKE/dt " << dKE_dt << " W";
  }
  RecordProperty("max_relative_power_error", Sci(max_relative));
  EXPECT_LT(max_relative, 1e-6);
}

// The power balance cannot see forces that do no work (the skew part of C, e.g. gyroscopic
// terms), so also check every component through Lagrange's equations built from the CRBA mass
// matrix alone: τ − g = d/dt (M q̇) − ½ q̇ᵀ (∂M/∂q_i) q̇.
TEST(InverseDynamicsTest, IiwaSatisfiesLagrangeEquations) {
  const RobotModel model = Iiwa();
  InverseDynamics dynamics(model);
  const int n = model.num_positions();
  const Vector3d gravity_W(0, 0, -kG);
  std::mt19937 rng(14);
  double max_relative = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const VectorXd q = RandomPositions(model, rng);
    const VectorXd qd = RandomVelocities(model, rng);
    const VectorXd qdd = RandomAccelerations(n, 10.0, rng);
    // Compute's result is a reference into the solver, which GravityTorques overwrites: copy it
    // first (in one expression the order is unspecified; clang evaluated Compute first and the
    // test compared g - g with the true torques).
    const VectorXd tau_total = dynamics.Compute(q, qd, qdd, gravity_W);
    const VectorXd tau = tau_total - dynamics.GravityTorques(q, gravity_W);
    const double scale = tau.cwiseAbs().maxCoeff() + 1e-3;
    for (int i = 0; i < n; ++i) {
      const double d_momentum_dt = Derivative(
          [&](double t) {
            const VectorXd qd_t = qd + qdd * t;
            return (dynamics.MassMatrix(q + qd * t + 0.5 * qdd * t * t) * qd_t)(i);
          },
          1e-3);
      const double dKE_dqi = Derivative(
          [&](double dq) { return 0.5 * qd.dot(dynamics.MassMatrix(q + dq * VectorXd::Unit(n, i)) * qd); }, 1e-3);
      const double relative = std::abs(tau(i) - (d_momentum_dt - dKE_dqi)) / scale;
      max_relative = std::max(max_relative, relative);
      EXPECT_LT(relative, 1e-6) << trial << " joint " << i;
    }
  }
  RecordProperty("max_relative_lagrange_error", Sci(max_relative));
}

// g(q) = ∂U/∂q with U(q) = −Σ m_i g·p_Cm,i: the holding torque is the gradient of the potential
// (the generalized gravity force is −∂U/∂q). Positions through forward kinematics.
TEST(InverseDynamicsTest, IiwaGravityTorquesAreGradientOfPotential) {
  const RobotModel model = Iiwa();
  InverseDynamics dynamics(model);
  const Vector3d gravity_W(0.3, -0.2, -kG);
  std::mt19937 rng(13);
  double max_error = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd q = RandomPositions(model, rng);
    const Isometry3d X_WB = trial == 0 ? Isometry3d::Identity() : RandomPose(rng);
    const auto potential = [&](const VectorXd& q_eval) {
      const std::vector<Isometry3d> X_WL = ComputeLinkPoses(model, q_eval, X_WB);
      double U_J = 0.0;
      for (std::size_t l = 0; l < model.links().size(); ++l) {
        const auto& inertial = model.links()[l].inertial;
        if (inertial) U_J -= inertial->mass_kg * gravity_W.dot(X_WL[l] * inertial->X_LCm.translation());
      }
      return U_J;
    };
    const VectorXd g = dynamics.GravityTorques(q, gravity_W, X_WB);
    for (int i = 0; i < q.size(); ++i) {
      const double dU_dqi = Derivative([&](double dq) { return potential(q + dq * VectorXd::Unit(q.size(), i)); }, 1e-3);
      max_error = std::max(max_error, std::abs(g(i) - dU_dqi));
      EXPECT_NEAR(g(i), dU_dqi, 1e-7) << trial << " joint " << i;
    }
  }
  RecordProperty("max_gravity_error_Nm", Sci(max_error));
}

TEST(InverseDynamicsTest, RejectsBadInput) {
  const RobotModel model = Iiwa();
  InverseDynamics dynamics(model);
  const VectorXd ok = VectorXd::Zero(9);
  const Vector3d g(0, 0, -kG);
  EXPECT_THROW(dynamics.Compute(VectorXd::Zero(7), ok, ok, g), InputError);
  EXPECT_THROW(dynamics.Compute(ok, VectorXd::Zero(10), ok, g), InputError);
  EXPECT_THROW(dynamics.Compute(ok, ok, VectorXd::Zero(0), g), InputError);
  VectorXd bad = ok;
  bad(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(dynamics.Compute(bad, ok, ok, g), InputError);
  EXPECT_THROW(dynamics.Compute(ok, bad, ok, g), InputError);
  bad(3) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(dynamics.Compute(ok, ok, bad, g), InputError);
  EXPECT_THROW(dynamics.Compute(ok, ok, ok, Vector3d(0, std::nan(""), 0)), InputError);
  Isometry3d X_WB = Isometry3d::Identity();
  X_WB.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(dynamics.Compute(ok, ok, ok, g, X_WB), InputError);
  EXPECT_THROW(dynamics.MassMatrix(VectorXd::Zero(8)), InputError);
  EXPECT_THROW(dynamics.GravityTorques(bad, g), InputError);
  try {
    dynamics.Compute(ok, VectorXd::Zero(3), ok, g);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "expected 9 joint velocities, got 3");
  }
}

}  // namespace
}  // namespace ringtoss
