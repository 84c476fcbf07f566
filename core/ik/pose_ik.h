#pragma once
// Pose inverse kinematics: joint positions q that put a frame F, fixed in a link L of the robot,
// at a target pose X_WT in the world, inside the joint limits.
//
// Only the movable joints between the root and L (the "chain") move; every other entry of q keeps
// its value from q_current. Each attempt is a local NLopt solve (L-BFGS by default) with the
// analytic gradient from the chain's geometric Jacobian (the quantity ComputeGeometricJacobian
// gives, computed in one pass with the forward kinematics); the first attempt starts at the seed,
// later ones at random configurations inside the limits, until the tolerances are met, the time
// budget runs out or max_attempts are used. The first attempt that meets the tolerances wins, so a
// solution in the seed's basin (the nearest the seed, in practice) is preferred over any other.
// See pose_ik.cpp for the objective and the measurements behind the default algorithm.
// Tolerances down to about 1e-9 are met; below, roundoff can stall the local solver.
//
// Errors (what the tolerances bound): the target frame T is X_WT.
//   position error    |w_p ⊙ p_TF|₀ : the norm of p_TF = R_TW (p_WF − p_WT) over the axes of T
//                     whose position weight is > 0 (a 0 weight frees that axis);
//   orientation error 2 asin(|v|₀): v the vector part of the quaternion of R_TF (taken with w ≥ 0),
//                     over the axes of T whose orientation weight is > 0; with every weight > 0
//                     it is the angle of R_TF. A 0 weight on z frees rotation about T's z.
// Units: m, rad, ms. Randomness only from std::mt19937_64 seeded with PoseIkOptions::rng_seed.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

// A frame F fixed in link `link` of the robot, at X_LF in the link frame.
struct IkFrame {
  int link = -1;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
};

enum class IkSeed {
  kCurrent,  // q_current (clamped into the limits)
  kNominal,  // RobotModel::nominal_positions(): mid-limits (q = 0 on the iiwa, a singularity)
  kRandom,   // uniform inside the limits, from the seeded generator
};

// The local optimiser of each attempt (NLopt, gradient-based, bounds = joint limits). kLbfgs is the
// default (fastest at full success in tests/bench/ik_bench.cpp; numbers in pose_ik.cpp); the others
// are kept for that benchmark's comparison (--algorithms).
enum class IkAlgorithm {
  kLbfgs,         // NLOPT_LD_LBFGS on the weighted sum of squared errors
  kSlsqp,         // NLOPT_LD_SLSQP on the sum of squares
  kSlsqpNearest,  // NLOPT_LD_SLSQP: min ½|q − q_start|² subject to weighted errors = 0
  kMma,           // NLOPT_LD_MMA on the sum of squares
  kCcsaq,         // NLOPT_LD_CCSAQ on the sum of squares
  kTnewton,       // NLOPT_LD_TNEWTON_PRECOND_RESTART on the sum of squares
};

const char* IkAlgorithmName(IkAlgorithm algorithm);

struct PoseIkOptions {
  double tol_m = 1e-5;        // bound on the position error, > 0
  double tol_rad = 1e-5;      // bound on the orientation error, > 0
  double timeout_ms = 5.0;    // wall-clock budget of all attempts together, >= 0
  int max_attempts = 0;       // > 0: at most this many attempts; 0: until the budget runs out
  bool position_only = false; // ignore the target's orientation (same as orientation weights 0)
  // Per-axis weights of the errors, in the target frame T: each >= 0 and finite; a 0 frees that
  // axis. They weight the objective and pick the axes the errors are measured over.
  Eigen::Vector3d position_weights = Eigen::Vector3d::Ones();
  Eigen::Vector3d orientation_weights = Eigen::Vector3d::Ones();
  IkSeed seed = IkSeed::kCurrent;
  std::uint64_t rng_seed = 0;  // seeds the random seed (kRandom) and every random restart
  IkAlgorithm algorithm = IkAlgorithm::kLbfgs;
};

struct PoseIkResult {
  bool solved = false;     // both errors within their tolerances
  Eigen::VectorXd q;       // every joint: the solution, or the best attempt (smallest objective)
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  // the frame's pose at q
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;  // 0 for position-only
  int attempts = 0;        // local solves started
  int evaluations = 0;     // FK + Jacobian evaluations, all attempts
  double elapsed_ms = 0.0;
};

// The position and orientation errors of X_WF against X_WT (see the file comment).
struct PoseIkErrors {
  double position_m = 0.0;
  double orientation_rad = 0.0;
};

// A solver for one frame of one robot; keeps its NLopt state between calls (construct once,
// solve many). Not thread-safe: one solver per thread. The model must outlive the solver.
class PoseIkSolver {
 public:
  // Throws InputError for a link out of range, a non-finite X_LF or X_WB, or a frame that no
  // movable joint moves.
  PoseIkSolver(const RobotModel& model, const IkFrame& frame,
               const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());
  ~PoseIkSolver();
  PoseIkSolver(PoseIkSolver&&) noexcept;
  PoseIkSolver& operator=(PoseIkSolver&&) noexcept;

  // Throws InputError for a non-finite target, a q_current of the wrong size or not finite, or bad
  // options. An unreachable target is no error: solved = false with the best attempt.
  PoseIkResult Solve(const Eigen::Isometry3d& X_WT, const Eigen::VectorXd& q_current,
                     const PoseIkOptions& options = {});

  // The objective an attempt minimises (kSlsqp, kLbfgs, ...): f(q) = ½ Σ (w_i e_i)², with
  // e = (p_TF, 2 v) (see the file comment; 2 v ≈ the rotation vector of R_TF). When `gradient` is
  // not null it receives ∂f/∂q over every joint (0 off the chain). For tests and diagnostics.
  double Objective(const Eigen::Isometry3d& X_WT, const Eigen::VectorXd& q, const PoseIkOptions& options,
                   Eigen::VectorXd* gradient = nullptr) const;
  PoseIkErrors Errors(const Eigen::Isometry3d& X_WT, const Eigen::Isometry3d& X_WF,
                      const PoseIkOptions& options) const;

  // q indices of the chain's joints, root first.
  const std::vector<int>& chain() const;
  const IkFrame& frame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot form of PoseIkSolver::Solve.
PoseIkResult SolvePoseIk(const RobotModel& model, const IkFrame& frame, const Eigen::Isometry3d& X_WT,
                         const Eigen::VectorXd& q_current, const PoseIkOptions& options = {},
                         const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

}  // namespace ringtoss
