#pragma once
// Conversions between Eigen and Bullet (double precision) value types.

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ringtoss {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}
inline Eigen::Matrix3d ToEigen(const btMatrix3x3& R) {
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) M(i, j) = R[i][j];
  }
  return M;
}

inline btTransform ToBt(const Eigen::Isometry3d& X) {
  return btTransform(ToBt(Eigen::Matrix3d(X.rotation())), ToBt(Eigen::Vector3d(X.translation())));
}
inline Eigen::Isometry3d ToEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ToEigen(X.getBasis());
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

inline btQuaternion ToBtQuaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}

}  // namespace ringtoss
