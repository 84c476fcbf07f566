#include "core/ik/diff_ik.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A q value counts as at its limit within this distance (rad or m).
constexpr double kAtLimit = 1e-12;

std::vector<int> ChainOf(const RobotModel& model, int link) {
  const MultibodyModel& bodies = model.multibody();
  std::vector<BodyIndex> path;
  bodies.PathTo(bodies.body_of_link(LinkIndex(link)), path);
  std::vector<int> chain;
  // From the link down to the root, then reversed: each entry where it first moves the link.
  for (auto b = path.rbegin(); b != path.rend(); ++b) {
    // A follower is moved through its leader (whose Jacobian column carries it).
    const MultibodyBody& body = bodies.body(*b);
    const int k = body.follows ? body.follows->leader.value : body.q.value;
    if (std::find(chain.begin(), chain.end(), k) == chain.end()) chain.push_back(k);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Damped least squares over the columns in `free`: q̇_free = Aᵀ (A Aᵀ + λ² I)⁻¹ b.
VectorXd DampedLeastSquares(const MatrixXd& A, const VectorXd& b, double damping) {
  if (A.cols() == 0) return VectorXd();
  if (damping > 0.0) {
    MatrixXd M = A * A.transpose();
    M.diagonal().array() += damping * damping;
    return A.transpose() * M.ldlt().solve(b);
  }
  return A.completeOrthogonalDecomposition().solve(b);  // minimum-norm least squares
}

}  // namespace

DiffIkResult SolveDiffIk(const RobotModel& model, const IkFrame& frame, const VectorXd& q, const Twist& V_WF_desired,
                         const DiffIkOptions& options, const Eigen::Isometry3d& X_WB) {
  if (frame.link < 0 || frame.link >= static_cast<int>(model.links().size())) {
    throw InputError("link index " + std::to_string(frame.link) + " out of range");
  }
  if (!frame.X_LF.matrix().allFinite()) throw InputError("frame offset X_LF must be finite");
  if (!V_WF_desired.allFinite()) throw InputError("desired twist must be finite");
  if (!(std::isfinite(options.damping) && options.damping >= 0.0)) throw InputError("damping must be >= 0 and finite");
  if (!(std::isfinite(options.dt_s) && options.dt_s >= 0.0)) throw InputError("dt must be >= 0 and finite");
  if (!options.weights.allFinite() || (options.weights.array() < 0.0).any()) {
    throw InputError("twist weights must be >= 0 and finite");
  }
  // ComputeGeometricJacobian checks q's size and finiteness.
  const auto J = ComputeGeometricJacobian(model, q, frame.link, frame.X_LF.translation(), X_WB);
  const std::vector<int> chain = ChainOf(model, frame.link);

  // Rows that count, weighted.
  std::vector<int> rows;
  for (int r = 0; r < 6; ++r) {
    if (options.weights(r) > 0.0 && !(options.position_only && r >= 3)) rows.push_back(r);
  }
  const auto m = static_cast<Eigen::Index>(rows.size());
  VectorXd b(m);
  for (Eigen::Index i = 0; i < m; ++i) b(i) = options.weights(rows[i]) * V_WF_desired(rows[i]);

  // Per-joint velocity bounds from the velocity limits, the position limits and dt.
  const VectorXd lower = model.lower_limits(), upper = model.upper_limits(), vmax = model.velocity_limits();
  const auto n = static_cast<Eigen::Index>(chain.size());
  VectorXd lo(n), hi(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const int i = chain[k];
    lo(k) = -vmax(i);
    hi(k) = vmax(i);
    if (options.dt_s > 0.0) {
      hi(k) = std::min(hi(k), std::max(0.0, (upper(i) - q(i)) / options.dt_s));
      lo(k) = std::max(lo(k), std::min(0.0, (lower(i) - q(i)) / options.dt_s));
    }
    if (q(i) >= upper(i) - kAtLimit) hi(k) = 0.0;
    if (q(i) <= lower(i) + kAtLimit) lo(k) = 0.0;
  }

  std::vector<bool> blocked(n, false);
  VectorXd qd_chain = VectorXd::Zero(n);
  DiffIkResult result;
  while (true) {
    std::vector<Eigen::Index> free;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!blocked[k]) free.push_back(k);
    }
    MatrixXd A(m, static_cast<Eigen::Index>(free.size()));
    for (Eigen::Index i = 0; i < m; ++i) {
      for (std::size_t c = 0; c < free.size(); ++c) {
        A(i, static_cast<Eigen::Index>(c)) = options.weights(rows[i]) * J(rows[i], chain[free[c]]);
      }
    }
    const VectorXd x = DampedLeastSquares(A, b, options.damping);
    qd_chain.setZero();
    for (std::size_t c = 0; c < free.size(); ++c) qd_chain(free[c]) = x(static_cast<Eigen::Index>(c));
    bool changed = false;
    for (Eigen::Index k : free) {
      if ((qd_chain(k) > 0.0 && hi(k) <= 0.0) || (qd_chain(k) < 0.0 && lo(k) >= 0.0)) {
        blocked[k] = true;
        ++result.blocked_joints;
        changed = true;
      }
    }
    if (!changed) break;
  }

  double scale = 1.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (qd_chain(k) > hi(k)) scale = std::min(scale, hi(k) / qd_chain(k));
    if (qd_chain(k) < lo(k)) scale = std::min(scale, lo(k) / qd_chain(k));
  }
  qd_chain *= scale;
  result.scale = scale;
  result.qd = VectorXd::Zero(q.size());
  for (Eigen::Index k = 0; k < n; ++k) result.qd(chain[k]) = qd_chain(k);
  model.ApplyMimicToRates(result.qd);
  result.V_WF_achieved = J * result.qd;
  return result;
}

}  // namespace ringtoss
