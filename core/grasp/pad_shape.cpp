#include "core/grasp/pad_shape.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ringtoss {
namespace {

constexpr double kAxisTolerance = 1e-9;

// Half-extent along S's axis i.
double AxisHalfExtent(const CollisionShape& shape, int i) {
  switch (shape.type) {
    case ShapeType::kBox: return 0.5 * shape.box_size_m(i);
    case ShapeType::kSphere: return shape.radius_m;
    case ShapeType::kCylinder: return i == 2 ? 0.5 * shape.length_m : shape.radius_m;
    case ShapeType::kCapsule: return i == 2 ? 0.5 * shape.length_m + shape.radius_m : shape.radius_m;
  }
  return 0.0;
}

}  // namespace

double ShapeSupport(const CollisionShape& shape, const Eigen::Vector3d& u_S) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(u_S(i)) > 1.0 - kAxisTolerance) return AxisHalfExtent(shape, i);
  }
  const double radial = std::hypot(u_S.x(), u_S.y());
  switch (shape.type) {
    case ShapeType::kBox: return 0.5 * u_S.cwiseAbs().dot(shape.box_size_m);
    case ShapeType::kSphere: return shape.radius_m * u_S.norm();
    case ShapeType::kCylinder: return shape.radius_m * radial + 0.5 * shape.length_m * std::abs(u_S.z());
    case ShapeType::kCapsule: return shape.radius_m * u_S.norm() + 0.5 * shape.length_m * std::abs(u_S.z());
  }
  return 0.0;
}

double ShapeReachAcross(const CollisionShape& shape, const Eigen::Vector3d& u_S) {
  double reach = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(u_S(i)) < std::numbers::sqrt2 / 2) reach = std::max(reach, AxisHalfExtent(shape, i));
  }
  return reach;
}

double ShapeRadiusAcross(const CollisionShape& shape, const Eigen::Vector3d& u_S) {
  const Eigen::Vector3d u = u_S.normalized();
  double radius = 0.0;
  for (const Eigen::Vector3d& p : ShapeSamplePoints(shape)) radius = std::max(radius, (p - p.dot(u) * u).norm());
  return radius;
}

std::vector<Eigen::Vector3d> ShapeSamplePoints(const CollisionShape& shape) {
  std::vector<Eigen::Vector3d> points;
  if (shape.type == ShapeType::kBox) {
    for (int i = -1; i <= 1; ++i) {
      for (int j = -1; j <= 1; ++j) {
        for (int k = -1; k <= 1; ++k) {
          points.push_back(0.5 * Eigen::Vector3d(i, j, k).cwiseProduct(shape.box_size_m));
        }
      }
    }
    return points;
  }
  const double r = shape.radius_m;
  if (shape.type == ShapeType::kSphere) {
    points.push_back(Eigen::Vector3d::Zero());
    for (int i = 0; i < 3; ++i) {
      points.push_back(r * Eigen::Vector3d::Unit(i));
      points.push_back(-r * Eigen::Vector3d::Unit(i));
    }
    for (int i = -1; i <= 1; i += 2) {
      for (int j = -1; j <= 1; j += 2) {
        for (int k = -1; k <= 1; k += 2) points.push_back(r / std::sqrt(3.0) * Eigen::Vector3d(i, j, k));
      }
    }
    return points;
  }
  const double h = 0.5 * shape.length_m;
  for (const double z : {-h, 0.0, h}) {
    points.push_back(Eigen::Vector3d(0, 0, z));
    for (int a = 0; a < 8; ++a) {
      const double phi = a * std::numbers::pi / 4;
      points.push_back(Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z));
    }
  }
  if (shape.type == ShapeType::kCapsule) {
    points.push_back(Eigen::Vector3d(0, 0, h + r));
    points.push_back(Eigen::Vector3d(0, 0, -h - r));
  }
  return points;
}

}  // namespace ringtoss
