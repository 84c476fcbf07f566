#include "core/physics/air_wrench.h"

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>

#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "core/physics/bullet_convert.h"

namespace ringtoss {

AirBody RingAirBody(const RingSpec& ring, const RingShapeOptions& options) {
  const RingMassProperties mass = ComputeRingMassProperties(ring, options);
  const RingCollisionShape shape = BuildRingCollisionShape(ring, options);
  AirBody body;
  body.mass_kg = mass.mass_kg;
  body.volume_m3 = mass.volume_m3;
  body.I_B_kgm2 = mass.I_principal_kgm2;
  const double r = ring.minor_radius_m;
  const int n = shape.compound->getNumChildShapes();
  for (int i = 0; i < n; ++i) {
    Eigen::Isometry3d X_BP = ToEigen(shape.compound->getChildTransform(i));
    X_BP.translation() -= mass.p_RCm_m;  // the ring frame to the centre-of-mass frame
    Eigen::Vector3d semi_axes_m;
    if (const auto* capsule = dynamic_cast<const btCapsuleShape*>(shape.compound->getChildShape(i))) {
      semi_axes_m = Eigen::Vector3d(r, capsule->getHalfHeight() + r, r);
    } else {
      // A hull: the half extents of its box in the piece frame (margin included).
      btVector3 lo, hi;
      shape.compound->getChildShape(i)->getAabb(btTransform::getIdentity(), lo, hi);
      semi_axes_m = 0.5 * ToEigen(hi - lo);
    }
    body.pieces.push_back(MakeAirPiece(X_BP, semi_axes_m));
  }
  return body;
}

AirBody PegAirBody(const CylinderSpec& peg) {
  const double m = peg.mass_kg, r = peg.radius_m, L = peg.length_m;
  if (!(m > 0.0) || !(r > 0.0) || !(L > 0.0) || !std::isfinite(m + r + L)) {
    throw InputError("air: the peg needs mass, radius and length > 0");
  }
  AirBody body;
  body.mass_kg = m;
  body.volume_m3 = std::numbers::pi * r * r * L;
  const double I_across = m * (3.0 * r * r + L * L) / 12.0;
  body.I_B_kgm2 = Eigen::Vector3d(I_across, I_across, 0.5 * m * r * r);
  body.pieces.push_back(MakeAirPiece(Eigen::Isometry3d::Identity(), Eigen::Vector3d(r, r, 0.5 * L)));
  return body;
}

AirWrench ApplyAirWrench(btRigidBody& body, const AirSettings& air, const AirBody& air_body, const Eigen::Vector3d& g_W) {
  FreeBodyState state;
  state.X_WB = ToEigen(body.getCenterOfMassTransform());
  state.v_WB = ToEigen(body.getLinearVelocity());
  state.w_WB = ToEigen(body.getAngularVelocity());
  const AirWrench wrench = ComputeAirWrench(air, air_body, state, g_W);
  if (!air.enabled) return wrench;
  body.applyCentralForce(ToBt(wrench.force_W_N));
  body.applyTorque(ToBt(wrench.torque_W_Nm));
  return wrench;
}

}  // namespace ringtoss
