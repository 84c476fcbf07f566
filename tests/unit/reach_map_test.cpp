// The reach map: the scene's own peg is reachable by the circular strategy, a peg 2 m out is not
// (joint 1 would have to turn faster than its limit: the tangent speed grows with the distance),
// the grid is laid out as documented, and the map does not depend on the thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/flight/flight.h"
#include "core/analysis/reach_map.h"
#include "core/errors.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";
constexpr double kDeg = std::numbers::pi / 180.0;

ReachOptions Options(ReachGrid grid, std::vector<ThrowStrategy> strategies) {
  ReachOptions o;
  o.grid = grid;
  o.strategies = std::move(strategies);
  o.plan.sampled = ReachSampledOptions();
  return o;
}

TEST(ReachMapTest, TheScenesPegIsReachableAndOneTwoMetresOutIsNot) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Scene& scene = loaded.scene;
  // The default scene's peg stands at (0, 0.70): 0.70 m from the base at 90 deg.
  const Eigen::Vector3d peg = scene.peg.X_WCylinder.translation();
  ASSERT_NEAR(std::hypot(peg.x(), peg.y()), 0.70, 1e-12);
  const ReachGrid grid{.distance_min_m = 0.70, .distance_max_m = 2.0, .distance_steps = 2,
                       .azimuth_min_rad = 90 * kDeg, .azimuth_max_rad = 90 * kDeg, .azimuth_steps = 1};
  const ReachMap map = ComputeReachMap(scene, loaded.robot, InitialPositions(scene, loaded.robot),
                                       Options(grid, {ThrowStrategy::kCircular}), WorkControl{.threads = 2});
  ASSERT_EQ(map.cells.size(), 2u);
  const ReachCell& near = map.cells[0];
  const ReachCell& far = map.cells[1];
  // The cells' targets: at the distance and azimuth, at the peg's own height.
  EXPECT_NEAR(near.p_target_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(near.p_target_W.y(), 0.70, 1e-12);
  EXPECT_NEAR(far.p_target_W.y(), 2.0, 1e-12);
  EXPECT_EQ(near.p_target_W.z(), peg.z());
  EXPECT_TRUE(near.results[0].reachable) << near.results[0].reason;
  EXPECT_EQ(near.results[0].category, "ok");
  EXPECT_LE(near.results[0].landing_error_m, map.hit_tolerance_m);
  EXPECT_FALSE(far.results[0].reachable);
  EXPECT_FALSE(far.results[0].reason.empty());
  EXPECT_NE(far.results[0].category, "other") << far.results[0].reason;
  EXPECT_EQ(map.Reachable(0), 1);
  // Independent truth for the far cell: a level release from the highest circle (1.0 m) to the
  // 0.25 m peg top lasts T = sqrt(2 * 0.75 / g) (minus the discrete flight's h/2), and the ring
  // must cover the tangent sqrt(d^2 - rho^2) >= sqrt(4 - 0.75^2) m in it at rho <= 0.75 m from the
  // axis: joint 1 would turn at least that speed / 0.75 m, over its 1.4835 rad/s.
  const double T = std::sqrt(2 * 0.75 / 9.81);
  const double rate = std::sqrt(4.0 - 0.75 * 0.75) / T / 0.75;
  EXPECT_GT(rate, 1.4835);
  EXPECT_EQ(far.results[0].category, "joint velocity limit") << far.results[0].reason;
}

TEST(ReachMapTest, ResultsDoNotDependOnTheThreadCount) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Scene& scene = loaded.scene;
  const Eigen::VectorXd q = InitialPositions(scene, loaded.robot);
  const ReachGrid grid{.distance_min_m = 0.6, .distance_max_m = 1.0, .distance_steps = 3,
                       .azimuth_min_rad = 80 * kDeg, .azimuth_max_rad = 100 * kDeg, .azimuth_steps = 2};
  const ReachOptions options = Options(grid, {ThrowStrategy::kCircular, ThrowStrategy::kSampled});
  const ReachMap one = ComputeReachMap(scene, loaded.robot, q, options, WorkControl{.threads = 1});
  const ReachMap three = ComputeReachMap(scene, loaded.robot, q, options, WorkControl{.threads = 3});
  ASSERT_EQ(one.cells.size(), 6u);
  ASSERT_EQ(three.cells.size(), one.cells.size());
  int reachable = 0;
  for (std::size_t i = 0; i < one.cells.size(); ++i) {
    ASSERT_EQ(one.cells[i].results.size(), 2u);
    EXPECT_EQ(one.cells[i].p_target_W, three.cells[i].p_target_W);
    for (std::size_t s = 0; s < 2; ++s) {
      const ReachResult& a = one.cells[i].results[s];
      const ReachResult& b = three.cells[i].results[s];
      EXPECT_EQ(a.reachable, b.reachable) << i << " " << s;
      EXPECT_EQ(a.category, b.category) << i << " " << s;
      EXPECT_EQ(a.reason, b.reason) << i << " " << s;
      if (!std::isnan(a.landing_error_m) || !std::isnan(b.landing_error_m)) {
        EXPECT_EQ(a.landing_error_m, b.landing_error_m) << i << " " << s;
      }
      EXPECT_NE(a.category, "not run");
      reachable += a.reachable;
    }
  }
  // Not a map where everything fails the same way: some cell is reachable, some is not.
  EXPECT_GT(reachable, 0);
  EXPECT_LT(reachable, 12);
  // Azimuth-major order.
  EXPECT_NEAR(one.cells[1].distance_m, 0.8, 1e-12);
  EXPECT_NEAR(one.cells[3].azimuth_rad, 100 * kDeg, 1e-12);
}

// 0.6 m at 30 deg lies 1e-16 m outside the planner's 0.6 m candidate circle: the tangent is 1e-8 m,
// and the throw would last 1.2e8 s (its limit check then never ended). The circle is now refused
// and the next one (0.55 m) hits the peg.
TEST(ReachMapTest, AGoalARoundingErrorOutsideACandidateCircleIsPlannedQuickly) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Scene& scene = loaded.scene;
  const ReachGrid grid{.distance_min_m = 0.6, .distance_max_m = 0.6, .distance_steps = 1,
                       .azimuth_min_rad = 30 * kDeg, .azimuth_max_rad = 30 * kDeg, .azimuth_steps = 1};
  const ReachMap map = ComputeReachMap(scene, loaded.robot, InitialPositions(scene, loaded.robot),
                                       Options(grid, {ThrowStrategy::kCircular}), WorkControl{.threads = 1});
  // (Before the fix this test never returned: the planner's own distance to the goal came out
  // 1e-16 m over 0.6 m here.)
  EXPECT_TRUE(map.cells[0].results[0].reachable) << map.cells[0].results[0].reason;
}

TEST(ReachMapTest, DefaultGridIsCentredOnThePegAndBadGridsAreRefused) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const ReachGrid g = DefaultReachGrid(loaded.scene);
  EXPECT_NEAR(g.azimuth_min_rad, 30 * kDeg, 1e-12);
  EXPECT_NEAR(g.azimuth_max_rad, 150 * kDeg, 1e-12);
  EXPECT_EQ(g.distance_min_m, 0.3);
  EXPECT_EQ(g.distance_max_m, 1.3);
  EXPECT_NO_THROW(ValidateReachGrid(g));
  ReachGrid bad = g;
  bad.distance_min_m = 2.0;
  EXPECT_THROW(ValidateReachGrid(bad), InputError);
  bad = g;
  bad.azimuth_steps = 0;
  EXPECT_THROW(ValidateReachGrid(bad), InputError);
  bad = g;
  bad.distance_min_m = -0.1;
  EXPECT_THROW(ValidateReachGrid(bad), InputError);
  bad = g;
  bad.distance_steps = 1;  // 0.3 != 1.3
  EXPECT_THROW(ValidateReachGrid(bad), InputError);
  bad = g;
  bad.azimuth_max_rad = std::nan("");
  EXPECT_THROW(ValidateReachGrid(bad), InputError);
}

// Categories come from the planners' failure codes, not from their words: cells whose reason is
// known without planning. A goal 0.3 m from the axis lies inside every candidate circle (radii
// 0.45-0.75 m); a goal 2 m out needs joint 1 faster than its limit (the test above bounds it).
TEST(ReachMapTest, CategoriesAreThePlannersFailureCodes) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Scene& scene = loaded.scene;
  const ReachGrid grid{.distance_min_m = 0.3, .distance_max_m = 2.0, .distance_steps = 2,
                       .azimuth_min_rad = 90 * kDeg, .azimuth_max_rad = 90 * kDeg, .azimuth_steps = 1};
  const ReachMap map = ComputeReachMap(scene, loaded.robot, InitialPositions(scene, loaded.robot),
                                       Options(grid, {ThrowStrategy::kCircular}), WorkControl{.threads = 2});
  ASSERT_EQ(map.cells.size(), 2u);
  EXPECT_EQ(map.cells[0].results[0].category, PlanFailureName(PlanFailure::kGoalTooClose))
      << map.cells[0].results[0].reason;
  EXPECT_EQ(map.cells[1].results[0].category, PlanFailureName(PlanFailure::kVelocityLimit))
      << map.cells[1].results[0].reason;
}

TEST(ReachMapTest, EveryFailureCodeHasItsOwnName) {
  const PlanFailure all[] = {PlanFailure::kOther,         PlanFailure::kClearance,         PlanFailure::kGoalTooClose,
                             PlanFailure::kGoalTooHigh,   PlanFailure::kOutOfReach,        PlanFailure::kAccelerationLimit,
                             PlanFailure::kVelocityLimit, PlanFailure::kNoRoomToStop,      PlanFailure::kPositionLimit,
                             PlanFailure::kNoTrajectory,  PlanFailure::kTimeBudget,        PlanFailure::kAirUnreachable,
                             PlanFailure::kBeyondEnvelope};
  for (PlanFailure a : all) {
    for (PlanFailure b : all) {
      if (a != b) {
        EXPECT_STRNE(PlanFailureName(a), PlanFailureName(b));
      }
    }
  }
}

// The planners' throws against the throwing envelope: every reachable cell lies inside the bound at
// its azimuth, and the map's curve holds every grid azimuth, in order, half a step beyond each end.
TEST(ReachMapTest, PlannedLandingsStayInsideTheEnvelope) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Scene& scene = loaded.scene;
  const ReachGrid grid{.distance_min_m = 0.6, .distance_max_m = 0.9, .distance_steps = 3,
                       .azimuth_min_rad = 80 * kDeg, .azimuth_max_rad = 100 * kDeg, .azimuth_steps = 2};
  ReachOptions options = Options(grid, {ThrowStrategy::kCircular, ThrowStrategy::kSampled});
  options.envelope_options.samples = 1000;
  const ReachMap map =
      ComputeReachMap(scene, loaded.robot, InitialPositions(scene, loaded.robot), options, WorkControl{.threads = 2});
  ASSERT_GE(map.envelope.size(), 3u);
  EXPECT_NEAR(map.envelope.front().azimuth_rad, 70 * kDeg, 1e-12);
  EXPECT_NEAR(map.envelope.back().azimuth_rad, 110 * kDeg, 1e-12);
  int reachable = 0;
  for (const ReachCell& cell : map.cells) {
    const auto at = std::find_if(map.envelope.begin(), map.envelope.end(),
                                 [&](const EnvelopeBound& b) { return b.azimuth_rad == cell.azimuth_rad; });
    ASSERT_NE(at, map.envelope.end()) << cell.azimuth_rad;
    for (const ReachResult& r : cell.results) {
      if (!r.reachable) continue;
      ++reachable;
      EXPECT_LT(cell.distance_m, at->bound_m);
    }
  }
  EXPECT_GE(reachable, 4);  // both strategies reach the default peg's neighbourhood
}

// A cell beyond the throwing envelope's bound (2.55 m at 90 deg on the default scene, 5 % margin)
// gets its own category, without running a planner.
TEST(ReachMapTest, ACellBeyondTheEnvelopeIsItsOwnCategory) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const ReachGrid grid{.distance_min_m = 3.0, .distance_max_m = 3.0, .distance_steps = 1,
                       .azimuth_min_rad = 90 * kDeg, .azimuth_max_rad = 90 * kDeg, .azimuth_steps = 1};
  const ReachMap map = ComputeReachMap(loaded.scene, loaded.robot, InitialPositions(loaded.scene, loaded.robot),
                                       Options(grid, {ThrowStrategy::kCircular, ThrowStrategy::kSampled}),
                                       WorkControl{.threads = 2});
  for (const ReachResult& r : map.cells[0].results) {
    EXPECT_EQ(r.category, PlanFailureName(PlanFailure::kBeyondEnvelope)) << r.reason;
    EXPECT_NE(r.reason.find("target 3.000 m from the base is beyond the throwing envelope's bound"), std::string::npos)
        << r.reason;
  }
}

}  // namespace
}  // namespace ringtoss
