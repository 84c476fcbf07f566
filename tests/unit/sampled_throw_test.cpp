// The sampled throw strategy (core/planning/sampled_throw.h) against independent truths: the
// plan's last knot, through the test's own FK and Jacobian, puts the ring at the release pose with
// the release velocity; that velocity is the closed-form projectile velocity for the planned
// flight time, and the simulator's discrete flight from it crosses the peg-top height within 1 mm
// of the peg's axis; the trajectory starts at rest and keeps every limit; the gripper is behind the
// ring for push and ahead of it for sling; same seed, same plan; bad input is an InputError and an
// impossible throw a PlanError carrying the stats.

#include "core/planning/sampled_throw.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/flight/flight.h"
#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/grasp/grasp_geometry.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// Pad gap = 2 q + 0.011 m (the URDF's comment); closed on the ring's 0.06 m thick tube.
constexpr double kFingerOnRing_m = 0.0245;

struct ThrowSetup {
  LoadedScene loaded;
  ThrowContext context;
};

// The context as the grasp planner builds it: the ring frame fixed in the hand (the fingers'
// parent link) from the pads' geometry, the scene's initial arm posture with the fingers closed on
// the ring as the seed, the peg-top centre as the goal.
// Heap-held: the context points into the loaded scene.
std::unique_ptr<ThrowSetup> MakeSetup(GraspStyle style = GraspStyle::kPush) {
  auto owner = std::make_unique<ThrowSetup>(ThrowSetup{LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml"), {}});
  ThrowSetup& s = *owner;
  const RobotModel& robot = s.loaded.robot;
  const Scene& scene = s.loaded.scene;
  VectorXd q = InitialPositions(scene, robot);
  for (const char* finger : {"wsg_finger_left_joint", "wsg_finger_right_joint"}) {
    q(robot.joints()[robot.GetJointIndex(finger)].q_index) = kFingerOnRing_m;
  }
  const int hand = robot.joints()[robot.GetJointIndex("wsg_finger_left_joint")].parent_link;
  const Isometry3d X_WRing = RingPoseBetweenPads(robot, q, scene.robot.X_WBase, scene.ring);
  s.context.robot = &s.loaded.robot;
  s.context.scene = &s.loaded.scene;
  s.context.held_in_hand = {.link = hand, .X_LF = ComputeLinkPose(robot, q, hand, scene.robot.X_WBase).inverse() * X_WRing};
  s.context.q_seed = q;
  for (int j = 1; j <= 7; ++j) {
    s.context.arm_q_indices.push_back(robot.joints()[robot.GetJointIndex("iiwa_joint_" + std::to_string(j))].q_index);
  }
  s.context.p_goal_W = PegTopCentre(scene.peg);
  s.context.time_step_s = scene.simulation.time_step_s;
  s.context.grasp_style = style;
  return owner;
}

VectorXd Arm(const ThrowContext& c, const VectorXd& full) {
  VectorXd out(c.arm_q_indices.size());
  for (std::size_t i = 0; i < c.arm_q_indices.size(); ++i) out(static_cast<Eigen::Index>(i)) = full(c.arm_q_indices[i]);
  return out;
}

// Every claim of a returned plan, checked with the test's own kinematics.
void ExpectValidPlan(const ThrowSetup& s, const ThrowPlan& plan, const SampledThrowOptions& options) {
  const ThrowContext& c = s.context;
  const RobotModel& robot = s.loaded.robot;
  const Scene& scene = s.loaded.scene;
  EXPECT_EQ(plan.strategy, ThrowStrategy::kSampled);
  EXPECT_EQ(plan.grasp_style, c.grasp_style);
  ASSERT_TRUE(plan.sampled.has_value());
  EXPECT_EQ(plan.sampled->successes, 1);
  EXPECT_GE(plan.sampled->optimizations, 1);
  EXPECT_DOUBLE_EQ(plan.flight_time_s, options.flight_time_s);
  ASSERT_EQ(plan.joint_names.size(), 7u);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(plan.joint_names[j], "iiwa_joint_" + std::to_string(j + 1));

  // Knots: at rest at q_start at t = 0, at q_release with qd_release at t = duration.
  ASSERT_GE(plan.knots.size(), 2u);
  const TrajectoryKnot& first = plan.knots.front();
  const TrajectoryKnot& last = plan.knots.back();
  EXPECT_EQ(first.t_s, 0.0);
  EXPECT_EQ(first.qd.norm(), 0.0);
  EXPECT_EQ(first.qdd.norm(), 0.0);
  EXPECT_EQ((first.q - Arm(c, plan.q_start)).norm(), 0.0);
  EXPECT_DOUBLE_EQ(last.t_s, plan.duration_s);
  EXPECT_GT(plan.duration_s, 0.0);
  EXPECT_LT((last.q - Arm(c, plan.q_release)).norm(), 1e-12);
  EXPECT_LT((last.qd - Arm(c, plan.qd_release)).norm(), 1e-12);

  // Joints off the arm keep their seed values and do not move.
  ASSERT_EQ(plan.q_release.size(), robot.num_positions());
  ASSERT_EQ(plan.qd_release.size(), robot.num_positions());
  for (int i = 0; i < robot.num_positions(); ++i) {
    if (std::find(c.arm_q_indices.begin(), c.arm_q_indices.end(), i) != c.arm_q_indices.end()) continue;
    EXPECT_EQ(plan.q_release(i), c.q_seed(i));
    EXPECT_EQ(plan.q_start(i), c.q_seed(i));
    EXPECT_EQ(plan.qd_release(i), 0.0);
  }

  // Limits of the trajectory the controller will follow.
  const JointTrajectory trajectory(robot, plan.joint_names, plan.knots);
  // The throw ends at the release velocity (the follow-through continues it): CheckLimits checks
  // that step last, so reporting it means every sample before passed.
  const std::optional<LimitViolation> violation = trajectory.CheckLimits(robot);
  ASSERT_TRUE(violation.has_value());
  EXPECT_EQ(violation->kind, LimitKind::kVelocityStep) << DescribeLimitViolation(*violation, robot);
  EXPECT_EQ(violation->t_s, plan.duration_s);
  // And the limits directly, on a finer grid (0.1 ms) than CheckLimits' and the planner's.
  for (double t = 0.0; t <= plan.duration_s; t += 1e-4) {
    const JointSample q = trajectory.Sample(t);
    for (int j = 0; j < 7; ++j) {
      const JointLimits& l = robot.joints()[robot.GetJointIndex(plan.joint_names[j])].limits;
      ASSERT_GE(q.q(j), l.lower) << plan.joint_names[j] << " at " << t;
      ASSERT_LE(q.q(j), l.upper) << plan.joint_names[j] << " at " << t;
      ASSERT_LE(std::abs(q.qd(j)), l.velocity) << plan.joint_names[j] << " at " << t;
      ASSERT_LE(std::abs(q.qdd(j)), l.acceleration) << plan.joint_names[j] << " at " << t;
    }
  }

  // The ring at release, by FK and the Jacobian of the hand link at the ring's centre.
  const Isometry3d X_WRing =
      ComputeLinkPose(robot, plan.q_release, c.held_in_hand.link, scene.robot.X_WBase) * c.held_in_hand.X_LF;
  EXPECT_LT((X_WRing.translation() - plan.X_WHeld_release.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(X_WRing.linear().transpose() * plan.X_WHeld_release.linear()).angle(), 1e-9);
  EXPECT_GT(std::abs(X_WRing.linear().col(2).z()), 1.0 - 1e-6) << "ring axis not vertical";
  const Eigen::Matrix<double, 6, 1> V = ComputeGeometricJacobian(robot, plan.q_release, c.held_in_hand.link,
                                                                 c.held_in_hand.X_LF.translation(), scene.robot.X_WBase) *
                                        plan.qd_release;
  EXPECT_LT((V.head<3>() - plan.v_release_W).norm(), 1e-9);
  EXPECT_LT((V.tail<3>() - plan.w_release_W).norm(), 1e-9);
  EXPECT_LT(V.tail<3>().norm(), 1e-6) << "the ring should leave without spin";

  // The velocity is the projectile's for the planned flight time (closed form, discrete flight).
  const Vector3d& g = scene.gravity_W;
  const double T = options.flight_time_s, h = c.time_step_s;
  const Vector3d p0 = X_WRing.translation();
  const Vector3d v_expected = (c.p_goal_W - p0) / T - 0.5 * g * T - 0.5 * g * h;
  EXPECT_LT((V.head<3>() - v_expected).norm(), 1e-3);

  // The simulator's flight from the release state threads the goal.
  const std::optional<HeightCrossing> crossing = PredictDescendingCrossing(p0, V.head<3>(), g, h, c.p_goal_W.z(), 5.0);
  ASSERT_TRUE(crossing.has_value());
  EXPECT_LT((crossing->p_W - c.p_goal_W).head<2>().norm(), 1e-3);
  EXPECT_NEAR(crossing->t_s, T, 2.0 * h);

  // Push: the fingers point along the throw (the gripper behind the ring); sling: against it.
  const PadGeometry pads = ComputePadGeometry(robot, plan.q_release, scene.robot.X_WBase);
  const Vector3d throw_dir = Vector3d(V.x(), V.y(), 0.0).normalized();
  const double sense = c.grasp_style == GraspStyle::kPush ? 1.0 : -1.0;
  EXPECT_GT(sense * pads.pointing_W.dot(throw_dir), 1.0 - 1e-6);
}

TEST(SampledThrowTest, DefaultPlanMeetsReleaseStateAndLimits) {
  const auto s = MakeSetup();
  const SampledThrowOptions options;
  SampledThrowStats stats;
  const ThrowPlan plan = PlanSampledThrow(s->context, options, &stats);
  ExpectValidPlan(*s, plan, options);
  EXPECT_EQ(stats.successes, 1);
  EXPECT_EQ(stats.optimizations, plan.sampled->optimizations);
  EXPECT_EQ(stats.samples, plan.sampled->samples);
  EXPECT_LE(stats.samples, options.max_samples);
  EXPECT_EQ(stats.best_violation, 0.0);
}

// Sling puts the hand ahead of the ring, so toward the peg it would have to reach beyond the
// release point; with the goal nearer the base than the release region the throw runs inward and
// the leading hand stays within reach.
TEST(SampledThrowTest, SlingPlanHasTheGripperAhead) {
  auto s = MakeSetup(GraspStyle::kSling);
  s->context.p_goal_W = Vector3d(0.0, 0.35, 0.25);
  const SampledThrowOptions options;
  ExpectValidPlan(*s, PlanSampledThrow(s->context, options), options);
}

TEST(SampledThrowTest, SameSeedSamePlan) {
  const auto s = MakeSetup();
  SampledThrowOptions options;
  options.rng_seed = 7;
  const ThrowPlan a = PlanSampledThrow(s->context, options);
  const ThrowPlan b = PlanSampledThrow(s->context, options);
  ASSERT_EQ(a.knots.size(), b.knots.size());
  for (std::size_t k = 0; k < a.knots.size(); ++k) {
    EXPECT_EQ(a.knots[k].t_s, b.knots[k].t_s);
    EXPECT_EQ(a.knots[k].q, b.knots[k].q);
    EXPECT_EQ(a.knots[k].qd, b.knots[k].qd);
    EXPECT_EQ(a.knots[k].qdd, b.knots[k].qdd);
  }
  EXPECT_EQ(a.v_release_W, b.v_release_W);
  EXPECT_EQ(a.sampled->samples, b.sampled->samples);
  EXPECT_EQ(a.sampled->ik_failures, b.sampled->ik_failures);
  EXPECT_EQ(a.sampled->optimizations, b.sampled->optimizations);
  // Another seed draws another release point.
  options.rng_seed = 8;
  const ThrowPlan other = PlanSampledThrow(s->context, options);
  EXPECT_GT((other.X_WHeld_release.translation() - a.X_WHeld_release.translation()).norm(), 1e-6);
}

TEST(SampledThrowTest, ImpossibleThrowIsAPlanErrorWithStats) {
  const auto s = MakeSetup();
  SampledThrowOptions options;
  options.flight_time_s = 0.02;  // tens of m/s: beyond every joint's velocity limit
  options.max_samples = 5;
  SampledThrowStats stats;
  try {
    PlanSampledThrow(s->context, options, &stats);
    FAIL() << "expected PlanError";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("5 samples"), std::string::npos) << e.what();
  }
  EXPECT_EQ(stats.samples, 5);
  EXPECT_EQ(stats.successes, 0);
  EXPECT_EQ(stats.optimizations, 0);
  EXPECT_EQ(stats.ik_failures, 5);
  EXPECT_FALSE(stats.last_failure.empty());
}

TEST(SampledThrowTest, BadInputIsAnInputError) {
  const auto s = MakeSetup();
  auto expect_input_error = [&](const ThrowContext& context, const SampledThrowOptions& options) {
    EXPECT_THROW(PlanSampledThrow(context, options), InputError);
  };
  const SampledThrowOptions good;
  SampledThrowOptions o = good;
  o.max_tries = 0;
  expect_input_error(s->context, o);
  o = good, o.max_samples = 0;
  expect_input_error(s->context, o);
  o = good, o.flight_time_s = 0.0;
  expect_input_error(s->context, o);
  o = good, o.flight_time_s = std::nan("");
  expect_input_error(s->context, o);
  o = good, o.prerelease_step_s = -0.01;
  expect_input_error(s->context, o);
  o = good, o.extrapolation_k = 0.5;
  expect_input_error(s->context, o);
  o = good, o.timeout_ms = 0.0;
  expect_input_error(s->context, o);

  ThrowContext c = s->context;
  c.q_seed = VectorXd::Zero(3);
  expect_input_error(c, good);
  c = s->context, c.arm_q_indices.pop_back();  // joint 7 moves the hand but is not commanded
  expect_input_error(c, good);
  c = s->context, c.arm_q_indices.push_back(c.arm_q_indices.front());
  expect_input_error(c, good);
  c = s->context, c.p_goal_W.x() = std::nan("");
  expect_input_error(c, good);
  c = s->context, c.time_step_s = 0.0;
  expect_input_error(c, good);
  c = s->context, c.robot = nullptr;
  expect_input_error(c, good);
}

}  // namespace
}  // namespace ringtoss
