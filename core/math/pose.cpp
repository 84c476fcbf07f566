#include "core/math/pose.h"

#include <cmath>

namespace ringtoss {

Matrix3d RotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Vector3d::UnitX()))
      .toRotationMatrix();
}

Matrix3d RotationFromRpy(const Vector3d& rpy_rad) {
  return RotationFromRpy(rpy_rad.x(), rpy_rad.y(), rpy_rad.z());
}

Vector3d RpyFromRotation(const Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin(p), hypot(R(0,0), R(1,0)) = cos(p) >= 0.
  // atan2 rather than asin: asin loses half the digits near pitch = ±pi/2.
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch > 1e-12) return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
  // Gimbal lock: only roll ∓ yaw is defined; put it all in yaw.
  return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
}

Isometry3d MakePose(const Vector3d& p, const Vector3d& rpy_rad) {
  return MakePose(p, RotationFromRpy(rpy_rad));
}

Isometry3d MakePose(const Vector3d& p, const Matrix3d& R) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

bool IsFinite(const Isometry3d& X) { return X.matrix().allFinite(); }

}  // namespace ringtoss
