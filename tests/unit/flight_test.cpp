// Free flight: the closed forms against their own recursion and against Bullet itself (a ring
// compound in a btDiscreteDynamicsWorld under gravity, no contact), crossing prediction against
// brute-force stepping and an exact straight-line case, and the over-peg and in-ring tests on
// built poses.

#include "core/flight/flight.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "core/errors.h"
#include "core/math/pose.h"
#include "core/physics/ring_shape.h"

namespace ringtoss {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
const Vector3d kGravity(0.0, 0.0, -9.81);

TEST(DiscreteFlight, ClosedFormEqualsSemiImplicitEulerRecursion) {
  const Vector3d p0(0.2, -0.1, 1.0), v0(0.7, 0.3, 1.5);
  const double h = 0.001;
  Vector3d p = p0, v = v0;
  for (int n = 1; n <= 2000; ++n) {
    v += kGravity * h;
    p += v * h;
    if (n % 100 == 0) {
      EXPECT_LT((DiscreteFlightPosition(p0, v0, kGravity, h, n) - p).norm(), 1e-12) << n;
      EXPECT_LT((DiscreteFlightVelocity(v0, kGravity, h, n) - v).norm(), 1e-12) << n;
    }
  }
  EXPECT_EQ(DiscreteFlightPosition(p0, v0, kGravity, h, 0), p0);
  EXPECT_THROW(DiscreteFlightPosition(p0, v0, kGravity, 0.0, 1), InputError);
  EXPECT_THROW(DiscreteFlightPosition(p0, v0, kGravity, h, -1), InputError);
}

TEST(DiscreteFlight, OffsetFromParabolaIsGhtOverTwo) {
  const Vector3d p0(0, 0, 1), v0(1, 0, 0);
  const double h = 0.001;
  const Vector3d d = DiscreteFlightPosition(p0, v0, kGravity, h, 500) - AnalyticFlightPosition(p0, v0, kGravity, 0.5);
  EXPECT_NEAR(d.z(), -9.81 * h * 0.5 / 2.0, 1e-12);  // 2.4525 mm below
  EXPECT_NEAR(d.x(), 0.0, 1e-12);
}

// Bullet, as the simulator runs it: a 1 g ring compound, spinning, in free flight.
TEST(DiscreteFlight, MatchesBulletFreeFlight) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(kGravity.x(), kGravity.y(), kGravity.z()));

  RingSpec ring;
  ring.profile = RingProfile::kFlat;
  const RingCollisionShape shape = BuildRingCollisionShape(ring, RingShapeOptions{});
  const RingMassProperties props = ComputeRingMassProperties(ring, RingShapeOptions{});
  const Eigen::Vector3d& I = props.I_principal_kgm2;
  btRigidBody::btRigidBodyConstructionInfo info(props.mass_kg, nullptr, shape.compound.get(),
                                                btVector3(I.x(), I.y(), I.z()));
  const Vector3d p0(0.35, 0.62, 1.0), v0(-0.4, 0.6, 0.8);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(btVector3(p0.x(), p0.y(), p0.z()));
  btRigidBody body(info);
  body.setLinearVelocity(btVector3(v0.x(), v0.y(), v0.z()));
  body.setAngularVelocity(btVector3(0.5, -1.0, 6.0));
  body.setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(&body);

  const double h = 0.001;
  std::vector<TrajectorySample> samples{{0.0, p0}};
  double worst_discrete = 0.0;
  for (int n = 1; n <= 500; ++n) {
    ASSERT_EQ(world.stepSimulation(h, 1, h), 1);
    const btVector3& o = body.getWorldTransform().getOrigin();
    const Vector3d p(o.x(), o.y(), o.z());
    samples.push_back({n * h, p});
    worst_discrete = std::max(worst_discrete, (p - DiscreteFlightPosition(p0, v0, kGravity, h, n)).norm());
    // The parabola is off by the integrator's g·h·t/2, exactly.
    const double t = n * h;
    const Vector3d offset = p - AnalyticFlightPosition(p0, v0, kGravity, t);
    EXPECT_NEAR(offset.z(), -9.81 * h * t / 2.0, 1e-9) << n;
    EXPECT_LE(offset.norm(), 9.81 * h * t / 2.0 + 1e-9) << n;
  }
  world.removeRigidBody(&body);
  EXPECT_LT(worst_discrete, 1e-9);
  std::printf("[ measured ] Bullet vs DiscreteFlightPosition over 0.5 s: %.3g m; vs parabola at 0.5 s: %.6f m\n",
              worst_discrete, (samples.back().p_W - AnalyticFlightPosition(p0, v0, kGravity, 0.5)).norm());

  // The measured trajectory crosses 0.6 m (after its apex at 1.03 m) where the prediction says.
  const auto predicted = PredictDescendingCrossing(p0, v0, kGravity, h, 0.6, 0.5);
  const auto measured = FindDescendingCrossing(samples, 0.6);
  ASSERT_TRUE(predicted && measured);
  EXPECT_EQ(predicted->step, measured->step);
  EXPECT_NEAR(predicted->t_s, measured->t_s, 1e-9);
  EXPECT_LT((predicted->p_W - measured->p_W).norm(), 1e-9);
  EXPECT_LT((predicted->v_W - measured->v_W).norm(), 1e-6);
}

TEST(DescendingCrossing, StraightLineIsExact) {
  // No gravity, falling at 2 m/s from 1 m: through 0.3 m at exactly 0.35 s, inside step 117.
  const Vector3d p0(0.1, 0.2, 1.0), v0(0.5, 0.0, -2.0);
  const auto c = PredictDescendingCrossing(p0, v0, Vector3d::Zero(), 0.003, 0.3, 1.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->step, 117);
  EXPECT_NEAR(c->t_s, 0.35, 1e-12);
  EXPECT_LT((c->p_W - Vector3d(0.1 + 0.5 * 0.35, 0.2, 0.3)).norm(), 1e-12);
  EXPECT_LT((c->v_W - v0).norm(), 1e-12);
}

TEST(DescendingCrossing, BallisticAgainstShiftedParabola) {
  // The discrete samples lie on p0 + (v0 + g·h/2)·t + g·t²/2; between samples the path is the
  // chord, at most g·h²/8 off that curve, so the crossing time agrees to ~(g·h²/8)/|v_z|.
  const Vector3d p0(0.0, 0.0, 1.0), v0(0.757, 0.0, 0.0);
  const double h = 0.001, z = 0.25;
  const auto c = PredictDescendingCrossing(p0, v0, kGravity, h, z, 2.0);
  ASSERT_TRUE(c);
  const double vz_shift = 0.5 * 9.81 * h;  // starts falling at −g·h/2
  const double t_curve = (-vz_shift + std::sqrt(vz_shift * vz_shift + 2.0 * 9.81 * 0.75)) / 9.81;
  EXPECT_NEAR(c->t_s, t_curve, 1e-6);
  EXPECT_NEAR(c->t_s, std::sqrt(2.0 * 0.75 / 9.81), h);  // 0.391 s
  EXPECT_EQ(c->step, static_cast<int>(std::ceil(c->t_s / h)));
  EXPECT_DOUBLE_EQ(c->p_W.z(), z);
  EXPECT_NEAR(c->p_W.x(), 0.757 * c->t_s, 1e-12);
  EXPECT_NEAR(c->v_W.z(), -9.81 * h * c->step, 1e-12);
  // On the chord between the two bracketing steps.
  const Vector3d a = DiscreteFlightPosition(p0, v0, kGravity, h, c->step - 1);
  const Vector3d b = DiscreteFlightPosition(p0, v0, kGravity, h, c->step);
  const double alpha = (a.z() - z) / (a.z() - b.z());
  EXPECT_LT((c->p_W - (a + alpha * (b - a))).norm(), 1e-12);
}

TEST(DescendingCrossing, AgreesWithBruteForceStepping) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int found = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vector3d p0(u(rng), u(rng), 1.0 + u(rng));
    const Vector3d v0(u(rng), u(rng), 3.0 * u(rng));
    const Vector3d g(0.3 * u(rng), 0.0, trial % 10 == 0 ? 0.0 : -9.81 + u(rng));
    const double h = 0.0005 + 0.01 * (u(rng) + 1.0);
    const double z = 1.0 + 1.2 * u(rng);
    const double max_time = 1.0 + u(rng);
    std::optional<HeightCrossing> brute;
    for (int k = 1; (k - 1) * h <= max_time; ++k) {
      const double za = DiscreteFlightPosition(p0, v0, g, h, k - 1).z();
      const double zb = DiscreteFlightPosition(p0, v0, g, h, k).z();
      if (za >= z && zb < z) {
        const double t = (k - 1 + (za - z) / (za - zb)) * h;
        if (t <= max_time) brute = HeightCrossing{t, Vector3d::Zero(), Vector3d::Zero(), k};
        break;
      }
    }
    const auto fast = PredictDescendingCrossing(p0, v0, g, h, z, max_time);
    ASSERT_EQ(brute.has_value(), fast.has_value()) << trial;
    if (fast) {
      ++found;
      EXPECT_EQ(fast->step, brute->step) << trial;
      EXPECT_NEAR(fast->t_s, brute->t_s, 1e-12) << trial;
    }
  }
  EXPECT_GT(found, 100);
}

TEST(DescendingCrossing, EdgeCases) {
  const double h = 0.001;
  // Thrown up through z first: the descending pass is the one reported.
  const auto up = PredictDescendingCrossing(Vector3d(0, 0, 0.0), Vector3d(0, 0, 3.0), kGravity, h, 0.2, 2.0);
  ASSERT_TRUE(up);
  EXPECT_LT(up->v_W.z(), 0.0);
  EXPECT_GT(up->t_s, 0.5);
  // Apex below z, or the crossing after max_time, or rising under no gravity: none.
  EXPECT_FALSE(PredictDescendingCrossing(Vector3d(0, 0, 0), Vector3d(0, 0, 1.0), kGravity, h, 0.2, 2.0));
  EXPECT_FALSE(PredictDescendingCrossing(Vector3d(0, 0, 1), Vector3d::Zero(), kGravity, h, 0.25, 0.3));
  EXPECT_FALSE(PredictDescendingCrossing(Vector3d(0, 0, 1), Vector3d(0, 0, 1), Vector3d::Zero(), h, 0.25, 5.0));
  // Starting exactly at z and falling: crossing at t = 0.
  const auto at = PredictDescendingCrossing(Vector3d(0, 0, 0.25), Vector3d::Zero(), kGravity, h, 0.25, 1.0);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->step, 1);
  EXPECT_EQ(at->t_s, 0.0);
  EXPECT_THROW(PredictDescendingCrossing(Vector3d::Zero(), Vector3d::Zero(), kGravity, -h, 0.0, 1.0), InputError);
  EXPECT_THROW(PredictDescendingCrossing(Vector3d::Zero(), Vector3d::Zero(), kGravity, h, 0.0, 1e9), InputError);
  EXPECT_THROW(PredictDescendingCrossing(Vector3d::Zero(), Vector3d::Zero(), kGravity, h, std::nan(""), 1.0),
               InputError);
}

TEST(FindDescendingCrossing, SamplesAndValidation) {
  const std::vector<TrajectorySample> samples{
      {0.0, Vector3d(0, 0, 0.2)}, {0.1, Vector3d(0, 0, 0.4)}, {0.3, Vector3d(1, 0, 0.3)}, {0.4, Vector3d(2, 0, 0.1)}};
  const auto c = FindDescendingCrossing(samples, 0.25);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->step, 3);
  EXPECT_NEAR(c->t_s, 0.325, 1e-12);
  EXPECT_LT((c->p_W - Vector3d(1.25, 0, 0.25)).norm(), 1e-12);
  EXPECT_LT((c->v_W - Vector3d(10, 0, -2)).norm(), 1e-12);
  EXPECT_FALSE(FindDescendingCrossing(samples, 0.5));
  EXPECT_FALSE(FindDescendingCrossing({}, 0.0));
  EXPECT_THROW(FindDescendingCrossing({{0.0, Vector3d::Zero()}, {0.0, Vector3d::Zero()}}, 0.0), InputError);
}

// --- over the peg ---------------------------------------------------------------------------

CylinderSpec ScenePeg() {
  CylinderSpec peg;  // as in scenes/ring_toss.yaml: standing on the ground at +y, top at 0.25 m
  peg.radius_m = 0.02;
  peg.length_m = 0.25;
  peg.X_WCylinder = MakePose(Vector3d(0.0, 0.76, 0.125), Vector3d(0.0, 0.0, 0.0));
  return peg;
}

TEST(OverPeg, ConstructedPoses) {
  const RingSpec ring;  // R 0.10, r 0.03
  const CylinderSpec peg = ScenePeg();
  auto eval = [&](const Vector3d& p, const Vector3d& rpy) { return EvaluateRingOverPeg(MakePose(p, rpy), ring, peg); };

  const PegEncirclement resting = eval(Vector3d(0.0, 0.76, 0.03), Vector3d::Zero());  // flat on the ground
  EXPECT_TRUE(resting.over_peg) << resting.reason;
  EXPECT_NEAR(resting.axis_offset_m, 0.0, 1e-12);
  EXPECT_NEAR(resting.height_along_peg_m, 0.03, 1e-12);

  const PegEncirclement aside = eval(Vector3d(0.10, 0.76, 0.03), Vector3d::Zero());  // 10 cm off
  EXPECT_FALSE(aside.over_peg);
  EXPECT_NEAR(aside.axis_offset_m, 0.10, 1e-12);
  EXPECT_NE(aside.reason.find("outside the hole"), std::string::npos) << aside.reason;

  // Near the rim: 6.9 cm off is threaded, 7.1 cm is not.
  EXPECT_TRUE(eval(Vector3d(0.069, 0.76, 0.1), Vector3d::Zero()).over_peg);
  EXPECT_FALSE(eval(Vector3d(0.0, 0.76 - 0.071, 0.1), Vector3d::Zero()).over_peg);

  // Tilted 30° about x, centred on the axis, leaning on the peg: threaded.
  const PegEncirclement tilted = eval(Vector3d(0.0, 0.76, 0.12), Vector3d(kPi / 6.0, 0.0, 0.0));
  EXPECT_TRUE(tilted.over_peg) << tilted.reason;
  EXPECT_NEAR(tilted.axis_offset_m, 0.0, 1e-12);
  // Tilted 30° and shifted 4 cm within its own plane: the axis meets the plane 4 cm from the
  // centre, still 0.12 m up the peg.
  const Eigen::Matrix3d R30 = RotationFromRpy(kPi / 6.0, 0.0, 0.0);
  const Vector3d shifted = Vector3d(0.0, 0.76, 0.12) + 0.04 * R30.col(1);
  const PegEncirclement off = EvaluateRingOverPeg(MakePose(shifted, R30), ring, peg);
  EXPECT_TRUE(off.over_peg) << off.reason;
  EXPECT_NEAR(off.axis_offset_m, 0.04, 1e-12);
  EXPECT_NEAR(off.height_along_peg_m, 0.12, 1e-12);

  const PegEncirclement above = eval(Vector3d(0.0, 0.76, 0.35), Vector3d::Zero());
  EXPECT_FALSE(above.over_peg);
  EXPECT_NE(above.reason.find("above the top"), std::string::npos) << above.reason;
  EXPECT_TRUE(eval(Vector3d(0.0, 0.76, 0.25), Vector3d::Zero()).over_peg);  // on the top face plane
  EXPECT_FALSE(eval(Vector3d(0.0, 0.76, -0.01), Vector3d::Zero()).over_peg);

  // Plane parallel to the axis (ring standing on edge), centred on it: not over, no crossing.
  const PegEncirclement edge = eval(Vector3d(0.0, 0.76, 0.1), Vector3d(kPi / 2.0, 0.0, 0.0));
  EXPECT_FALSE(edge.over_peg);
  EXPECT_TRUE(std::isnan(edge.axis_offset_m));
  EXPECT_NE(edge.reason.find("parallel"), std::string::npos) << edge.reason;
  // Tilted 75° (past acos(r/R) = 72.5°): the hole is closed seen along the axis.
  EXPECT_FALSE(eval(Vector3d(0.0, 0.76, 0.1), Vector3d(75.0 * kPi / 180.0, 0.0, 0.0)).over_peg);
  EXPECT_TRUE(eval(Vector3d(0.0, 0.76, 0.1), Vector3d(70.0 * kPi / 180.0, 0.0, 0.0)).over_peg);
  // Upside down is still over.
  EXPECT_TRUE(eval(Vector3d(0.0, 0.76, 0.03), Vector3d(kPi, 0.0, 0.0)).over_peg);
}

TEST(OverPeg, LeaningPegAndValidation) {
  RingSpec ring;
  CylinderSpec peg = ScenePeg();
  const Eigen::Matrix3d R_lean = RotationFromRpy(0.0, 0.4, 0.0);
  peg.X_WCylinder = MakePose(Vector3d(1.0, 0.0, 0.2), R_lean);
  // A ring perpendicular to the peg, 0.1 m up its axis from the centre: over, whatever the peg's pose.
  const Vector3d centre = Vector3d(1.0, 0.0, 0.2) + 0.1 * R_lean.col(2);
  const PegEncirclement e = EvaluateRingOverPeg(MakePose(centre, R_lean), ring, peg);
  EXPECT_TRUE(e.over_peg) << e.reason;
  EXPECT_NEAR(e.height_along_peg_m, 0.225, 1e-12);
  ring.minor_radius_m = 0.2;
  EXPECT_THROW(EvaluateRingOverPeg(MakePose(centre, R_lean), ring, peg), InputError);
  EXPECT_NE(std::string(kOverPegDefinition).find("R - r"), std::string::npos);
}

TEST(LandingError, DistanceToPegTopCentre) {
  const CylinderSpec peg = ScenePeg();
  EXPECT_LT((PegTopCentre(peg) - Vector3d(0.0, 0.76, 0.25)).norm(), 1e-15);
  EXPECT_NEAR(LandingError(Vector3d(0.0, 0.76, 0.25), peg), 0.0, 1e-15);
  EXPECT_NEAR(LandingError(Vector3d(0.03, 0.80, 0.25), peg), 0.05, 1e-12);
}

// The inverted game's test on poses whose answer geometry alone decides (R 0.10, r 0.03: hole
// radius 0.07; ring flat on the floor at (0, 0.7), its mean plane at z 0.03).
TEST(PegInRing, ConstructedPoses) {
  RingSpec ring;
  ring.X_WRing = MakePose(Vector3d(0.0, 0.70, 0.03), Vector3d(0.0, 0.0, 0.0));
  CylinderSpec peg;
  peg.radius_m = 0.015;
  peg.length_m = 0.12;
  auto eval = [&](const Vector3d& p, const Vector3d& rpy) {
    return EvaluatePegInRing(MakePose(p, rpy), peg, ring.X_WRing, ring);
  };
  // Standing on the floor at the ring's centre: in, its axis on the ring's axis.
  const PegInRing centred = eval(Vector3d(0.0, 0.70, 0.06), Vector3d::Zero());
  EXPECT_TRUE(centred.in_ring) << centred.reason;
  EXPECT_NEAR(centred.hole_offset_m, 0.0, 1e-12);
  // Standing 10 cm off the centre (on the tube's footprint): not in.
  const PegInRing aside = eval(Vector3d(0.10, 0.70, 0.06), Vector3d::Zero());
  EXPECT_FALSE(aside.in_ring);
  EXPECT_NEAR(aside.hole_offset_m, 0.10, 1e-12);
  EXPECT_NE(aside.reason.find("outside the hole"), std::string::npos) << aside.reason;
  // Near the rim: 6.9 cm off is in, 7.1 cm is not.
  EXPECT_TRUE(eval(Vector3d(0.0, 0.70 + 0.069, 0.06), Vector3d::Zero()).in_ring);
  EXPECT_FALSE(eval(Vector3d(0.0, 0.70 - 0.071, 0.06), Vector3d::Zero()).in_ring);
  // Lying flat inside the hole (0.12 m long in a 0.14 m hole): in, though its axis never threads
  // the ring's plane.
  const PegInRing lying = eval(Vector3d(0.0, 0.70, 0.015), Vector3d(0.0, kPi / 2, 0.0));
  EXPECT_TRUE(lying.in_ring) << lying.reason;
  EXPECT_NEAR(lying.height_m, -0.015, 1e-12);
  // Lying on top of the tube (axis 0.075 m up, above the slab |z - 0.03| <= 0.03): not in.
  const PegInRing on_top = eval(Vector3d(0.0, 0.70, 0.075), Vector3d(0.0, kPi / 2, 0.0));
  EXPECT_FALSE(on_top.in_ring);
  EXPECT_TRUE(std::isnan(on_top.hole_offset_m));
  // Hovering above the ring, upright, its bottom 1 cm above the tube: not in.
  EXPECT_FALSE(eval(Vector3d(0.0, 0.70, 0.06 + 0.07), Vector3d::Zero()).in_ring);
  // Leaning on the tube from inside: bottom 3 cm from the centre on the floor, tilted 40 deg
  // outwards: its lower part is in the hole.
  const double tilt = 40.0 * kPi / 180.0;
  const Vector3d bottom(0.03, 0.70, 0.0);
  const Vector3d axis(std::sin(tilt), 0.0, std::cos(tilt));
  EXPECT_TRUE(eval(bottom + 0.06 * axis, Vector3d(0.0, tilt, 0.0)).in_ring);
  EXPECT_THROW(eval(Vector3d(0.0, 0.70, std::nan("")), Vector3d::Zero()), InputError);
}

TEST(PegInRing, RingTopCentreIsTheGoal) {
  RingSpec ring;  // r 0.03
  ring.X_WRing = MakePose(Vector3d(0.0, 0.70, 0.03), Vector3d(0.0, 0.0, 0.0));
  EXPECT_LT((RingTopCentre(ring, kGravity) - Vector3d(0.0, 0.70, 0.06)).norm(), 1e-15);
  // Upside down (axis along gravity): still the top, against gravity.
  ring.X_WRing = MakePose(Vector3d(0.0, 0.70, 0.03), Vector3d(kPi, 0.0, 0.0));
  EXPECT_LT((RingTopCentre(ring, kGravity) - Vector3d(0.0, 0.70, 0.06)).norm(), 1e-15);
  Scene scene;
  scene.ring = ring;
  scene.peg.length_m = 0.25;
  scene.peg.X_WCylinder = MakePose(Vector3d(0.0, 0.76, 0.125), Vector3d(0.0, 0.0, 0.0));
  EXPECT_LT((ThrowGoal(scene) - Vector3d(0.0, 0.76, 0.25)).norm(), 1e-15);  // ring_over_peg: peg top
  scene.game = Game::kPegIntoRing;
  EXPECT_LT((ThrowGoal(scene) - Vector3d(0.0, 0.70, 0.06)).norm(), 1e-15);
}

}  // namespace
}  // namespace ringtoss
