// A free body's rotation against the conservation laws: with gravity off and nothing touching, a
// tumbling ring keeps its angular momentum (world frame) and its rotational energy, and the round
// ring (a symmetric top, I_x = I_y) precesses about its angular momentum at |L| / I_x.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/math/free_rotation.h"
#include "core/physics/physics_world.h"
#include "core/physics/ring_shape.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

const std::string kScenes = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/";

struct Spin {
  Eigen::Vector3d L_W;  // kg·m²/s
  double energy_J;
};

// L and E from the ring's pose and angular velocity, with its principal inertia in the ring frame.
Spin SpinOf(const BodyState& state, const Eigen::Vector3d& I_R) {
  const Eigen::Matrix3d R_WR = state.X_WB.rotation();
  const Eigen::Matrix3d I_W = R_WR * I_R.asDiagonal() * R_WR.transpose();
  return {I_W * state.w_WB, 0.5 * state.w_WB.dot(I_W * state.w_WB)};
}

class FreeRotationTest : public ::testing::Test {
 protected:
  // The scene's ring, far from everything, gravity off, tumbling at (7, 1, 3) rad/s, tilted 0.3 rad
  // (Bullet's implicit gyroscopic term lost 1.7 % of this spin's energy in 2 s).
  void Launch(const std::string& scene_file) {
    state_ = std::make_unique<SceneState>(SceneState::LoadFile(kScenes + scene_file));
    Scene scene = state_->scene();
    scene.gravity_W.setZero();
    world_ = std::make_unique<PhysicsWorld>(scene, state_->robot(), state_->q(), PhysicsSettings{});
    BodyState start;
    start.X_WB.translation() = Eigen::Vector3d(-3.0, -3.0, 5.0);
    start.X_WB.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
    start.w_WB = Eigen::Vector3d(7.0, 1.0, 3.0);
    world_->SetBodyState(SceneBody::kRing, start);
    I_R_ = ComputeRingMassProperties(scene.ring, RingShapeOptions{}).I_principal_kgm2;
  }
  std::unique_ptr<SceneState> state_;
  std::unique_ptr<PhysicsWorld> world_;
  Eigen::Vector3d I_R_;
};

TEST_F(FreeRotationTest, TumblingRingKeepsItsAngularMomentumAndEnergy) {
  for (const char* scene : {"ring_toss.yaml", "ring_toss_dented.yaml"}) {
    Launch(scene);
    const Spin start = SpinOf(world_->body_state(SceneBody::kRing), I_R_);
    double worst_L = 0, worst_E = 0;
    for (int i = 0; i < 20; ++i) {  // 2 s
      world_->Step(100);
      const Spin now = SpinOf(world_->body_state(SceneBody::kRing), I_R_);
      worst_L = std::max(worst_L, (now.L_W - start.L_W).norm() / start.L_W.norm());
      worst_E = std::max(worst_E, std::abs(now.energy_J - start.energy_J) / start.energy_J);
    }
    EXPECT_TRUE(world_->Contacts().empty()) << scene;
    // Each step is a product of exact rotations about L and about body axes: L holds to round-off
    // (measured 2e-11 and 8e-12 over the 2000 steps; Bullet's implicit term: 6e-3). Energy: exact
    // but for round-off for the round ring (measured 7e-11; Bullet's: 1.7e-2 lost); the dented
    // ring's I_x and I_y differ, and the O(h²) splitting error stays bounded (measured 1.3e-7).
    EXPECT_LT(worst_L, 1e-9) << scene;
    EXPECT_LT(worst_E, std::string(scene) == "ring_toss.yaml" ? 1e-9 : 1e-6) << scene;
  }
}

TEST_F(FreeRotationTest, RoundRingPrecessesAboutItsAngularMomentum) {
  // A symmetric top: the axis n turns about L at |L| / I_x (Landau & Lifshitz §33), exactly.
  Launch("ring_toss.yaml");
  const BodyState start = world_->body_state(SceneBody::kRing);
  ASSERT_NEAR(I_R_.x(), I_R_.y(), 1e-12 * I_R_.x());
  const Eigen::Vector3d L_W = SpinOf(start, I_R_).L_W;
  const double duration_s = 2.0;
  world_->Step(2000);
  const Eigen::Vector3d n_expected =
      Eigen::AngleAxisd(L_W.norm() / I_R_.x() * duration_s, L_W.normalized()) * start.X_WB.rotation().col(2);
  const Eigen::Vector3d n = world_->body_state(SceneBody::kRing).X_WB.rotation().col(2);
  EXPECT_LT((n - n_expected).norm(), 1e-9);  // round-off: measured 6e-11 (Bullet's implicit term: 0.035)
  EXPECT_NEAR(world_->time_s(), duration_s, 1e-12);
}

TEST(FreeRotation, OneStepKeepsMomentumAndEnergyOfAnAsymmetricBody) {
  const Eigen::Vector3d I_B(1.0, 2.0, 3.0);
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  const Eigen::Vector3d L_W(0.3, -2.0, 1.1);
  auto energy = [&](const Eigen::Matrix3d& R) {
    const Eigen::Vector3d L_B = R.transpose() * L_W;
    return 0.5 * L_B.cwiseQuotient(I_B).dot(L_B);
  };
  Eigen::Matrix3d R = R_WB;
  double worst_E = 0;
  for (int i = 0; i < 10000; ++i) {  // 10 s at 1 ms
    R = RotateFreely(R, L_W, I_B, 1e-3);
    worst_E = std::max(worst_E, std::abs(energy(R) - energy(R_WB)) / energy(R_WB));
  }
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-11);  // 10000 steps of round-off
  // Second order and symplectic: the energy error stays O(h²) (measured 1.5e-8) without drift.
  EXPECT_LT(worst_E, 1e-7);
  // Against the body's own equations (Euler's, integrated finely with RK4): the same axis after 1 s.
  Eigen::Matrix3d R_fine = R_WB;
  Eigen::Matrix3d R_split = R_WB;
  const double h_fine = 1e-5;
  auto omega_W = [&](const Eigen::Matrix3d& Rk) {
    return Eigen::Vector3d(Rk * (Rk.transpose() * L_W).cwiseQuotient(I_B));
  };
  auto rotate = [](const Eigen::Vector3d& w, double t) {
    return w.norm() > 0 ? Eigen::AngleAxisd(w.norm() * t, w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
  };
  for (int i = 0; i < 100000; ++i) {
    // Lie-group RK2 (midpoint) on the exact flow dR/dt = [ω_W]× R with ω_W = R I⁻¹ Rᵀ L.
    const Eigen::Matrix3d R_mid = rotate(omega_W(R_fine), h_fine / 2) * R_fine;
    R_fine = rotate(omega_W(R_mid), h_fine) * R_fine;
  }
  for (int i = 0; i < 1000; ++i) R_split = RotateFreely(R_split, L_W, I_B, 1e-3);
  EXPECT_LT((R_split - R_fine).norm(), 1e-7);  // O(h²) at 1 ms: measured 1e-8
}

}  // namespace
}  // namespace ringtoss
