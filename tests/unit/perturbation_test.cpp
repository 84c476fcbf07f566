// Perturbed trials: the spec's parsing and its errors, the draws (seeded per trial and key, so
// independent of sharding and of the other keys, Gaussian), what a perturbation changes in the
// world's scene and setup, and a release delay moving the fingers' opening in the world by that much.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "core/experiments/perturbation.h"
#include "core/experiments/trials.h"
#include "core/physics/world_setup.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string ErrorOf(const std::string& text) {
  try {
    ParsePerturbSpec(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PerturbSpecTest, ParsesKeysAndPrintsThemCanonically) {
  const PerturbSpec spec = ParsePerturbSpec("peg_mm=5,release_delay_ms=2.5,joint_offset_mrad=0");
  ASSERT_EQ(spec.sigma.size(), 3u);
  EXPECT_EQ(spec.sigma.at(PerturbKey::kPegMm), 5.0);
  EXPECT_EQ(spec.sigma.at(PerturbKey::kReleaseDelayMs), 2.5);
  EXPECT_EQ(PerturbSpecText(spec), "release_delay_ms=2.5,peg_mm=5,joint_offset_mrad=0");
}

TEST(PerturbSpecTest, BadInputNamesWhat) {
  EXPECT_NE(ErrorOf("wind=3").find("unknown key 'wind'"), std::string::npos);
  EXPECT_NE(ErrorOf("mass_pct=-1").find("mass_pct's sigma must be 0 .. 33, got -1"), std::string::npos);
  EXPECT_NE(ErrorOf("mass_pct=40").find("must be 0 .. 33"), std::string::npos);
  EXPECT_NE(ErrorOf("mass_pct=nan").find("must be a number"), std::string::npos);
  EXPECT_NE(ErrorOf("mass_pct=").find("must be a number"), std::string::npos);
  EXPECT_NE(ErrorOf("mass_pct").find("is not KEY=SIGMA"), std::string::npos);
  EXPECT_NE(ErrorOf("peg_mm=1,peg_mm=2").find("given twice"), std::string::npos);
  EXPECT_NE(ErrorOf("peg_mm=1,").find("is not KEY=SIGMA"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("expected KEY=SIGMA"), std::string::npos);
}

TEST(PerturbDrawTest, SeededPerTrialAndKeyIndependentOfOtherKeys) {
  const PerturbSpec both = ParsePerturbSpec("release_delay_ms=5,mass_pct=20");
  const PerturbSpec one = ParsePerturbSpec("release_delay_ms=10");
  for (std::size_t i = 0; i < 20; ++i) {
    const Perturbation a = DrawPerturbation(both, 7, i, 7);
    const Perturbation b = DrawPerturbation(both, 7, i, 7);
    EXPECT_TRUE(SameBits(a.release_delay_s, b.release_delay_s));
    EXPECT_TRUE(SameBits(a.mass_factor, b.mass_factor));
    // The same standard normal, scaled: a key's draws do not depend on the others or on sigma.
    EXPECT_NEAR(DrawPerturbation(one, 7, i, 7).release_delay_s, 2.0 * a.release_delay_s, 1e-15);
    EXPECT_EQ(a.friction_factor, 1.0);
    EXPECT_EQ(a.joint_offset_rad.size(), 0);
  }
  EXPECT_NE(DrawPerturbation(both, 7, 0, 7).release_delay_s, DrawPerturbation(both, 8, 0, 7).release_delay_s);
  EXPECT_NE(DrawPerturbation(both, 7, 0, 7).release_delay_s, DrawPerturbation(both, 7, 1, 7).release_delay_s);
}

TEST(PerturbDrawTest, StandardNormalCutAtThreeSigma) {
  const PerturbSpec spec = ParsePerturbSpec("release_delay_ms=1,peg_mm=1,joint_offset_mrad=1");
  double sum = 0.0, sum2 = 0.0, largest = 0.0;
  std::size_t n = 0, within_one = 0;
  for (std::size_t i = 0; i < 4000; ++i) {
    const Perturbation p = DrawPerturbation(spec, 3, i, 7);
    ASSERT_EQ(p.joint_offset_rad.size(), 7);
    std::vector<double> z = {1e3 * p.release_delay_s, 1e3 * p.target_offset_m.x(), 1e3 * p.target_offset_m.y()};
    for (int j = 0; j < 7; ++j) z.push_back(1e3 * p.joint_offset_rad(j));
    for (double v : z) {
      sum += v;
      sum2 += v * v;
      largest = std::max(largest, std::abs(v));
      within_one += std::abs(v) < 1.0;
      ++n;
    }
  }
  const double mean = sum / static_cast<double>(n);
  const double var = sum2 / static_cast<double>(n) - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.03);  // 4 standard errors of 40000 draws
  EXPECT_NEAR(var, 0.973, 0.03);  // a normal cut at 3 sigma: 1 - 6 phi(3) / (2 Phi(3) - 1)
  EXPECT_LE(largest, 3.0);
  EXPECT_NEAR(static_cast<double>(within_one) / static_cast<double>(n), 0.683, 0.01);
}

TEST(PerturbDrawTest, SizeIsTheRmsInSigmas) {
  Perturbation p;
  p.target_offset_m = {0.003, -0.004};  // 5 mm off, sigma 5 mm per axis: rms of (0.6, -0.8)
  p.release_delay_s = -0.010;
  const PerturbSpec spec = ParsePerturbSpec("peg_mm=5,release_delay_ms=5,mass_pct=0");
  EXPECT_NEAR(PerturbationSize(PerturbKey::kPegMm, p, spec), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(PerturbationSize(PerturbKey::kReleaseDelayMs, p, spec), 2.0, 1e-12);
  EXPECT_EQ(PerturbationSize(PerturbKey::kMassPct, p, spec), 0.0);
}

TEST(PerturbWorldTest, ScalesTheThrownObjectAndMovesTheTarget) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  Scene scene = loaded.scene;
  WorldSetup world;
  std::optional<double> force_N;
  Perturbation p;
  p.target_offset_m = {0.004, -0.002};
  p.mass_factor = 1.2;
  p.friction_factor = 0.7;
  p.grip_force_factor = 1.1;
  PerturbWorld(p, loaded.robot, scene, world, force_N);
  EXPECT_NEAR(scene.peg.X_WCylinder.translation().x() - loaded.scene.peg.X_WCylinder.translation().x(), 0.004, 1e-15);
  EXPECT_NEAR(scene.peg.X_WCylinder.translation().y() - loaded.scene.peg.X_WCylinder.translation().y(), -0.002, 1e-15);
  EXPECT_EQ(scene.peg.X_WCylinder.translation().z(), loaded.scene.peg.X_WCylinder.translation().z());
  EXPECT_DOUBLE_EQ(scene.ring.mass_kg, 1.2 * loaded.scene.ring.mass_kg);
  EXPECT_DOUBLE_EQ(scene.ring.friction, 0.7 * loaded.scene.ring.friction);
  ASSERT_TRUE(force_N.has_value());
  EXPECT_DOUBLE_EQ(*force_N, 1.1 * loaded.scene.robot.gripper_force_limit_N);
  // A friction override of the ring is what gets scaled.
  Scene scene2 = loaded.scene;
  WorldSetup world2;
  world2.friction_overrides[SceneBody::kRing].friction = 2.0;
  PerturbWorld(p, loaded.robot, scene2, world2, force_N);
  EXPECT_DOUBLE_EQ(world2.friction_overrides[SceneBody::kRing].friction, 1.4);
  EXPECT_EQ(scene2.ring.friction, loaded.scene.ring.friction);
}

// The fingers' width over the run of a plan in a fresh world.
std::vector<double> FingerWidths(const LoadedScene& loaded, const Eigen::VectorXd& q, const TossPlan& plan,
                                 double until_s) {
  const std::unique_ptr<PhysicsWorld> world = BuildWorld(loaded.scene, loaded.robot, q, WorldSetup{});
  world->FollowTrajectory(plan.Trajectory(loaded.robot));
  std::vector<double> widths;
  while (world->time_s() < until_s) {
    world->Step();
    widths.push_back(world->gripper_width_m());
  }
  return widths;
}

// The first step index at which the fingers have opened by 1 mm beyond their width at `from`.
std::size_t OpeningStep(const std::vector<double>& widths, std::size_t from) {
  for (std::size_t k = from; k < widths.size(); ++k) {
    if (widths[k] > widths[from] + 1e-3) return k;
  }
  return widths.size();
}

TEST(PerturbPlanTest, AReleaseDelayDelaysTheFingersOpening) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const TossPlan plan = PlanToss(loaded.scene, loaded.robot, q, TossPlanOptions{});
  const double h = loaded.scene.simulation.time_step_s;
  Perturbation late;
  late.release_delay_s = 0.012;
  const TossPlan delayed = PerturbPlan(plan, loaded.robot, late);
  EXPECT_NEAR(delayed.release_command_time_s - plan.release_command_time_s, 0.012, 1e-12);
  EXPECT_EQ(delayed.knots.size(), plan.knots.size() + 1);
  // The arm's motion is the same curve (a sampled knot on a quintic Hermite).
  const JointTrajectory a = plan.Trajectory(loaded.robot), b = delayed.Trajectory(loaded.robot);
  EXPECT_EQ(b.interpolation(), TrajectoryInterpolation::kQuinticHermite);
  for (double t = plan.release_command_time_s - 0.05; t < plan.release_command_time_s + 0.05; t += 0.0037) {
    EXPECT_LT((a.Sample(t).q - b.Sample(t).q).cwiseAbs().maxCoeff(), 1e-12) << t;
  }
  const double until_s = plan.release_command_time_s + 0.1;
  const std::vector<double> nominal = FingerWidths(loaded, q, plan, until_s);
  const std::vector<double> moved = FingerWidths(loaded, q, delayed, until_s);
  const auto from = static_cast<std::size_t>(std::floor((plan.release_command_time_s - 0.02) / h));
  const std::size_t k0 = OpeningStep(nominal, from), k1 = OpeningStep(moved, from);
  ASSERT_LT(k0, nominal.size());
  ASSERT_LT(k1, moved.size());
  // The command moves by exactly 12 steps; the 1 mm mark by 12 ± 1, since the opening finger's
  // speed depends on how the ring still presses on it (the arm is at another point of its run).
  EXPECT_NEAR(static_cast<double>(k1) - static_cast<double>(k0), 12.0, 1.0);
  // When the nominal fingers have opened 1 mm, the delayed ones are still on the ring.
  EXPECT_LT(moved[k0], moved[from] + 1e-4);
}

TEST(PerturbPlanTest, AJointOffsetBiasesEveryKnot) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  const TossPlan plan = PlanToss(loaded.scene, loaded.robot, q, TossPlanOptions{});
  Perturbation p;
  p.joint_offset_rad = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(plan.joint_names.size()), 0.001, 0.007);
  const TossPlan biased = PerturbPlan(plan, loaded.robot, p);
  ASSERT_EQ(biased.knots.size(), plan.knots.size());
  for (std::size_t i = 0; i < plan.knots.size(); ++i) {
    EXPECT_LT((biased.knots[i].q - plan.knots[i].q - p.joint_offset_rad).cwiseAbs().maxCoeff(), 1e-15);
  }
  p.joint_offset_rad = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(PerturbPlan(plan, loaded.robot, p), InputError);
}

TEST(PerturbTrialsTest, DrawsDoNotDependOnTheShardAndNoSpecDrawsNothing) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  const Eigen::VectorXd q = InitialPositions(loaded.scene, loaded.robot);
  TossTrialSetup setup;
  setup.execution.ideal_grasp = true;
  TrialsRunOptions all;
  all.perturb = ParsePerturbSpec("release_delay_ms=3,peg_mm=2,joint_offset_mrad=1");
  all.shard = {0, 100};  // runs trial 0 only
  TrialsRunOptions other = all;
  other.shard = {1, 100};  // runs trial 1 only
  const TrialsResult a = RunTrials(loaded.scene, loaded.robot, q, setup, 3, 5, DefaultTrialBand(), {}, all);
  const TrialsResult b = RunTrials(loaded.scene, loaded.robot, q, setup, 3, 5, DefaultTrialBand(), {}, other);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(SameBits(a.trials[i].perturbation.release_delay_s, b.trials[i].perturbation.release_delay_s));
    EXPECT_EQ(a.trials[i].perturbation.joint_offset_rad, b.trials[i].perturbation.joint_offset_rad);
    EXPECT_TRUE(SameBits(a.trials[i].perturbation.release_delay_s,
                         DrawPerturbation(all.perturb, 5, i, 7).release_delay_s));
  }
  EXPECT_TRUE(a.trials[0].done);
  EXPECT_FALSE(a.trials[1].done);
  EXPECT_TRUE(b.trials[1].done);
  // The targets are those of the run without perturbations.
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(SameBits(a.trials[i].offset.distance_m, DrawTrialOffset(DefaultTrialBand(), 5, i).distance_m));
  }
  const std::vector<PerturbSuccessRow> rows = SuccessByPerturbationSize(a);
  ASSERT_EQ(rows.size(), 4u);  // three keys and the largest
  std::size_t counted = 0;
  for (std::size_t bin = 0; bin < kPerturbSizeBins; ++bin) counted += rows.back().done[bin];
  EXPECT_EQ(counted, 1u);
}

}  // namespace
}  // namespace ringtoss
