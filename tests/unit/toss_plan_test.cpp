// Invariants of the toss plan for the default scene: the throw ends at the planned release
// velocity, the constant-acceleration throw has the constant-velocity one's end points and
// T_ca = 2 T_cv (§III-C), the tangent passes through the peg, the limits hold, and the planned
// discrete flight reaches the peg top.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/flight/flight.h"
#include "core/kinematics/kinematics.h"
#include "core/planning/toss_plan.h"
#include "core/execution/miss_reason.h"
#include "core/execution/toss_execution.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

Eigen::VectorXd InitialQ(const LoadedScene& loaded) { return InitialPositions(loaded.scene, loaded.robot); }

class TossPlanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedScene(LoadSceneFile(kScenePath));
    TossPlanOptions options;
    plan_ = new TossPlan(PlanToss(loaded_->scene, loaded_->robot, InitialQ(*loaded_), options));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete loaded_;
  }
  static LoadedScene* loaded_;
  static TossPlan* plan_;
};
LoadedScene* TossPlanTest::loaded_ = nullptr;
TossPlan* TossPlanTest::plan_ = nullptr;

TEST_F(TossPlanTest, ThrowEndsAtThePlannedReleaseVelocity) {
  const TossPlan& p = *plan_;
  const ThrowPlan& t = p.throw_plan;
  const JointTrajectory traj = p.Trajectory(loaded_->robot);
  const JointSample s = traj.Sample(p.release_time_s);
  Eigen::VectorXd q = t.q_release, qd = Eigen::VectorXd::Zero(q.size());
  for (int i = 0; i < traj.num_joints(); ++i) {
    q(traj.q_indices()[i]) = s.q(i);
    qd(traj.q_indices()[i]) = s.qd(i);
  }
  // Independent of the planner: FK and Jacobian of the held ring frame.
  const auto J = ComputeGeometricJacobian(loaded_->robot, q, p.grasp.held_in_hand.link,
                                          p.grasp.held_in_hand.X_LF.translation(), loaded_->scene.robot.X_WBase);
  const Eigen::Vector3d v_W = (J * qd).head<3>();
  EXPECT_LT((v_W - t.v_release_W).norm(), 1e-9);
  const Eigen::Isometry3d X_WRing = ComputeLinkPose(loaded_->robot, q, p.grasp.held_in_hand.link,
                                                    loaded_->scene.robot.X_WBase) * p.grasp.held_in_hand.X_LF;
  EXPECT_LT((X_WRing.translation() - t.X_WHeld_release.translation()).norm(), 1e-9);
  // Level release, ring flat.
  EXPECT_NEAR(t.v_release_W.z(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(t.X_WHeld_release.linear().col(2).z()), 1.0, 1e-6);
}

TEST_F(TossPlanTest, ConstantAccelerationMatchesTheConstantVelocityDerivation) {
  const TossPlan& p = *plan_;
  const ThrowCircle& c = *p.throw_plan.circle;
  EXPECT_NEAR(c.constant_acceleration_duration_s, 2.0 * c.constant_velocity_duration_s, 1e-12);
  const int j = loaded_->robot.joints()[loaded_->robot.GetJointIndex(c.joint_name)].q_index;
  const double q0 = p.throw_plan.q_start(j);
  const double rate = c.joint_rate_rad_s;
  auto cv = [&](double t) { return Eigen::VectorXd::Constant(1, q0 + rate * t); };
  const JointTrajectory traj = p.Trajectory(loaded_->robot);
  int col = -1;
  for (int i = 0; i < traj.num_joints(); ++i) {
    if (traj.q_indices()[i] == j) col = i;
  }
  ASSERT_GE(col, 0);
  // Same end points: the cv trajectory ends where the release is.
  EXPECT_NEAR(cv(c.constant_velocity_duration_s)(0), p.throw_plan.q_release(j), 1e-12);
  for (double f : {0.0, 0.1, 0.37, 0.5, 0.8, 1.0}) {
    const double t = f * c.constant_acceleration_duration_s;
    const double expected = ConstantAccelerationFromConstantVelocity(cv, c.constant_velocity_duration_s, t)(0);
    const JointSample s = traj.Sample(p.throw_start_time_s + t);
    EXPECT_NEAR(s.q(col), expected, 1e-9) << "at " << t << " s into the throw";
  }
  // Zero start speed, release at the cv rate.
  EXPECT_NEAR(traj.Sample(p.throw_start_time_s).qd(col), 0.0, 1e-12);
  EXPECT_NEAR(traj.Sample(p.release_time_s).qd(col), rate, 1e-9);
}

TEST_F(TossPlanTest, TangentPassesThroughThePeg) {
  const ThrowCircle& c = *plan_->throw_plan.circle;
  EXPECT_LT(c.tangent_miss_m, 1e-9);
  EXPECT_GT(c.tangent_length_m, 0.0);
  // The ring's velocity is tangent to its circle: perpendicular to the radius.
  const Eigen::Vector3d radius = c.p_release_W - c.centre_W;
  EXPECT_NEAR(radius.normalized().dot(plan_->throw_plan.v_release_W.normalized()), 0.0, 1e-9);
  EXPECT_NEAR(radius.norm(), c.radius_m, 1e-9);
}

TEST_F(TossPlanTest, EveryJointStaysWithinItsLimits) {
  EXPECT_FALSE(plan_->limit_violation.has_value());
  EXPECT_FALSE(plan_->Trajectory(loaded_->robot).CheckLimits(loaded_->robot, 1e-4).has_value());
}

TEST_F(TossPlanTest, FollowThroughKeepsTheHandOffTheFlyingRing) {
  EXPECT_GT(plan_->follow_through_clearance_m, 0.0);
}

TEST_F(TossPlanTest, PredictedDiscreteFlightReachesThePegTop) {
  ASSERT_TRUE(plan_->predicted.crossing.has_value());
  EXPECT_LT(plan_->predicted.landing_error_m, 1e-4);
}

TEST_F(TossPlanTest, IdealGraspLandsWithinOneCentimetre) {
  PhysicsWorld world(loaded_->scene, loaded_->robot, InitialQ(*loaded_), PhysicsSettings{});
  ExecutionOptions o;
  o.ideal_grasp = true;
  const ExecutionReport r = ExecuteTossPlan(world, loaded_->scene, loaded_->robot, *plan_, o);
  EXPECT_TRUE(r.released);
  EXPECT_NEAR(r.release_time_s, plan_->release_time_s, 1e-9);
  EXPECT_LT(r.landing_error_m, 0.01);
  EXPECT_TRUE(r.over_peg.over_peg) << r.over_peg.reason;
  EXPECT_FALSE(r.robot_touched_after_release) << r.robot_touch_link << " at " << r.robot_touch_time_s;
}

TEST_F(TossPlanTest, RealGraspLandsOverThePeg) {
  PhysicsWorld world(loaded_->scene, loaded_->robot, InitialQ(*loaded_), PhysicsSettings{});
  const ExecutionReport r = ExecuteTossPlan(world, loaded_->scene, loaded_->robot, *plan_, {});
  EXPECT_TRUE(r.released);
  EXPECT_FALSE(r.dropped_early);
  EXPECT_FALSE(r.robot_touched_after_release) << r.robot_touch_link << " at " << r.robot_touch_time_s;
  EXPECT_LT(r.max_slip_m, 0.005);
  EXPECT_TRUE(r.over_peg.over_peg) << r.over_peg.reason;
}

// The flattened and dented rings (the study's variations), real grasp: held by the faces of
// their flats or notch, which the contact model must not reduce to one point per pad (a point at
// a different corner of each face made the squeeze a couple and threw the ring 8-12 cm off).
TEST(ProfileTossTest, FlatAndDentedRingsLandOverThePegWithTheRealGrasp) {
  for (const char* scene : {"/scenes/ring_toss_flat.yaml", "/scenes/ring_toss_dented.yaml"}) {
    SCOPED_TRACE(scene);
    const LoadedScene loaded = LoadSceneFile(std::string(RINGTOSS_SOURCE_DIR) + scene);
    TossPlanOptions options;
    options.min_clearance_m = loaded.scene.min_clearance_m;  // the dented scene's is 5 mm
    const TossPlan plan = PlanToss(loaded.scene, loaded.robot, InitialQ(loaded), options);
    PhysicsWorld world(loaded.scene, loaded.robot, InitialQ(loaded), PhysicsSettings{});
    const ExecutionReport r = ExecuteTossPlan(world, loaded.scene, loaded.robot, plan, {});
    EXPECT_TRUE(r.success()) << MissReason(plan, r);
    EXPECT_TRUE(r.released);
    EXPECT_FALSE(r.robot_touched_after_release) << r.robot_touch_link;
    EXPECT_LT(r.max_slip_m, 0.005);
    EXPECT_LT(r.landing_error_m, 0.01);
    EXPECT_TRUE(r.over_peg.over_peg) << r.over_peg.reason;
  }
}

// The inverted game (scenes/inverted_toss.yaml): the same planner holds the peg across its side
// and aims its centre of mass at the ring-top centre; the ideal grasp lands within 1 cm and in
// the ring, the real grasp in the ring, cleanly released.
TEST(InvertedTossTest, PegLandsInTheRing) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/inverted_toss.yaml");
  TossPlanOptions options;
  const TossPlan plan = PlanToss(loaded.scene, loaded.robot, InitialQ(loaded), options);
  EXPECT_LT((plan.p_goal_W - RingTopCentre(loaded.scene.ring, loaded.scene.gravity_W)).norm(), 1e-12);
  EXPECT_LT(plan.predicted.landing_error_m, 1e-4);
  // Released upright (the peg's axis, H's z, vertical) and level.
  EXPECT_NEAR(std::abs(plan.throw_plan.X_WHeld_release.linear().col(2).z()), 1.0, 1e-6);
  EXPECT_NEAR(plan.throw_plan.v_release_W.z(), 0.0, 1e-9);
  EXPECT_FALSE(plan.limit_violation.has_value());
  for (const bool ideal : {true, false}) {
    PhysicsWorld world(loaded.scene, loaded.robot, InitialQ(loaded), PhysicsSettings{});
    ExecutionOptions o;
    o.ideal_grasp = ideal;
    const ExecutionReport r = ExecuteTossPlan(world, loaded.scene, loaded.robot, plan, o);
    SCOPED_TRACE(ideal ? "ideal grasp" : "real grasp");
    EXPECT_EQ(world.roles().thrown, SceneBody::kPeg);
    EXPECT_TRUE(r.released);
    EXPECT_FALSE(r.dropped_early);
    EXPECT_FALSE(r.robot_touched_after_release) << r.robot_touch_link;
    EXPECT_LT(r.landing_error_m, ideal ? 0.01 : 0.05);
    EXPECT_TRUE(r.on_target()) << r.target_reason();
    EXPECT_TRUE(r.in_ring.in_ring);
  }
}

}  // namespace
}  // namespace ringtoss
