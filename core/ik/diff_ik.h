#pragma once
// Differential inverse kinematics: joint velocities q̇ that give a frame F (fixed in a link of the
// robot) a desired twist V_WF = (v: linear velocity of F's origin, m/s; ω: angular velocity,
// rad/s), both in world coordinates, by damped least squares on the chain's geometric Jacobian:
//   q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ V    (rows of J and V weighted; position-only drops the ω rows).
// Limits: a joint at a position limit that it would move beyond is taken out and the rest solved
// again (repeated until none is); then q̇ is scaled down uniformly (its direction kept) until every
// joint is within its velocity limit and, with dt > 0, stays inside its position limits over dt.
// The result reports the twist actually achieved, J q̇, over all six rows.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/ik/pose_ik.h"
#include "core/model/robot_model.h"

namespace ringtoss {

using Twist = Eigen::Matrix<double, 6, 1>;  // rows 0..2 linear (m/s), 3..5 angular (rad/s)

struct DiffIkOptions {
  double damping = 1e-3;        // λ (m/s per rad/s of joint speed, in effect), >= 0
  bool position_only = false;   // track v only; ω is free
  double dt_s = 0.0;            // > 0: keep q + q̇ dt inside the position limits
  // Row weights of the twist (>= 0): how much each row counts in the least-squares fit.
  Twist weights = Twist::Ones();
};

struct DiffIkResult {
  Eigen::VectorXd qd;         // every joint (0 off the chain), rad/s or m/s
  Twist V_WF_achieved = Twist::Zero();  // J q̇
  double scale = 1.0;         // the uniform factor applied for the limits (1: none needed)
  int blocked_joints = 0;     // joints taken out at a position limit
};

// Throws InputError for a bad frame, q of the wrong size or not finite, a non-finite twist or bad
// options.
DiffIkResult SolveDiffIk(const RobotModel& model, const IkFrame& frame, const Eigen::VectorXd& q,
                         const Twist& V_WF_desired, const DiffIkOptions& options = {},
                         const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

}  // namespace ringtoss
