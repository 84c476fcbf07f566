// The direct solver's own contact rows (core/physics/direct_contact_rows.cpp, with Jacobians and
// responses from MultibodyResponse) against the rows Bullet builds for the same contacts, field
// by field, while the gripper closes on the ring, holds it and swings it.

#include <gtest/gtest.h>

#include <cmath>

#include "core/grasp/grasp_geometry.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene_state.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {
namespace {

const std::string kScene = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

TEST(DirectContactRowsTest, EveryFieldMatchesBulletsRowsWhileGraspingAndSwinging) {
  SceneState state = SceneState::LoadFile(kScene);
  Eigen::VectorXd q = state.q();
  q(0) = -M_PI / 2;
  q(7) = q(8) = 0.0255;
  state.SetPositions(q);
  PhysicsSettings settings;
  PhysicsWorld world(state.scene(), state.robot(), state.q(), settings);
  world.SetBodyPose(SceneBody::kRing, RingPoseBetweenPads(state.robot(), q, state.scene().robot.X_WBase, state.scene().ring));
  world.SetCheckContactRows(true);
  world.CloseGripper();
  world.Step(700);  // closing, then squeezing
  const long long held_rows = world.contact_row_check().rows;
  std::vector<TrajectoryKnot> knots(3);
  for (int i = 0; i < 3; ++i) {
    knots[i].t_s = 0.5 * i;
    knots[i].q = Eigen::VectorXd::Constant(1, q(0) + (i == 1 ? 0.5 : 0.0));
  }
  world.FollowTrajectory(JointTrajectory(state.robot(), {"iiwa_joint_1"}, std::move(knots)));
  world.Step(1000);
  const PhysicsWorld::ContactRowCheck check = world.contact_row_check();
  EXPECT_GT(held_rows, 700);           // every step of the pinch had rows
  EXPECT_GT(check.rows, held_rows + 1000);
  EXPECT_LT(check.max_difference, 1e-9) << check.rows << " rows";
  EXPECT_TRUE(world.Touches(SceneBody::kRing, SceneBody::kRobot));
}

}  // namespace
}  // namespace ringtoss
