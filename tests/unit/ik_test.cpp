// Pose IK (core/ik/pose_ik.h): FK → IK → FK round trips at random configurations, joint limits,
// the objective's gradient against central finite differences, the fused chain kinematics against
// ComputeLinkPose, options (seeds, weights, position-only, attempts, budget), unreachable and
// non-finite targets, and the `ik` command leaving the joints alone when it fails.
// Time budgets here are generous (the answers do not depend on them unless a target is
// unreachable), so the tests pass on slow (sanitizer) builds too.

#include "core/ik/pose_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/math/pose.h"
#include "core/grasp/grasp_geometry.h"
#include "core/scene/scene_state.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kGenerousMs = 500.0;
const Vector3d kNoRotation = Vector3d::Zero();  // roll pitch yaw
const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

const RobotModel& Iiwa() {
  static const RobotModel model = RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf");
  return model;
}

// A small robot with a prismatic joint, a general (tilted) revolute axis and a continuous joint.
constexpr const char* kMixedUrdf = R"(<robot name="mixed">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="1"/>
  </joint>
  <link name="carriage"/>
  <joint name="tilt" type="revolute">
    <parent link="carriage"/><child link="arm"/>
    <origin xyz="0 0.1 0.3" rpy="0.2 -0.1 0.4"/>
    <axis xyz="0.3 1 -0.2"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/>
  </joint>
  <link name="arm"/>
  <joint name="spin" type="continuous">
    <parent link="arm"/><child link="hand"/>
    <origin xyz="0.4 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 0 -1"/>
  </joint>
  <link name="hand"/>
  <joint name="wrist" type="revolute">
    <parent link="hand"/><child link="tool"/>
    <origin xyz="0.2 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="1" effort="1"/>
  </joint>
  <link name="tool"/>
</robot>
)";

VectorXd RandomInLimits(const RobotModel& model, std::mt19937_64& rng) {
  VectorXd q(model.num_positions());
  for (int i = 0; i < q.size(); ++i) {
    const double lo = std::isfinite(model.lower_limits()(i)) ? model.lower_limits()(i) : -3.0;
    const double hi = std::isfinite(model.upper_limits()(i)) ? model.upper_limits()(i) : 3.0;
    q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

bool InsideLimits(const RobotModel& model, const VectorXd& q) {
  return (q.array() >= model.lower_limits().array()).all() && (q.array() <= model.upper_limits().array()).all();
}

double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

// A frame in the ring as the gripper holds it: the ring pose between the pads, in wsg_body.
IkFrame RingFrame(const RobotModel& model) {
  LoadedScene scene = LoadSceneFile(kScenePath);
  const VectorXd q = model.nominal_positions();
  const int body = model.GetLinkIndex("wsg_body");
  const Isometry3d X_WRing = RingPoseBetweenPads(model, q, Isometry3d::Identity(), scene.scene.ring);
  // A point on the ring's rim, not its centre, so the offset has a rotation and a translation.
  const Isometry3d X_RingRim = MakePose(Vector3d(0.1, 0.0, 0.0), Vector3d(0.0, 0.0, 0.5));
  return {.link = body, .X_LF = ComputeLinkPose(model, q, body).inverse() * X_WRing * X_RingRim};
}

void ExpectRoundTrip(const RobotModel& model, const IkFrame& frame, int trials, std::uint64_t seed) {
  PoseIkSolver solver(model, frame);
  std::mt19937_64 rng(seed);
  PoseIkOptions options;
  options.seed = IkSeed::kNominal;
  options.timeout_ms = kGenerousMs;
  for (int t = 0; t < trials; ++t) {
    const VectorXd q_true = RandomInLimits(model, rng);
    const Isometry3d X_WT = ComputeLinkPose(model, q_true, frame.link) * frame.X_LF;
    options.rng_seed = static_cast<std::uint64_t>(t);
    const PoseIkResult r = solver.Solve(X_WT, model.nominal_positions(), options);
    ASSERT_TRUE(r.solved) << "trial " << t << ": position " << r.position_error_m << " m, orientation "
                          << r.orientation_error_rad << " rad after " << r.attempts << " attempts";
    EXPECT_TRUE(InsideLimits(model, r.q)) << t;
    // FK of the answer, independently of the solver's own kinematics.
    const Isometry3d X_WF = ComputeLinkPose(model, r.q, frame.link) * frame.X_LF;
    EXPECT_LE((X_WF.translation() - X_WT.translation()).norm(), options.tol_m * 1.000001) << t;
    EXPECT_LE(AngleBetween(X_WF.linear(), X_WT.linear()), options.tol_rad * 1.000001) << t;
    EXPECT_LE(r.position_error_m, options.tol_m);
    EXPECT_LE(r.orientation_error_rad, options.tol_rad);
    EXPECT_TRUE(X_WF.isApprox(r.X_WF, 1e-12)) << t;
  }
}

TEST(PoseIkTest, RoundTripsLink7) { ExpectRoundTrip(Iiwa(), {.link = Iiwa().GetLinkIndex("iiwa_link_7")}, 1000, 1); }

TEST(PoseIkTest, RoundTripsGraspFrame) {
  ExpectRoundTrip(Iiwa(), {.link = Iiwa().GetLinkIndex("wsg_grasp_frame")}, 500, 2);
}

TEST(PoseIkTest, RoundTripsAFrameInTheHeldRing) { ExpectRoundTrip(Iiwa(), RingFrame(Iiwa()), 500, 3); }

TEST(PoseIkTest, RoundTripsPrismaticTiltedAndContinuousJoints) {
  const RobotModel model = RobotModel::FromUrdfString(kMixedUrdf, "mixed.urdf");
  // Four joints, six constraints: only poses FK produced are reachable, so use those.
  ExpectRoundTrip(model, {.link = model.GetLinkIndex("tool"), .X_LF = MakePose(Vector3d(0.05, 0, 0), Vector3d(0, 0, 0.3))},
                  200, 4);
}

TEST(PoseIkTest, ObjectiveGradientMatchesFiniteDifferences) {
  const RobotModel& model = Iiwa();
  const RobotModel mixed = RobotModel::FromUrdfString(kMixedUrdf, "mixed.urdf");
  std::mt19937_64 rng(5);
  struct Case {
    const RobotModel* model;
    IkFrame frame;
    PoseIkOptions options;
  };
  PoseIkOptions full, position_only, weighted;
  position_only.position_only = true;
  weighted.position_weights = Vector3d(0.5, 0.0, 2.0);
  weighted.orientation_weights = Vector3d(1.5, 0.3, 0.0);
  const std::vector<Case> cases = {
      {&model, {.link = model.GetLinkIndex("iiwa_link_7")}, full},
      {&model, RingFrame(model), full},
      {&model, {.link = model.GetLinkIndex("wsg_grasp_frame")}, position_only},
      {&model, {.link = model.GetLinkIndex("wsg_grasp_frame")}, weighted},
      {&mixed, {.link = mixed.GetLinkIndex("tool"), .X_LF = MakePose(Vector3d(0.1, 0.2, 0), Vector3d(0.4, 0, 0))}, full},
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const RobotModel& m = *cases[c].model;
    const PoseIkSolver solver(m, cases[c].frame);
    for (int trial = 0; trial < 20; ++trial) {
      const Isometry3d X_WT = ComputeLinkPose(m, RandomInLimits(m, rng), cases[c].frame.link) * cases[c].frame.X_LF;
      VectorXd q = RandomInLimits(m, rng);
      VectorXd gradient;
      solver.Objective(X_WT, q, cases[c].options, &gradient);
      ASSERT_EQ(gradient.size(), q.size());
      constexpr double h = 1e-6;
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        VectorXd qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        const double fd =
            (solver.Objective(X_WT, qp, cases[c].options) - solver.Objective(X_WT, qm, cases[c].options)) / (2 * h);
        EXPECT_NEAR(gradient(i), fd, 1e-7 * (1.0 + std::abs(fd))) << "case " << c << " trial " << trial << " q" << i;
      }
    }
  }
}

TEST(PoseIkTest, ObjectiveAndErrorsAgreeWithComputeLinkPose) {
  // The solver's own chain kinematics against the library's: the objective of a position-only,
  // unit-weight target is ½ |p_WF − p_WT|², and Errors() of the FK pose gives the distance and angle.
  const RobotModel& model = Iiwa();
  std::mt19937_64 rng(6);
  const IkFrame frame = RingFrame(model);
  const PoseIkSolver solver(model, frame);
  PoseIkOptions position_only;
  position_only.position_only = true;
  for (int trial = 0; trial < 50; ++trial) {
    const VectorXd q = RandomInLimits(model, rng);
    const Isometry3d X_WF = ComputeLinkPose(model, q, frame.link) * frame.X_LF;
    const Isometry3d X_WT = MakePose(Vector3d(0.3, -0.2, 0.9), Vector3d(0.1, 0.2, 0.3));
    EXPECT_NEAR(solver.Objective(X_WT, q, position_only), 0.5 * (X_WF.translation() - X_WT.translation()).squaredNorm(),
                1e-12);
    // Full pose: ½ (|p_TF|² + |2 v|²), v the vector part of quat(R_TF) with w >= 0.
    Eigen::Quaterniond quat_TF(Eigen::Matrix3d(X_WT.linear().transpose() * X_WF.linear()));
    if (quat_TF.w() < 0) quat_TF.coeffs() *= -1.0;
    EXPECT_NEAR(solver.Objective(X_WT, q, PoseIkOptions{}),
                0.5 * (X_WF.translation() - X_WT.translation()).squaredNorm() + 2.0 * quat_TF.vec().squaredNorm(), 1e-12);
    const PoseIkErrors e = solver.Errors(X_WT, X_WF, PoseIkOptions{});
    EXPECT_NEAR(e.position_m, (X_WF.translation() - X_WT.translation()).norm(), 1e-12);
    EXPECT_NEAR(e.orientation_rad, AngleBetween(X_WF.linear(), X_WT.linear()), 1e-9);
  }
}

TEST(PoseIkTest, LimitsHoldEvenForTheBestAttemptAtUnreachableTargets) {
  const RobotModel& model = Iiwa();
  const int link7 = model.GetLinkIndex("iiwa_link_7");
  PoseIkSolver solver(model, {.link = link7});
  std::mt19937_64 rng(7);
  PoseIkOptions options;
  options.max_attempts = 3;
  options.timeout_ms = kGenerousMs;
  for (int trial = 0; trial < 20; ++trial) {
    // Beyond reach (link 7 is at most 1.261 m from the base), in a random direction.
    const Vector3d direction = Vector3d::Random().normalized();
    const Isometry3d X_WT = MakePose(Vector3d(Vector3d(0, 0, 0.36) + 3.0 * direction), Vector3d(Vector3d::Random()));
    options.seed = IkSeed::kRandom;
    options.rng_seed = static_cast<std::uint64_t>(trial);
    const PoseIkResult r = solver.Solve(X_WT, RandomInLimits(model, rng), options);
    EXPECT_FALSE(r.solved);
    EXPECT_EQ(r.attempts, 3);
    EXPECT_TRUE(InsideLimits(model, r.q)) << trial;
    EXPECT_GT(r.position_error_m, 1.5);
    // The reported errors belong to the reported q.
    EXPECT_NEAR((ComputeLinkPose(model, r.q, link7).translation() - X_WT.translation()).norm(), r.position_error_m,
                1e-9);
  }
}

TEST(PoseIkTest, UnreachableTargetFailsWithTheBestAttempt) {
  const RobotModel& model = Iiwa();
  PoseIkSolver solver(model, {.link = model.GetLinkIndex("iiwa_link_7")});
  // Straight up, 5 m: the best is the arm stretched upright, link 7 at 1.261 m.
  PoseIkOptions options;
  options.max_attempts = 2;
  options.timeout_ms = kGenerousMs;
  const PoseIkResult r = solver.Solve(MakePose(Vector3d(0, 0, 5), kNoRotation), model.nominal_positions(), options);
  EXPECT_FALSE(r.solved);
  EXPECT_NEAR(r.position_error_m, 5.0 - 1.261, 1e-4);
  EXPECT_LT(r.orientation_error_rad, 1e-3);
  EXPECT_GT(r.evaluations, 0);
  EXPECT_TRUE(InsideLimits(model, r.q));
}

TEST(PoseIkTest, TimeBudgetStopsTheSearch) {
  const RobotModel& model = Iiwa();
  PoseIkSolver solver(model, {.link = model.GetLinkIndex("iiwa_link_7")});
  PoseIkOptions options;
  options.timeout_ms = 20.0;
  const PoseIkResult r = solver.Solve(MakePose(Vector3d(3, 0, 0), kNoRotation), model.nominal_positions(), options);
  EXPECT_FALSE(r.solved);
  EXPECT_GT(r.attempts, 1);  // restarts happened
  EXPECT_GE(r.elapsed_ms, 20.0);
  EXPECT_LT(r.elapsed_ms, 20.0 + 200.0);  // stops soon after (loose: loaded CI machines)
  options.timeout_ms = 0.0;                 // still evaluates the seed once
  const PoseIkResult zero = solver.Solve(MakePose(Vector3d(3, 0, 0), kNoRotation), model.nominal_positions(), options);
  EXPECT_FALSE(zero.solved);
  EXPECT_EQ(zero.attempts, 1);
  EXPECT_GE(zero.evaluations, 1);
}

TEST(PoseIkTest, NonFiniteInputsAndBadOptionsThrow) {
  const RobotModel& model = Iiwa();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PoseIkSolver solver(model, {.link = model.GetLinkIndex("iiwa_link_7")});
  const VectorXd q = model.nominal_positions();
  EXPECT_THROW(solver.Solve(MakePose(Vector3d(nan, 0, 1), kNoRotation), q), InputError);
  EXPECT_THROW(solver.Solve(MakePose(Vector3d(0.5, 0, 1), Vector3d(0, nan, 0)), q), InputError);
  VectorXd q_nan = q;
  q_nan(2) = nan;
  const Isometry3d X_WT = MakePose(Vector3d(0.5, 0, 1), kNoRotation);
  EXPECT_THROW(solver.Solve(X_WT, q_nan), InputError);
  EXPECT_THROW(solver.Solve(X_WT, VectorXd::Zero(3)), InputError);
  auto with = [](auto change) {
    PoseIkOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(solver.Solve(X_WT, q, with([](PoseIkOptions& o) { o.tol_m = 0; })), InputError);
  EXPECT_THROW(solver.Solve(X_WT, q, with([&](PoseIkOptions& o) { o.tol_rad = nan; })), InputError);
  EXPECT_THROW(solver.Solve(X_WT, q, with([](PoseIkOptions& o) { o.timeout_ms = -1; })), InputError);
  EXPECT_THROW(solver.Solve(X_WT, q, with([](PoseIkOptions& o) { o.max_attempts = -1; })), InputError);
  EXPECT_THROW(solver.Solve(X_WT, q, with([](PoseIkOptions& o) { o.position_weights.x() = -1; })), InputError);
  EXPECT_THROW(solver.Solve(X_WT, q, with([](PoseIkOptions& o) {
                 o.position_weights.setZero();
                 o.position_only = true;
               })),
               InputError);
  EXPECT_THROW(PoseIkSolver(model, {.link = 99}), InputError);
  EXPECT_THROW(PoseIkSolver(model, {.link = model.root_link()}), InputError);  // nothing moves it
  Isometry3d bad = Isometry3d::Identity();
  bad.translation().x() = nan;
  EXPECT_THROW(PoseIkSolver(model, {.link = 3, .X_LF = bad}), InputError);
}

TEST(PoseIkTest, CurrentSeedThatSolvesIsReturnedUnchanged) {
  const RobotModel& model = Iiwa();
  const int link = model.GetLinkIndex("wsg_grasp_frame");
  PoseIkSolver solver(model, {.link = link});
  std::mt19937_64 rng(8);
  const VectorXd q = RandomInLimits(model, rng);
  const PoseIkResult r = solver.Solve(ComputeLinkPose(model, q, link), q);
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(r.q, q);
}

TEST(PoseIkTest, PrefersTheSolutionNearTheSeed) {
  // A small move from the current configuration: the answer stays near it, although a 7-joint arm
  // has infinitely many (and the iiwa far-away elbow-flipped) solutions.
  const RobotModel& model = Iiwa();
  const int link = model.GetLinkIndex("wsg_grasp_frame");
  PoseIkSolver solver(model, {.link = link});
  std::mt19937_64 rng(9);
  PoseIkOptions options;
  options.timeout_ms = kGenerousMs;
  for (int trial = 0; trial < 20; ++trial) {
    // Around a well-conditioned configuration (elbow and wrist bent), clear of the limits.
    VectorXd q = model.nominal_positions();
    q.head<7>() << 0.3, 0.6, -0.2, -1.4, 0.4, 0.9, 0.1;
    for (int i = 0; i < 7; ++i) q(i) += std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
    Isometry3d X_WT = ComputeLinkPose(model, q, link);
    X_WT.translation() += Vector3d(0.01, -0.01, 0.01);
    const PoseIkResult r = solver.Solve(X_WT, q, options);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.attempts, 1);
    EXPECT_LT((r.q - q).norm(), 0.2) << trial;
  }
}

TEST(PoseIkTest, OffChainJointsKeepTheirValues) {
  const RobotModel& model = Iiwa();
  const int link = model.GetLinkIndex("wsg_grasp_frame");
  PoseIkSolver solver(model, {.link = link});
  EXPECT_EQ(solver.chain(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  VectorXd q_current = model.nominal_positions();
  q_current(7) = 0.01;
  q_current(8) = 0.04;
  PoseIkOptions options;
  options.timeout_ms = kGenerousMs;
  const PoseIkResult r = solver.Solve(MakePose(Vector3d(0.5, 0.1, 0.6), Vector3d(-1.5, 0, 1.5)), q_current, options);
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.q(7), 0.01);
  EXPECT_EQ(r.q(8), 0.04);
}

TEST(PoseIkTest, PositionOnlyAndFreeAxes) {
  const RobotModel& model = Iiwa();
  const int link = model.GetLinkIndex("wsg_grasp_frame");
  PoseIkSolver solver(model, {.link = link});
  PoseIkOptions options;
  options.timeout_ms = kGenerousMs;
  options.seed = IkSeed::kNominal;
  // Position only: any orientation, the position exactly.
  options.position_only = true;
  const Isometry3d X_WT = MakePose(Vector3d(0.4, 0.3, 0.7), Vector3d(0.3, 0.2, 0.1));
  PoseIkResult r = solver.Solve(X_WT, model.nominal_positions(), options);
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.orientation_error_rad, 0.0);
  EXPECT_LE((r.X_WF.translation() - X_WT.translation()).norm(), options.tol_m);
  // z of the target frame free (height free here: the target frame is level), x and y held.
  options.position_weights = Vector3d(1, 1, 0);
  const Isometry3d X_WHigh = MakePose(Vector3d(0.3, 0.2, 3.0), kNoRotation);
  r = solver.Solve(X_WHigh, model.nominal_positions(), options);
  ASSERT_TRUE(r.solved);
  EXPECT_LE((r.X_WF.translation() - X_WHigh.translation()).head<2>().norm(), options.tol_m);
  EXPECT_LT(r.X_WF.translation().z(), 1.6);  // it cannot reach 3 m: the z error is ignored
  // Full orientation but free rotation about the target's z: the target's z axis is matched.
  options = PoseIkOptions{};
  options.timeout_ms = kGenerousMs;
  options.orientation_weights = Vector3d(1, 1, 0);
  const Isometry3d X_WAxis = MakePose(Vector3d(0.5, 0.0, 0.5), Vector3d(3.0, 0.2, 0.0));
  r = solver.Solve(X_WAxis, model.nominal_positions(), options);
  ASSERT_TRUE(r.solved);
  EXPECT_NEAR(r.X_WF.linear().col(2).dot(X_WAxis.linear().col(2)), 1.0, 1e-9);
}

TEST(PoseIkTest, RandomSeedIsReproducibleAndEveryAlgorithmSolves) {
  const RobotModel& model = Iiwa();
  const int link = model.GetLinkIndex("iiwa_link_7");
  PoseIkSolver solver(model, {.link = link});
  std::mt19937_64 rng(10);
  const Isometry3d X_WT = ComputeLinkPose(model, RandomInLimits(model, rng), link);
  PoseIkOptions options;
  options.seed = IkSeed::kRandom;
  options.rng_seed = 42;
  options.timeout_ms = kGenerousMs;
  const PoseIkResult a = solver.Solve(X_WT, model.nominal_positions(), options);
  const PoseIkResult b = solver.Solve(X_WT, model.nominal_positions(), options);
  ASSERT_TRUE(a.solved);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.evaluations, b.evaluations);
  for (IkAlgorithm algorithm : {IkAlgorithm::kLbfgs, IkAlgorithm::kSlsqp, IkAlgorithm::kSlsqpNearest,
                                IkAlgorithm::kTnewton}) {
    options.algorithm = algorithm;
    options.seed = IkSeed::kNominal;
    options.tol_m = options.tol_rad = 1e-4;
    const PoseIkResult r = solver.Solve(X_WT, model.nominal_positions(), options);
    EXPECT_TRUE(r.solved) << IkAlgorithmName(algorithm);
    EXPECT_TRUE(InsideLimits(model, r.q)) << IkAlgorithmName(algorithm);
  }
}

TEST(PoseIkTest, TightToleranceIsMet) {
  const RobotModel& model = Iiwa();
  const int link = model.GetLinkIndex("wsg_grasp_frame");
  PoseIkSolver solver(model, {.link = link});
  std::mt19937_64 rng(11);
  PoseIkOptions options;
  options.tol_m = options.tol_rad = 1e-9;
  options.timeout_ms = kGenerousMs;
  for (int trial = 0; trial < 20; ++trial) {
    const Isometry3d X_WT = ComputeLinkPose(model, RandomInLimits(model, rng), link);
    const PoseIkResult r = solver.Solve(X_WT, model.nominal_positions(), options);
    ASSERT_TRUE(r.solved) << trial;
    EXPECT_LE(r.position_error_m, 1e-9);
    EXPECT_LE(r.orientation_error_rad, 1e-9);
  }
}

TEST(PoseIkCommandTest, FailureLeavesTheJointsAlone) {
  const shell::CommandTable table = shell::BuildCommandTable();
  std::ostringstream out;
  shell::Session session(table, out);
  shell::ExecuteLine(session, std::string("load ") + kScenePath);
  const VectorXd before = session.scene->q();
  try {
    shell::ExecuteLine(session, "ik iiwa_link_7 0 0 5 0 0 0 --apply --timeout-ms 100");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ik: no IK solution for iiwa_link_7 within 100 ms: best position error 3.739 m, orientation error 0.00 rad");
  }
  EXPECT_EQ(session.scene->q(), before);
  // And a solvable one with --apply moves them there.
  shell::ExecuteLine(session, "ik iiwa_link_7 0.4 0.1 0.9 --apply --timeout-ms 500");
  EXPECT_LE((ComputeLinkPose(session.scene->robot(), session.scene->q(), session.scene->robot().GetLinkIndex("iiwa_link_7"))
                 .translation() -
             Vector3d(0.4, 0.1, 0.9))
                .norm(),
            1e-6);
}

}  // namespace
}  // namespace ringtoss
