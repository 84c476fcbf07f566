#pragma once
// Rigid-body inverse dynamics of a fixed-base RobotModel: recursive Newton–Euler (RNEA) for
// τ = M(q) q̈ + C(q, q̇) q̇ + g(q), and the composite-rigid-body algorithm (CRBA) for M(q).
//
// Bodies: one per movable joint (its child link, in that link's frame), plus the fixed base.
// Links attached by fixed joints merge rigidly into the body they hang from; links without an
// inertial are massless; whatever merges into the base (the root link, ...) never moves and so
// produces no joint torque. Joint friction, damping and rotor inertia are not modelled.
//
// Units: m, rad, kg, s; τ in N·m (revolute, continuous) or N (prismatic), one entry per q.
// X_WB: the root link's pose in the world; gravity_W: gravitational acceleration in the world
// (m/s², e.g. (0, 0, −9.81)). Only X_WB's rotation matters for a fixed base.
//
// The walks themselves are core/dynamics/multibody_dynamics.h, over RobotModel::multibody().
//
// Not thread-safe: an instance keeps its scratch (MultibodyData); use one instance per thread.
// After construction Compute into a caller's τ of the right size allocates nothing; the calls
// that return vectors or matrices allocate them.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/model/multibody_data.h"
#include "core/model/robot_model.h"

namespace ringtoss {

class InverseDynamics {
 public:
  // Keeps a reference to `model`, which must outlive this object and not change.
  explicit InverseDynamics(const RobotModel& model);

  const RobotModel& model() const { return *model_; }

  // Joint torques / forces τ that produce accelerations qdd at (q, qd) under gravity, the base
  // fixed at X_WB, into tau (resized to n entries if it has another size). Throws InputError on a
  // wrong size or a value that is not finite.
  void Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
               const Eigen::Vector3d& gravity_W, const Eigen::Isometry3d& X_WB, Eigen::VectorXd& tau);
  // The same τ as a new vector.
  Eigen::VectorXd Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::Vector3d& gravity_W,
                          const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

  // Joint-space mass matrix M(q) (n×n, symmetric positive definite for a model whose bodies all
  // have mass), by the composite-rigid-body algorithm. Throws InputError.
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q);

  // g(q): the torques that hold the robot still at q (Compute with q̇ = q̈ = 0). Throws InputError.
  Eigen::VectorXd GravityTorques(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity_W,
                                 const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

  // Per-body mass parameters in the body frame (the joint's child link frame), the fixed children
  // already merged. Indexed like q. Exposed for tests and diagnostics.
  using BodyInertia = ringtoss::BodyInertia;
  const BodyInertia& body_inertia(int q_index) const {
    const MultibodyModel& bodies = model_->multibody();
    return bodies.body(bodies.body_of_q(QIndex(q_index))).inertia;
  }

 private:
  void CheckVector(const Eigen::VectorXd& v, const char* what) const;

  const RobotModel* model_;
  MultibodyData data_;
  Eigen::VectorXd zero_;  // q̇ = q̈ = 0 for GravityTorques
};

}  // namespace ringtoss
