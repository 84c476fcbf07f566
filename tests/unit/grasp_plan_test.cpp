// Grasp selection on the scene files: where the pads pinch, and that IK really puts them there.

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/grasp/grasp_geometry.h"
#include "core/planning/grasp_plan.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScenesDir = RINGTOSS_SOURCE_DIR "/scenes/";

Eigen::VectorXd InitialQ(const LoadedScene& loaded) { return InitialPositions(loaded.scene, loaded.robot); }

TEST(GraspPlanTest, PinchesTheTubeBesideThePlatformAndIkPutsThePadsThere) {
  const LoadedScene l = LoadSceneFile(kScenesDir + "ring_toss.yaml");
  const GraspPlan g = PlanGrasp(l.scene, l.robot, InitialQ(l));
  const Eigen::Isometry3d& X_WRing = l.scene.ring.X_WRing;
  // The held frame is the lying ring turned about its axis: same centre, same axis (up to sign).
  EXPECT_LT((g.X_WHeld_grasp.translation() - X_WRing.translation()).norm(), 1e-12);
  EXPECT_NEAR(std::abs(g.X_WHeld_grasp.linear().col(2).dot(X_WRing.linear().col(2))), 1.0, 1e-12);
  // The pinched point (the held frame's +x on the tube) lies off the beam by more than a pad's reach.
  const Eigen::Vector3d p_WPinch = g.X_WHeld_grasp * Eigen::Vector3d(l.scene.ring.major_radius_m, 0, 0);
  const Eigen::Vector3d p_B = l.scene.platform.X_WBox.inverse() * p_WPinch;
  const Eigen::Vector2d outside = (p_B.head<2>().cwiseAbs() - 0.5 * l.scene.platform.size_m.head<2>()).cwiseMax(0.0);
  EXPECT_GT(outside.norm(), 0.041 + 0.01 - 1e-12);
  // Independent of the planner: the pads at q_grasp, by FK, pinch the ring where it lies.
  Eigen::VectorXd q = g.q_grasp;
  const PadGeometry pads = ComputePadGeometry(l.robot, q, l.scene.robot.X_WBase);
  EXPECT_LT((pads.p_WMid - p_WPinch).norm(), 2e-5);
  EXPECT_NEAR(std::abs(pads.squeeze_W.dot(X_WRing.linear().col(2))), 1.0, 1e-5);
  // Pregrasp: backed off along the fingers (away from the ring's centre), same orientation.
  const Eigen::Vector3d back = g.X_WHeld_pregrasp.translation() - g.X_WHeld_grasp.translation();
  EXPECT_NEAR(back.norm(), GraspOptions{}.pregrasp_distance_m, 1e-12);
  EXPECT_NEAR(back.normalized().dot((p_WPinch - X_WRing.translation()).normalized()), 1.0, 1e-12);
  // Lift: straight up.
  EXPECT_LT((g.X_WHeld_lift.translation() - g.X_WHeld_grasp.translation() -
             Eigen::Vector3d(0, 0, GraspOptions{}.lift_height_m)).norm(), 1e-12);
  EXPECT_GT(g.open_width_m, g.held_width_m);
}

TEST(GraspPlanTest, TheDentedRingIsPinchedAtItsNotch) {
  const LoadedScene l = LoadSceneFile(kScenesDir + "ring_toss_dented.yaml");
  const GraspPlan g = PlanGrasp(l.scene, l.robot, InitialQ(l));
  EXPECT_EQ(g.azimuth_rad, 0.0);
}

TEST(GraspPlanTest, AnUnreachableRingIsReportedAsSuch) {
  LoadedScene l = LoadSceneFile(kScenesDir + "ring_toss.yaml");
  l.scene.ring.X_WRing.translation() = Eigen::Vector3d(2.5, 0, 0.43);
  l.scene.platform.X_WBox.translation() = Eigen::Vector3d(2.5, 0, 0.2);
  try {
    PlanGrasp(l.scene, l.robot, InitialQ(l));
    FAIL() << "expected a PlanError";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("no grasp of the ring is reachable"), std::string::npos) << e.what();
  }
}

TEST(GraspPlanTest, ARingOnTopOfAWidePlatformHasNoPinchPoint) {
  LoadedScene l = LoadSceneFile(kScenesDir + "ring_toss.yaml");
  l.scene.platform.size_m = Eigen::Vector3d(0.5, 0.5, 0.4);
  EXPECT_THROW(PlanGrasp(l.scene, l.robot, InitialQ(l)), PlanError);
}

}  // namespace
}  // namespace ringtoss
