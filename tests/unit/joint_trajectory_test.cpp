// Joint trajectories against independent truths: each interpolation reproduces a polynomial it
// must reproduce exactly (quintic from its boundary values, cubic from positions and velocities, a
// zero-end-velocity cubic from positions alone); velocity and acceleration agree with central
// differences of position and velocity; continuity at knots; holds before and after; limit
// checks find constructed violations at their analytic times.

#include "tests/unit/trajectory_test_helpers.h"
#include "core/trajectory/joint_trajectory.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/model/robot_model.h"
#include "core/scene/scene_loader.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;
using Eigen::VectorXd;

const fs::path kSourceDir = RINGTOSS_SOURCE_DIR;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The default robot with the scene's acceleration limits (joint 1: 1.4835 rad/s, 8.57 rad/s²).
const RobotModel& Robot() {
  static const LoadedScene loaded = LoadSceneFile(kSourceDir / "scenes" / "ring_toss.yaml");
  return loaded.robot;
}

using test::Knot;
using test::Vec;

// A polynomial c0 + c1 t + ... and its first two derivatives.
struct Poly {
  std::vector<double> c;
  double Eval(double t, int derivative = 0) const {
    double sum = 0.0;
    for (std::size_t k = static_cast<std::size_t>(derivative); k < c.size(); ++k) {
      double factor = 1.0;
      for (int d = 0; d < derivative; ++d) factor *= static_cast<double>(k - static_cast<std::size_t>(d));
      sum += c[k] * factor * std::pow(t, static_cast<double>(k) - derivative);
    }
    return sum;
  }
};

const std::vector<std::string> kTwoJoints = {"iiwa_joint_1", "iiwa_joint_2"};

// Knots of two joints following p1, p2 at `times`, carrying derivatives up to `order` (0, 1 or 2).
std::vector<TrajectoryKnot> PolyKnots(const Poly& p1, const Poly& p2, const std::vector<double>& times, int order) {
  std::vector<TrajectoryKnot> knots;
  for (double t : times) {
    knots.push_back(Knot(t, Vec({p1.Eval(t), p2.Eval(t)}),
                         order >= 1 ? Vec({p1.Eval(t, 1), p2.Eval(t, 1)}) : VectorXd(),
                         order >= 2 ? Vec({p1.Eval(t, 2), p2.Eval(t, 2)}) : VectorXd()));
  }
  return knots;
}

void ExpectFollowsPolys(const JointTrajectory& trajectory, const Poly& p1, const Poly& p2, double t0, double t1) {
  for (int i = 0; i <= 200; ++i) {
    const double t = t0 + (t1 - t0) * i / 200.0;
    const JointSample s = trajectory.Sample(t);
    SCOPED_TRACE("t = " + std::to_string(t));
    EXPECT_NEAR(s.q(0), p1.Eval(t), 1e-12);
    EXPECT_NEAR(s.q(1), p2.Eval(t), 1e-12);
    EXPECT_NEAR(s.qd(0), p1.Eval(t, 1), 1e-11);
    EXPECT_NEAR(s.qd(1), p2.Eval(t, 1), 1e-11);
    EXPECT_NEAR(s.qdd(0), p1.Eval(t, 2), 1e-10);
    EXPECT_NEAR(s.qdd(1), p2.Eval(t, 2), 1e-10);
  }
}

// --- Exact reproduction ------------------------------------------------------------------------

TEST(JointTrajectoryTest, QuinticKnotsReproduceAQuinticPolynomial) {
  const Poly p1{{0.1, 0.2, -0.3, 0.15, -0.05, 0.01}};
  const Poly p2{{-0.4, 0.5, 0.1, -0.2, 0.03, -0.004}};
  const JointTrajectory trajectory(Robot(), kTwoJoints, PolyKnots(p1, p2, {0.5, 1.25, 2.0}, 2));
  EXPECT_EQ(trajectory.interpolation(), TrajectoryInterpolation::kQuinticHermite);
  ExpectFollowsPolys(trajectory, p1, p2, 0.5, 2.0);
}

TEST(JointTrajectoryTest, CubicHermiteKnotsReproduceACubicPolynomial) {
  const Poly p1{{0.3, -0.2, 0.5, -0.25}};
  const Poly p2{{-1.0, 0.0, 0.7, 0.1}};
  const JointTrajectory trajectory(Robot(), kTwoJoints, PolyKnots(p1, p2, {0.0, 0.7, 1.5, 2.0}, 1));
  EXPECT_EQ(trajectory.interpolation(), TrajectoryInterpolation::kCubicHermite);
  ExpectFollowsPolys(trajectory, p1, p2, 0.0, 2.0);
}

TEST(JointTrajectoryTest, PositionOnlyKnotsReproduceACubicWithZeroEndVelocities) {
  // q = a + X (3 s² − 2 s³), s = (t − 1) / 2 on [1, 3]: C², zero velocity at both ends, so it is the
  // clamped spline through any of its points.
  auto cubic = [](double a, double x) {
    const double T = 2.0, t0 = 1.0;
    return Poly{{a + x * (3 * t0 * t0 / (T * T) + 2 * t0 * t0 * t0 / (T * T * T)),
                 x * (-6 * t0 / (T * T) - 6 * t0 * t0 / (T * T * T)), x * (3 / (T * T) + 6 * t0 / (T * T * T)),
                 x * (-2 / (T * T * T))}};
  };
  const Poly p1 = cubic(0.2, 0.8), p2 = cubic(-0.5, -0.3);
  ASSERT_NEAR(p1.Eval(1.0), 0.2, 1e-15);
  ASSERT_NEAR(p1.Eval(3.0), 1.0, 1e-14);
  ASSERT_NEAR(p1.Eval(1.0, 1), 0.0, 1e-14);
  ASSERT_NEAR(p1.Eval(3.0, 1), 0.0, 1e-14);
  const JointTrajectory trajectory(Robot(), kTwoJoints, PolyKnots(p1, p2, {1.0, 1.3, 1.45, 2.4, 3.0}, 0));
  EXPECT_EQ(trajectory.interpolation(), TrajectoryInterpolation::kClampedCubicSpline);
  ExpectFollowsPolys(trajectory, p1, p2, 1.0, 3.0);
}

TEST(JointTrajectoryTest, ThreeUniformKnotsGiveTheTextbookSplineVelocity) {
  // Uniform h: v0 = v2 = 0 and 4 h v1 = 3 h (d0 + d1), so v1 = 3 (d0 + d1) / 4.
  const JointTrajectory trajectory(Robot(), {"iiwa_joint_3"},
                                   {Knot(0.0, Vec({0.0})), Knot(0.5, Vec({0.2})), Knot(1.0, Vec({1.0}))});
  const double d0 = 0.2 / 0.5, d1 = 0.8 / 0.5;
  EXPECT_NEAR(trajectory.Sample(0.5).qd(0), 0.75 * (d0 + d1), 1e-12);
  EXPECT_NEAR(trajectory.Sample(0.0).qd(0), 0.0, 1e-15);
  EXPECT_NEAR(trajectory.Sample(1.0).qd(0), 0.0, 1e-12);
}

// --- Derivatives, continuity ------------------------------------------------------------------

// Generic (not polynomial) knots of two joints with all derivatives.
std::vector<TrajectoryKnot> GenericKnots(int order) {
  const std::vector<double> times = {0.2, 0.5, 1.1, 1.3, 2.0};
  std::vector<TrajectoryKnot> knots;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    VectorXd q = Vec({0.4 * std::sin(3.0 * t), -0.2 + 0.3 * std::cos(2.0 * t) * t});
    VectorXd qd = Vec({0.5 * std::cos(5.0 * t), 0.2 - 0.4 * t});
    VectorXd qdd = Vec({-1.5 * std::sin(t), 0.7 * t - 0.3});
    if (k == 0 || k + 1 == times.size()) qd.setZero();  // smooth ends
    knots.push_back(Knot(t, q, order >= 1 ? qd : VectorXd(), order >= 2 ? qdd : VectorXd()));
  }
  return knots;
}

class InterpolationTest : public ::testing::TestWithParam<int> {};

TEST_P(InterpolationTest, DerivativesMatchCentralDifferences) {
  const JointTrajectory trajectory(Robot(), kTwoJoints, GenericKnots(GetParam()));
  // Central differences with h = 1e-6: truncation h²/6 |q'''| (velocity) and h²/6 |q''''|
  // (acceleration; up to ~1e5 rad/s⁴ on the quintic's 0.2 s segments) stay below 2e-8, rounding
  // eps |q| / h near 2e-10. Tolerances 1e-8 and 1e-7 (measured worst cases: 4e-10 and 1.3e-8).
  // Points keep 1e-3 from knots, where q'' (cubic Hermite) or q''' may jump.
  const double h = 1e-6;
  int checked = 0;
  for (double t = 0.0; t <= 2.3; t += 0.0137) {
    bool near_knot = false;
    for (const TrajectoryKnot& knot : trajectory.knots()) near_knot |= std::abs(t - knot.t_s) < 1e-3;
    if (near_knot) continue;
    const JointSample s = trajectory.Sample(t), plus = trajectory.Sample(t + h), minus = trajectory.Sample(t - h);
    for (int j = 0; j < 2; ++j) {
      SCOPED_TRACE("t = " + std::to_string(t) + ", joint " + std::to_string(j));
      EXPECT_NEAR(s.qd(j), (plus.q(j) - minus.q(j)) / (2 * h), 1e-8);
      EXPECT_NEAR(s.qdd(j), (plus.qd(j) - minus.qd(j)) / (2 * h), 1e-7);
    }
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST_P(InterpolationTest, ContinuousAtKnotsAndReproducesKnotValues) {
  const std::vector<TrajectoryKnot> knots = GenericKnots(GetParam());
  const JointTrajectory trajectory(Robot(), kTwoJoints, knots);
  const bool c2 = trajectory.interpolation() != TrajectoryInterpolation::kCubicHermite;
  const double eps = 1e-9;  // left and right limits differ by O(eps) for continuous quantities
  for (std::size_t k = 0; k < knots.size(); ++k) {
    SCOPED_TRACE("knot " + std::to_string(k));
    const JointSample at = trajectory.Sample(knots[k].t_s);
    EXPECT_LT((at.q - knots[k].q).norm(), 1e-12);
    if (GetParam() >= 1) {
      EXPECT_LT((at.qd - knots[k].qd).norm(), 1e-11);
    }
    if (GetParam() >= 2) {
      EXPECT_LT((at.qdd - knots[k].qdd).norm(), 1e-10);
    }
    if (k == 0 || k + 1 == knots.size()) continue;
    const JointSample left = trajectory.Sample(knots[k].t_s - eps), right = trajectory.Sample(knots[k].t_s + eps);
    EXPECT_LT((left.q - right.q).norm(), 1e-8);
    EXPECT_LT((left.qd - right.qd).norm(), 1e-6);
    if (c2) {
      EXPECT_LT((left.qdd - right.qdd).norm(), 1e-5);
    }
  }
  // The end knots have zero velocity, so velocity is also continuous into the holds.
  EXPECT_LT(trajectory.Sample(knots.front().t_s).qd.norm(), 1e-12);
  EXPECT_LT(trajectory.Sample(knots.back().t_s).qd.norm(), 1e-11);
}

INSTANTIATE_TEST_SUITE_P(Orders, InterpolationTest, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == 0 ? "Positions" : info.param == 1 ? "Velocities"
                                                                                              : "Accelerations");
                         });

TEST(JointTrajectoryTest, CubicHermiteAccelerationMayJumpAtAKnot) {
  // Not a requirement but a reminder of why q-only knots use the spline: with given velocities the
  // acceleration at a knot is one-sided.
  const JointTrajectory trajectory(Robot(), {"iiwa_joint_1"},
                                   {Knot(0.0, Vec({0.0}), Vec({0.0})), Knot(1.0, Vec({0.5}), Vec({0.5})),
                                    Knot(2.0, Vec({0.5}), Vec({0.0}))});
  EXPECT_GT(std::abs(trajectory.Sample(1.0 - 1e-9).qdd(0) - trajectory.Sample(1.0 + 1e-9).qdd(0)), 0.1);
}

// --- Holds --------------------------------------------------------------------------------------

TEST(JointTrajectoryTest, HoldsTheFirstStateBeforeAndTheLastAfter) {
  const JointTrajectory trajectory(Robot(), kTwoJoints,
                                   {Knot(1.0, Vec({0.1, 0.2}), Vec({0.3, -0.1}), Vec({1.0, 2.0})),
                                    Knot(2.5, Vec({-0.4, 0.6}), Vec({0.2, 0.1}), Vec({-1.0, 0.5}))});
  for (double t : {-100.0, 0.0, 0.999999}) {
    const JointSample s = trajectory.Sample(t);
    EXPECT_EQ(s.q, Vec({0.1, 0.2})) << t;
    EXPECT_EQ(s.qd, VectorXd::Zero(2)) << t;
    EXPECT_EQ(s.qdd, VectorXd::Zero(2)) << t;
  }
  for (double t : {2.500001, 3.0, 1e6}) {
    const JointSample s = trajectory.Sample(t);
    EXPECT_EQ(s.q, Vec({-0.4, 0.6})) << t;
    EXPECT_EQ(s.qd, VectorXd::Zero(2)) << t;
    EXPECT_EQ(s.qdd, VectorXd::Zero(2)) << t;
  }
  // On the knots themselves: the knot's state.
  EXPECT_LT((trajectory.Sample(1.0).qd - Vec({0.3, -0.1})).norm(), 1e-12);
  EXPECT_LT((trajectory.Sample(2.5).qdd - Vec({-1.0, 0.5})).norm(), 1e-10);
  EXPECT_THROW(trajectory.Sample(kNaN), InputError);
}

TEST(JointTrajectoryTest, SingleKnotHoldsEverywhere) {
  const JointTrajectory trajectory(Robot(), {"iiwa_joint_4"}, {Knot(0.5, Vec({-1.0}))});
  EXPECT_EQ(trajectory.duration_s(), 0.0);
  for (double t : {0.0, 0.5, 1.0}) {
    const JointSample s = trajectory.Sample(t);
    EXPECT_EQ(s.q(0), -1.0);
    EXPECT_EQ(s.qd(0), 0.0);
    EXPECT_EQ(s.qdd(0), 0.0);
  }
  EXPECT_FALSE(trajectory.CheckLimits(Robot()).has_value());
}

// --- Accessors ----------------------------------------------------------------------------------

TEST(JointTrajectoryTest, AccessorsAndPerKnotCommands) {
  std::vector<TrajectoryKnot> knots = {Knot(0.5, Vec({0.0, 0.0})), Knot(1.0, Vec({0.1, 0.0})),
                                       Knot(2.0, Vec({0.2, 0.1})), Knot(3.5, Vec({0.2, 0.1}))};
  knots[0].phase = "pregrasp";
  knots[1].gripper_width_m = 0.11;
  knots[2].phase = "grasp";
  knots[2].gripper_width_m = 0.06;
  const JointTrajectory trajectory(Robot(), {"iiwa_joint_2", "iiwa_joint_1"}, knots);
  EXPECT_EQ(trajectory.start_time_s(), 0.5);
  EXPECT_EQ(trajectory.end_time_s(), 3.5);
  EXPECT_EQ(trajectory.duration_s(), 3.0);
  EXPECT_EQ(trajectory.joint_names(), (std::vector<std::string>{"iiwa_joint_2", "iiwa_joint_1"}));
  const RobotModel& robot = Robot();
  EXPECT_EQ(trajectory.q_indices(), (std::vector<int>{robot.joints()[robot.GetJointIndex("iiwa_joint_2")].q_index,
                                                      robot.joints()[robot.GetJointIndex("iiwa_joint_1")].q_index}));
  EXPECT_EQ(trajectory.num_joints(), 2);
  EXPECT_FALSE(trajectory.has_velocities());
  EXPECT_FALSE(trajectory.has_accelerations());
  EXPECT_TRUE(trajectory.has_phases());
  EXPECT_TRUE(trajectory.has_gripper_commands());
  EXPECT_TRUE(std::isnan(trajectory.GripperWidthAt_m(0.9)));
  EXPECT_EQ(trajectory.GripperWidthAt_m(1.0), 0.11);
  EXPECT_EQ(trajectory.GripperWidthAt_m(1.9), 0.11);
  EXPECT_EQ(trajectory.GripperWidthAt_m(10.0), 0.06);
  EXPECT_EQ(trajectory.PhaseAt(0.0), "");
  EXPECT_EQ(trajectory.PhaseAt(0.5), "pregrasp");
  EXPECT_EQ(trajectory.PhaseAt(1.5), "pregrasp");  // knot 1 has no label: the previous one holds
  EXPECT_EQ(trajectory.PhaseAt(3.5), "grasp");
}

// --- Construction errors ------------------------------------------------------------------------

void ExpectConstructionError(const std::vector<std::string>& joints, const std::vector<TrajectoryKnot>& knots,
                             const std::vector<std::string>& parts) {
  try {
    JointTrajectory trajectory(Robot(), joints, knots);
    ADD_FAILURE() << "no error; expected one with " << parts.front();
  } catch (const InputError& e) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "missing \"" << part << "\" in: " << e.what();
    }
  }
}

TEST(JointTrajectoryTest, RejectsInvalidInput) {
  const std::vector<TrajectoryKnot> one = {Knot(0.0, Vec({0.0}))};
  ExpectConstructionError({"elbow"}, one, {"elbow is not a joint of iiwa14_wsg50", "iiwa_joint_1"});
  ExpectConstructionError({"iiwa_joint_ee"}, one, {"iiwa_joint_ee is a fixed joint"});
  ExpectConstructionError({"iiwa_joint_1", "iiwa_joint_1"}, {Knot(0.0, Vec({0.0, 0.0}))}, {"listed twice"});
  ExpectConstructionError({}, one, {"at least one joint"});
  ExpectConstructionError({"iiwa_joint_1"}, {}, {"at least one knot"});
  ExpectConstructionError({"iiwa_joint_1"}, {Knot(0.0, Vec({0.0, 1.0}))}, {"knots[0]", "q has 2 entries, expected 1"});
  ExpectConstructionError({"iiwa_joint_1"}, {Knot(0.0, Vec({0.0})), Knot(1.0, Vec({kNaN}))},
                          {"knots[1]", "q of iiwa_joint_1 must be finite"});
  ExpectConstructionError({"iiwa_joint_1"}, {Knot(0.0, Vec({0.0})), Knot(0.0, Vec({0.1}))},
                          {"knots[1] (t_s 0)", "after the previous knot's 0"});
  ExpectConstructionError({"iiwa_joint_1"}, {Knot(kNaN, Vec({0.0}))}, {"knots[0]", "t_s must be finite"});
  ExpectConstructionError({"iiwa_joint_1"}, {Knot(0.0, Vec({0.0}), Vec({0.0})), Knot(1.0, Vec({0.1}))},
                          {"knots[1]", "same derivatives"});
  ExpectConstructionError({"iiwa_joint_1"}, {Knot(0.0, Vec({0.0}), VectorXd(), Vec({0.0}))}, {"qdd", "without qd"});
  std::vector<TrajectoryKnot> bad = one;
  bad[0].gripper_width_m = -0.01;
  ExpectConstructionError({"iiwa_joint_1"}, bad, {"gripper_width_m must be >= 0"});
  bad = one;
  bad[0].phase = "lift off";
  ExpectConstructionError({"iiwa_joint_1"}, bad, {"phase \"lift off\""});
}

// --- Limit checks --------------------------------------------------------------------------------

// Joint 1 from 0 to x in T s with zero end velocities: q = x (3 s² − 2 s³), s = (t − t0) / T.
JointTrajectory SmoothStep(double t0, double x, double T) {
  return JointTrajectory(Robot(), {"iiwa_joint_1"}, {Knot(t0, Vec({0.0})), Knot(t0 + T, Vec({x}))});
}

TEST(JointTrajectoryTest, CheckLimitsFindsThePositionCrossing) {
  const double upper = 2.96705972839, t0 = 2.0, T = 10.0, x = 3.0;
  // Independent truth: bisection on the closed form for x (3 s² − 2 s³) = upper.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (x * (3 * mid * mid - 2 * mid * mid * mid) < upper ? lo : hi) = mid;
  }
  const double t_cross = t0 + T * lo;
  const std::optional<LimitViolation> violation = SmoothStep(t0, x, T).CheckLimits(Robot());
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->kind, LimitKind::kPosition);
  EXPECT_EQ(violation->joint_name, "iiwa_joint_1");
  EXPECT_EQ(violation->joint_index, 0);
  EXPECT_GE(violation->t_s, t_cross);
  EXPECT_LE(violation->t_s, t_cross + 1e-3);  // the first 1 ms sample past the crossing
  EXPECT_GT(violation->value, upper);
  EXPECT_DOUBLE_EQ(violation->limit, upper);
  const std::string text = DescribeLimitViolation(*violation, Robot());
  EXPECT_NE(text.find("iiwa_joint_1 position"), std::string::npos) << text;
  EXPECT_NE(text.find("[-2.967060, 2.967060] rad (-170.00 to 170.00 deg)"), std::string::npos) << text;
}

TEST(JointTrajectoryTest, CheckLimitsFindsTheVelocityCrossing) {
  // v = (6 x / T) s (1 − s) reaches v_max at s = (1 − sqrt(1 − 4 v_max T / (6 x))) / 2; the peak
  // acceleration 6 x / T² = 7.4 rad/s² stays under 8.57.
  const double v_max = 1.4835298641951802, x = 1.0, T = 0.9;
  const double s = (1.0 - std::sqrt(1.0 - 4.0 * v_max * T / (6.0 * x))) / 2.0;
  const std::optional<LimitViolation> violation = SmoothStep(0.0, x, T).CheckLimits(Robot());
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->kind, LimitKind::kVelocity);
  EXPECT_GE(violation->t_s, s * T);
  EXPECT_LE(violation->t_s, s * T + 1e-3);
  EXPECT_GT(violation->value, v_max);
  EXPECT_DOUBLE_EQ(violation->limit, v_max);
  // A finer step finds the crossing closer.
  const std::optional<LimitViolation> fine = SmoothStep(0.0, x, T).CheckLimits(Robot(), 1e-5);
  ASSERT_TRUE(fine.has_value());
  EXPECT_NEAR(fine->t_s, s * T, 1e-5);
}

TEST(JointTrajectoryTest, CheckLimitsFindsTheAccelerationAtTheStartOfALaterSegment) {
  // Still for 1 s, then 0 -> 0.2 rad in 0.35 s (cubic Hermite, zero velocities): the acceleration
  // jumps at t = 1 to 6 x / T² = 9.80 rad/s² > 8.57; peak velocity 1.5 x / T = 0.86 rad/s.
  const JointTrajectory trajectory(Robot(), {"iiwa_joint_1"},
                                   {Knot(0.0, Vec({0.0}), Vec({0.0})), Knot(1.0, Vec({0.0}), Vec({0.0})),
                                    Knot(1.35, Vec({0.2}), Vec({0.0}))});
  const std::optional<LimitViolation> violation = trajectory.CheckLimits(Robot());
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->kind, LimitKind::kAcceleration);
  EXPECT_DOUBLE_EQ(violation->t_s, 1.0);
  EXPECT_NEAR(violation->value, 6 * 0.2 / (0.35 * 0.35), 1e-9);
  EXPECT_DOUBLE_EQ(violation->limit, 8.57);
  // Slower, it passes.
  EXPECT_FALSE(SmoothStep(0.0, 0.2, 0.5).CheckLimits(Robot()).has_value());
}

TEST(JointTrajectoryTest, CheckLimitsReportsVelocityStepsIntoTheHolds) {
  const JointTrajectory start(Robot(), {"iiwa_joint_1", "iiwa_joint_2"},
                              {Knot(0.25, Vec({0.0, 0.0}), Vec({0.0, 0.3})),
                               Knot(1.0, Vec({0.2, 0.2}), Vec({0.0, 0.0}))});
  std::optional<LimitViolation> violation = start.CheckLimits(Robot());
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->kind, LimitKind::kVelocityStep);
  EXPECT_EQ(violation->joint_name, "iiwa_joint_2");
  EXPECT_EQ(violation->t_s, 0.25);
  EXPECT_EQ(violation->value, 0.3);

  const JointTrajectory end(Robot(), {"iiwa_joint_1"},
                            {Knot(0.0, Vec({0.0}), Vec({0.0})), Knot(1.0, Vec({0.2}), Vec({-0.1}))});
  violation = end.CheckLimits(Robot());
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->kind, LimitKind::kVelocityStep);
  EXPECT_EQ(violation->t_s, 1.0);
  EXPECT_EQ(violation->value, -0.1);
}

TEST(JointTrajectoryTest, CheckLimitsUsesTheModelsLimitsAndRejectsBadSteps) {
  // Without the scene's acceleration limits the URDF model is unlimited in acceleration.
  const RobotModel bare = RobotModel::FromUrdfFile(kSourceDir / "scenes" / "models" / "iiwa14_wsg50.urdf");
  const JointTrajectory fast = SmoothStep(0.0, 0.2, 0.35);
  ASSERT_TRUE(fast.CheckLimits(Robot()).has_value());
  EXPECT_FALSE(fast.CheckLimits(bare).has_value());
  EXPECT_THROW(fast.CheckLimits(Robot(), 0.0), InputError);
  EXPECT_THROW(fast.CheckLimits(Robot(), kNaN), InputError);
}

}  // namespace
}  // namespace ringtoss
