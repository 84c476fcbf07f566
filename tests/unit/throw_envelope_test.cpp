// The throwing envelope (core/planning/throw_envelope.h): the directional speed limit against brute
// force over the box's vertices, the ballistic range against its closed forms, the bound of a
// one-joint arm against its hand-derived value, and the planners' throws on the default scene
// inside the bound.

#include "core/planning/throw_envelope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/flight/flight.h"
#include "core/kinematics/kinematics.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

TEST(DirectionalSpeedLimitTest, EqualsTheBestVertexOfTheBox) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3Xd J(3, 7);
    Eigen::VectorXd w(7);
    for (int i = 0; i < 7; ++i) {
      J.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
      w(i) = 1.0 + u(rng) * 0.9;
    }
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    // A linear objective over a box is largest at a vertex: all 2^7 of them.
    double best = -1e300;
    for (int mask = 0; mask < 128; ++mask) {
      Eigen::VectorXd qd(7);
      for (int i = 0; i < 7; ++i) qd(i) = (mask >> i & 1) ? w(i) : -w(i);
      best = std::max(best, d.dot(J * qd));
    }
    EXPECT_NEAR(DirectionalSpeedLimit(J, w, d), best, 1e-12);
  }
}

TEST(BallisticRangeTest, MatchesTheClosedForms) {
  // Same height: v² sin 2θ / g.
  EXPECT_NEAR(*BallisticRange(3.0, 0.4, 0.0, kG), 9.0 * std::sin(0.8) / kG, 1e-12);
  // Level from h: v √(2h/g).
  EXPECT_NEAR(*BallisticRange(2.0, 0.0, 0.5, kG), 2.0 * std::sqrt(1.0 / kG), 1e-12);
  // From h at θ: v cosθ (v sinθ + √(v² sin²θ + 2 g h)) / g.
  const double v = 2.5, th = 0.7, h = 0.3;
  EXPECT_NEAR(*BallisticRange(v, th, h, kG),
              v * std::cos(th) * (v * std::sin(th) + std::sqrt(v * v * std::sin(th) * std::sin(th) + 2 * kG * h)) / kG,
              1e-12);
  // 1 m up needs v_z >= √(2 g): 4.43 m/s.
  EXPECT_FALSE(BallisticRange(4.4, kPi / 2, -1.0, kG).has_value());
  EXPECT_TRUE(BallisticRange(4.5, kPi / 2, -1.0, kG).has_value());
  EXPECT_FALSE(BallisticRange(3.0, -0.2, -0.1, kG).has_value());  // going down, the goal above
}

// One revolute joint about the vertical through the base, a point r from its axis at the target's
// height, speed limit w.
constexpr const char* kTurnUrdf = R"(<robot name="turn">
  <link name="base"/>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.8" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" velocity="6" effort="1"/>
  </joint>
  <link name="arm"/>
</robot>
)";

TEST(ThrowEnvelopeTest, OneJointMatchesTheHandDerivedBound) {
  const RobotModel robot = RobotModel::FromUrdfString(kTurnUrdf, "turn.urdf");
  const double r = 0.5, w = 6.0;
  EnvelopeProblem problem;
  problem.arm_q_indices = {0};
  problem.link = robot.GetLinkIndex("arm");
  problem.p_LPoint = Eigen::Vector3d(r, 0, 0);
  problem.target_height_m = 0.8;
  // By hand. J = r w along the tangent t, so s(d) = r w cosθ |cos δ| (δ: d's azimuth from t), and
  // at the same height the range is s² sin 2θ / g = R(θ) cos²δ, R(θ) = r²w²/g cos²θ sin 2θ, largest
  // at tan θ = 1/√3: R* = (3√3/8) r²w²/g. With β the point's azimuth from the one asked and ψ d's
  // from the point's radius (δ = ψ - 90°), the landing projects to r cos β + R* sin²ψ cos(β + ψ);
  // over β that is √(r² + A² + 2 r A cos ψ), A = R* sin²ψ, whose maximum over c = cos ψ is at the
  // root of 2R* c³ - 3 r c² - 2R* c + r = 0 in (0, 1).
  const double R = 3.0 * std::sqrt(3.0) / 8.0 * r * r * w * w / kG;
  auto cubic = [&](double c) { return 2 * R * c * c * c - 3 * r * c * c - 2 * R * c + r; };
  double lo = 0.0, hi = 1.0;  // cubic(0) = r > 0, cubic(1) = -2r < 0
  for (int i = 0; i < 200; ++i) (cubic(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double c = 0.5 * (lo + hi), A = R * (1 - c * c);
  const double expected = std::sqrt(r * r + A * A + 2 * r * A * c);
  ThrowEnvelopeOptions options;
  options.samples = 200;
  const ThrowEnvelope envelope = ComputeThrowEnvelope(robot, problem, {0.0, 1.0, -2.5}, options);
  for (const EnvelopeBound& b : envelope.bounds) {
    EXPECT_NEAR(b.bound_m, expected, 1e-9) << b.azimuth_rad;
    EXPECT_LE(b.sampled_m, b.bound_m);
    EXPECT_NEAR(b.release_elevation_rad, kPi / 6, 1e-4);
    EXPECT_NEAR(b.release_distance_m, r, 1e-12);
  }
  // Any real throw (horizontal, r w along the tangent) at the same height lands on the circle r.
  EXPECT_GT(expected, r);
}

TEST(ThrowEnvelopeTest, RefusesBadInput) {
  const RobotModel robot = RobotModel::FromUrdfString(kTurnUrdf, "turn.urdf");
  EnvelopeProblem problem;
  problem.arm_q_indices = {0};
  problem.link = robot.GetLinkIndex("arm");
  ThrowEnvelopeOptions options;
  options.samples = 0;
  EXPECT_THROW(ComputeThrowEnvelope(robot, problem, {0.0}, options), InputError);
  EXPECT_THROW(ComputeThrowEnvelope(robot, problem, {std::nan("")}), InputError);
  problem.gravity_W = Eigen::Vector3d::Zero();
  EXPECT_THROW(ComputeThrowEnvelope(robot, problem, {0.0}), InputError);
}

TEST(ThrowEnvelopeTest, SameSeedSameBoundAndTheGoalCheckAgrees) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const EnvelopeProblem problem = SceneEnvelopeProblem(loaded.scene, loaded.robot);
  ThrowEnvelopeOptions options;
  options.samples = 300;
  const ThrowEnvelope a = ComputeThrowEnvelope(loaded.robot, problem, {kPi / 2}, options);
  const ThrowEnvelope b = ComputeThrowEnvelope(loaded.robot, problem, {kPi / 2}, options);
  EXPECT_EQ(a.bounds[0].bound_m, b.bounds[0].bound_m);
  const double bound = a.bounds[0].bound_m;
  EXPECT_GT(bound, 1.0);
  // The attaining configuration gives that speed and height.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(loaded.robot.num_positions());
  for (std::size_t i = 0; i < problem.arm_q_indices.size(); ++i) q(problem.arm_q_indices[i]) = a.bounds[0].q_arm(i);
  const Eigen::Vector3d p = ComputeLinkPose(loaded.robot, q, problem.link, problem.X_WBase) * problem.p_LPoint;
  EXPECT_NEAR(p.z(), a.bounds[0].release_height_m, 1e-12);
  const Eigen::Vector3d base = problem.X_WBase.translation();
  const EnvelopeCheck inside = CheckThrowEnvelope(loaded.robot, problem, base + Eigen::Vector3d(0, bound, 0), options);
  EXPECT_FALSE(inside.beyond);
  const EnvelopeCheck beyond =
      CheckThrowEnvelope(loaded.robot, problem, base + Eigen::Vector3d(0, 1.2 * bound, 0), options);
  EXPECT_TRUE(beyond.beyond);
  EXPECT_EQ(beyond.bound_m, bound);
  EXPECT_NEAR(beyond.azimuth_rad, kPi / 2, 1e-12);
}

// The circular planner's throw on the default scene is one the envelope counts: at the release
// configuration the LP's speed along the planned release velocity is at least its speed (the plan
// keeps the speed limits), and the predicted crossing lies inside the bound at its azimuth.
TEST(ThrowEnvelopeTest, ThePlannedThrowIsInsideTheBound) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const Scene& scene = loaded.scene;
  const RobotModel& robot = loaded.robot;
  const TossPlan plan = PlanToss(scene, robot, InitialPositions(scene, robot), TossPlanOptions{});
  const EnvelopeProblem problem = SceneEnvelopeProblem(scene, robot);
  const ThrowPlan& t = plan.throw_plan;
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      ComputeGeometricJacobian(robot, t.q_release, problem.link, problem.p_LPoint, problem.X_WBase);
  Eigen::Matrix3Xd J_v(3, problem.arm_q_indices.size());
  Eigen::VectorXd w(problem.arm_q_indices.size()), qd(problem.arm_q_indices.size());
  for (std::size_t i = 0; i < problem.arm_q_indices.size(); ++i) {
    const int qi = problem.arm_q_indices[i];
    J_v.col(i) = J.block<3, 1>(0, qi);
    w(i) = robot.joints()[robot.movable_joints()[qi]].limits.velocity;
    qd(i) = t.qd_release(qi);
  }
  // The held point's velocity from the plan's joint rates is the plan's release velocity.
  EXPECT_LT((J_v * qd - t.v_release_W).norm(), 1e-6);
  const double speed = t.v_release_W.norm();
  EXPECT_GE(DirectionalSpeedLimit(J_v, w, t.v_release_W / speed), speed);
  ASSERT_TRUE(plan.predicted.crossing.has_value());
  const Eigen::Vector3d landing = plan.predicted.crossing->p_W;
  const Eigen::Vector2d rel = landing.head<2>() - problem.X_WBase.translation().head<2>();
  ThrowEnvelopeOptions options;
  options.samples = 500;
  const ThrowEnvelope envelope =
      ComputeThrowEnvelope(robot, problem, {std::atan2(rel.y(), rel.x())}, options);
  EXPECT_LT(rel.norm(), envelope.bounds[0].bound_m);
}

}  // namespace
}  // namespace ringtoss
