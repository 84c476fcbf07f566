// The ring's collision shape and mass properties against independent truths: the solid torus's
// closed-form inertia, a seeded Monte-Carlo integration of each profile (membership written here
// from the profile definitions, not core's), and Bullet's own GJK distance from points off the
// ideal surface to the built compound (which measures how far the segmented surface strays).

#include "core/physics/ring_shape.h"

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "core/errors.h"

namespace ringtoss {
namespace {

constexpr double kPi = 3.14159265358979323846;

RingSpec StudyRing(RingProfile profile) {
  RingSpec ring;
  ring.major_radius_m = 0.10;
  ring.minor_radius_m = 0.03;
  ring.mass_kg = 0.001;
  ring.profile = profile;
  return ring;
}

// The profile's cut half-height, from the header's definition (independent of core's helper).
double HalfHeight(const RingSpec& ring, const RingShapeOptions& options, double phi) {
  const double r = ring.minor_radius_m;
  if (ring.profile == RingProfile::kFlat) return options.flat_half_height_fraction * r;
  if (ring.profile == RingProfile::kDented) {
    const double wrapped = std::atan2(std::sin(phi), std::cos(phi));
    if (std::abs(wrapped) <= options.dent_half_angle_rad) return options.dent_half_height_fraction * r;
  }
  return r;
}

// Signed distance from p_R to a convex shape placed at X_RChild, by Bullet's GJK (EPA inside).
double ChildDistance(const btConvexShape& child, const btTransform& X_RChild, const btVector3& p_R) {
  btSphereShape point(0.0);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&point, &child, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA.setIdentity();
  input.m_transformA.setOrigin(p_R);
  input.m_transformB = X_RChild;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  return out.m_hasResult ? out.m_distance : std::numeric_limits<double>::infinity();
}

// Distance from a point outside the compound to it (min over children).
double CompoundDistance(const btCompoundShape& compound, const btVector3& p_R) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < compound.getNumChildShapes(); ++i) {
    const auto* child = static_cast<const btConvexShape*>(compound.getChildShape(i));
    best = std::min(best, ChildDistance(*child, compound.getChildTransform(i), p_R));
  }
  return best;
}

// Distance from the ring axis (a long zero-radius capsule, i.e. a segment) to the compound.
double AxisDistance(const btCompoundShape& compound) {
  btCapsuleShapeZ axis(0.0, 1.0);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < compound.getNumChildShapes(); ++i) {
    const auto* child = static_cast<const btConvexShape*>(compound.getChildShape(i));
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa;
    btGjkPairDetector gjk(&axis, child, &simplex, &epa);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA.setIdentity();
    input.m_transformB = compound.getChildTransform(i);
    btPointCollector out;
    gjk.getClosestPoints(input, out, nullptr);
    if (out.m_hasResult) best = std::min(best, out.m_distance);
  }
  return best;
}

struct Deviation {
  double max_outward_m = -std::numeric_limits<double>::infinity();  // shape beyond the ideal surface
  double max_inward_m = -std::numeric_limits<double>::infinity();   // shape short of it
  int samples = 0;
  double MaxAbs() const { return std::max(max_outward_m, max_inward_m); }
};

// Samples the ideal surface (tube, flat cuts, notch floor; not the notch walls), steps kProbe out
// along the normal and asks GJK how far the compound is: kProbe − distance is the shape's surface
// offset there (+ outward).
Deviation MeasureDeviation(const RingSpec& ring, const RingShapeOptions& options, int n_phi, int n_psi) {
  constexpr double kProbe = 0.003;
  const RingCollisionShape shape = BuildRingCollisionShape(ring, options);
  const double R = ring.major_radius_m;
  const double r = ring.minor_radius_m;
  const double wall_skip_rad = 0.005 / (R - r);  // probes near the notch walls would see the wall
  Deviation deviation;
  auto probe = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const Eigen::Vector3d q = p + kProbe * n;
    const double offset = kProbe - CompoundDistance(*shape.compound, btVector3(q.x(), q.y(), q.z()));
    deviation.max_outward_m = std::max(deviation.max_outward_m, offset);
    deviation.max_inward_m = std::max(deviation.max_inward_m, -offset);
    ++deviation.samples;
  };
  for (int i = 0; i < n_phi; ++i) {
    const double phi = 2.0 * kPi * (i + 0.37) / n_phi;  // off the piece boundaries and centres
    if (ring.profile == RingProfile::kDented &&
        std::abs(std::abs(std::atan2(std::sin(phi), std::cos(phi))) - options.dent_half_angle_rad) < wall_skip_rad) {
      continue;
    }
    const double h = HalfHeight(ring, options, phi);
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    for (int j = 0; j < n_psi; ++j) {
      const double psi = 2.0 * kPi * (j + 0.5) / n_psi;
      if (std::abs(r * std::sin(psi)) > h) continue;
      const Eigen::Vector3d n = std::cos(psi) * radial + std::sin(psi) * up;
      probe(R * radial + r * n, n);
    }
    if (h < r) {
      const double w = std::sqrt(r * r - h * h);
      for (int j = 0; j <= 8; ++j) {
        const double u = -w + 2.0 * w * j / 8.0;
        for (double sign : {-1.0, 1.0}) probe((R + u) * radial + sign * h * up, sign * up);
      }
    }
  }
  return deviation;
}

// --- mass properties -------------------------------------------------------------------------

TEST(TorusMassProperties, ClosedForm) {
  const RingMassProperties props = TorusMassProperties(0.001, 0.10, 0.03);
  EXPECT_DOUBLE_EQ(props.mass_kg, 0.001);
  EXPECT_NEAR(props.I_axis_kgm2, 0.001 * (0.01 + 0.75 * 0.0009), 1e-18);   // 1.0675e-5
  EXPECT_NEAR(props.I_diameter_kgm2, 0.001 * (0.005 + 0.625 * 0.0009), 1e-18);  // 5.5625e-6
  EXPECT_NEAR(props.volume_m3, 2.0 * kPi * kPi * 0.10 * 0.0009, 1e-15);
  EXPECT_THROW(TorusMassProperties(0.001, 0.03, 0.03), InputError);
  EXPECT_THROW(TorusMassProperties(0.0, 0.10, 0.03), InputError);
  EXPECT_THROW(TorusMassProperties(std::nan(""), 0.10, 0.03), InputError);
}

TEST(RingMassProperties, RoundIntegrationEqualsClosedForm) {
  for (double r : {0.03, 0.01, 0.09}) {
    RingSpec ring = StudyRing(RingProfile::kRound);
    ring.minor_radius_m = r;
    ring.mass_kg = 0.37;
    const RingMassProperties exact = TorusMassProperties(ring.mass_kg, ring.major_radius_m, r);
    const RingMassProperties integrated = ComputeRingMassProperties(ring, RingShapeOptions{});
    EXPECT_NEAR(integrated.I_axis_kgm2 / exact.I_axis_kgm2, 1.0, 1e-12) << r;
    EXPECT_NEAR(integrated.I_diameter_kgm2 / exact.I_diameter_kgm2, 1.0, 1e-12) << r;
    EXPECT_NEAR(integrated.I_principal_kgm2.x() / exact.I_diameter_kgm2, 1.0, 1e-12) << r;
    EXPECT_NEAR(integrated.I_principal_kgm2.y() / exact.I_diameter_kgm2, 1.0, 1e-12) << r;
    EXPECT_NEAR(integrated.volume_m3 / exact.volume_m3, 1.0, 1e-12) << r;
    EXPECT_LT(integrated.p_RCm_m.norm(), 1e-15) << r;
  }
}

TEST(RingMassProperties, UncutFlatAndShallowDentEqualRound) {
  const RingMassProperties exact = TorusMassProperties(0.001, 0.10, 0.03);
  RingShapeOptions options;
  options.flat_half_height_fraction = 1.0;
  const RingMassProperties flat = ComputeRingMassProperties(StudyRing(RingProfile::kFlat), options);
  EXPECT_NEAR(flat.I_axis_kgm2 / exact.I_axis_kgm2, 1.0, 1e-12);
  options.dent_half_height_fraction = 1.0 - 1e-12;
  const RingMassProperties dented = ComputeRingMassProperties(StudyRing(RingProfile::kDented), options);
  EXPECT_NEAR(dented.I_axis_kgm2 / exact.I_axis_kgm2, 1.0, 1e-9);
  EXPECT_LT(dented.p_RCm_m.norm(), 1e-9);
}

// Monte-Carlo over the bounding box with the profile's own membership test.
struct MonteCarlo {
  double volume_m3, x_cm_m, I_xx_kgm2, I_yy_kgm2, I_zz_kgm2;
  double sigma_x_cm_m;
};

MonteCarlo MonteCarloMass(const RingSpec& ring, const RingShapeOptions& options, int samples) {
  const double R = ring.major_radius_m, r = ring.minor_radius_m;
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> xy(-(R + r), R + r), zd(-r, r);
  double n_in = 0, sx = 0, sxx = 0, syy = 0, szz = 0;
  for (int i = 0; i < samples; ++i) {
    const double x = xy(rng), y = xy(rng), z = zd(rng);
    const double u = std::hypot(x, y) - R;
    if (u * u + z * z > r * r || std::abs(z) > HalfHeight(ring, options, std::atan2(y, x))) continue;
    n_in += 1;
    sx += x;
    sxx += x * x;
    syy += y * y;
    szz += z * z;
  }
  const double box = 4.0 * (R + r) * (R + r) * 2.0 * r;
  const double m = ring.mass_kg;
  MonteCarlo mc;
  mc.volume_m3 = box * n_in / samples;
  mc.x_cm_m = sx / n_in;
  const double ex2 = sxx / n_in, ey2 = syy / n_in, ez2 = szz / n_in;
  mc.I_xx_kgm2 = m * (ey2 + ez2);
  mc.I_yy_kgm2 = m * (ex2 - mc.x_cm_m * mc.x_cm_m + ez2);
  mc.I_zz_kgm2 = m * (ex2 - mc.x_cm_m * mc.x_cm_m + ey2);
  mc.sigma_x_cm_m = std::sqrt((ex2 - mc.x_cm_m * mc.x_cm_m) / n_in);
  return mc;
}

void ExpectMatchesMonteCarlo(RingProfile profile) {
  const RingSpec ring = StudyRing(profile);
  const RingShapeOptions options;
  const RingMassProperties props = ComputeRingMassProperties(ring, options);
  const MonteCarlo mc = MonteCarloMass(ring, options, 4'000'000);
  std::printf("[ measured ] %s: V %.6e m3 (MC %.6e), x_cm %.4e m (MC %.4e ± %.1e), I (%.5e, %.5e, %.5e) kg m2 "
              "(MC %.5e, %.5e, %.5e)\n",
              RingProfileName(profile), props.volume_m3, mc.volume_m3, props.p_RCm_m.x(), mc.x_cm_m,
              mc.sigma_x_cm_m, props.I_principal_kgm2.x(), props.I_principal_kgm2.y(), props.I_principal_kgm2.z(),
              mc.I_xx_kgm2, mc.I_yy_kgm2, mc.I_zz_kgm2);
  // Tolerances ≈ 5 standard errors of 4e6 samples (≈ 1.7e6 inside).
  EXPECT_NEAR(props.volume_m3 / mc.volume_m3, 1.0, 2.5e-3);
  EXPECT_NEAR(props.p_RCm_m.x(), mc.x_cm_m, 5.0 * mc.sigma_x_cm_m);
  EXPECT_NEAR(props.I_principal_kgm2.x() / mc.I_xx_kgm2, 1.0, 2e-3);
  EXPECT_NEAR(props.I_principal_kgm2.y() / mc.I_yy_kgm2, 1.0, 2e-3);
  EXPECT_NEAR(props.I_principal_kgm2.z() / mc.I_zz_kgm2, 1.0, 2e-3);
  EXPECT_DOUBLE_EQ(props.I_axis_kgm2, props.I_principal_kgm2.z());
  EXPECT_DOUBLE_EQ(props.I_diameter_kgm2, 0.5 * (props.I_principal_kgm2.x() + props.I_principal_kgm2.y()));
  EXPECT_EQ(props.p_RCm_m.y(), 0.0);
  EXPECT_EQ(props.p_RCm_m.z(), 0.0);
}

TEST(RingMassProperties, FlatMatchesMonteCarlo) {
  ExpectMatchesMonteCarlo(RingProfile::kFlat);
  // The cut removes the tube's top and bottom, far from the axis in z: I_diameter drops more.
  const RingMassProperties flat = ComputeRingMassProperties(StudyRing(RingProfile::kFlat), RingShapeOptions{});
  const RingMassProperties round = TorusMassProperties(0.001, 0.10, 0.03);
  EXPECT_LT(flat.volume_m3, round.volume_m3);
  EXPECT_LT(flat.I_diameter_kgm2 / round.I_diameter_kgm2, flat.I_axis_kgm2 / round.I_axis_kgm2);
  EXPECT_LT(std::abs(flat.p_RCm_m.x()), 1e-15);
}

TEST(RingMassProperties, DentedMatchesMonteCarloAndShiftsCentreOfMass) {
  ExpectMatchesMonteCarlo(RingProfile::kDented);
  const RingMassProperties dented = ComputeRingMassProperties(StudyRing(RingProfile::kDented), RingShapeOptions{});
  // Material removed at +x moves the centre of mass to −x; closed form of the removed part: two
  // circular segments (area r²(acos(f) − f√(1−f²)) each, centroid at ρ = R) over ±12°.
  const double R = 0.10, r = 0.03, f = 0.5, alpha = 12.0 * kPi / 180.0;
  const double segment_area = r * r * (std::acos(f) - f * std::sqrt(1.0 - f * f));
  const double removed_volume = 2.0 * alpha * R * 2.0 * segment_area;
  EXPECT_NEAR(dented.volume_m3, 2.0 * kPi * kPi * R * r * r - removed_volume, 1e-15);
  EXPECT_LT(dented.p_RCm_m.x(), -0.002);
  EXPECT_GT(dented.p_RCm_m.x(), -0.0035);
}

TEST(RingMassProperties, RejectsBadInput) {
  RingSpec ring = StudyRing(RingProfile::kRound);
  ring.mass_kg = -1.0;
  EXPECT_THROW(ComputeRingMassProperties(ring, RingShapeOptions{}), InputError);
  ring = StudyRing(RingProfile::kFlat);
  RingShapeOptions options;
  options.flat_half_height_fraction = 0.0;
  EXPECT_THROW(ComputeRingMassProperties(ring, options), InputError);
}

// --- collision shape --------------------------------------------------------------------------

TEST(RingCollisionShape, PiecesAndTypes) {
  for (int segments : {4, 16, 256}) {
    RingShapeOptions options;
    options.segments = segments;
    const RingCollisionShape round = BuildRingCollisionShape(StudyRing(RingProfile::kRound), options);
    ASSERT_EQ(round.compound->getNumChildShapes(), segments);
    EXPECT_EQ(round.children.size(), static_cast<std::size_t>(segments));
    EXPECT_EQ(round.compound->getChildShape(0)->getShapeType(), CAPSULE_SHAPE_PROXYTYPE);
    for (RingProfile profile : {RingProfile::kFlat, RingProfile::kDented}) {
      const RingCollisionShape hulls = BuildRingCollisionShape(StudyRing(profile), options);
      ASSERT_EQ(hulls.compound->getNumChildShapes(), segments);
      for (int i = 0; i < segments; ++i) {
        const btCollisionShape* child = hulls.compound->getChildShape(i);
        ASSERT_EQ(child->getShapeType(), CONVEX_HULL_SHAPE_PROXYTYPE);
        EXPECT_DOUBLE_EQ(child->getMargin(), options.hull_margin_m);
        EXPECT_LE(static_cast<const btConvexHullShape*>(child)->getNumPoints(), 2 * (options.section_points + 4));
      }
    }
  }
}

TEST(RingCollisionShape, AabbIsTheRingsBox) {
  // The hulls' cached boxes must be rebuilt after the margin change (else 4 cm fatter).
  for (RingProfile profile : {RingProfile::kRound, RingProfile::kFlat, RingProfile::kDented}) {
    const RingCollisionShape shape = BuildRingCollisionShape(StudyRing(profile), RingShapeOptions{});
    btVector3 lo, hi;
    btTransform identity;
    identity.setIdentity();
    shape.compound->getAabb(identity, lo, hi);
    // R + r = 0.13 m give or take the segmentation, and Bullet's child boxes are rotated local
    // boxes (a little loose); never 4 cm fat.
    EXPECT_GT(hi.x(), 0.128) << RingProfileName(profile);
    EXPECT_LT(hi.x(), 0.14) << RingProfileName(profile);
    EXPECT_LT(lo.y(), -0.128) << RingProfileName(profile);
    EXPECT_GT(lo.y(), -0.14) << RingProfileName(profile);
    EXPECT_LT(hi.z(), 0.032) << RingProfileName(profile);
  }
}

TEST(RingCollisionShape, RejectsBadInput) {
  const RingSpec ring = StudyRing(RingProfile::kRound);
  RingShapeOptions options;
  options.segments = 3;
  EXPECT_THROW(BuildRingCollisionShape(ring, options), InputError);
  options.segments = 257;
  EXPECT_THROW(BuildRingCollisionShape(ring, options), InputError);
  RingSpec bad = ring;
  bad.minor_radius_m = 0.10;
  EXPECT_THROW(BuildRingCollisionShape(bad, RingShapeOptions{}), InputError);
  bad.minor_radius_m = -0.01;
  EXPECT_THROW(BuildRingCollisionShape(bad, RingShapeOptions{}), InputError);
  bad = ring;
  bad.major_radius_m = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BuildRingCollisionShape(bad, RingShapeOptions{}), InputError);
  RingShapeOptions dent;
  dent.dent_half_height_fraction = 1.0;
  EXPECT_THROW(BuildRingCollisionShape(StudyRing(RingProfile::kDented), dent), InputError);
  dent = RingShapeOptions{};
  dent.dent_half_angle_rad = 1.2;
  EXPECT_THROW(BuildRingCollisionShape(StudyRing(RingProfile::kDented), dent), InputError);
  RingShapeOptions margin;
  margin.hull_margin_m = 0.01;
  EXPECT_THROW(BuildRingCollisionShape(StudyRing(RingProfile::kFlat), margin), InputError);
}

TEST(RingCollisionShape, GjkSanityOnOneCapsule) {
  // The probe's convention (distance to the capsule's surface, margin included) on a known case.
  btCapsuleShape capsule(0.03, 0.04);  // axis along local y
  btTransform X;
  X.setIdentity();
  EXPECT_NEAR(ChildDistance(capsule, X, btVector3(0.05, 0.01, 0.0)), 0.02, 1e-9);
  EXPECT_NEAR(ChildDistance(capsule, X, btVector3(0.0, 0.07, 0.0)), 0.02, 1e-9);
}

TEST(RingCollisionShape, SurfaceDeviationFromIdealIsSetBySegmentCount) {
  struct Case {
    RingProfile profile;
    int segments;
    double bound_m;
  };
  // round: ±δ = R(1 − c)/(1 + c), c = cos(π/N) (0.96 mm at 16); hulls: (R + r)(1 − c)/(1 + c) from
  // the chords plus the section polygon's bulge (≈ 1.4 mm at 16).
  for (const Case& c : {Case{RingProfile::kRound, 16, 0.00097}, Case{RingProfile::kFlat, 16, 0.0015},
                        Case{RingProfile::kDented, 16, 0.0015}, Case{RingProfile::kRound, 64, 0.00007},
                        Case{RingProfile::kFlat, 64, 0.00025}, Case{RingProfile::kDented, 64, 0.00025}}) {
    RingShapeOptions options;
    options.segments = c.segments;
    const Deviation d = MeasureDeviation(StudyRing(c.profile), options, c.segments == 16 ? 360 : 256, 48);
    std::printf("[ measured ] %s N=%d: surface outward %+.3f mm, inward %+.3f mm over %d samples\n",
                RingProfileName(c.profile), c.segments, 1e3 * d.max_outward_m, 1e3 * d.max_inward_m, d.samples);
    EXPECT_LT(d.MaxAbs(), c.bound_m) << RingProfileName(c.profile) << " N=" << c.segments;
    EXPECT_GT(d.samples, 1000);
  }
}

TEST(RingCollisionShape, HoleRadius) {
  for (RingProfile profile : {RingProfile::kRound, RingProfile::kFlat, RingProfile::kDented}) {
    for (int segments : {8, 16, 64}) {
      RingShapeOptions options;
      options.segments = segments;
      const RingSpec ring = StudyRing(profile);
      const RingCollisionShape shape = BuildRingCollisionShape(ring, options);
      const double predicted = RingCollisionShapeHoleRadius(ring, options);
      const double measured = AxisDistance(*shape.compound);
      if (segments == 16) {
        std::printf("[ measured ] %s N=16: hole radius %.6f m (ideal %.6f m)\n", RingProfileName(profile), measured,
                    0.07);
      }
      EXPECT_NEAR(measured, predicted, 1e-7) << RingProfileName(profile) << " N=" << segments;
      EXPECT_LT(measured, 0.07) << RingProfileName(profile);
      // Down by at most the chord sag R(1 − c)/(1 + c) plus the hull sections' polygon bulge.
      const double c = std::cos(kPi / segments);
      EXPECT_GT(measured, 0.07 - 0.1 * (1.0 - c) / (1.0 + c) * 1.1 - 0.00015) << RingProfileName(profile);
    }
  }
}

TEST(RingCollisionShape, FlatTopAndBottomAtTheCut) {
  RingShapeOptions options;
  const RingSpec ring = StudyRing(RingProfile::kFlat);
  const RingCollisionShape shape = BuildRingCollisionShape(ring, options);
  const double h = options.flat_half_height_fraction * ring.minor_radius_m;  // 0.018 m
  for (double phi_deg : {0.0, 5.0, 11.25, 47.0, 180.0, 300.0}) {
    for (double rho : {0.09, 0.10, 0.11}) {
      const double phi = phi_deg * kPi / 180.0;
      for (double sign : {1.0, -1.0}) {
        const btVector3 p(rho * std::cos(phi), rho * std::sin(phi), sign * (h + 0.005));
        EXPECT_NEAR(CompoundDistance(*shape.compound, p), 0.005, 1e-7) << phi_deg << " " << rho << " " << sign;
      }
    }
  }
}

TEST(RingCollisionShape, DentIsAGrooveAtPlusX) {
  RingShapeOptions options;
  const RingSpec ring = StudyRing(RingProfile::kDented);
  const RingCollisionShape shape = BuildRingCollisionShape(ring, options);
  const double h_dent = options.dent_half_height_fraction * ring.minor_radius_m;  // 0.015 m
  // Groove floor at azimuth 0 (and near its walls), top and bottom.
  for (double phi_deg : {0.0, 6.0, -8.0}) {
    const double phi = phi_deg * kPi / 180.0;
    for (double sign : {1.0, -1.0}) {
      const btVector3 p(0.10 * std::cos(phi), 0.10 * std::sin(phi), sign * (h_dent + 0.005));
      EXPECT_NEAR(CompoundDistance(*shape.compound, p), 0.005, 1e-7) << phi_deg;
    }
  }
  // Full tube beyond the walls: a point just above the groove floor is inside the tube there.
  for (double phi_deg : {14.0, -14.0, 90.0, 180.0}) {
    const double phi = phi_deg * kPi / 180.0;
    const btVector3 p(0.10 * std::cos(phi), 0.10 * std::sin(phi), 0.0305);
    EXPECT_LT(CompoundDistance(*shape.compound, p), 0.0015) << phi_deg;  // tube top ≈ r, not 0.5 r
  }
  // The wall: from inside the groove at azimuth 0, 2 mm above the floor, the nearest surface is the
  // floor 2 mm away; at azimuth 11.5° the wall (0.5° ≈ 0.87 mm away along the tangent) is nearer.
  const btVector3 mid(0.10, 0.0, h_dent + 0.002);
  EXPECT_NEAR(CompoundDistance(*shape.compound, mid), 0.002, 1e-7);
  const double phi = 11.5 * kPi / 180.0;
  const btVector3 near_wall(0.10 * std::cos(phi), 0.10 * std::sin(phi), h_dent + 0.002);
  EXPECT_NEAR(CompoundDistance(*shape.compound, near_wall), 0.10 * std::sin(0.5 * kPi / 180.0), 1e-7);
}

TEST(RingProfile, MembershipAndHalfHeight) {
  const RingShapeOptions options;
  const RingSpec dented = StudyRing(RingProfile::kDented);
  EXPECT_DOUBLE_EQ(RingProfileHalfHeight(dented, options, 0.0), 0.015);
  EXPECT_DOUBLE_EQ(RingProfileHalfHeight(dented, options, 2.0 * kPi - 0.1), 0.015);
  EXPECT_DOUBLE_EQ(RingProfileHalfHeight(dented, options, 0.3), 0.03);
  EXPECT_TRUE(RingSolidContains(dented, options, Eigen::Vector3d(0.10, 0.0, 0.014)));
  EXPECT_FALSE(RingSolidContains(dented, options, Eigen::Vector3d(0.10, 0.0, 0.016)));
  EXPECT_TRUE(RingSolidContains(dented, options, Eigen::Vector3d(0.0, 0.10, 0.029)));
  EXPECT_FALSE(RingSolidContains(dented, options, Eigen::Vector3d(0.0, 0.0, 0.0)));
}

}  // namespace
}  // namespace ringtoss
