#pragma once
// The ring's Bullet collision shape and its mass properties, for the three profiles of the study:
// round (a torus), flat (top and bottom of the tube cut flat, more finger contact) and dented (a
// notch where the fingers grasp).
//
// Ring frame R: origin at the ring centre, z along the ring's axis. Azimuth φ is measured about z
// from +x. The tube's cross-section at azimuth φ, in the half-plane (ρ, z) with ρ the distance from
// the axis, is the disk (ρ − R)² + z² ≤ r² cut to |z| ≤ h(φ):
//   round:  h = r everywhere (no cut);
//   flat:   h = flat_half_height_fraction · r everywhere;
//   dented: h = dent_half_height_fraction · r for |φ| ≤ dent_half_angle_rad (the notch, centred on
//           the ring frame's +x axis: the grasp planner aims the finger pads at azimuth 0), h = r
//           elsewhere. The notch is a groove in the top and bottom, bounded on both sides by the
//           full round tube: its walls are the planes φ = ±dent_half_angle_rad.

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/scene/scene.h"

namespace ringtoss {

struct RingShapeOptions {
  // Pieces around the ring, 4..256. Sets the surface deviation from the ideal solid (≈ 1 mm at 16
  // for R = 0.10 m, falling as 1/segments²) and the contact count (one manifold per piece).
  int segments = 16;
  // flat: the cut half-height as a fraction of the minor radius r, in (0, 1] (1: no cut).
  double flat_half_height_fraction = 0.6;
  // dented: the notch's half-height as a fraction of r, in (0, 1), and its half-span in azimuth
  // about +x, in (0, 60°]. The notch gets its own piece(s), so its walls are exact.
  double dent_half_height_fraction = 0.5;
  double dent_half_angle_rad = 12.0 * 3.14159265358979323846 / 180.0;
  // flat/dented pieces are convex hulls: points on the tube circle per cross-section, 8..64.
  int section_points = 24;
  // Collision margin of the hulls, in [0, 0.25·min(r, cut half-height)]. Bullet inflates a hull by
  // its margin (Minkowski sum with a sphere), so the hull points are placed that far inside the
  // ideal surface: the outer surface is where it should be, with edges rounded by the margin.
  double hull_margin_m = 0.0005;
};

// Bullet's btCompoundShape does not own its children: this keeps them alive together. Move-only;
// the compound must be destroyed before (or with) the children, which member order guarantees.
struct RingCollisionShape {
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::unique_ptr<btCompoundShape> compound;
};

// The ring's collision shape in the ring frame (origin at the ring centre, not at the centre of
// mass: for the dented ring shift the children by −p_RCm_m before using it for a rigid body).
// round: one btCapsuleShape per piece, its segment a chord of the polygon whose vertices are at
//   radius R_v = 2R / (1 + cos(π/N)), so the tube centre line deviates from the circle of radius R
//   by at most ±δ = R(1 − cos(π/N)) / (1 + cos(π/N)) (inside at the chord middles, outside at the
//   vertices) and the surface by the same δ (0.96 mm for R = 0.10 m, N = 16).
// flat/dented: one btConvexHullShape per piece: the cross-section polygon at the piece's two end
//   azimuths, radially scaled about the axis by k = 2 / (1 + cos(Δ/2)) (Δ the widest piece) to
//   balance the chords' inward sag against the ends' outward bulge in the same way; the polygon's
//   circle is balanced likewise (±0.13 mm at 24 points), and the flats and notch walls are exact.
//   Measured against the ideal surface with Bullet's GJK: ±0.97 mm round, ±1.3 mm flat, ±1.5 mm
//   dented at N = 16 (its 24° notch piece is the widest); ±0.06 / 0.13 / 0.15 mm at N = 64.
//   Polyhedral features are not initialised: Bullet's polyhedral clipping path ignores margins.
// Throws InputError for radii that are not positive and finite, r ≥ R, or options out of range.
RingCollisionShape BuildRingCollisionShape(const RingSpec& ring, const RingShapeOptions& options);

// The radius of the largest cylinder about the ring axis that passes through the built shape's
// hole (the ideal ring's is R − r): round R_v·cos(π/N) − r = R − r − δ (0.06903 m for the study's
// ring at N = 16); flat/dented k·cos(Δ/2)·(R − r_p) − margin with r_p the section polygon's vertex
// radius (0.06919 m flat, 0.06910 m dented at the defaults).
double RingCollisionShapeHoleRadius(const RingSpec& ring, const RingShapeOptions& options);

// The cut half-height h(φ) of the profile at azimuth φ (rad), in metres (r where uncut).
double RingProfileHalfHeight(const RingSpec& ring, const RingShapeOptions& options, double azimuth_rad);

// Is p_R (a point in the ring frame, m) inside the ideal solid of the profile (boundary included)?
bool RingSolidContains(const RingSpec& ring, const RingShapeOptions& options, const Eigen::Vector3d& p_R);

struct RingMassProperties {
  double mass_kg = 0.0;
  double volume_m3 = 0.0;        // of the ideal solid (density = mass / volume)
  double I_axis_kgm2 = 0.0;      // about the ring axis through the centre of mass
  double I_diameter_kgm2 = 0.0;  // about a diameter through the centre of mass (dented: mean of x, y)
  // Centre of mass in the ring frame. Zero except for the dented ring, whose notch removes 2.6 % of
  // the material at +x: −2.7 mm along x at the defaults (2.7 % of R, not negligible).
  Eigen::Vector3d p_RCm_m = Eigen::Vector3d::Zero();
  // (Ixx, Iyy, Izz) about the centre of mass along the ring frame's axes, which are principal for
  // every profile (the solid is symmetric under z → −z and y → −y).
  Eigen::Vector3d I_principal_kgm2 = Eigen::Vector3d::Zero();
};

// The solid torus: I_axis = m(R² + ¾r²), I_diameter = m(R²/2 + ⅝r²).
RingMassProperties TorusMassProperties(double mass_kg, double major_radius_m, double minor_radius_m);

// The ideal solid of ring.profile at uniform density with total mass ring.mass_kg (not Bullet's
// box estimate, and not the segmented shape): integrated in cylindrical coordinates, the azimuth
// analytically per region of constant cut, the cross-section by Gauss-Legendre in z = r·sin θ
// (smooth integrand: exact to rounding). For round it equals TorusMassProperties.
RingMassProperties ComputeRingMassProperties(const RingSpec& ring, const RingShapeOptions& options);

}  // namespace ringtoss
