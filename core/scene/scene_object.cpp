#include "core/scene/scene_object.h"

namespace ringtoss {

Eigen::Vector3d ObjectPrincipalInertia(const ObjectSpec& object) {
  const double m = object.mass_kg;
  const CollisionShape& s = object.shape;
  switch (s.type) {
    case ShapeType::kBox: {
      const Eigen::Vector3d d2 = s.box_size_m.cwiseAbs2();
      return m / 12.0 * Eigen::Vector3d(d2.y() + d2.z(), d2.x() + d2.z(), d2.x() + d2.y());
    }
    case ShapeType::kCylinder: {
      const double r = s.radius_m, L = s.length_m;
      const double across = m * (3.0 * r * r + L * L) / 12.0;
      return Eigen::Vector3d(across, across, 0.5 * m * r * r);
    }
    case ShapeType::kSphere: return Eigen::Vector3d::Constant(0.4 * m * s.radius_m * s.radius_m);
    case ShapeType::kCapsule: break;  // not an object shape (the loader refuses it)
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace ringtoss
