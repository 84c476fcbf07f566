#include "core/math/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace ringtoss {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PoseTest, RpyMatchesUrdfFixedAxisConvention) {
  // Roll about x first, then pitch about the fixed y, then yaw about the fixed z.
  const Matrix3d R = RotationFromRpy(0.3, -0.4, 1.1);
  const Matrix3d expected = (Eigen::AngleAxisd(1.1, Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.4, Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_TRUE(R.isApprox(expected, 1e-15));
  // A quarter turn in yaw maps x to y.
  EXPECT_TRUE((RotationFromRpy(0, 0, kPi / 2) * Vector3d::UnitX()).isApprox(Vector3d::UnitY(), 1e-15));
}

TEST(PoseTest, RpyRoundTripsAtRandomRotations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> pitch(-kPi / 2 + 1e-6, kPi / 2 - 1e-6);
  for (int i = 0; i < 1000; ++i) {
    const Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    const Vector3d back = RpyFromRotation(RotationFromRpy(rpy));
    EXPECT_TRUE(RotationFromRpy(back).isApprox(RotationFromRpy(rpy), 1e-12)) << rpy.transpose();
    EXPECT_NEAR(back.y(), rpy.y(), 1e-9);
  }
}

TEST(PoseTest, RpyAtGimbalLockStillReproducesTheRotation) {
  for (const double pitch : {kPi / 2, -kPi / 2}) {
    const Matrix3d R = RotationFromRpy(0.7, pitch, -0.2);
    EXPECT_TRUE(RotationFromRpy(RpyFromRotation(R)).isApprox(R, 1e-12));
  }
}

TEST(PoseTest, MakePoseAndFiniteCheck) {
  const Isometry3d X = MakePose(Vector3d(1, 2, 3), Vector3d(0, 0, kPi));
  EXPECT_TRUE((X * Vector3d::UnitX()).isApprox(Vector3d(0, 2, 3), 1e-15));
  EXPECT_TRUE(IsFinite(X));
  EXPECT_FALSE(IsFinite(MakePose(Vector3d(NAN, 0, 0), Vector3d(0, 0, 0))));
}

}  // namespace
}  // namespace ringtoss
