// Sweeps and trials: value parsing and its errors, the Wilson interval against published values
// and its defining equation, the trial scenes' distribution, a trial against a direct plan +
// execute, and the thread count not changing a single bit of a sweep's numbers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "core/errors.h"
#include "core/execution/toss_execution.h"
#include "core/experiments/sweep.h"
#include "core/experiments/toss_trial.h"
#include "core/experiments/trials.h"
#include "core/physics/world_setup.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";
const char* const kInvertedPath = RINGTOSS_SOURCE_DIR "/scenes/inverted_toss.yaml";

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameResult(const TossTrialResult& a, const TossTrialResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.error, b.error);
  EXPECT_TRUE(SameBits(a.planned_landing_error_m, b.planned_landing_error_m));
  EXPECT_TRUE(SameBits(a.throw_joint_acceleration_rad_s2, b.throw_joint_acceleration_rad_s2));
  EXPECT_TRUE(SameBits(a.throw_travel_rad, b.throw_travel_rad));
  EXPECT_TRUE(SameBits(a.landing_error_m, b.landing_error_m)) << a.landing_error_m << " vs " << b.landing_error_m;
  EXPECT_EQ(a.on_target, b.on_target);
  EXPECT_TRUE(SameBits(a.max_slip_m, b.max_slip_m)) << a.max_slip_m << " vs " << b.max_slip_m;
  EXPECT_TRUE(SameBits(a.max_slip_rotation_rad, b.max_slip_rotation_rad));
  EXPECT_EQ(a.robot_touched_after_release, b.robot_touched_after_release);
  EXPECT_EQ(a.dropped_early, b.dropped_early);
  EXPECT_EQ(a.miss_reason, b.miss_reason);
}

TossTrialSetup DefaultSetup(bool ideal_grasp) {
  TossTrialSetup setup;
  setup.execution.ideal_grasp = ideal_grasp;
  return setup;
}

// --- Values ---

TEST(SweepValuesTest, ListAndRange) {
  const auto list = ParseSweepValues(SweepParameter::kFriction, {"0.5", "1", "2e0"});
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].number, 0.5);
  EXPECT_EQ(list[2].number, 2.0);
  const auto range = SweepRange(SweepParameter::kGripForce, 20, 80, 4);
  ASSERT_EQ(range.size(), 4u);
  EXPECT_EQ(range[0].number, 20.0);
  EXPECT_DOUBLE_EQ(range[1].number, 40.0);
  EXPECT_DOUBLE_EQ(range[2].number, 60.0);
  EXPECT_EQ(range[3].number, 80.0);
  const auto tenths = SweepRange(SweepParameter::kFriction, 0.1, 0.5, 5);
  EXPECT_EQ(tenths[2].number, 0.3);  // not 0.1 + 2 * 0.1 = 0.30000000000000004
  EXPECT_EQ(SweepValueText(SweepParameter::kFriction, tenths[2]), "0.3");
  const auto profiles = ParseSweepValues(SweepParameter::kProfile, {"round", "flat", "dented"});
  ASSERT_EQ(profiles.size(), 3u);
  EXPECT_EQ(*profiles[1].profile, RingProfile::kFlat);
  EXPECT_EQ(SweepValueText(SweepParameter::kProfile, profiles[2]), "dented");
  EXPECT_EQ(SweepValueText(SweepParameter::kTimeStep, ParseSweepValues(SweepParameter::kTimeStep, {"0.0005"})[0]), "0.0005");
  EXPECT_EQ(ParseSweepParameter("peg_distance"), SweepParameter::kPegDistance);
  EXPECT_EQ(ParseSweepParameter("travel_deg"), SweepParameter::kTravelDeg);
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepValuesTest, BadValuesNameWhatAndWhere) {
  EXPECT_NE(ErrorOf([] { ParseSweepParameter("frict"); }).find("unknown sweep parameter 'frict'"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kFriction, {"1", "nan"}); }).find("value 2 ('nan')"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kFriction, {"abc"}); }).find("finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kFriction, {"-1"}); }).find("friction must be >= 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kTimeStep, {"0"}); }).find("time_step must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kTravelDeg, {"721"}); }).find("<= 720"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kProfile, {"square"}); }).find("round, flat or dented"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepValues(SweepParameter::kFriction, {}); }).find("no values"), std::string::npos);
  EXPECT_NE(ErrorOf([] { SweepRange(SweepParameter::kFriction, 0, 1, 0); }).find("--steps must be 2.."),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { SweepRange(SweepParameter::kFriction, 0, 1, -3); }).find("got -3"), std::string::npos);
  EXPECT_NE(ErrorOf([] { SweepRange(SweepParameter::kFriction, 0, 1, 1); }).find("--steps"), std::string::npos);
  EXPECT_NE(ErrorOf([] { SweepRange(SweepParameter::kProfile, 0, 1, 3); }).find("profile takes names"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { SweepRange(SweepParameter::kFriction, -1, 1, 3); }).find("FROM: "), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepRange(SweepParameter::kProfile, {"0", "1"}, 2); }).find("profile takes names"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSweepRange(SweepParameter::kFriction, {"0", "1", "2"}, 3); }).find("two values"),
            std::string::npos);
  EXPECT_EQ(ParseSweepRange(SweepParameter::kFriction, {"0", "1"}, 3)[1].number, 0.5);
}

TEST(SweepValuesTest, SceneChecks) {
  const LoadedScene ring = LoadSceneFile(kScenePath);
  const LoadedScene inverted = LoadSceneFile(kInvertedPath);
  SweepValue big{.number = 1e5};
  EXPECT_NE(ErrorOf([&] { CheckSweepValue(SweepParameter::kGripForce, big, ring.scene, ring.robot); })
                .find("effort limit"),
            std::string::npos);
  SweepValue d{.number = 0.7};
  EXPECT_NE(ErrorOf([&] { CheckSweepValue(SweepParameter::kRingDistance, d, ring.scene, ring.robot); })
                .find("thrown object"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { CheckSweepValue(SweepParameter::kPegDistance, d, inverted.scene, inverted.robot); })
                .find("ring_distance"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { CheckSweepValue(SweepParameter::kRingDistance, d, inverted.scene, inverted.robot); }), "");
}

TEST(SweepValuesTest, MovingTheTargetKeepsItsHeightAndTheOtherCoordinate) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  Scene scene = loaded.scene;
  TossTrialSetup setup = DefaultSetup(false);
  const Eigen::Vector3d before = scene.peg.X_WCylinder.translation();
  ApplySweepValue(SweepParameter::kPegDistance, SweepValue{.number = 0.65}, scene, setup);
  const Eigen::Vector3d after = scene.peg.X_WCylinder.translation();
  EXPECT_NEAR(std::hypot(after.x(), after.y()), 0.65, 1e-15);
  EXPECT_NEAR(std::atan2(after.y(), after.x()), std::atan2(before.y(), before.x()), 1e-15);
  EXPECT_EQ(after.z(), before.z());
  ApplySweepValue(SweepParameter::kPegAzimuthDeg, SweepValue{.number = 45}, scene, setup);
  const Eigen::Vector3d turned = scene.peg.X_WCylinder.translation();
  EXPECT_NEAR(turned.x(), 0.65 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(turned.y(), 0.65 / std::sqrt(2.0), 1e-15);
  ApplySweepValue(SweepParameter::kTimeStep, SweepValue{.number = 0.0005}, scene, setup);
  // One value that the planner and the world both read.
  EXPECT_EQ(scene.simulation.time_step_s, 0.0005);
  ApplySweepValue(SweepParameter::kFriction, SweepValue{.number = 2}, scene, setup);
  EXPECT_EQ(setup.world.friction_overrides.at(SceneBody::kRobot).friction, 2.0);
}

// --- Wilson interval ---

TEST(WilsonIntervalTest, PublishedValues) {
  // Newcombe (1998), Statistics in Medicine 17:857, Table I (method 3, Wilson score, 95 %).
  Interval a = WilsonInterval(81, 263);
  EXPECT_NEAR(a.lo, 0.2553, 5e-5);
  EXPECT_NEAR(a.hi, 0.3662, 5e-5);
  Interval b = WilsonInterval(15, 148);
  EXPECT_NEAR(b.lo, 0.0624, 5e-5);
  EXPECT_NEAR(b.hi, 0.1605, 5e-5);
  Interval c = WilsonInterval(0, 20);
  EXPECT_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 0.1611, 5e-5);
  Interval d = WilsonInterval(1, 29);
  EXPECT_NEAR(d.lo, 0.0061, 5e-5);
  EXPECT_NEAR(d.hi, 0.1718, 5e-5);
}

TEST(WilsonIntervalTest, BoundsSolveTheScoreEquation) {
  // Each bound p satisfies (k/n - p)² = z² p (1 - p) / n.
  const double z = 1.959963984540054;
  for (auto [k, n] : {std::pair<std::size_t, std::size_t>{3, 10}, {50, 100}, {97, 100}, {1, 1000}}) {
    const Interval i = WilsonInterval(k, n);
    const double p_hat = static_cast<double>(k) / static_cast<double>(n);
    for (double p : {i.lo, i.hi}) {
      EXPECT_NEAR((p_hat - p) * (p_hat - p), z * z * p * (1 - p) / static_cast<double>(n), 1e-15);
    }
    EXPECT_LT(i.lo, p_hat);
    EXPECT_GT(i.hi, p_hat);
  }
}

// --- Trial scenes ---

TEST(TrialsTest, OffsetsAreSeededInTheBandAndUniformByArea) {
  const TrialBand band = DefaultTrialBand();
  const auto a = DrawTrialOffsets(band, 7, 20000);
  const auto b = DrawTrialOffsets(band, 7, 10);
  const auto c = DrawTrialOffsets(band, 8, 10);
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_TRUE(SameBits(a[i].distance_m, b[i].distance_m));
    EXPECT_TRUE(SameBits(a[i].azimuth_rad, b[i].azimuth_rad));
  }
  EXPECT_FALSE(SameBits(b[0].distance_m, c[0].distance_m));
  double sum_r2 = 0, sum_az = 0;
  for (const BaseOffset& o : a) {
    EXPECT_GE(o.distance_m, band.min_distance_m);
    EXPECT_LE(o.distance_m, band.max_distance_m);
    EXPECT_GE(o.azimuth_rad, band.min_azimuth_rad);
    EXPECT_LE(o.azimuth_rad, band.max_azimuth_rad);
    sum_r2 += o.distance_m * o.distance_m;
    sum_az += o.azimuth_rad;
  }
  // Uniform by area: r² uniform on [r_min², r_max²] (mean the midpoint, sd (hi-lo)/sqrt(12)),
  // azimuth uniform; 20000 samples: 5 standard errors.
  const double lo = band.min_distance_m * band.min_distance_m, hi = band.max_distance_m * band.max_distance_m;
  const double n = static_cast<double>(a.size());
  EXPECT_NEAR(sum_r2 / n, 0.5 * (lo + hi), 5 * (hi - lo) / std::sqrt(12 * n));
  const double span = band.max_azimuth_rad - band.min_azimuth_rad;
  EXPECT_NEAR(sum_az / n, band.min_azimuth_rad + 0.5 * span, 5 * span / std::sqrt(12 * n));
}

TEST(TrialsTest, SummaryCountsAndStatistics) {
  TrialsResult r;
  auto add = [&](TrialStatus status, double error, bool on_target, bool done = true) {
    TrialRecord t;
    t.done = done;
    t.result.status = status;
    t.result.landing_error_m = error;
    t.result.on_target = on_target;
    t.result.success = on_target;
    r.trials.push_back(t);
  };
  add(TrialStatus::kRan, 0.0005, true);
  add(TrialStatus::kRan, 0.0030, true);
  add(TrialStatus::kRan, 0.0200, false);
  add(TrialStatus::kRan, 0.0010, true);
  add(TrialStatus::kRan, std::nan(""), false);
  add(TrialStatus::kPlanFailed, 0, false);
  add(TrialStatus::kRan, 0.5, false, false);  // not done: left out
  // Over the peg, but the arm pressed on the platform: a miss.
  add(TrialStatus::kRan, 0.0004, true);
  r.trials.back().result.success = false;
  r.trials.back().result.robot_scene_contact = true;
  const TrialsSummary s = Summarize(r);
  EXPECT_EQ(s.done, 7u);
  EXPECT_EQ(s.successes, 3u);
  EXPECT_EQ(s.misses, 3u);
  EXPECT_EQ(s.robot_scene_contacts, 1u);
  EXPECT_EQ(s.plan_failures, 1u);
  EXPECT_DOUBLE_EQ(s.success_rate, 3.0 / 7.0);
  EXPECT_EQ(s.landed, 5u);
  EXPECT_DOUBLE_EQ(s.median_m, 0.0010);
  EXPECT_DOUBLE_EQ(s.mean_m, (0.0005 + 0.0030 + 0.0200 + 0.0010 + 0.0004) / 5);
  EXPECT_DOUBLE_EQ(s.p90_m, 0.0200);  // nearest rank: ceil(0.9 * 5) = 5th
  EXPECT_DOUBLE_EQ(s.max_m, 0.0200);
  // Bins [0,1) [1,2) [2,5) [5,10) [10,20) [20,50) ... mm: 0.4 0.5 | 1.0 | 3.0 | - | - | 20.
  ASSERT_EQ(s.histogram.size(), 8u);
  EXPECT_EQ(s.histogram[0], 2u);
  EXPECT_EQ(s.histogram[1], 1u);
  EXPECT_EQ(s.histogram[2], 1u);
  EXPECT_EQ(s.histogram[5], 1u);
}

// --- Tosses ---

TEST(TossTrialTest, EqualsADirectPlanAndExecute) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const TossTrialSetup setup = DefaultSetup(true);
  const TossTrialResult trial = RunTossTrial(loaded.scene, loaded.robot, q, setup);
  // The same by hand, in one world.
  const TossPlan plan = PlanToss(loaded.scene, loaded.robot, q, setup.plan);
  PhysicsWorld world(loaded.scene, loaded.robot, q, setup.world.physics);
  ExecutionOptions options;
  options.ideal_grasp = true;
  const ExecutionReport report = ExecuteTossPlan(world, loaded.scene, loaded.robot, plan, options);
  ASSERT_EQ(trial.status, TrialStatus::kRan);
  EXPECT_TRUE(SameBits(trial.planned_landing_error_m, plan.predicted.landing_error_m));
  EXPECT_TRUE(SameBits(trial.landing_error_m, report.landing_error_m));
  EXPECT_EQ(trial.on_target, report.on_target());
  EXPECT_TRUE(SameBits(trial.max_slip_m, report.max_slip_m));
  EXPECT_TRUE(SameBits(trial.max_slip_rotation_rad, report.max_slip_rotation_rad));
  EXPECT_EQ(trial.robot_touched_after_release, report.robot_touched_after_release);
  EXPECT_EQ(trial.on_target, trial.miss_reason.empty());
}

TEST(TossTrialTest, APlanErrorIsAResultNotAThrow) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  Scene scene = loaded.scene;
  TossTrialSetup setup = DefaultSetup(true);
  ApplySweepValue(SweepParameter::kPegDistance, SweepValue{.number = 3.0}, scene, setup);  // far out of reach
  const TossTrialResult r = RunTossTrial(scene, loaded.robot, InitialPositions(scene, loaded.robot), setup);
  EXPECT_EQ(r.status, TrialStatus::kPlanFailed);
  EXPECT_FALSE(r.error.empty());
}

// Every task builds its own Bullet world: if Bullet kept shared mutable state that mattered, two
// worlds stepping at once would not give the numbers one world at a time gives.
TEST(SweepTest, NumbersDoNotDependOnTheThreadCount) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const TossTrialSetup setup = DefaultSetup(false);  // the real grasp: contact solver at work
  const auto values = ParseSweepValues(SweepParameter::kFriction, {"0.8", "1.5"});
  const SweepResult one = RunSweep(loaded.scene, loaded.robot, q, setup, SweepParameter::kFriction, values,
                                   WorkControl{.threads = 1});
  const SweepResult two = RunSweep(loaded.scene, loaded.robot, q, setup, SweepParameter::kFriction, values,
                                   WorkControl{.threads = 2});
  ASSERT_EQ(one.points.size(), 2u);
  ASSERT_EQ(two.points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(one.points[i].done);
    EXPECT_TRUE(two.points[i].done);
    EXPECT_EQ(one.points[i].result.status, TrialStatus::kRan);
    ExpectSameResult(one.points[i].result, two.points[i].result);
  }
  // The two values did make different tosses (the comparison is not of two copies of one).
  EXPECT_FALSE(SameBits(one.points[0].result.max_slip_m, one.points[1].result.max_slip_m));
}

}  // namespace
}  // namespace ringtoss
