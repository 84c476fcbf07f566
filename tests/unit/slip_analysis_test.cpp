// The slip analysis against independent truths: a ring held still needs its weight m·g and the
// weight's moment over the lever R; along the default throw the demand equals m (a − g) and
// I α + ω × I ω + lever × F with a, ω, α from finite differences of the held ring's pose; the
// capacity check on hand-made loads matches the formulas worked by hand; and the prediction agrees
// with the simulation: no slip with the pads' torsional friction, slip without it.

#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/slip_analysis.h"
#include "core/errors.h"
#include "core/execution/toss_execution.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/ring_shape.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

constexpr double kPi = 3.14159265358979323846;

class SlipAnalysisTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedScene(LoadSceneFile(RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml"));
    TossPlanOptions options;
    plan_ = new TossPlan(PlanToss(loaded_->scene, loaded_->robot, InitialPositions(loaded_->scene, loaded_->robot), options));
    demands_ = new GraspDemands(ComputeGraspDemands(*plan_, loaded_->robot, loaded_->scene));
  }
  static void TearDownTestSuite() {
    delete demands_;
    delete plan_;
    delete loaded_;
  }
  // X_WH, the held ring's frame, at plan time t (FK of the hand, independent of the analysis).
  static Eigen::Isometry3d HeldPose(double t_s) {
    const JointTrajectory traj = plan_->Trajectory(loaded_->robot);
    const JointSample s = traj.Sample(t_s);
    Eigen::VectorXd q = plan_->throw_plan.q_start;
    for (int i = 0; i < traj.num_joints(); ++i) q(traj.q_indices()[i]) = s.q(i);
    return ComputeLinkPose(loaded_->robot, q, plan_->grasp.hand_link, loaded_->scene.robot.X_WBase) *
           plan_->grasp.held_in_hand.X_LF;
  }
  static LoadedScene* loaded_;
  static TossPlan* plan_;
  static GraspDemands* demands_;
};
LoadedScene* SlipAnalysisTest::loaded_ = nullptr;
TossPlan* SlipAnalysisTest::plan_ = nullptr;
GraspDemands* SlipAnalysisTest::demands_ = nullptr;

TEST_F(SlipAnalysisTest, SamplesSpanTheCloseToTheRelease) {
  ASSERT_FALSE(demands_->samples.empty());
  double close_end_s = 0.0;
  for (const PlanSegment& s : plan_->segments) {
    if (s.phase == PlanPhase::kClose) close_end_s = s.end_time_s;
  }
  EXPECT_DOUBLE_EQ(demands_->samples.front().t_s, close_end_s);
  EXPECT_DOUBLE_EQ(demands_->samples.back().t_s, plan_->release_time_s);
  EXPECT_DOUBLE_EQ(demands_->sample_period_s, plan_->simulation.time_step_s);
  EXPECT_NEAR(demands_->lever_m, loaded_->scene.ring.major_radius_m, 1e-9);
}

TEST_F(SlipAnalysisTest, RingHeldStillNeedsItsWeightAndTheWeightsMoment) {
  const double m = loaded_->scene.ring.mass_kg, g = 9.81, R = loaded_->scene.ring.major_radius_m;
  const JointTrajectory traj = plan_->Trajectory(loaded_->robot);
  int still = 0;
  for (const GraspDemand& d : demands_->samples) {
    const JointSample s = traj.Sample(d.t_s);
    if (s.qd.cwiseAbs().maxCoeff() != 0.0 || s.qdd.cwiseAbs().maxCoeff() != 0.0) continue;  // the arm at rest
    ++still;
    const Eigen::Vector3d F = d.force_C_N(), M = d.moment_C_Nm();
    EXPECT_LT(d.inertial_force_C_N.norm(), 1e-12);
    EXPECT_NEAR(F.norm(), m * g, 1e-12);
    EXPECT_NEAR(std::abs(F.z()), m * g, 1e-9);  // the ring lies flat: its weight is along the squeeze
    // The centre is R from the pinch along −x of the pinch frame: M = (−R, 0, 0) × F, |M| = m g R.
    EXPECT_LT((M - Eigen::Vector3d(-R, 0, 0).cross(F)).norm(), 1e-12);
    EXPECT_NEAR(M.norm(), m * g * R, 1e-12);
  }
  EXPECT_GT(still, 100);
}

TEST_F(SlipAnalysisTest, DemandMatchesFiniteDifferencesOfTheHeldPose) {
  const RingMassProperties mass = TorusMassProperties(loaded_->scene.ring.mass_kg, loaded_->scene.ring.major_radius_m,
                                                      loaded_->scene.ring.minor_radius_m);
  const Eigen::Matrix3d I_H = mass.I_principal_kgm2.asDiagonal();
  const Eigen::Vector3d g_W = loaded_->scene.gravity_W;
  const double R = loaded_->scene.ring.major_radius_m;
  int checked = 0;
  for (size_t k = 500; k < demands_->samples.size(); k += 1500) {
    const GraspDemand& d = demands_->samples[k];
    const double h = 1e-4, t = d.t_s;
    const Eigen::Isometry3d X_m = HeldPose(t - h), X_0 = HeldPose(t), X_p = HeldPose(t + h);
    const Eigen::Vector3d a_W = (X_p.translation() - 2.0 * X_0.translation() + X_m.translation()) / (h * h);
    auto w_between = [&](const Eigen::Isometry3d& A, const Eigen::Isometry3d& B, double dt) {
      const Eigen::AngleAxisd aa(B.linear() * A.linear().transpose());
      return Eigen::Vector3d(aa.angle() * aa.axis() / dt);
    };
    const Eigen::Vector3d w_W = w_between(X_m, X_p, 2.0 * h);
    const Eigen::Vector3d alpha_W = (w_between(X_0, X_p, h) - w_between(X_m, X_0, h)) / h;
    const double m = loaded_->scene.ring.mass_kg;
    const Eigen::Vector3d F_W = m * (a_W - g_W);
    const Eigen::Matrix3d I_W = X_0.linear() * I_H * X_0.linear().transpose();
    // The pinch is R from the centre along the held frame's +x.
    const Eigen::Vector3d lever_W = -R * X_0.linear().col(0);
    const Eigen::Vector3d M_W = I_W * alpha_W + w_W.cross(I_W * w_W) + lever_W.cross(F_W);
    // The pinch frame has the held frame's axes.
    const Eigen::Vector3d F_C = X_0.linear().transpose() * F_W, M_C = X_0.linear().transpose() * M_W;
    // Second differences across the knots of the straight lift (quintics whose jerk jumps) are
    // good to ~2e-6 of the weight; the throw's inertial load is ~1e-1 of it.
    EXPECT_LT((d.force_C_N() - F_C).norm(), 1e-5 * m * 9.81) << d.phase << " t " << t;
    EXPECT_LT((d.moment_C_Nm() - M_C).norm(), 1e-5 * m * 9.81 * R) << d.phase << " t " << t;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// One hand-made load: F_xy = 8 N along x, F_z = 8 N, M_z = 0.1 N·m; F = 40 N, μ = 1, s = 5 mm,
// d = 6 cm. Pads: N = 40 ∓ 4 N, each f = 4 N; torsion 0.1 / (2·0.005·40) = 0.25.
GraspDemands OneLoad() {
  GraspDemands d;
  d.mass_kg = 0.001;
  d.gravity_mps2 = 9.81;
  d.lever_m = 0.1;
  d.sample_period_s = 0.001;
  GraspDemand x;
  x.t_s = 1.0;
  x.phase = "throw";
  x.inertial_force_C_N = Eigen::Vector3d(8.0, 0.0, 8.0);
  x.inertial_moment_C_Nm = Eigen::Vector3d(0.0, 0.0, 0.1);
  d.samples.push_back(x);
  return d;
}

TEST(SlipCapacityTest, HandWorkedLoad) {
  GraspContactModel c;
  c.grip_force_N = 40.0;
  c.friction = 1.0;
  c.spinning_friction_m = 0.005;
  c.pad_separation_m = 0.06;
  const SlipAnalysis a = EvaluateSlip(OneLoad(), c);
  ASSERT_EQ(a.samples.size(), 1u);
  const SlipSample& s = a.samples[0];
  EXPECT_NEAR(s.sliding, 8.0 / 80.0, 1e-12);
  EXPECT_NEAR(s.torsion, 0.25, 1e-12);
  EXPECT_NEAR(s.tilt, 0.0, 1e-12);
  EXPECT_NEAR(s.squeeze, 8.0 / 80.0, 1e-12);
  EXPECT_NEAR(s.combined, 4.0 / 36.0 + 0.25, 1e-12);
  EXPECT_NEAR(s.margin, 1.0 - 4.0 / 36.0 - 0.25, 1e-12);
  EXPECT_EQ(s.critical, SlipComponent::kTorsion);
  EXPECT_FALSE(a.onset_time_s.has_value());
  // Thresholds where the margin reaches 0: 4/36 + 0.1 / (80 s) = 1.
  const auto s_min = SlipThreshold(OneLoad(), c, SlipKnob::kSpinningFriction);
  ASSERT_TRUE(s_min.has_value());
  EXPECT_NEAR(*s_min, 0.1 / (80.0 * (1.0 - 4.0 / 36.0)), 1e-9);
  // The largest inertial scale that keeps a positive margin leaves a margin of 0 there.
  const auto k_max = SlipThreshold(OneLoad(), c, SlipKnob::kAcceleration);
  ASSERT_TRUE(k_max.has_value());
  const SlipAnalysis at_k = EvaluateSlip(OneLoad(), c, *k_max);
  EXPECT_NEAR(at_k.min_margin, 0.0, 1e-9);
  // A moment across the squeeze axis: the friction couple over d.
  GraspDemands tilt = OneLoad();
  tilt.samples[0].inertial_force_C_N.setZero();
  tilt.samples[0].inertial_moment_C_Nm = Eigen::Vector3d(0.0, 1.2, 0.0);
  const SlipSample t = EvaluateSlip(tilt, c).samples[0];
  EXPECT_NEAR(t.tilt, 1.2 / (1.0 * 0.06 * 40.0), 1e-12);
  EXPECT_NEAR(t.combined, (1.2 / 0.06) / 40.0, 1e-12);  // each pad: f = M / d
  EXPECT_EQ(t.critical, SlipComponent::kTilt);
  // All at once: F_xy = 8 N along x, F_z = 8 N, M_y = 1.2 N·m. The first pad (z = −d/2, pushing
  // along +z: N = 44 N) carries f = 4 − 20 = −16 N, the second (N = 36 N) 4 + 20 = 24 N, whose
  // moment about the pinch is 0.03·16 + 0.03·24 = 1.2 N·m about y.
  GraspDemands both = tilt;
  both.samples[0].inertial_force_C_N = Eigen::Vector3d(8.0, 0.0, 8.0);
  const SlipSample b = EvaluateSlip(both, c).samples[0];
  EXPECT_NEAR(b.combined, 24.0 / 36.0, 1e-12);
}

TEST(SlipCapacityTest, NoTorsionalFrictionSlipsUnderAnyTwist) {
  GraspContactModel c;
  c.spinning_friction_m = 0.0;
  const SlipAnalysis a = EvaluateSlip(OneLoad(), c);
  EXPECT_TRUE(std::isinf(a.samples[0].torsion));
  EXPECT_LT(a.min_margin, 0.0);
  ASSERT_TRUE(a.onset_time_s.has_value());
  EXPECT_DOUBLE_EQ(*a.onset_time_s, 1.0);
  // More grip or friction scales a zero capacity: no fix.
  EXPECT_FALSE(SlipThreshold(OneLoad(), c, SlipKnob::kGripForce).has_value());
  EXPECT_FALSE(SlipThreshold(OneLoad(), c, SlipKnob::kFriction).has_value());
  EXPECT_TRUE(SlipThreshold(OneLoad(), c, SlipKnob::kSpinningFriction).has_value());
  c.grip_force_N = -1.0;
  EXPECT_THROW(EvaluateSlip(OneLoad(), c), InputError);
}

TEST(SlipCapacityTest, BulletCombination) {
  const ContactCoefficients pad{0.8, 0.005}, ring{0.5, 0.001};
  EXPECT_DOUBLE_EQ(CombinedFriction(pad, ring), 0.4);
  EXPECT_DOUBLE_EQ(CombinedSpinningFriction(pad, ring), 0.005 * 0.5 + 0.001 * 0.8);
}

// The study's finding, predicted and simulated: with the pads' torsional friction the default toss
// keeps the ring (margin > 0, < 1 mm and < 1° in the simulation); without it (spinning 0) the
// analysis predicts slip and the simulated ring slides and turns far more.
TEST_F(SlipAnalysisTest, PredictionAgreesWithTheSimulation) {
  const Eigen::VectorXd q0 = InitialPositions(loaded_->scene, loaded_->robot);
  PhysicsWorld with(loaded_->scene, loaded_->robot, q0, PhysicsSettings{});
  const GraspContactModel c_with = ContactModelFromWorld(with, *plan_);
  EXPECT_NEAR(c_with.spinning_friction_m, 1.0 * 0.02 / 4.0, 1e-12);  // μ L / 4 of the 20 mm pad
  const SlipAnalysis a_with = EvaluateSlip(*demands_, c_with);
  EXPECT_GT(a_with.min_margin, 0.5);
  EXPECT_FALSE(a_with.onset_time_s.has_value());
  const ExecutionReport r_with = ExecuteTossPlan(with, loaded_->scene, loaded_->robot, *plan_, {});

  PhysicsWorld without(loaded_->scene, loaded_->robot, q0, PhysicsSettings{});
  without.SetFriction(SceneBody::kRobot, 1.0, 0.0, std::nullopt);
  const GraspContactModel c_without = ContactModelFromWorld(without, *plan_);
  EXPECT_EQ(c_without.spinning_friction_m, 0.0);
  const SlipAnalysis a_without = EvaluateSlip(*demands_, c_without);
  EXPECT_LT(a_without.min_margin, 0.0);
  ASSERT_TRUE(a_without.onset_time_s.has_value());
  EXPECT_EQ(a_without.samples[a_without.onset_sample].critical, SlipComponent::kTorsion);
  const ExecutionReport r_without = ExecuteTossPlan(without, loaded_->scene, loaded_->robot, *plan_, {});

  EXPECT_LT(r_with.max_slip_m, 0.001);
  EXPECT_LT(r_with.max_slip_rotation_rad, kPi / 180.0);
  EXPECT_GT(std::max(r_without.max_slip_m / 0.005, r_without.max_slip_rotation_rad / (5.0 * kPi / 180.0)), 1.0)
      << r_without.max_slip_m << " m, " << r_without.max_slip_rotation_rad << " rad";
  // The recorded series: one sample per held step, its maxima the report's.
  for (const ExecutionReport* r : {&r_with, &r_without}) {
    ASSERT_FALSE(r->grasp_slip.empty());
    double max_m = 0.0, max_rad = 0.0;
    for (const GraspSlipSample& s : r->grasp_slip) {
      max_m = std::max(max_m, s.slip_m);
      max_rad = std::max(max_rad, s.slip_rotation_rad);
    }
    EXPECT_EQ(max_m, r->max_slip_m);
    EXPECT_EQ(max_rad, r->max_slip_rotation_rad);
    EXPECT_NEAR(r->grasp_slip.back().t_s, plan_->release_command_time_s, 1e-6);
  }
}

}  // namespace
}  // namespace ringtoss
