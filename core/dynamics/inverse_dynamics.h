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
// Not thread-safe: Compute() works in (and returns) buffers owned by the instance; use one
// instance per thread. After construction no call allocates except MassMatrix() and
// GravityTorques(), which return new objects.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

class InverseDynamics {
 public:
  // Keeps a reference to `model`, which must outlive this object and not change.
  explicit InverseDynamics(const RobotModel& model);

  const RobotModel& model() const { return *model_; }

  // Joint torques / forces τ that produce accelerations qdd at (q, qd) under gravity, the base
  // fixed at X_WB. The returned reference stays valid until the next Compute or GravityTorques.
  // Throws InputError on a wrong size or a value that is not finite.
  const Eigen::VectorXd& Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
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
  struct BodyInertia {
    double mass_kg = 0.0;
    Eigen::Vector3d h_kgm = Eigen::Vector3d::Zero();       // first moment m·p_LCm
    Eigen::Matrix3d I_Lo_kgm2 = Eigen::Matrix3d::Zero();   // rotational inertia about the frame origin
  };
  const BodyInertia& body_inertia(int q_index) const { return bodies_[body_of_q_[q_index]].inertia; }

 private:
  struct Body {
    int parent = -1;   // index into bodies_, -1 for the base
    int q_index = -1;
    JointType type = JointType::kRevolute;
    Eigen::Matrix3d R_PJ;  // joint frame in the parent body's frame (fixed links folded in)
    Eigen::Vector3d p_PJ;
    Eigen::Vector3d axis;  // unit axis, in the joint frame = in this body's frame
    bool axis_is_pos_z = false;
    bool axis_is_neg_z = false;
    BodyInertia inertia;
  };

  void CheckVector(const Eigen::VectorXd& v, const char* what) const;
  // Fills R_PC_, p_PC_ (this body's frame in its parent's) from q.
  void UpdateTransforms(const Eigen::VectorXd& q);

  const RobotModel* model_;
  std::vector<Body> bodies_;    // parents before children
  std::vector<int> body_of_q_;  // q index -> body index
  // Workspace, sized at construction.
  std::vector<Eigen::Matrix3d> R_PC_;
  std::vector<Eigen::Vector3d> p_PC_;
  std::vector<Eigen::Vector3d> w_, v_;          // spatial velocity in the body frame: ω, v of the origin
  std::vector<Eigen::Vector3d> dw_, dv_;        // spatial acceleration (v̇ is the spatial, not classical, one)
  std::vector<Eigen::Vector3d> n_, f_;          // spatial force transmitted by the joint: moment about origin, force
  Eigen::VectorXd tau_;
};

}  // namespace ringtoss
