#pragma once
// Poses and rotations. Monogram notation: X_AB is the pose of frame B in frame A,
// R_AB its rotation, p_AB the position of B's origin in A (all in metres, radians).

#include <Eigen/Geometry>

namespace ringtoss {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// URDF convention: rotation about fixed axes x (roll), then y (pitch), then z (yaw):
// R = Rz(yaw) * Ry(pitch) * Rx(roll).
Matrix3d RotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad);
Matrix3d RotationFromRpy(const Vector3d& rpy_rad);

// Inverse of RotationFromRpy; pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi].
// At pitch = ±pi/2 (gimbal lock) roll is set to 0 and yaw carries the rotation.
Vector3d RpyFromRotation(const Matrix3d& R);

Isometry3d MakePose(const Vector3d& p, const Vector3d& rpy_rad);
Isometry3d MakePose(const Vector3d& p, const Matrix3d& R);

// Everything finite?
bool IsFinite(const Isometry3d& X);

}  // namespace ringtoss
