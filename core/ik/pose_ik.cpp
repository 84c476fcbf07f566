// Pose IK: each attempt is one NLopt local solve of
//   min f(q) = ½ Σ (w_i e_i)²,  e = (p_TF, 2 v)  (v: vector part of quat(R_TF), w >= 0),
//   subject to the joint limits (bounds), with the exact gradient ∂f/∂q = Σ e_i ∂e_i/∂q from the
//   chain's geometric Jacobian. The callback stops the solve (nlopt_force_stop) as soon as both
//   errors are within tolerance or the time budget is spent.
//
// Why L-BFGS (tests/bench/ik_bench --algorithms; iiwa link 7, TRAC-IK protocol, 1e-5, 5 ms,
// nominal seed, 2000 poses, with restarts; mean time, this 2-core machine):
//   lbfgs           100.00 %  0.029 ms   ~39 FK+Jacobian evaluations per pose, ~0.75 µs each
//   slsqp           100.00 %  0.059 ms   the same ~39 evaluations; its QP step doubles the cost
//   tnewton         100.00 %  0.059 ms   ~96 evaluations
//   slsqp-nearest    97.10 %  0.71 ms    min |q − q_start|² s.t. e = 0: stalls at the singular seed
//   mma, ccsaq       ~67 %    2.2 ms     conservative steps: hundreds of evaluations
//   (ccsaq with the Gauss-Newton Hessian as preconditioner: ~10 evaluations per solve, but tens of
//   thousands of preconditioner calls in its dual solver, ~10 ms.)
// L-BFGS keeps 10 vector pairs (5: 49 evaluations, 20: 37 but slower per step); an attempt gets at
// most 300 evaluations (100: more attempts on near-singular targets, no gain beyond 300).

#include "core/ik/pose_ik.h"

#include <nlopt.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "core/errors.h"
#include "core/kinematics/multibody_kinematics.h"

namespace ringtoss {
namespace {

using Clock = std::chrono::steady_clock;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

nlopt_algorithm NloptAlgorithm(IkAlgorithm algorithm) {
  switch (algorithm) {
    case IkAlgorithm::kSlsqp:
    case IkAlgorithm::kSlsqpNearest:
      return NLOPT_LD_SLSQP;
    case IkAlgorithm::kLbfgs:
      return NLOPT_LD_LBFGS;
    case IkAlgorithm::kMma:
      return NLOPT_LD_MMA;
    case IkAlgorithm::kCcsaq:
      return NLOPT_LD_CCSAQ;
    case IkAlgorithm::kTnewton:
      return NLOPT_LD_TNEWTON_PRECOND_RESTART;
  }
  return NLOPT_LD_SLSQP;
}

constexpr int kAlgorithmCount = 6;
// An attempt that ends with f below this (errors of about 1e-3) is polished, at most kMaxPolishes times.
constexpr double kPolishBelow = 1e-6;
constexpr int kMaxPolishes = 4;
// Longest chain the solver takes (movable joints between the root and the frame's link).
constexpr int kMaxChain = 32;

void CheckFinitePose(const Isometry3d& X, const char* what) {
  if (!X.matrix().allFinite()) throw InputError(std::string(what) + " must be finite");
}

void CheckOptions(const PoseIkOptions& o) {
  if (!(std::isfinite(o.tol_m) && o.tol_m > 0.0)) throw InputError("IK position tolerance must be > 0 and finite");
  if (!(std::isfinite(o.tol_rad) && o.tol_rad > 0.0)) {
    throw InputError("IK orientation tolerance must be > 0 and finite");
  }
  if (!(std::isfinite(o.timeout_ms) && o.timeout_ms >= 0.0)) throw InputError("IK time budget must be >= 0 and finite");
  if (o.max_attempts < 0) throw InputError("IK max attempts must be >= 0");
  for (const Vector3d* w : {&o.position_weights, &o.orientation_weights}) {
    if (!w->allFinite() || (w->array() < 0.0).any()) throw InputError("IK weights must be >= 0 and finite");
  }
  const bool orientation = !o.position_only && (o.orientation_weights.array() > 0.0).any();
  if (!orientation && !(o.position_weights.array() > 0.0).any()) throw InputError("IK weights are all 0");
}

}  // namespace

const char* IkAlgorithmName(IkAlgorithm algorithm) {
  switch (algorithm) {
    case IkAlgorithm::kSlsqp:
      return "slsqp";
    case IkAlgorithm::kSlsqpNearest:
      return "slsqp-nearest";
    case IkAlgorithm::kLbfgs:
      return "lbfgs";
    case IkAlgorithm::kMma:
      return "mma";
    case IkAlgorithm::kCcsaq:
      return "ccsaq";
    case IkAlgorithm::kTnewton:
      return "tnewton";
  }
  return "?";
}

struct PoseIkSolver::Impl {
  const RobotModel* model = nullptr;
  IkFrame frame;
  Isometry3d X_WB = Isometry3d::Identity();
  std::vector<int> chain;  // q indices, root first
  std::vector<BodyIndex> path;  // the chain's bodies in RobotModel::multibody(), root first
  Isometry3d X_tail = Isometry3d::Identity();  // F in the frame of the body that carries it
  // Scratch of ChainKinematics: the whole q (the chain's entries written from x) and the walks'.
  mutable VectorXd q_work;
  mutable MultibodyData data;
  std::vector<double> lower, upper;
  VectorXd nominal;        // full q
  std::array<nlopt_opt, kAlgorithmCount> opts{};

  // The target of the current solve.
  struct Target {
    Matrix3d R_TW = Matrix3d::Identity();
    Vector3d p_WT = Vector3d::Zero();
    Vector3d wp = Vector3d::Ones();  // position weights
    Vector3d wr = Vector3d::Ones();  // orientation weights (0 when position-only)
    bool orientation = true;
    double tol_m = 1e-5, tol_rad = 1e-5;
  };

  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxChain>;

  // Errors and objective at one configuration.
  struct Evaluation {
    Isometry3d X_WF = Isometry3d::Identity();
    Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();  // weighted errors
    double f = 0.0;                                                       // ½ |e|²
    PoseIkErrors errors;
    bool within = false;  // both errors within tolerance
    Matrix3d A = Matrix3d::Identity();  // ∂(2v)/∂ω_W = (w I − [v]×) R_TW (see EvaluatePose)
    Vector3d u = Vector3d::Zero(), s = Vector3d::Zero();  // ∂f/∂q_k = u·J_v,k + s·J_ω,k
  };

  // State of one Solve shared with the NLopt callbacks.
  struct Run {
    Impl* impl = nullptr;
    const Target* target = nullptr;
    nlopt_opt opt = nullptr;
    Clock::time_point deadline;
    std::vector<double> start;  // start of the current attempt (kSlsqpNearest)
    // Rows of the constraint vector of kSlsqpNearest: indices into e with weight > 0.
    std::array<int, 6> rows{};
    int num_rows = 0;
    Jacobian J;
    // Best so far.
    bool solved = false;
    double best_f = kInf;
    std::vector<double> best_x;
    Evaluation best;
    int evaluations = 0;
    bool timed_out = false;
    double scale = 1.0;  // the local solver sees scale · f
  };

  ~Impl() {
    for (nlopt_opt& o : opts) {
      if (o != nullptr) nlopt_destroy(o);
    }
  }

  nlopt_opt Opt(IkAlgorithm algorithm) {
    nlopt_opt& o = opts[static_cast<int>(algorithm)];
    if (o == nullptr) {
      const auto n = static_cast<unsigned>(chain.size());
      o = nlopt_create(NloptAlgorithm(algorithm), n);
      if (o == nullptr) throw Error("NLopt could not create an optimiser");
      nlopt_set_lower_bounds(o, lower.data());
      nlopt_set_upper_bounds(o, upper.data());
      // Each attempt stops when it meets the tolerances (forced stop), when it stalls (a local
      // minimum), or after kMaxEvaluations; then a restart is cheaper than more iterations.
      nlopt_set_maxeval(o, kMaxEvaluations);
      nlopt_set_ftol_rel(o, 1e-10);
      nlopt_set_xtol_rel(o, 1e-10);
      if (algorithm == IkAlgorithm::kLbfgs) nlopt_set_vector_storage(o, kLbfgsStorage);
    }
    return o;
  }

  static constexpr int kMaxEvaluations = 300;
  static constexpr int kLbfgsStorage = 10;

  // Forward kinematics of F and, when J is not null, its geometric Jacobian over the chain (rows
  // 0..2 linear velocity of F's origin, 3..5 angular velocity, world frame): the same quantities
  // as ComputeLinkPose · X_LF and ComputeGeometricJacobian, by the same walk down the chain,
  // without allocating (the tests check them against those functions).
  Isometry3d ChainKinematics(const double* x, Jacobian* J) const {
    const MultibodyModel& bodies = model->multibody();
    for (std::size_t k = 0; k < chain.size(); ++k) q_work(chain[k]) = x[k];
    UpdatePoses(bodies, q_work, Followers::kTrackLeader, X_WB, path, data);
    const Isometry3d X_WF = data.X_WC[path.back().value] * X_tail;
    if (J != nullptr) {
      J->resize(6, static_cast<Eigen::Index>(path.size()));
      for (std::size_t k = 0; k < path.size(); ++k) {
        JointMotion_W(bodies, data, path[k], X_WF.translation(), J->col(static_cast<Eigen::Index>(k)));
      }
    }
    return X_WF;
  }

  // Errors, objective and the gradient's two world vectors at X_WF.
  static void EvaluatePose(const Target& t, const Isometry3d& X_WF, Evaluation& ev) {
    ev.X_WF = X_WF;
    const Vector3d p_TF = t.R_TW * (X_WF.translation() - t.p_WT);
    const Matrix3d R_TF = t.R_TW * X_WF.linear();
    Quaterniond quat_TF(R_TF);
    if (quat_TF.w() < 0.0) quat_TF.coeffs() *= -1.0;
    const Vector3d v = quat_TF.vec();
    ev.e.head<3>() = t.wp.cwiseProduct(p_TF);
    ev.e.tail<3>() = t.orientation ? Vector3d(2.0 * t.wr.cwiseProduct(v)) : Vector3d::Zero();
    ev.f = 0.5 * ev.e.squaredNorm();
    // Errors over the weighted axes.
    Vector3d p_masked = p_TF, v_masked = v;
    for (int i = 0; i < 3; ++i) {
      if (t.wp(i) == 0.0) p_masked(i) = 0.0;
      if (t.wr(i) == 0.0) v_masked(i) = 0.0;
    }
    ev.errors.position_m = p_masked.norm();
    ev.errors.orientation_rad = t.orientation ? 2.0 * std::asin(std::min(1.0, v_masked.norm())) : 0.0;
    ev.within = ev.errors.position_m <= t.tol_m && ev.errors.orientation_rad <= t.tol_rad;
    // ∂e/∂q: position rows wp ⊙ R_TW J_v; orientation rows wr ⊙ 2 · ½ (w I − [v]×) R_TW J_ω, since
    // d(quat_TF)/dt = ½ (0, ω_T) ⊗ quat_TF with ω_T = R_TW ω_W. So ∂f/∂q_k = eᵀ ∂e/∂q_k =
    // u·J_v,k + s·J_ω,k with u = R_TWᵀ (wp ⊙ e_p), s = Aᵀ (wr ⊙ e_r), A = (w I − [v]×) R_TW.
    Matrix3d Q;
    Q << quat_TF.w(), v.z(), -v.y(),  //
        -v.z(), quat_TF.w(), v.x(),   //
        v.y(), -v.x(), quat_TF.w();
    ev.A = Q * t.R_TW;
    ev.u = t.R_TW.transpose() * t.wp.cwiseProduct(ev.e.head<3>());
    ev.s = ev.A.transpose() * t.wr.cwiseProduct(ev.e.tail<3>());
  }

  // ∂e/∂q from the Jacobian (the constraint gradient of kSlsqpNearest).
  static void ErrorJacobian(const Target& t, const Evaluation& ev, const Jacobian& J, Jacobian& de_dq) {
    de_dq.resize(6, J.cols());
    for (Eigen::Index k = 0; k < J.cols(); ++k) {
      de_dq.col(k).head<3>() = t.wp.cwiseProduct(t.R_TW * J.col(k).head<3>());
      de_dq.col(k).tail<3>() = t.wr.cwiseProduct(ev.A * J.col(k).tail<3>());
    }
  }

  // One evaluation inside an attempt: FK and Jacobian, bookkeeping, stop checks.
  static void EvaluateInRun(Run& run, const double* x, Evaluation& ev, bool jacobian) {
    Impl& impl = *run.impl;
    EvaluatePose(*run.target, impl.ChainKinematics(x, jacobian ? &run.J : nullptr), ev);
    ++run.evaluations;
    if (ev.within || ev.f < run.best_f) {
      run.best_f = ev.within ? -1.0 : ev.f;
      run.best_x.assign(x, x + impl.chain.size());
      run.best = ev;
    }
    if (ev.within) {
      run.solved = true;
      nlopt_force_stop(run.opt);
    } else if (Clock::now() >= run.deadline) {
      run.timed_out = true;
      nlopt_force_stop(run.opt);
    }
  }

  static double SumOfSquares(unsigned n, const double* x, double* grad, void* data) {
    Run& run = *static_cast<Run*>(data);
    Evaluation ev;
    EvaluateInRun(run, x, ev, grad != nullptr);
    if (grad != nullptr) {
      for (unsigned k = 0; k < n; ++k) {
        grad[k] = run.scale * (ev.u.dot(run.J.col(k).head<3>()) + ev.s.dot(run.J.col(k).tail<3>()));
      }
    }
    return run.scale * ev.f;
  }

  static double DistanceFromStart(unsigned n, const double* x, double* grad, void* data) {
    const Run& run = *static_cast<const Run*>(data);
    double f = 0.0;
    for (unsigned k = 0; k < n; ++k) {
      const double d = x[k] - run.start[k];
      f += 0.5 * d * d;
      if (grad != nullptr) grad[k] = d;
    }
    return f;
  }

  static void ErrorConstraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
    Run& run = *static_cast<Run*>(data);
    Evaluation ev;
    EvaluateInRun(run, x, ev, grad != nullptr);
    Jacobian de_dq;
    if (grad != nullptr) ErrorJacobian(*run.target, ev, run.J, de_dq);
    for (unsigned r = 0; r < m; ++r) {
      result[r] = ev.e(run.rows[r]);
      if (grad != nullptr) {
        for (unsigned k = 0; k < n; ++k) grad[r * n + k] = de_dq(run.rows[r], k);
      }
    }
  }

  Target MakeTarget(const Isometry3d& X_WT, const PoseIkOptions& options) const {
    Target t;
    t.R_TW = X_WT.linear().transpose();
    t.p_WT = X_WT.translation();
    t.wp = options.position_weights;
    t.orientation = !options.position_only && (options.orientation_weights.array() > 0.0).any();
    t.wr = t.orientation ? options.orientation_weights : Vector3d::Zero();
    t.tol_m = options.tol_m;
    t.tol_rad = options.tol_rad;
    return t;
  }

  void CheckQ(const VectorXd& q) const {
    if (q.size() != model->num_positions()) {
      throw InputError("expected " + std::to_string(model->num_positions()) + " joint positions, got " +
                       std::to_string(q.size()));
    }
    if (!q.allFinite()) throw InputError("joint positions must be finite");
  }

  double RandomInLimits(std::size_t k, std::mt19937_64& rng) const {
    const double lo = std::isfinite(lower[k]) ? lower[k] : -kPi;
    const double hi = std::isfinite(upper[k]) ? upper[k] : kPi;
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }
};

PoseIkSolver::PoseIkSolver(const RobotModel& model, const IkFrame& frame, const Isometry3d& X_WB)
    : impl_(std::make_unique<Impl>()) {
  if (frame.link < 0 || frame.link >= static_cast<int>(model.links().size())) {
    throw InputError("link index " + std::to_string(frame.link) + " out of range (the model has " +
                     std::to_string(model.links().size()) + " links)");
  }
  CheckFinitePose(frame.X_LF, "frame offset X_LF");
  CheckFinitePose(X_WB, "base pose");
  Impl& m = *impl_;
  m.model = &model;
  m.frame = frame;
  m.X_WB = X_WB;
  const MultibodyModel& bodies = model.multibody();
  const BodyIndex body = bodies.body_of_link(LinkIndex(frame.link));
  bodies.PathTo(body, m.path);
  for (const BodyIndex b : m.path) {
    // Its chain has one unknown per joint; a follower is not one.
    const Joint& joint = model.joints()[model.movable_joints()[bodies.body(b).q.value]];
    if (joint.mimic) {
      throw InputError("pose IK does not solve through mimic joint " + joint.name + " (it follows " +
                       model.joints()[joint.mimic->leader_joint].name + "), which moves link " +
                       model.links()[frame.link].name);
    }
    m.chain.push_back(bodies.body(b).q.value);
  }
  if (m.chain.empty()) {
    throw InputError("no movable joint moves link " + model.links()[frame.link].name + ": nothing for IK to solve");
  }
  if (static_cast<int>(m.chain.size()) > kMaxChain) {
    throw InputError("IK takes chains of at most " + std::to_string(kMaxChain) + " joints, link " +
                     model.links()[frame.link].name + " has " + std::to_string(m.chain.size()));
  }
  m.X_tail = bodies.X_BL(LinkIndex(frame.link)) * frame.X_LF;
  m.q_work = VectorXd::Zero(model.num_positions());
  m.data = MultibodyData(bodies);
  const VectorXd lo = model.lower_limits(), hi = model.upper_limits();
  for (int i : m.chain) {
    m.lower.push_back(lo(i));
    m.upper.push_back(hi(i));
  }
  m.nominal = model.nominal_positions();
}

PoseIkSolver::~PoseIkSolver() = default;
PoseIkSolver::PoseIkSolver(PoseIkSolver&&) noexcept = default;
PoseIkSolver& PoseIkSolver::operator=(PoseIkSolver&&) noexcept = default;

const std::vector<int>& PoseIkSolver::chain() const { return impl_->chain; }
const IkFrame& PoseIkSolver::frame() const { return impl_->frame; }

double PoseIkSolver::Objective(const Isometry3d& X_WT, const VectorXd& q, const PoseIkOptions& options,
                               VectorXd* gradient) const {
  CheckFinitePose(X_WT, "IK target pose");
  CheckOptions(options);
  const Impl& m = *impl_;
  m.CheckQ(q);
  const Impl::Target t = m.MakeTarget(X_WT, options);
  std::vector<double> x(m.chain.size());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = q(m.chain[k]);
  Impl::Jacobian J;
  Impl::Evaluation ev;
  Impl::EvaluatePose(t, m.ChainKinematics(x.data(), &J), ev);
  if (gradient != nullptr) {
    gradient->setZero(q.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      const auto col = static_cast<Eigen::Index>(k);
      (*gradient)(m.chain[k]) = ev.u.dot(J.col(col).head<3>()) + ev.s.dot(J.col(col).tail<3>());
    }
  }
  return ev.f;
}

PoseIkErrors PoseIkSolver::Errors(const Isometry3d& X_WT, const Isometry3d& X_WF, const PoseIkOptions& options) const {
  Impl::Evaluation ev;
  Impl::EvaluatePose(impl_->MakeTarget(X_WT, options), X_WF, ev);
  return ev.errors;
}

PoseIkResult PoseIkSolver::Solve(const Isometry3d& X_WT, const VectorXd& q_current, const PoseIkOptions& options) {
  const Clock::time_point started = Clock::now();
  CheckFinitePose(X_WT, "IK target pose");
  CheckOptions(options);
  Impl& m = *impl_;
  m.CheckQ(q_current);

  const Impl::Target target = m.MakeTarget(X_WT, options);
  const std::size_t n = m.chain.size();
  std::mt19937_64 rng(options.rng_seed);

  Impl::Run run;
  run.impl = &m;
  run.target = &target;
  run.opt = m.Opt(options.algorithm);
  run.deadline = started + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double, std::milli>(options.timeout_ms));
  run.best_x.reserve(n);
  if (options.algorithm == IkAlgorithm::kSlsqpNearest) {
    for (int i = 0; i < 6; ++i) {
      const double w = i < 3 ? target.wp(i) : target.wr(i - 3);
      if (w > 0.0) run.rows[run.num_rows++] = i;
    }
    nlopt_remove_equality_constraints(run.opt);
    const std::vector<double> tol(run.num_rows, 1e-12);
    nlopt_add_equality_mconstraint(run.opt, run.num_rows, &Impl::ErrorConstraints, &run, tol.data());
    nlopt_set_min_objective(run.opt, &Impl::DistanceFromStart, &run);
  } else {
    nlopt_set_min_objective(run.opt, &Impl::SumOfSquares, &run);
  }

  // The seed, inside the limits.
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = m.chain[k];
    switch (options.seed) {
      case IkSeed::kCurrent:
        x[k] = q_current(i);
        break;
      case IkSeed::kNominal:
        x[k] = m.nominal(i);
        break;
      case IkSeed::kRandom:
        x[k] = m.RandomInLimits(k, rng);
        break;
    }
    x[k] = std::clamp(x[k], m.lower[k], m.upper[k]);
  }

  int attempts = 0;
  while (true) {
    ++attempts;
    run.scale = 1.0;
    for (int polish = 0;; ++polish) {
      run.start = x;
      double f = 0.0;
      nlopt_optimize(run.opt, x.data(), &f);
      if (run.solved || run.timed_out || Clock::now() >= run.deadline) break;
      // L-BFGS stops where its largest partial derivative is below 1e-8 (NLopt's Luksan code), which
      // near a tight tolerance or a singularity is short of it: polish from there with the objective
      // scaled by 1/√f (measured: 1/f makes the first steps far too long). A local minimum far from
      // 0 gets a random restart instead.
      const double f_end = f / run.scale;
      if (polish >= kMaxPolishes || !(f_end < kPolishBelow) || f_end <= 0.0) break;
      run.scale = 1.0 / std::sqrt(f_end);
    }
    if (run.solved || run.timed_out || Clock::now() >= run.deadline) break;
    if (options.max_attempts > 0 && attempts >= options.max_attempts) break;
    for (std::size_t k = 0; k < n; ++k) x[k] = m.RandomInLimits(k, rng);
  }

  PoseIkResult result;
  result.solved = run.solved;
  result.q = q_current;
  if (!run.best_x.empty()) {
    for (std::size_t k = 0; k < n; ++k) result.q(m.chain[k]) = run.best_x[k];
    result.X_WF = run.best.X_WF;
    result.position_error_m = run.best.errors.position_m;
    result.orientation_error_rad = run.best.errors.orientation_rad;
  }
  result.attempts = attempts;
  result.evaluations = run.evaluations;
  result.elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
  return result;
}

PoseIkResult SolvePoseIk(const RobotModel& model, const IkFrame& frame, const Isometry3d& X_WT,
                         const VectorXd& q_current, const PoseIkOptions& options, const Isometry3d& X_WB) {
  PoseIkSolver solver(model, frame, X_WB);
  return solver.Solve(X_WT, q_current, options);
}

}  // namespace ringtoss
