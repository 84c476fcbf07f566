#pragma once
// The force and torque the air puts on a rigid body (docs/air.md): buoyancy, and per piece of the
// body MuJoCo's ellipsoid fluid model (quadratic blunt/slender drag, angular drag, Kutta and
// Magnus lift, viscous Stokes resistance, the velocity terms of added mass), summed about the
// centre of mass. A pure function of the body's state; no wind (the air is at rest in W).
//
// Frames: W world, B the body frame at its centre of mass, P a piece's frame (its ellipsoid's axes).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/scene/air_settings.h"

namespace ringtoss {

// One piece as the air sees it: an ellipsoid of semi-axes along P's x, y, z, centred at P's origin.
// The physics layer fills these from the collision shape (a capsule of radius r and half-length a
// along y: semi-axes (r, a + r, r); a cylinder of radius r, half-length a along z: (r, r, a)).
// Made by MakeAirPiece, which also works out its added mass once (not every step).
struct AirPiece {
  Eigen::Isometry3d X_BP = Eigen::Isometry3d::Identity();
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d added_mass_m3 = Eigen::Vector3d::Zero();    // virtual mass per unit density
  Eigen::Vector3d added_inertia_m5 = Eigen::Vector3d::Zero(); // virtual moment of inertia per unit density
};

// The body: its mass, the volume it displaces (of the ideal solid, for buoyancy; its centroid is
// the centre of mass, the body being uniform), its principal inertia along B's axes, its pieces.
struct AirBody {
  double mass_kg = 0.0;
  double volume_m3 = 0.0;
  Eigen::Vector3d I_B_kgm2 = Eigen::Vector3d::Zero();
  std::vector<AirPiece> pieces;
};

// A free body's state: B's pose, the centre of mass's velocity and the angular velocity (W).
struct FreeBodyState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();
};

// Force at the centre of mass and torque about it, world frame.
struct AirWrench {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();
};

// The air's wrench on the body (zero when air.enabled is false). Throws InputError for invalid
// settings, a body with mass <= 0, volume < 0 or a piece semi-axis <= 0, or a non-finite state.
AirWrench ComputeAirWrench(const AirSettings& air, const AirBody& body, const FreeBodyState& state,
                           const Eigen::Vector3d& g_W);

// One piece's ellipsoid-model wrench in its own frame P (not W, despite the field names) from
// its velocity at P's origin and angular velocity, both in P: force at P's origin and torque.
AirWrench EllipsoidPieceWrench(const AirSettings& air, const AirPiece& piece, const Eigen::Vector3d& v_P,
                               const Eigen::Vector3d& w_P);

// The added-mass coefficients of an ellipsoid (Lamb, Hydrodynamics §114–115; Tuckerman 1925):
// kappa_i = ∫₀^∞ r_x r_y r_z / ((r_i² + λ) √((r_x² + λ)(r_y² + λ)(r_z² + λ))) dλ, virtual mass
// V κ_i / (2 − κ_i) and virtual moment of inertia per unit density (m³ and m⁵).
struct AddedMass {
  Eigen::Vector3d kappa = Eigen::Vector3d::Zero();
  Eigen::Vector3d mass_m3 = Eigen::Vector3d::Zero();
  Eigen::Vector3d inertia_m5 = Eigen::Vector3d::Zero();
};
AddedMass EllipsoidAddedMass(const Eigen::Vector3d& semi_axes_m);

// A piece with its added mass. Throws InputError for semi-axes that are not finite and > 0.
AirPiece MakeAirPiece(const Eigen::Isometry3d& X_BP, const Eigen::Vector3d& semi_axes_m);

}  // namespace ringtoss
