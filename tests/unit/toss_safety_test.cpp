// What a robot owner checks on the default toss, on cases whose answer is known: the plan keeps
// its clearance along its whole length (the check's own report, and a dense scan of the executed
// reference); a welded ring slips nothing; the execution sees the arm pressed into the platform
// on purpose (the link, the body, a force) and sees nothing on the planned toss; a plan is
// refused with the pair, the time and the distance when the clearance asked for cannot be had.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "core/errors.h"
#include "core/execution/robot_contact_watch.h"
#include "core/execution/toss_execution.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/world_setup.h"
#include "core/planning/plan_clearance.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

class TossSafetyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedScene(LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml"));
    TossPlanOptions options;
    plan_ = new TossPlan(PlanToss(loaded_->scene, loaded_->robot, Q0(), options));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete loaded_;
  }
  static Eigen::VectorXd Q0() { return InitialPositions(loaded_->scene, loaded_->robot); }
  static LoadedScene* loaded_;
  static TossPlan* plan_;
};
LoadedScene* TossSafetyTest::loaded_ = nullptr;
TossPlan* TossSafetyTest::plan_ = nullptr;

TEST_F(TossSafetyTest, ThePlanKeepsItsClearanceOnADenseScan) {
  const TossPlan& p = *plan_;
  ASSERT_FALSE(p.clearance.first_violation.found());
  EXPECT_GE(p.clearance.min.distance_m, 0.01);
  ASSERT_EQ(p.clearance.segments.size(), p.segments.size());
  // Every 2 ms of the plan, every pair the check covers (the ring held from the close's end).
  const CollisionModel model(loaded_->scene, loaded_->robot);
  const JointTrajectory traj = p.Trajectory(loaded_->robot);
  const MotionToCheck m = TossPlanMotion(loaded_->scene, loaded_->robot, p, traj, Q0(), 0.01);
  double scan_min = 1e9;
  for (double t = 0.0; t < p.release_time_s; t += 0.002) {
    Eigen::VectorXd q = Q0();
    const JointSample s = traj.Sample(t);
    for (int j = 0; j < traj.num_joints(); ++j) q(traj.q_indices()[j]) = s.q(j);
    ConfigurationQuery query;
    // Before the lift the fingers straddle the ring and it rests on the platform, by design.
    query.thrown = t >= m.held->lifted_s;
    if (query.thrown) {
      query.X_WThrown = ComputeLinkPose(loaded_->robot, q, m.held->hand_link, m.X_WBase) * m.held->X_LH;
      query.thrown_touches_fingers = true;
    }
    if (t >= p.release_command_time_s) break;  // the fingers open: the flight check's business
    scan_min = std::min(scan_min, ConfigurationClearance(model, loaded_->robot, q, m.X_WBase, query).distance_m);
  }
  // The scan (with the fingers at q_start's) never goes below the check's threshold either.
  EXPECT_GE(scan_min, 0.01 - 1e-4);
}

TEST_F(TossSafetyTest, AWeldedRingSlipsNothingAndTheRobotTouchesNothing) {
  WorldSetup setup;
  const auto world = BuildWorld(loaded_->scene, loaded_->robot, Q0(), setup);
  ExecutionOptions options;
  options.ideal_grasp = true;
  const ExecutionReport r = ExecuteTossPlan(*world, loaded_->scene, loaded_->robot, *plan_, options);
  EXPECT_LT(r.max_slip_m, 1e-6);
  EXPECT_LT(r.max_slip_rotation_rad, 1e-6);
  EXPECT_TRUE(r.on_target());
  EXPECT_FALSE(r.robot_contacts.scene_contact);
  EXPECT_FALSE(r.robot_contacts.self_contact);
  EXPECT_TRUE(r.success());
}

TEST_F(TossSafetyTest, TheWatchSeesTheArmPressedIntoThePlatform) {
  const RobotModel& robot = loaded_->robot;
  WorldSetup setup;
  const auto world = BuildWorld(loaded_->scene, robot, Q0(), setup);
  // Joint 2 forward to 90°, the elbow straight: the arm comes down onto the platform.
  std::vector<std::string> names;
  for (int k = 0; k < 7; ++k) names.push_back(robot.joints()[robot.movable_joints()[k]].name);
  TrajectoryKnot a, b;
  a.t_s = 0.0;
  a.q = Q0().head(7);
  b.t_s = 2.0;
  b.q = a.q;
  b.q(robot.joints()[robot.GetJointIndex("iiwa_joint_2")].q_index) = M_PI / 2;
  b.q(robot.joints()[robot.GetJointIndex("iiwa_joint_4")].q_index) = 0.0;
  world->FollowTrajectory(JointTrajectory(robot, names, {a, b}));
  RobotContactWatch watch(loaded_->scene, robot);
  // Until 0.1 s after the first touch: then the arm, driven on into the platform, flails (measured
  // up to 45 rad/s; from 1.4 s on, about a third of the runs started within 1e-11 rad of Q0 exceed
  // the 50 rad/s blow-up check, before and after the multibody model's change of roundoff).
  for (int i = 0; i < 2500; ++i) {
    world->Step();
    watch.Observe(*world);
    if (watch.summary().scene_contact && world->time_s() > watch.summary().first_scene_time_s + 0.1) break;
  }
  const RobotContactSummary& c = watch.summary();
  ASSERT_TRUE(c.scene_contact);
  EXPECT_EQ(c.first_scene_body, "platform");
  EXPECT_EQ(c.first_scene_link.rfind("iiwa_link_", 0), 0u) << c.first_scene_link;
  EXPECT_GT(c.max_scene_force_N, 10.0);
  EXPECT_GT(c.first_scene_time_s, 0.1);
  EXPECT_LT(c.first_scene_time_s, 2.0);
}

TEST_F(TossSafetyTest, AClearanceThatCannotBeHadIsRefusedWithThePair) {
  TossPlanOptions options;
  options.min_clearance_m = 0.5;
  try {
    PlanToss(loaded_->scene, loaded_->robot, Q0(), options);
    FAIL() << "planned with 0.5 m of clearance";
  } catch (const PlanError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("minimum clearance 0.5 m"), std::string::npos) << what;
    EXPECT_NE(what.find(" m of "), std::string::npos) << what;
  }
  options.min_clearance_m = -0.1;
  EXPECT_THROW(PlanToss(loaded_->scene, loaded_->robot, Q0(), options), InputError);
}

}  // namespace
}  // namespace ringtoss
