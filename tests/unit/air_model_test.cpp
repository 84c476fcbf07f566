// The air model against known answers: buoyancy ρVg of the torus, drag on a sphere and along an
// ellipsoid's axes against ½ρC_dAv², Lamb's added mass of a sphere and a prolate spheroid, the
// symmetry of a ring flying along its axis, a terminal velocity, and the settings' checks.

#include "core/flight/air_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/errors.h"
#include "core/flight/air_flight.h"
#include "core/math/pose.h"
#include "core/physics/air_wrench.h"

namespace ringtoss {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
const Vector3d kGravity(0.0, 0.0, -9.81);

AirSettings Air() {
  AirSettings air;
  air.enabled = true;
  return air;
}

AirBody StudyRing(double mass_kg = 0.1) {
  RingSpec ring;
  ring.mass_kg = mass_kg;
  return RingAirBody(ring, RingShapeOptions{});
}

TEST(AirModel, BuoyancyOfTheRingAtRestIsRhoVg) {
  const AirBody ring = StudyRing();
  const double V = 2.0 * kPi * kPi * 0.10 * 0.03 * 0.03;  // 1.777 L
  EXPECT_NEAR(ring.volume_m3, V, 1e-15);
  EXPECT_EQ(ring.pieces.size(), 16u);
  FreeBodyState at_rest;
  at_rest.X_WB = MakePose(Vector3d(0.3, 0.2, 1.0), Vector3d(0.4, -0.2, 1.0));
  const AirWrench wrench = ComputeAirWrench(Air(), ring, at_rest, kGravity);
  EXPECT_NEAR(wrench.force_W_N.z(), 1.204 * V * 9.81, 1e-15);
  EXPECT_NEAR(wrench.force_W_N.head<2>().norm(), 0.0, 1e-18);
  EXPECT_NEAR(wrench.torque_W_Nm.norm(), 0.0, 1e-18);
}

TEST(AirModel, AirOffOrEmptyGivesNoWrench) {
  FreeBodyState state;
  state.v_WB = Vector3d(3.0, 1.0, -2.0);
  state.w_WB = Vector3d(1.0, 5.0, 20.0);
  AirSettings off;  // enabled = false by default: the study's vacuum
  const AirWrench none = ComputeAirWrench(off, StudyRing(), state, kGravity);
  EXPECT_EQ(none.force_W_N, Vector3d::Zero());
  EXPECT_EQ(none.torque_W_Nm, Vector3d::Zero());
  AirSettings vacuum = Air();
  vacuum.density_kg_m3 = 0.0;
  vacuum.viscosity_Pa_s = 0.0;
  const AirWrench zero = ComputeAirWrench(vacuum, StudyRing(), state, kGravity);
  EXPECT_EQ(zero.force_W_N.norm(), 0.0);
  EXPECT_EQ(zero.torque_W_Nm.norm(), 0.0);
}

// MuJoCo's quadratic drag is ρ C A v², so C_blunt is half the textbook C_d of ½ρC_dAv².
TEST(AirModel, SphereDragIsHalfRhoCdAvSquared) {
  AirSettings air = Air();
  air.viscosity_Pa_s = 0.0;
  air.coefficients.blunt_drag = 0.235;  // a sphere's C_d = 0.47 at Re ~ 1e5
  const double a = 0.05;
  const AirPiece sphere = MakeAirPiece(Eigen::Isometry3d::Identity(), Vector3d(a, a, a));
  const Vector3d v(3.0, -4.0, 12.0);  // 13 m/s, any direction (a sphere has no lift)
  const AirWrench wrench = EllipsoidPieceWrench(air, sphere, v, Vector3d::Zero());
  const double expected = 0.5 * 1.204 * 0.47 * kPi * a * a * v.squaredNorm();
  EXPECT_NEAR(wrench.force_W_N.norm(), expected, 1e-12 * expected);
  EXPECT_NEAR(wrench.force_W_N.normalized().dot(-v.normalized()), 1.0, 1e-14);
  EXPECT_NEAR(wrench.torque_W_Nm.norm(), 0.0, 1e-15);
}

// Along a principal axis the projected area is π r_j r_k and nothing lifts; the slender term
// adds C_slender·(A_max − A_proj).
TEST(AirModel, EllipsoidDragAlongEachAxis) {
  AirSettings air = Air();
  air.viscosity_Pa_s = 0.0;
  const EllipsoidFluidCoefficients& c = air.coefficients;
  const Vector3d r(0.03, 0.05, 0.02);
  const AirPiece piece = MakeAirPiece(Eigen::Isometry3d::Identity(), r);
  const double A_max = kPi * 0.05 * 0.03;
  for (int i = 0; i < 3; ++i) {
    const Vector3d v = 7.0 * Vector3d::Unit(i);
    const double A = kPi * r((i + 1) % 3) * r((i + 2) % 3);
    const double expected = 1.204 * (c.blunt_drag * A + c.slender_drag * (A_max - A)) * 49.0;
    const AirWrench wrench = EllipsoidPieceWrench(air, piece, v, Vector3d::Zero());
    EXPECT_NEAR(wrench.force_W_N(i), -expected, 1e-12 * expected) << i;
    EXPECT_NEAR(wrench.force_W_N.norm(), expected, 1e-12 * expected) << i;
  }
}

// Stokes: 6πμa·v on a sphere, 8πμa³·ω against its turning (air at rest, density 0).
TEST(AirModel, StokesResistanceOfASphere) {
  AirSettings air = Air();
  air.density_kg_m3 = 0.0;
  const double a = 1e-4;
  const AirPiece sphere = MakeAirPiece(Eigen::Isometry3d::Identity(), Vector3d(a, a, a));
  const AirWrench wrench = EllipsoidPieceWrench(air, sphere, Vector3d(0.0, 0.0, -0.01), Vector3d(0.0, 2.0, 0.0));
  EXPECT_NEAR(wrench.force_W_N.z(), 6.0 * kPi * 1.81e-5 * a * 0.01, 1e-22);
  EXPECT_NEAR(wrench.torque_W_Nm.y(), -8.0 * kPi * 1.81e-5 * a * a * a * 2.0, 1e-28);
}

// Lamb §92 and §114: a sphere carries half its displaced mass; a prolate spheroid of
// eccentricity e has α₀ = 2(1 − e²)/e³·(½ln((1 + e)/(1 − e)) − e) along its axis and
// β₀ = 1/e² − (1 − e²)/(2e³)·ln((1 + e)/(1 − e)) across (κ in MuJoCo's notation).
TEST(AirModel, AddedMassOfSphereAndProlateSpheroid) {
  const AddedMass sphere = EllipsoidAddedMass(Vector3d(0.1, 0.1, 0.1));
  const double V = 4.0 / 3.0 * kPi * 1e-3;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sphere.kappa(i), 2.0 / 3.0, 1e-13);
    EXPECT_NEAR(sphere.mass_m3(i), 0.5 * V, 1e-15);
    EXPECT_NEAR(sphere.inertia_m5(i), 0.0, 1e-20);
  }
  const double a = 0.0497, b = 0.03;  // the ring's capsule pieces as ellipsoids
  const double e = std::sqrt(1.0 - b * b / (a * a));
  const double log_term = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (0.5 * log_term - e);
  const double beta0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e * e * e) * log_term;
  const AddedMass spheroid = EllipsoidAddedMass(Vector3d(b, b, a));
  EXPECT_NEAR(spheroid.kappa.z(), alpha0, 1e-12);
  EXPECT_NEAR(spheroid.kappa.x(), beta0, 1e-12);
  EXPECT_NEAR(spheroid.kappa.y(), beta0, 1e-12);
  EXPECT_NEAR(spheroid.kappa.sum(), 2.0, 1e-12);  // Σκ = 2 for every ellipsoid
  EXPECT_NEAR(spheroid.inertia_m5.z(), 0.0, 1e-20);  // no moment about the symmetry axis
  EXPECT_GT(spheroid.inertia_m5.x(), 0.0);
}

// A flat ring flying along its axis, spinning about it: by symmetry the side force and the torque
// about any diameter vanish, and the force is along −v.
TEST(AirModel, RingMovingAlongItsAxisHasNoSideForce) {
  const AirBody ring = StudyRing();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 10; ++trial) {
    FreeBodyState state;
    state.X_WB = MakePose(Vector3d(0.0, 0.0, 1.0), Vector3d(angle(rng), angle(rng), angle(rng)));
    const Vector3d axis_W = state.X_WB.linear().col(2);
    state.v_WB = 6.0 * axis_W;
    state.w_WB = 15.0 * axis_W;
    AirSettings air = Air();
    air.density_kg_m3 = 1.204;
    const AirWrench wrench = ComputeAirWrench(air, ring, state, Vector3d::Zero());  // no buoyancy
    const Vector3d side = wrench.force_W_N - wrench.force_W_N.dot(axis_W) * axis_W;
    EXPECT_LT(side.norm(), 1e-12 * wrench.force_W_N.norm()) << trial;
    EXPECT_LT(wrench.force_W_N.dot(axis_W), 0.0);
    const Vector3d tilt = wrench.torque_W_Nm - wrench.torque_W_Nm.dot(axis_W) * axis_W;
    EXPECT_LT(tilt.norm(), 1e-12) << trial;
    // Without Kutta lift (whose tangential part on the oblique pieces can drive the spin), the
    // spin is damped.
    air.coefficients.kutta_lift = 0.0;
    EXPECT_LT(ComputeAirWrench(air, ring, state, Vector3d::Zero()).torque_W_Nm.dot(axis_W), 0.0);
  }
}

// A sphere dropped from rest reaches v_t where weight − buoyancy = drag:
// (m − ρV) g = ρ C_blunt π a² v_t² + 6πμa v_t (a quadratic in v_t).
TEST(AirModel, TerminalVelocityOfAFallingSphere) {
  AirSettings air = Air();
  const double a = 0.02, m = 0.005;
  AirBody ball;
  ball.mass_kg = m;
  ball.volume_m3 = 4.0 / 3.0 * kPi * a * a * a;
  ball.I_B_kgm2 = Vector3d::Constant(0.4 * m * a * a);
  ball.pieces.push_back(MakeAirPiece(Eigen::Isometry3d::Identity(), Vector3d(a, a, a)));
  const double A2 = 1.204 * air.coefficients.blunt_drag * kPi * a * a;
  const double A1 = 6.0 * kPi * air.viscosity_Pa_s * a;
  const double W = (m - 1.204 * ball.volume_m3) * 9.81;
  const double v_t = (-A1 + std::sqrt(A1 * A1 + 4.0 * A2 * W)) / (2.0 * A2);
  FreeBodyState state;
  state.X_WB.translation() = Vector3d(0.0, 0.0, 100.0);
  for (int k = 0; k < 20000; ++k) state = StepAirFlight(air, ball, state, kGravity, 0.001);
  EXPECT_NEAR(-state.v_WB.z(), v_t, 1e-9 * v_t);
  EXPECT_NEAR(state.v_WB.head<2>().norm(), 0.0, 1e-15);
}

TEST(AirSettingsCheck, BadValuesNameTheKey) {
  AirSettings air = Air();
  air.density_kg_m3 = -1.0;
  ASSERT_TRUE(FindAirSettingsIssue(air));
  EXPECT_EQ(FindAirSettingsIssue(air)->key, "air.density");
  EXPECT_THROW(ValidateAirSettings(air), InputError);
  air.density_kg_m3 = 1.2;
  air.viscosity_Pa_s = std::nan("");
  EXPECT_EQ(FindAirSettingsIssue(air)->key, "air.viscosity");
  air.viscosity_Pa_s = 1.8e-5;
  air.coefficients.kutta_lift = 11.0;
  EXPECT_EQ(FindAirSettingsIssue(air)->message, "air.coefficients.kutta_lift must be a finite number in [0, 10], got 11");
  air.coefficients.kutta_lift = 1.0;
  EXPECT_FALSE(FindAirSettingsIssue(air));
  FreeBodyState state;
  AirBody body = StudyRing();
  body.mass_kg = 0.0;
  EXPECT_THROW(ComputeAirWrench(air, body, state, kGravity), InputError);
  EXPECT_THROW(MakeAirPiece(Eigen::Isometry3d::Identity(), Vector3d(0.1, -0.1, 0.1)), InputError);
}

}  // namespace
}  // namespace ringtoss
