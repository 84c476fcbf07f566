#include "core/math/free_rotation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ringtoss {
namespace {

Eigen::Matrix3d Turn(double angle_rad, const Eigen::Vector3d& unit_axis) {
  return Eigen::AngleAxisd(angle_rad, unit_axis).toRotationMatrix();
}

}  // namespace

Eigen::Matrix3d RotateFreely(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& L_W, const Eigen::Vector3d& I_B,
                             double h_s) {
  // a, b: the pair of closest moments; c: the third.
  int c = 0;
  double closest = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::abs(1 / I_B((k + 1) % 3) - 1 / I_B((k + 2) % 3));
    if (gap < closest) {
      closest = gap;
      c = k;
    }
  }
  const int a = (c + 1) % 3, b = (c + 2) % 3;
  // A turn about body axis k at the rate L_k·(1/I_k − 1/I_a), for t seconds.
  auto body_turn = [&](const Eigen::Matrix3d& R, int k, double t_s) -> Eigen::Matrix3d {
    const double L_k = R.col(k).dot(L_W);  // (Rᵀ L_W)_k
    const double rate = L_k * (1 / I_B(k) - 1 / I_B(a));
    return R * Turn(rate * t_s, Eigen::Vector3d::Unit(k));
  };
  Eigen::Matrix3d R = body_turn(R_WB, b, h_s / 2);
  R = body_turn(R, c, h_s);
  R = body_turn(R, b, h_s / 2);
  const double L = L_W.norm();
  if (L > 0) R = Turn(L / I_B(a) * h_s, L_W / L) * R;
  return R;
}

}  // namespace ringtoss
