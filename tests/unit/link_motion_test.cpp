// ComputeLinkMotion against independent truths: the geometric Jacobian for the velocities and
// finite differences of forward kinematics along q(t) = q0 + q̇ t + q̈ t²/2 for the accelerations,
// on the arm's last link and on a (prismatic) finger.

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/link_motion.h"
#include "core/scene/scene_loader.h"

namespace ringtoss {
namespace {

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(LinkMotionTest, MatchesJacobianAndFiniteDifferences) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const RobotModel& robot = loaded.robot;
  const Eigen::Isometry3d X_WB = Eigen::Translation3d(0.1, -0.2, 0.3) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  const int n = robot.num_positions();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::vector<std::string> link_names = {"iiwa_link_7", "wsg_finger_left", "wsg_body"};
  const Eigen::Vector3d p_LF(0.03, -0.02, 0.1);  // an offset point, so that every term counts
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int k = 0; k < n; ++k) {
      q(k) = uniform(rng);
      qd(k) = 1.5 * uniform(rng);
      qdd(k) = 3.0 * uniform(rng);
    }
    q.tail(2) = Eigen::Vector2d(0.02, 0.03);  // fingers inside their travel
    for (const std::string& name : link_names) {
      const int link = robot.GetLinkIndex(name);
      const LinkMotion m = ComputeLinkMotion(robot, q, qd, qdd, link, X_WB);
      EXPECT_TRUE(m.X_WL.isApprox(ComputeLinkPose(robot, q, link, X_WB), 1e-12));
      const auto J = ComputeGeometricJacobian(robot, q, link, Eigen::Vector3d::Zero(), X_WB);
      const Eigen::Matrix<double, 6, 1> twist = J * qd;
      EXPECT_LT((m.v_W - twist.head<3>()).norm(), 1e-10) << name;
      EXPECT_LT((m.w_W - twist.tail<3>()).norm(), 1e-10) << name;
      // Finite differences along the joint path.
      const double h = 1e-4;
      auto q_at = [&](double t) { return Eigen::VectorXd(q + qd * t + 0.5 * qdd * t * t); };
      auto pose = [&](double t) { return ComputeLinkPose(robot, q_at(t), link, X_WB); };
      const Eigen::Vector3d p_m = pose(-h) * p_LF, p_0 = pose(0) * p_LF, p_p = pose(h) * p_LF;
      const Eigen::Vector3d a_fd = (p_p - 2.0 * p_0 + p_m) / (h * h);
      const Eigen::Vector3d a = m.PointAcceleration_W(p_LF);
      EXPECT_LT((a - a_fd).norm(), 1e-5 * (1.0 + a.norm())) << name << ": " << a.transpose() << " vs " << a_fd.transpose();
      const Eigen::Vector3d w_fd = RotationVector(pose(h).linear() * pose(-h).linear().transpose()) / (2.0 * h);
      EXPECT_LT((m.w_W - w_fd).norm(), 1e-6 * (1.0 + m.w_W.norm())) << name;
      // α: the analytic angular velocity differentiated along the path.
      auto w_at = [&](double t) {
        return ComputeLinkMotion(robot, q_at(t), Eigen::VectorXd(qd + qdd * t), qdd, link, X_WB).w_W;
      };
      const Eigen::Vector3d alpha_fd = (w_at(h) - w_at(-h)) / (2.0 * h);
      EXPECT_LT((m.alpha_W - alpha_fd).norm(), 1e-6 * (1.0 + m.alpha_W.norm())) << name;
    }
  }
}

TEST(LinkMotionTest, RejectsBadInput) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const int n = loaded.robot.num_positions();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  EXPECT_THROW(ComputeLinkMotion(loaded.robot, z, Eigen::VectorXd::Zero(n - 1), z, 1), InputError);
  Eigen::VectorXd bad = z;
  bad(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ComputeLinkMotion(loaded.robot, z, z, bad, 1), InputError);
  EXPECT_THROW(ComputeLinkMotion(loaded.robot, z, z, z, 1000), InputError);
}

}  // namespace
}  // namespace ringtoss
