#include "core/physics/ring_shape.h"

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/math/gauss_legendre.h"

namespace ringtoss {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Num(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

void ValidateRadii(double major_radius_m, double minor_radius_m) {
  if (!std::isfinite(major_radius_m) || major_radius_m <= 0.0) {
    throw InputError("ring major radius must be a positive finite number, got " + Num(major_radius_m));
  }
  if (!std::isfinite(minor_radius_m) || minor_radius_m <= 0.0) {
    throw InputError("ring minor radius must be a positive finite number, got " + Num(minor_radius_m));
  }
  if (minor_radius_m >= major_radius_m) {
    throw InputError("ring minor radius (" + Num(minor_radius_m) + " m) must be < its major radius (" +
                     Num(major_radius_m) + " m)");
  }
}

void ValidateOptions(const RingSpec& ring, const RingShapeOptions& options) {
  ValidateRadii(ring.major_radius_m, ring.minor_radius_m);
  if (options.segments < 4 || options.segments > 256) {
    throw InputError("ring shape segments must be in 4..256, got " + std::to_string(options.segments));
  }
  if (options.section_points < 8 || options.section_points > 64) {
    throw InputError("ring shape section points must be in 8..64, got " + std::to_string(options.section_points));
  }
  const double flat = options.flat_half_height_fraction;
  if (!std::isfinite(flat) || flat <= 0.0 || flat > 1.0) {
    throw InputError("ring flat half-height fraction must be in (0, 1], got " + Num(flat));
  }
  const double dent = options.dent_half_height_fraction;
  if (!std::isfinite(dent) || dent <= 0.0 || dent >= 1.0) {
    throw InputError("ring dent half-height fraction must be in (0, 1), got " + Num(dent));
  }
  const double angle = options.dent_half_angle_rad;
  if (!std::isfinite(angle) || angle <= 0.0 || angle > kPi / 3.0 + 1e-12) {
    throw InputError("ring dent half-angle must be in (0, 60 deg], got " + Num(angle * 180.0 / kPi) + " deg");
  }
  double cut_fraction = 1.0;
  if (ring.profile == RingProfile::kFlat) cut_fraction = flat;
  if (ring.profile == RingProfile::kDented) cut_fraction = dent;
  const double smallest_cut_m = cut_fraction * ring.minor_radius_m;
  const double margin = options.hull_margin_m;
  if (std::isfinite(margin) && margin >= 0.0 && margin > 0.25 * smallest_cut_m && margin == RingShapeOptions{}.hull_margin_m) {
    // The scene's tube, not our margin, is what is wrong: say so in its terms.
    throw InputError("ring.minor_radius " + Num(ring.minor_radius_m) + " m is too thin for the ring's collision shape (" +
                     RingProfileName(ring.profile) + " profile): it needs at least " +
                     Num(4.0 * margin / cut_fraction) + " m");
  }
  if (!std::isfinite(margin) || margin < 0.0 || margin > 0.25 * smallest_cut_m) {
    throw InputError("ring hull margin must be in [0, " + Num(0.25 * smallest_cut_m) + "] m, got " + Num(margin));
  }
}

// One piece of the ring: azimuths [phi0, phi1] and the cut half-height over it.
struct Piece {
  double phi0_rad;
  double phi1_rad;
  double half_height_m;
  bool wall_at_phi0 = false;  // this end is a notch wall (exposed, not hidden in the next piece)
  bool wall_at_phi1 = false;
};

std::vector<Piece> Pieces(const RingSpec& ring, const RingShapeOptions& options) {
  const int n = options.segments;
  const double r = ring.minor_radius_m;
  std::vector<Piece> pieces;
  if (ring.profile == RingProfile::kDented) {
    // The notch gets whole pieces so its walls fall on piece boundaries.
    const double alpha = options.dent_half_angle_rad;
    const int n_notch = std::clamp(static_cast<int>(std::lround(2.0 * alpha * n / (2.0 * kPi))), 1, n - 3);
    const int n_rest = n - n_notch;
    const double h_notch = options.dent_half_height_fraction * r;
    for (int i = 0; i < n_notch; ++i) {
      pieces.push_back({-alpha + 2.0 * alpha * i / n_notch, -alpha + 2.0 * alpha * (i + 1) / n_notch, h_notch, false,
                        false});
    }
    const double rest = 2.0 * kPi - 2.0 * alpha;
    for (int i = 0; i < n_rest; ++i) {
      pieces.push_back({alpha + rest * i / n_rest, alpha + rest * (i + 1) / n_rest, r, i == 0, i == n_rest - 1});
    }
    return pieces;
  }
  // Pieces centred on 2πi/N, so one is centred on +x (a chord middle where the fingers grasp).
  const double h = ring.profile == RingProfile::kFlat ? options.flat_half_height_fraction * r : r;
  for (int i = 0; i < n; ++i) {
    pieces.push_back({(2.0 * i - 1.0) * kPi / n, (2.0 * i + 1.0) * kPi / n, h, false, false});
  }
  return pieces;
}

double WidestPiece(const std::vector<Piece>& pieces) {
  double widest = 0.0;
  for (const Piece& piece : pieces) widest = std::max(widest, piece.phi1_rad - piece.phi0_rad);
  return widest;
}

// Vertex radius of a K-gon balancing its edges' sag against its vertices' bulge about a circle.
double BalancedPolygonRadius(double circle_radius_m, int sides) {
  return 2.0 * circle_radius_m / (1.0 + std::cos(kPi / sides));
}

// The cross-section polygon in (u, z), u = ρ − R, shrunk by the margin (Bullet adds it back).
std::vector<Eigen::Vector2d> SectionPolygon(double r, double half_height_m, double margin_m, int points) {
  const double r_p = BalancedPolygonRadius(r - margin_m, points);
  const bool cut = half_height_m < r;
  const double h_inner = half_height_m - margin_m;
  std::vector<Eigen::Vector2d> polygon;
  for (int j = 0; j < points; ++j) {
    const double psi = 2.0 * kPi * j / points;
    const Eigen::Vector2d q(r_p * std::cos(psi), r_p * std::sin(psi));
    if (!cut || std::abs(q.y()) < h_inner - 1e-9 * r) polygon.push_back(q);
  }
  if (cut) {
    const double u = std::sqrt(r_p * r_p - h_inner * h_inner);
    for (double su : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) polygon.emplace_back(su * u, sz * h_inner);
    }
  }
  return polygon;
}

double SectionInnermostU(double r, double margin_m, int points) {
  const double r_p = BalancedPolygonRadius(r - margin_m, points);
  return points % 2 == 0 ? -r_p : -r_p * std::cos(kPi / points);
}

btTransform PieceFrame(double phi_mid_rad, double radius_m) {
  btTransform X;
  X.setBasis(btMatrix3x3(btQuaternion(btVector3(0, 0, 1), phi_mid_rad)));
  X.setOrigin(btVector3(radius_m * std::cos(phi_mid_rad), radius_m * std::sin(phi_mid_rad), 0.0));
  return X;
}

// Gauss-Legendre nodes and weights on [−1, 1] (Newton on P_n from the Chebyshev guesses).
constexpr int kGaussPoints = 48;
using GaussRule = GaussLegendreRule<kGaussPoints>;

const GaussRule& Gauss() {
  static const GaussRule rule = MakeGaussLegendreRule<kGaussPoints>();
  return rule;
}

// Cross-section moments of the cut disk, ∫∫ f dρ dz for f = ρ, ρ², ρ³, z²ρ.
struct SectionMoments {
  double rho1 = 0.0;
  double rho2 = 0.0;
  double rho3 = 0.0;
  double z2rho1 = 0.0;
};

SectionMoments CutDiskMoments(double R, double r, double half_height_m) {
  // z = r sin θ makes the half-width w = r cos θ smooth, so Gauss-Legendre is exact to rounding.
  const double theta_max = std::asin(std::min(1.0, half_height_m / r));
  const GaussRule& g = Gauss();
  SectionMoments m;
  for (int i = 0; i < kGaussPoints; ++i) {
    const double theta = theta_max * g.x[i];
    const double z = r * std::sin(theta);
    const double w = r * std::cos(theta);
    const double weight = g.w[i] * theta_max * w;  // dz = r cos θ dθ = w dθ
    // ∫ρ^k dρ over [R − w, R + w], expanded (no cancellation).
    const double i1 = 2.0 * R * w;
    const double i2 = 2.0 * R * R * w + 2.0 / 3.0 * w * w * w;
    const double i3 = 2.0 * R * R * R * w + 2.0 * R * w * w * w;
    m.rho1 += weight * i1;
    m.rho2 += weight * i2;
    m.rho3 += weight * i3;
    m.z2rho1 += weight * z * z * i1;
  }
  return m;
}

}  // namespace

double RingProfileHalfHeight(const RingSpec& ring, const RingShapeOptions& options, double azimuth_rad) {
  const double r = ring.minor_radius_m;
  switch (ring.profile) {
    case RingProfile::kRound:
      return r;
    case RingProfile::kFlat:
      return options.flat_half_height_fraction * r;
    case RingProfile::kDented:
      return std::abs(std::remainder(azimuth_rad, 2.0 * kPi)) <= options.dent_half_angle_rad
                 ? options.dent_half_height_fraction * r
                 : r;
  }
  return r;
}

bool RingSolidContains(const RingSpec& ring, const RingShapeOptions& options, const Eigen::Vector3d& p_R) {
  const double rho = std::hypot(p_R.x(), p_R.y());
  const double u = rho - ring.major_radius_m;
  const double r = ring.minor_radius_m;
  if (u * u + p_R.z() * p_R.z() > r * r) return false;
  return std::abs(p_R.z()) <= RingProfileHalfHeight(ring, options, std::atan2(p_R.y(), p_R.x()));
}

RingCollisionShape BuildRingCollisionShape(const RingSpec& ring, const RingShapeOptions& options) {
  ValidateOptions(ring, options);
  const double R = ring.major_radius_m;
  const double r = ring.minor_radius_m;
  const std::vector<Piece> pieces = Pieces(ring, options);

  RingCollisionShape shape;
  shape.compound = std::make_unique<btCompoundShape>(true, static_cast<int>(pieces.size()));

  if (ring.profile == RingProfile::kRound) {
    const double half_angle = kPi / options.segments;
    const double vertex_radius = 2.0 * R / (1.0 + std::cos(half_angle));
    const double chord = 2.0 * vertex_radius * std::sin(half_angle);
    for (const Piece& piece : pieces) {
      // btCapsuleShape's axis is its local y: the piece frame puts y along the tangent.
      auto capsule = std::make_unique<btCapsuleShape>(r, chord);
      const double phi_mid = 0.5 * (piece.phi0_rad + piece.phi1_rad);
      shape.compound->addChildShape(PieceFrame(phi_mid, vertex_radius * std::cos(half_angle)), capsule.get());
      shape.children.push_back(std::move(capsule));
    }
    return shape;
  }

  const double margin = options.hull_margin_m;
  const double scale = 2.0 / (1.0 + std::cos(0.5 * WidestPiece(pieces)));
  for (const Piece& piece : pieces) {
    const std::vector<Eigen::Vector2d> section = SectionPolygon(r, piece.half_height_m, margin, options.section_points);
    const double phi_mid = 0.5 * (piece.phi0_rad + piece.phi1_rad);
    const btTransform X_RPiece = PieceFrame(phi_mid, R);
    const btTransform X_PieceR = X_RPiece.inverse();
    auto hull = std::make_unique<btConvexHullShape>();
    for (int end = 0; end < 2; ++end) {
      const double phi = end == 0 ? piece.phi0_rad : piece.phi1_rad;
      // A notch wall is a planar end face: set it back by the margin, which Bullet adds back.
      const bool wall = end == 0 ? piece.wall_at_phi0 : piece.wall_at_phi1;
      const double into_piece = end == 0 ? 1.0 : -1.0;
      const btVector3 setback = wall ? into_piece * margin * btVector3(-std::sin(phi), std::cos(phi), 0.0)
                                     : btVector3(0.0, 0.0, 0.0);
      for (const Eigen::Vector2d& q : section) {
        const double rho = scale * (R + q.x());
        const btVector3 p_R(rho * std::cos(phi), rho * std::sin(phi), q.y());
        hull->addPoint(X_PieceR * (p_R + setback), false);
      }
    }
    // Every point is a hull vertex already; optimizeConvexHull() would quantize them (≈ 7 µm).
    hull->setMargin(margin);
    hull->recalcLocalAabb();  // the cached box was made with the default 4 cm margin
    shape.compound->addChildShape(X_RPiece, hull.get());
    shape.children.push_back(std::move(hull));
  }
  return shape;
}

double RingCollisionShapeHoleRadius(const RingSpec& ring, const RingShapeOptions& options) {
  ValidateOptions(ring, options);
  const double R = ring.major_radius_m;
  const double r = ring.minor_radius_m;
  if (ring.profile == RingProfile::kRound) {
    const double c = std::cos(kPi / options.segments);
    return 2.0 * R * c / (1.0 + c) - r;
  }
  const double c = std::cos(0.5 * WidestPiece(Pieces(ring, options)));
  const double u_min = SectionInnermostU(r, options.hull_margin_m, options.section_points);
  return 2.0 * c / (1.0 + c) * (R + u_min) - options.hull_margin_m;
}

RingMassProperties TorusMassProperties(double mass_kg, double major_radius_m, double minor_radius_m) {
  ValidateRadii(major_radius_m, minor_radius_m);
  if (!std::isfinite(mass_kg) || mass_kg <= 0.0) {
    throw InputError("ring mass must be a positive finite number, got " + Num(mass_kg));
  }
  const double R2 = major_radius_m * major_radius_m;
  const double r2 = minor_radius_m * minor_radius_m;
  RingMassProperties props;
  props.mass_kg = mass_kg;
  props.volume_m3 = 2.0 * kPi * kPi * major_radius_m * r2;
  props.I_axis_kgm2 = mass_kg * (R2 + 0.75 * r2);
  props.I_diameter_kgm2 = mass_kg * (0.5 * R2 + 0.625 * r2);
  props.I_principal_kgm2 = Eigen::Vector3d(props.I_diameter_kgm2, props.I_diameter_kgm2, props.I_axis_kgm2);
  return props;
}

RingMassProperties ComputeRingMassProperties(const RingSpec& ring, const RingShapeOptions& options) {
  ValidateOptions(ring, options);
  const double m = ring.mass_kg;
  if (!std::isfinite(m) || m <= 0.0) throw InputError("ring mass must be a positive finite number, got " + Num(m));
  const double R = ring.major_radius_m;
  const double r = ring.minor_radius_m;

  // Regions of constant cut: [a, b] in azimuth.
  struct Region {
    double a, b, half_height_m;
  };
  std::vector<Region> regions;
  switch (ring.profile) {
    case RingProfile::kRound:
      regions.push_back({0.0, 2.0 * kPi, r});
      break;
    case RingProfile::kFlat:
      regions.push_back({0.0, 2.0 * kPi, options.flat_half_height_fraction * r});
      break;
    case RingProfile::kDented: {
      const double alpha = options.dent_half_angle_rad;
      regions.push_back({-alpha, alpha, options.dent_half_height_fraction * r});
      regions.push_back({alpha, 2.0 * kPi - alpha, r});
      break;
    }
  }

  // x = ρ cos φ, y = ρ sin φ, dV = ρ dρ dz dφ.
  double volume = 0.0, sum_x = 0.0, sum_xx = 0.0, sum_yy = 0.0, sum_zz = 0.0;
  for (const Region& region : regions) {
    const SectionMoments s = CutDiskMoments(R, r, region.half_height_m);
    const double d_phi = region.b - region.a;
    const double int_cos = std::sin(region.b) - std::sin(region.a);
    const double int_cos2_minus_sin2 = 0.5 * (std::sin(2.0 * region.b) - std::sin(2.0 * region.a));
    volume += d_phi * s.rho1;
    sum_x += int_cos * s.rho2;
    sum_xx += 0.5 * (d_phi + int_cos2_minus_sin2) * s.rho3;
    sum_yy += 0.5 * (d_phi - int_cos2_minus_sin2) * s.rho3;
    sum_zz += d_phi * s.z2rho1;
  }
  const double density = m / volume;
  const double x_cm = sum_x / volume;

  RingMassProperties props;
  props.mass_kg = m;
  props.volume_m3 = volume;
  props.p_RCm_m = Eigen::Vector3d(x_cm, 0.0, 0.0);
  // Parallel-axis shift of the y and z axes to the centre of mass (it lies on x).
  const double Ixx = density * (sum_yy + sum_zz);
  const double Iyy = density * (sum_xx + sum_zz) - m * x_cm * x_cm;
  const double Izz = density * (sum_xx + sum_yy) - m * x_cm * x_cm;
  props.I_principal_kgm2 = Eigen::Vector3d(Ixx, Iyy, Izz);
  props.I_axis_kgm2 = Izz;
  props.I_diameter_kgm2 = 0.5 * (Ixx + Iyy);
  return props;
}

}  // namespace ringtoss
