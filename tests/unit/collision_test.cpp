// The planner's collision model and clearance check on cases whose answer is known: a ball on two
// slides against a box, a cylinder and the ground (distances in closed form); a motion that
// drives the iiwa into the platform (the pair and the time, against a dense scan); a ball that
// passes through the peg between two samples (caught, where a sampled check misses it); the
// allowed pairs; and OMPL's transit move around the platform (every piece clear on a dense scan).

#include <gtest/gtest.h>

#include <cmath>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "core/kinematics/kinematics.h"
#include "core/planning/transit_planner.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

// A ball of radius 0.05 m at (x, 0, 0.5 + z): two prismatic slides.
const char* const kSliderUrdf = R"(<robot name="slider">
  <link name="base"/>
  <joint name="x" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" velocity="20" effort="100"/></joint>
  <link name="carriage"/>
  <joint name="z" type="prismatic"><parent link="carriage"/><child link="ball"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="20" effort="100"/></joint>
  <link name="ball"><collision><origin xyz="0 0 0.5"/><geometry><sphere radius="0.05"/></geometry></collision></link>
</robot>)";

Scene SliderScene() {
  Scene scene;
  scene.platform.size_m = {0.3, 0.08, 0.4};
  scene.platform.X_WBox.translation() = Eigen::Vector3d(0.6, 0.0, 0.2);  // top at 0.4 m, x in [0.45, 0.75]
  scene.peg.radius_m = 0.02;
  scene.peg.length_m = 0.25;
  scene.peg.X_WCylinder.translation() = Eigen::Vector3d(1.5, 0.0, 0.125);  // top at 0.25 m
  scene.ring.X_WRing.translation() = Eigen::Vector3d(-1.5, 1.5, 0.03);    // far away, on the ground
  return scene;
}

struct Slider {
  Scene scene = SliderScene();
  RobotModel robot = RobotModel::FromUrdfString(kSliderUrdf, "slider.urdf");
  CollisionModel model{scene, robot};
  int ball() const { return *model.BodyOfLink(robot.GetLinkIndex("ball")); }
  int body(const std::string& name) const {
    for (size_t i = 0; i < model.bodies().size(); ++i) {
      if (model.bodies()[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }
  double Distance(double x, double z, const std::string& other) const {
    const Eigen::Isometry3d X_WBall = ComputeLinkPose(robot, Eigen::Vector2d(x, z), robot.GetLinkIndex("ball"));
    const int o = body(other);
    return model.Distance(ball(), X_WBall, o, model.scene_pose(o)).distance_m;
  }
};

TEST(CollisionModelTest, DistancesInClosedForm) {
  const Slider s;
  // Above the platform's top: centre height 0.5 + z, minus the radius, minus the top.
  EXPECT_NEAR(s.Distance(0.6, -0.02, "platform"), 0.5 - 0.02 - 0.05 - 0.4, 2e-4);
  // Sunk 5 cm into it (EPA's depth).
  EXPECT_NEAR(s.Distance(0.6, -0.10, "platform"), -0.05, 2e-4);
  // Beside it: the ball's centre 0.1 m from the x = 0.75 face at the top's height.
  EXPECT_NEAR(s.Distance(0.85, -0.1, "platform"), 0.1 - 0.05, 2e-4);
  // Above the peg's top (0.25 m), and beside its side.
  EXPECT_NEAR(s.Distance(1.5, -0.1, "peg"), 0.4 - 0.05 - 0.25, 2e-4);
  EXPECT_NEAR(s.Distance(1.3, -0.3, "peg"), 0.2 - 0.02 - 0.05, 2e-4);
  // The ground: exact (a support point, no margin).
  EXPECT_NEAR(s.Distance(0.0, -0.3, "ground"), 0.2 - 0.05, 1e-12);
  EXPECT_NEAR(s.Distance(0.0, -0.48, "ground"), -0.03, 1e-12);
}

// The ball's motion from (x0, z0) to (x1, z1) at constant velocity over duration_s.
JointTrajectory Line(const RobotModel& robot, Eigen::Vector2d a, Eigen::Vector2d b, double duration_s) {
  TrajectoryKnot k0, k1;
  k0.t_s = 0.0;
  k0.q = a;
  k0.qd = (b - a) / duration_s;
  k1.t_s = duration_s;
  k1.q = b;
  k1.qd = k0.qd;
  return JointTrajectory(robot, {"x", "z"}, {k0, k1});
}

MotionToCheck Motion(const JointTrajectory& traj, double step_s, double threshold_m) {
  MotionToCheck m;
  m.arm = &traj;
  m.q_other = Eigen::Vector2d::Zero();
  m.segments = {{"move", traj.start_time_s(), traj.end_time_s()}};
  m.time_step_s = step_s;
  m.threshold_m = threshold_m;
  return m;
}

TEST(MotionClearanceTest, CatchesABallPassingThroughThePegBetweenTwoSamples) {
  const Slider s;
  // 10 m/s along x at height 0.2 m (below the peg's top): it overlaps the peg for 14 ms, between
  // the samples at 0 and 0.1 s of a 0.1 s step.
  const JointTrajectory traj = Line(s.robot, {1.0, -0.3}, {2.0, -0.3}, 0.1);
  // A sampled check at the step sees nothing.
  double sampled_min = 1e9;
  for (double t : {0.0, 0.1}) {
    const JointSample q = traj.Sample(t);
    sampled_min = std::min(sampled_min, s.Distance(q.q(0), q.q(1), "peg"));
  }
  ASSERT_GT(sampled_min, 0.4);
  const ClearanceReport r = CheckMotionClearance(s.model, s.robot, Motion(traj, 0.1, 0.01));
  ASSERT_TRUE(r.first_violation.found());
  EXPECT_EQ(r.first_violation.name_a, "ball");
  EXPECT_EQ(r.first_violation.name_b, "peg");
  // It enters the 1 cm margin where the centre is 0.08 m before the peg's axis: x = 1.42.
  EXPECT_NEAR(r.first_violation.t_s, (1.42 - 1.0) / 10.0, 2e-4);
  EXPECT_LT(r.min.distance_m, 0.01);
}

TEST(MotionClearanceTest, ReportsTheNearestPassAndStaysQuietWhenClear) {
  const Slider s;
  // Over the platform's top with 3 cm to spare: clear at a 1 cm threshold, the minimum is the pass.
  const JointTrajectory traj = Line(s.robot, {0.0, -0.02}, {1.0, -0.02}, 2.0);
  const ClearanceReport r = CheckMotionClearance(s.model, s.robot, Motion(traj, 0.001, 0.01));
  EXPECT_FALSE(r.first_violation.found());
  EXPECT_EQ(r.min.name_b, "platform");
  EXPECT_NEAR(r.min.distance_m, 0.03, 2e-4);
  // Far fewer queries than a check of every pair at every step (2000 steps).
  EXPECT_LT(r.distance_queries, 2000);
}

TEST(MotionClearanceTest, DrivesTheIiwaIntoThePlatform) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const RobotModel& robot = loaded.robot;
  const CollisionModel model(loaded.scene, robot);
  const Eigen::VectorXd q0 = InitialPositions(loaded.scene, robot);
  // Joint 2 forward to 90°, elbow straight: the arm lies along +x at the shoulder's height
  // (0.36 m), through the platform (top 0.40 m, from x = 0.45 m).
  Eigen::VectorXd q1 = q0;
  q1(robot.joints()[robot.GetJointIndex("iiwa_joint_2")].q_index) = M_PI / 2;
  q1(robot.joints()[robot.GetJointIndex("iiwa_joint_4")].q_index) = 0.0;
  std::vector<std::string> names;
  std::vector<int> arm;
  for (int k = 0; k < 7; ++k) {
    names.push_back(robot.joints()[robot.movable_joints()[k]].name);
    arm.push_back(k);
  }
  TrajectoryKnot a, b;
  a.t_s = 0.0;
  a.q = q0.head(7);
  b.t_s = 2.0;
  b.q = q1.head(7);
  const JointTrajectory traj(robot, names, {a, b});
  MotionToCheck m;
  m.arm = &traj;
  m.q_other = q0;
  m.segments = {{"into-the-platform", 0.0, 2.0}};
  m.X_WBase = loaded.scene.robot.X_WBase;
  m.time_step_s = 0.001;
  m.threshold_m = 0.0;
  const ClearanceReport r = CheckMotionClearance(model, robot, m);
  ASSERT_TRUE(r.first_violation.found());
  EXPECT_EQ(r.first_violation.name_b, "platform");
  EXPECT_LT(r.min.distance_m, -0.01);
  // A dense scan of every pair (0.1 ms) finds the first contact at the same time.
  double t_first = -1.0;
  for (double t = 0.0; t <= 2.0 && t_first < 0.0; t += 1e-4) {
    Eigen::VectorXd q = q0;
    q.head(7) = traj.Sample(t).q;
    ConfigurationQuery query;
    query.thrown = false;
    if (ConfigurationClearance(model, robot, q, m.X_WBase, query).distance_m < 0.0) t_first = t;
  }
  ASSERT_GT(t_first, 0.0);
  EXPECT_NEAR(r.first_violation.t_s, t_first, 1.5e-3);
}

TEST(CollisionModelTest, AllowedPairsOfTheIiwa) {
  const LoadedScene loaded = LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml");
  const CollisionModel model(loaded.scene, loaded.robot);
  auto allowed = [&](const std::string& a, const std::string& b) {
    const auto& bodies = model.bodies();
    int ia = -1, ib = -1;
    for (size_t i = 0; i < bodies.size(); ++i) {
      if (bodies[i].name == a) ia = static_cast<int>(i);
      if (bodies[i].name == b) ib = static_cast<int>(i);
    }
    return ia >= 0 && ib >= 0 && model.IsAllowed(ia, ib);
  };
  EXPECT_TRUE(allowed("iiwa_link_0", "iiwa_link_1"));
  EXPECT_TRUE(allowed("iiwa_link_6", "iiwa_link_7"));
  EXPECT_TRUE(allowed("iiwa_link_7", "wsg_body"));  // through fixed joints
  EXPECT_TRUE(allowed("wsg_body", "wsg_finger_left"));
  EXPECT_TRUE(allowed("iiwa_link_0", "ground"));
  EXPECT_FALSE(allowed("iiwa_link_1", "ground"));
  EXPECT_FALSE(allowed("iiwa_link_2", "iiwa_link_7"));
  EXPECT_FALSE(allowed("iiwa_link_4", "platform"));
  // The scene's start pose is clear.
  ConfigurationQuery query;
  const ClearanceEvent now = ConfigurationClearance(model, loaded.robot, InitialPositions(loaded.scene, loaded.robot),
                                                    loaded.scene.robot.X_WBase, query);
  EXPECT_GT(now.distance_m, 0.01);
}

TEST(TransitPlannerTest, GoesOverThePlatform) {
  const Slider s;
  TransitQuery q;
  q.model = &s.model;
  q.robot = &s.robot;
  q.arm_q_indices = {0, 1};
  q.q_from = Eigen::Vector2d(0.2, -0.2);  // beside the platform, below its top
  q.q_to = Eigen::Vector2d(1.0, -0.2);
  q.min_clearance_m = 0.01;
  EXPECT_FALSE(TransitMoveClear(q, q.q_from, q.q_to));
  const std::optional<TransitResult> r = PlanTransit(q);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->direct);
  ASSERT_GE(r->waypoints_arm.size(), 3u);
  EXPECT_LT((r->waypoints_arm.front() - q.q_from).norm(), 1e-12);
  EXPECT_LT((r->waypoints_arm.back() - q.q_to).norm(), 1e-12);
  // Every piece clear on a dense scan (0.5 mm of ball travel).
  for (size_t i = 1; i < r->waypoints_arm.size(); ++i) {
    const Eigen::VectorXd a = r->waypoints_arm[i - 1], b = r->waypoints_arm[i];
    const int n = static_cast<int>(std::ceil((b - a).norm() / 5e-4)) + 1;
    for (int k = 0; k <= n; ++k) {
      const Eigen::VectorXd p = a + (b - a) * (double(k) / n);
      EXPECT_GE(s.Distance(p(0), p(1), "platform"), 0.01 - 1e-4) << "piece " << i << " at " << p.transpose();
    }
  }
  // The same search twice gives the same path (seeded, counted, not timed).
  const std::optional<TransitResult> again = PlanTransit(q);
  ASSERT_TRUE(again);
  ASSERT_EQ(again->waypoints_arm.size(), r->waypoints_arm.size());
  for (size_t i = 0; i < r->waypoints_arm.size(); ++i) {
    EXPECT_EQ((again->waypoints_arm[i] - r->waypoints_arm[i]).norm(), 0.0);
  }
}

}  // namespace
}  // namespace ringtoss
