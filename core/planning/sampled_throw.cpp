// The sampled throw strategy (the study's Algorithm 1, §V-B), world frame W, SI units.
//
// Per sample:
//   1. p_r uniform (by area and height) in the release region: an annulus sector about the robot
//      base's vertical axis, radius 0.50–0.75 m, height 0.70–1.00 m above the base, azimuth within
//      ±30° of the goal's azimuth: between the base and a peg like the default one, where the arm
//      holds the ring level with the gripper pointing out (push). Chosen from a scan of the default
//      scene: closer in, the throw is too fast for the joints; higher or wider, the level ring's
//      release pose is mostly out of reach. A sling throw toward such a peg would need the hand
//      beyond the release point (out of reach); it suits goals nearer the base than the region.
//   2. v_r for flight time T to the goal with the discrete-flight correction (−½ g h).
//   3. Ring release pose: axis vertical (same sense as the ring's axis at q_seed: the torus is
//      symmetric, and this spares the wrist half a turn), ring +x = −v̂_horizontal for push (the
//      gripper, which points along the ring's −x, is behind the ring), +v̂_horizontal for sling.
//   4. 6-D pose IK on the ring frame for the release pose (seeded from q_seed) and the pre-release
//      pose p_r' = p_r − step·v_r, same orientation (seeded from q_r so both lie in one basin).
//   5. q_0 = q_r − k (q_r − q_r'), clamped into the position limits (a clamped start is still a
//      valid start at rest; it only shortens the run-up of that joint).
//   6. u_r: the joint velocity whose ring-frame twist is exactly (v_r, ω = 0): the minimum-norm
//      solution in velocity-limit-normalised joints (u = D y, min |y|, D = diag(velocity limits)).
//      ω = 0 in full, not only about the horizontal axes: the ring leaves without spin, as the
//      flight prediction assumes, and the arm's 7th degree of freedom is enough. Rejected (counted
//      as an IK failure) when the 6×7 system has no exact solution or u_r breaks a velocity limit.
//   7. Kinematic trajectory optimisation (NLopt SLSQP, analytic gradients) of a quintic Hermite
//      joint trajectory, exactly JointTrajectory's interpolation: knots equally spaced over the
//      duration T; the first knot is (q_0, 0, 0), the last (q_r, u_r, qdd free), kInteriorKnots
//      knots in between free (q, qd, qdd). The study's start, final-pose and final-velocity
//      constraints hold by construction (exactly, not within ε): only the limits are left as
//      constraints, sampled inside every segment (bounds at the knots), against kLimitMargin of
//      each limit so JointTrajectory::CheckLimits' denser grid passes. Cost: T + path length
//      (joint space, rad), unit weights as the study's duration and path-length costs. Initial
//      guess: one quintic from (q_0, 0, 0) to (q_r, u_r, 0) over 0.02 k s (the study's 0.01 k s
//      guess runs at constant speed; from rest, reaching that speed over the same distance takes
//      twice as long).
//   8. Independent verification of the result: CheckLimits, the ring frame's FK at the end against
//      the release pose (1e-4 m, 1e-3 rad) and its velocity against v_r (1e-3 m/s), both from
//      JointTrajectory::Sample at the end time.
// The first verified optimisation is returned (as Algorithm 1 does). Stats: samples counts every
// draw (also those too close to the goal horizontally, which go no further); ik_failures counts
// unreachable release or pre-release poses and release twists the joints cannot give (singular or
// over a velocity limit); best_violation is the smallest, over the optimisations, of the largest
// relative excess over a limit (0.05: 5 % over kLimitMargin of a limit; 0 on success). Not checked: collisions of
// the arm with itself, the platform or the peg (the study's Algorithm 1 did not either).
// Deterministic for a given seed unless the wall budget runs out (IK attempts and NLopt
// evaluations are bounded by counts; the budget only cuts a search short).

#include "core/planning/sampled_throw.h"

#include "core/planning/projectile.h"
#include "core/planning/thrown_flight.h"

#include <nlopt.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

using Clock = std::chrono::steady_clock;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// The release region (see the file comment).
constexpr double kRegionMinRadius_m = 0.50;
constexpr double kRegionMaxRadius_m = 0.75;
constexpr double kRegionMinHeight_m = 0.70;
constexpr double kRegionMaxHeight_m = 1.00;
constexpr double kRegionHalfAngle_rad = std::numbers::pi / 6.0;
// Below this horizontal distance to the goal the throw's direction (and so the grasp) is undefined.
constexpr double kMinHorizontalReach_m = 0.05;

constexpr int kInteriorKnots = 2;
constexpr int kSamplesPerSegment = 12;  // limit checks inside each segment (interior points)
constexpr double kLimitMargin = 0.98;   // fraction of each velocity/acceleration limit the optimiser uses
constexpr double kPositionMargin_rad = 1e-3;
constexpr double kMinDuration_s = 0.05;
constexpr double kMaxDuration_s = 5.0;
constexpr int kMaxOptimizerEvaluations = 400;
constexpr double kPathLengthEpsilon = 1e-6;  // smooths |Δq| at 0
constexpr double kFeasibleViolation = 1e-6;  // relative to the margin limit

constexpr int kIkAttempts = 8;

// Verification tolerances of a returned plan.
constexpr double kVerifyPosition_m = 1e-4;
constexpr double kVerifyOrientation_rad = 1e-3;
constexpr double kVerifyVelocity_m_s = 1e-3;

// Quintic Hermite basis on s ∈ [0, 1] and its first two derivatives in s, ordered
// (p0, v0, a0, p1, v1, a1): q(s) = H0 p0 + h H1 v0 + h² H2 a0 + H3 p1 + h H4 v1 + h² H5 a1.
struct HermiteBasis {
  std::array<double, 6> b{}, db{}, ddb{};
};

HermiteBasis QuinticBasis(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  HermiteBasis h;
  h.b = {1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * (s2 - 3 * s3 + 3 * s4 - s5),
         10 * s3 - 15 * s4 + 6 * s5,     -4 * s3 + 7 * s4 - 3 * s5,     0.5 * (s3 - 2 * s4 + s5)};
  h.db = {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, s - 4.5 * s2 + 6 * s3 - 2.5 * s4,
          30 * s2 - 60 * s3 + 30 * s4,  -12 * s2 + 28 * s3 - 15 * s4,    1.5 * s2 - 4 * s3 + 2.5 * s4};
  h.ddb = {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 1 - 9 * s + 18 * s2 - 10 * s3,
           60 * s - 180 * s2 + 120 * s3,  -24 * s + 84 * s2 - 60 * s3, 3 * s - 12 * s2 + 10 * s3};
  return h;
}

// Coefficients of (q, qd, qdd) at a point of a segment of length h on its six endpoint values,
// and their derivatives with respect to h.
struct SegmentCoefficients {
  std::array<std::array<double, 6>, 3> c{}, dc_dh{};
};

SegmentCoefficients Coefficients(const HermiteBasis& B, double h) {
  SegmentCoefficients k;
  const double h2 = h * h, h3 = h2 * h;
  for (int b = 0; b < 6; ++b) {
    const int order = b % 3;  // 0: position, 1: velocity, 2: acceleration endpoint
    // Position: B·h^order; velocity: B'·h^(order−1); acceleration: B''·h^(order−2).
    const double p = order == 0 ? 1.0 : (order == 1 ? h : h2);
    const double dp = order == 0 ? 0.0 : (order == 1 ? 1.0 : 2.0 * h);
    k.c[0][b] = B.b[b] * p;
    k.dc_dh[0][b] = B.b[b] * dp;
    switch (order) {
      case 0:
        k.c[1][b] = B.db[b] / h, k.dc_dh[1][b] = -B.db[b] / h2;
        k.c[2][b] = B.ddb[b] / h2, k.dc_dh[2][b] = -2.0 * B.ddb[b] / h3;
        break;
      case 1:
        k.c[1][b] = B.db[b], k.dc_dh[1][b] = 0.0;
        k.c[2][b] = B.ddb[b] / h, k.dc_dh[2][b] = -B.ddb[b] / h2;
        break;
      default:
        k.c[1][b] = B.db[b] * h, k.dc_dh[1][b] = B.db[b];
        k.c[2][b] = B.ddb[b], k.dc_dh[2][b] = 0.0;
        break;
    }
  }
  return k;
}

// The throw's trajectory optimisation over the arm joints (see the file comment, step 7).
// Decision vector x: [T, knot 1 (q, qd/vscale, qdd/ascale), ..., knot N, final qdd/ascale].
class ThrowTrajectoryProblem {
 public:
  ThrowTrajectoryProblem(VectorXd q0, VectorXd qr, VectorXd ur, const VectorXd& lower, const VectorXd& upper,
                         const VectorXd& vlim, const VectorXd& alim)
      : q0_(std::move(q0)), qr_(std::move(qr)), ur_(std::move(ur)), nj_(static_cast<int>(q0_.size())) {
    lower_ = lower.array() + kPositionMargin_rad;
    upper_ = upper.array() - kPositionMargin_rad;
    vscale_.resize(nj_), ascale_.resize(nj_), vbound_.resize(nj_), abound_.resize(nj_);
    for (int j = 0; j < nj_; ++j) {
      // Unlimited joints: a nominal scale for conditioning and no bound.
      vscale_(j) = std::isfinite(vlim(j)) ? kLimitMargin * vlim(j) : 1.0;
      vbound_(j) = std::isfinite(vlim(j)) ? 1.0 : HUGE_VAL;
      ascale_(j) = std::isfinite(alim(j)) ? kLimitMargin * alim(j) : 10.0;
      abound_(j) = std::isfinite(alim(j)) ? 1.0 : HUGE_VAL;
    }
    zero_ = VectorXd::Zero(nj_);
    ones_ = VectorXd::Ones(nj_);
    for (int k = 1; k < kSamplesPerSegment; ++k) interior_.push_back(QuinticBasis(double(k) / kSamplesPerSegment));
    for (int k = 0; k <= kSamplesPerSegment; ++k) path_.push_back(QuinticBasis(double(k) / kSamplesPerSegment));
  }

  int num_variables() const { return 1 + 3 * nj_ * kInteriorKnots + nj_; }
  int num_constraints() const { return kSegments * static_cast<int>(interior_.size()) * nj_ * 3; }

  void Bounds(std::vector<double>& lo, std::vector<double>& hi) const {
    lo.assign(num_variables(), 0.0), hi.assign(num_variables(), 0.0);
    lo[0] = kMinDuration_s, hi[0] = kMaxDuration_s;
    for (int k = 1; k <= kInteriorKnots; ++k) {
      for (int j = 0; j < nj_; ++j) {
        lo[Index(k, 0) + j] = lower_(j), hi[Index(k, 0) + j] = upper_(j);
        lo[Index(k, 1) + j] = -vbound_(j), hi[Index(k, 1) + j] = vbound_(j);
        lo[Index(k, 2) + j] = -abound_(j), hi[Index(k, 2) + j] = abound_(j);
      }
    }
    for (int j = 0; j < nj_; ++j) lo[Index(kKnots - 1, 2) + j] = -abound_(j), hi[Index(kKnots - 1, 2) + j] = abound_(j);
  }

  // One quintic from (q_0, 0, 0) to (q_r, u_r, 0) over duration_s, read at the interior knots.
  std::vector<double> InitialGuess(double duration_s) const {
    std::vector<double> x(num_variables(), 0.0);
    x[0] = std::clamp(duration_s, kMinDuration_s, kMaxDuration_s);
    for (int k = 1; k <= kInteriorKnots; ++k) {
      const SegmentCoefficients c = Coefficients(QuinticBasis(double(k) / (kKnots - 1)), x[0]);
      const std::array<const VectorXd*, 6> v = {&q0_, &zero_, &zero_, &qr_, &ur_, &zero_};
      for (int j = 0; j < nj_; ++j) {
        double q = 0, qd = 0, qdd = 0;
        for (int b = 0; b < 6; ++b) {
          q += c.c[0][b] * (*v[b])(j), qd += c.c[1][b] * (*v[b])(j), qdd += c.c[2][b] * (*v[b])(j);
        }
        x[Index(k, 0) + j] = std::clamp(q, lower_(j), upper_(j));
        x[Index(k, 1) + j] = std::clamp(qd / vscale_(j), -vbound_(j), vbound_(j));
        x[Index(k, 2) + j] = std::clamp(qdd / ascale_(j), -abound_(j), abound_(j));
      }
    }
    return x;
  }

  // T + path length; gradient when grad is not null.
  double Objective(const double* x, double* grad) const {
    const int n = num_variables();
    if (grad) std::fill(grad, grad + n, 0.0);
    if (grad) grad[0] = 1.0;
    const double h = x[0] / kSegments;
    double length = 0.0;
    const int np = static_cast<int>(path_.size());
    std::vector<VectorXd> q(np, VectorXd(nj_));
    std::vector<SegmentCoefficients> c(np);
    for (int i = 0; i < kSegments; ++i) {
      const Endpoints e = SegmentEndpoints(i, x);
      for (int p = 0; p < np; ++p) {
        c[p] = Coefficients(path_[p], h);
        q[p] = Value(c[p].c[0], e);
      }
      // w_p = ∂length/∂q_p: (Δ_{p−1}/|Δ_{p−1}| − Δ_p/|Δ_p|).
      std::vector<VectorXd> w(np, VectorXd::Zero(nj_));
      for (int p = 0; p + 1 < np; ++p) {
        const VectorXd d = q[p + 1] - q[p];
        const double norm = std::sqrt(d.squaredNorm() + kPathLengthEpsilon * kPathLengthEpsilon);
        length += norm;
        w[p + 1] += d / norm;
        w[p] -= d / norm;
      }
      if (grad) {
        for (int p = 0; p < np; ++p) AddGradient(c[p].c[0], c[p].dc_dh[0], e, w[p], grad);
      }
    }
    return x[0] + length;
  }

  // Sampled limits, g <= 0: ((q − mid)/half)² − 1, (qd/vscale)² − 1, (qdd/ascale)² − 1 per joint.
  void Constraints(const double* x, double* result, double* grad) const {
    const int n = num_variables();
    if (grad) std::fill(grad, grad + static_cast<std::size_t>(n) * num_constraints(), 0.0);
    const double h = x[0] / kSegments;
    int row = 0;
    VectorXd w(nj_);
    for (int i = 0; i < kSegments; ++i) {
      const Endpoints e = SegmentEndpoints(i, x);
      for (const HermiteBasis& B : interior_) {
        const SegmentCoefficients c = Coefficients(B, h);
        for (int order = 0; order < 3; ++order) {
          const VectorXd v = Value(c.c[order], e);
          for (int j = 0; j < nj_; ++j, ++row) {
            double r = 0.0, scale = 1.0;
            bool limited = true;
            if (order == 0) {
              limited = std::isfinite(lower_(j)) && std::isfinite(upper_(j));
              scale = 0.5 * (upper_(j) - lower_(j));
              r = limited ? (v(j) - 0.5 * (upper_(j) + lower_(j))) / scale : 0.0;
            } else {
              limited = std::isfinite(order == 1 ? vbound_(j) : abound_(j));
              scale = order == 1 ? vscale_(j) : ascale_(j);
              r = v(j) / scale;
            }
            result[row] = limited ? r * r - 1.0 : -1.0;
            if (grad && limited) {
              w.setZero();
              w(j) = 2.0 * r / scale;
              AddGradient(c.c[order], c.dc_dh[order], e, w, grad + static_cast<std::size_t>(row) * n);
            }
          }
        }
      }
    }
  }

  // Largest relative excess over a (margin) limit: max(|r|) − 1 over the constraints, or over the
  // bounds (relative to each variable's bound), 0 when none is exceeded.
  double MaxViolation(const std::vector<double>& x) const {
    std::vector<double> g(num_constraints());
    Constraints(x.data(), g.data(), nullptr);
    double worst = 0.0;
    for (double v : g) worst = std::max(worst, std::sqrt(std::max(v + 1.0, 0.0)) - 1.0);
    std::vector<double> lo, hi;
    Bounds(lo, hi);
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max({worst, lo[i] - x[i], x[i] - hi[i]});
    return worst;
  }

  std::vector<TrajectoryKnot> Knots(const std::vector<double>& x) const {
    std::vector<TrajectoryKnot> knots;
    for (int k = 0; k < kKnots; ++k) {
      TrajectoryKnot knot;
      knot.t_s = k == kKnots - 1 ? x[0] : x[0] * k / (kKnots - 1);
      knot.q = KnotValue(k, 0, x.data());
      knot.qd = KnotValue(k, 1, x.data());
      knot.qdd = KnotValue(k, 2, x.data());
      knots.push_back(std::move(knot));
    }
    return knots;
  }

 private:
  static constexpr int kKnots = kInteriorKnots + 2;
  static constexpr int kSegments = kKnots - 1;

  // A segment's six endpoint values (p0, v0, a0, p1, v1, a1), each with the index of its first
  // variable in x (−1: fixed) and the scale from variable to value.
  struct Endpoints {
    std::array<VectorXd, 6> value;
    std::array<int, 6> index{};
    std::array<const VectorXd*, 6> scale{};
  };

  // First index in x of knot k's component (0 q, 1 qd, 2 qdd), or −1 when fixed.
  int Index(int k, int component) const {
    if (k == 0) return -1;
    if (k == kKnots - 1) return component == 2 ? 1 + 3 * nj_ * kInteriorKnots : -1;
    return 1 + 3 * nj_ * (k - 1) + nj_ * component;
  }
  const VectorXd* Scale(int component) const {
    return component == 0 ? &ones_ : (component == 1 ? &vscale_ : &ascale_);
  }
  VectorXd KnotValue(int k, int component, const double* x) const {
    const int index = Index(k, component);
    if (index >= 0) return Eigen::Map<const VectorXd>(x + index, nj_).cwiseProduct(*Scale(component));
    if (k == 0) return component == 0 ? q0_ : zero_;
    return component == 0 ? qr_ : ur_;
  }
  Endpoints SegmentEndpoints(int i, const double* x) const {
    Endpoints e;
    for (int b = 0; b < 6; ++b) {
      const int k = i + b / 3, component = b % 3;
      e.value[b] = KnotValue(k, component, x);
      e.index[b] = Index(k, component);
      e.scale[b] = Scale(component);
    }
    return e;
  }
  VectorXd Value(const std::array<double, 6>& c, const Endpoints& e) const {
    VectorXd v = VectorXd::Zero(nj_);
    for (int b = 0; b < 6; ++b) v += c[b] * e.value[b];
    return v;
  }
  // grad += Σ_j w_j ∂value_j/∂x for value = Σ_b c_b endpoint_b(x) (c depends on T through h).
  void AddGradient(const std::array<double, 6>& c, const std::array<double, 6>& dc_dh, const Endpoints& e,
                   const VectorXd& w, double* grad) const {
    double d_dh = 0.0;
    for (int b = 0; b < 6; ++b) {
      d_dh += dc_dh[b] * w.dot(e.value[b]);
      if (e.index[b] < 0) continue;
      for (int j = 0; j < nj_; ++j) grad[e.index[b] + j] += c[b] * w(j) * (*e.scale[b])(j);
    }
    grad[0] += d_dh / kSegments;
  }

  VectorXd q0_, qr_, ur_;
  int nj_ = 0;
  VectorXd lower_, upper_, vscale_, ascale_, vbound_, abound_, zero_, ones_;
  std::vector<HermiteBasis> interior_;  // limit samples inside a segment
  std::vector<HermiteBasis> path_;      // path-length samples, both ends included
};

double NloptObjective(unsigned /*n*/, const double* x, double* grad, void* data) {
  return static_cast<const ThrowTrajectoryProblem*>(data)->Objective(x, grad);
}

void NloptConstraints(unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* grad, void* data) {
  static_cast<const ThrowTrajectoryProblem*>(data)->Constraints(x, result, grad);
}

// Owns an nlopt_opt.
struct NloptHandle {
  nlopt_opt opt;
  explicit NloptHandle(unsigned n) : opt(nlopt_create(NLOPT_LD_SLSQP, n)) {}
  ~NloptHandle() { nlopt_destroy(opt); }
  NloptHandle(const NloptHandle&) = delete;
  NloptHandle& operator=(const NloptHandle&) = delete;
};

std::string Fixed(double value, int digits = 3) { return FixedText(value, digits); }

double RemainingMs(Clock::time_point deadline) {
  return std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
}

void CheckInputs(const ThrowContext& context, const SampledThrowOptions& options) {
  if (options.max_tries < 1) throw InputError("sampled throw: max_tries must be >= 1");
  if (options.max_samples < 1) throw InputError("sampled throw: max_samples must be >= 1");
  if (!(options.flight_time_s > 0.0) || !std::isfinite(options.flight_time_s)) {
    throw InputError("sampled throw: flight_time_s must be > 0 and finite");
  }
  if (!(options.prerelease_step_s > 0.0) || !std::isfinite(options.prerelease_step_s)) {
    throw InputError("sampled throw: prerelease_step_s must be > 0 and finite");
  }
  if (!(options.extrapolation_k >= 1.0) || !std::isfinite(options.extrapolation_k)) {
    throw InputError("sampled throw: extrapolation_k must be >= 1 and finite");
  }
  if (!(options.timeout_ms > 0.0) || !std::isfinite(options.timeout_ms)) {
    throw InputError("sampled throw: timeout_ms must be > 0 and finite");
  }
  if (context.robot == nullptr || context.scene == nullptr) throw InputError("sampled throw: no robot or scene");
  const RobotModel& robot = *context.robot;
  if (context.q_seed.size() != robot.num_positions() || !context.q_seed.allFinite()) {
    throw InputError("sampled throw: q_seed must have " + std::to_string(robot.num_positions()) + " finite entries");
  }
  if (context.arm_q_indices.empty()) throw InputError("sampled throw: no arm joints");
  std::set<int> distinct;
  for (int i : context.arm_q_indices) {
    if (i < 0 || i >= robot.num_positions() || !distinct.insert(i).second) {
      throw InputError("sampled throw: arm q index " + std::to_string(i) + " out of range or repeated");
    }
  }
  if (!context.p_goal_W.allFinite()) throw InputError("sampled throw: goal not finite");
  if (!(context.time_step_s > 0.0) || !std::isfinite(context.time_step_s)) {
    throw InputError("sampled throw: time_step_s must be > 0 and finite");
  }
}

// The ring's release pose: centre p, axis along ±z (sense `up`), +x horizontal, against the
// direction of the throw for push and along it for sling.
Isometry3d RingReleasePose(const Vector3d& p_W, const Vector3d& throw_dir_W, GraspStyle style, bool up) {
  const Vector3d z = up ? Vector3d(Vector3d::UnitZ()) : Vector3d(-Vector3d::UnitZ());
  const Vector3d x = style == GraspStyle::kPush ? -throw_dir_W : throw_dir_W;
  Isometry3d X = Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = p_W;
  return X;
}

// Aiming through air (docs/air.md): a release faster than this is out of reach, the flight is
// looked at this long, the miss at the flight time solved to the release pose's precision.
constexpr double kMaxAirReleaseSpeed_mps = 30.0;
constexpr double kMaxFlight_s = 10.0;
constexpr double kAimTolerance_m = 1e-9;
constexpr int kAimIterations = 40;

// The release velocity whose flight through air is at the goal after T (all three components, by
// shooting from the vacuum's v_vacuum), the release pose turning with its direction as
// RingReleasePose turns it. Throws PlanError (kAirUnreachable) saying why it cannot.
Vector3d AimThroughAir(const ThrownFlight& flight, const std::function<ReleaseState(const Vector3d&)>& release_of,
                       const Vector3d& v_vacuum_W, const Vector3d& p_goal_W, double flight_time_s,
                       const std::string& thrown, AirAim& aim) {
  auto miss = [&](const VectorXd& u) -> VectorXd {
    if (!(u.norm() <= kMaxAirReleaseSpeed_mps)) {
      throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: the " + thrown +
                      " would need a release faster than " + ShortestText(kMaxAirReleaseSpeed_mps) + " m/s");
    }
    return ThrownPositionAt(flight, release_of(u), flight_time_s) - p_goal_W;
  };
  const NewtonShooting newton = SolveShooting(miss, v_vacuum_W, kAimTolerance_m, kAimIterations);
  if (!newton.converged) {
    throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: shooting did not converge in " +
                    std::to_string(kAimIterations) + " steps (" + FixedText(newton.miss.norm(), 6) +
                    " m from the goal after " + ShortestText(flight_time_s) + " s)");
  }
  aim.iterations = newton.iterations;
  aim.residual_m = newton.miss.norm();
  const ReleaseState vacuum = release_of(v_vacuum_W);
  aim.p_release_vacuum_W = vacuum.X_WH.translation();
  aim.v_release_vacuum_W = v_vacuum_W;
  const std::optional<HeightCrossing> c = PredictThrownCrossing(flight, vacuum, p_goal_W.z(), kMaxFlight_s);
  aim.vacuum_landing_error_m = c ? (c->p_W - p_goal_W).norm() : std::numeric_limits<double>::quiet_NaN();
  return newton.u;
}

VectorXd Gather(const VectorXd& full, const std::vector<int>& indices) {
  VectorXd out(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) out(static_cast<Eigen::Index>(i)) = full(indices[i]);
  return out;
}

VectorXd Scatter(VectorXd full, const std::vector<int>& indices, const VectorXd& part) {
  for (std::size_t i = 0; i < indices.size(); ++i) full(indices[i]) = part(static_cast<Eigen::Index>(i));
  return full;
}

}  // namespace

ThrowPlan PlanSampledThrow(const ThrowContext& context, const SampledThrowOptions& options,
                           SampledThrowStats* stats_out) {
  CheckInputs(context, options);
  const RobotModel& robot = *context.robot;
  const Scene& scene = *context.scene;
  const Isometry3d& X_WBase = scene.robot.X_WBase;
  const std::vector<int>& arm = context.arm_q_indices;
  const int n_arm = static_cast<int>(arm.size());
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(options.timeout_ms));

  PoseIkSolver ik(robot, context.held_in_hand, X_WBase);
  // The IK moves the chain to the hand; the trajectory commands the arm joints: they must agree.
  if (std::set<int>(ik.chain().begin(), ik.chain().end()) != std::set<int>(arm.begin(), arm.end())) {
    throw InputError("sampled throw: the arm joints must be exactly the joints between the root and the hand link");
  }

  const VectorXd lower = Gather(robot.lower_limits(), arm), upper = Gather(robot.upper_limits(), arm);
  const VectorXd vlim = Gather(robot.velocity_limits(), arm), alim = Gather(robot.acceleration_limits(), arm);
  std::vector<std::string> joint_names;
  for (int i : arm) joint_names.push_back(robot.joints()[robot.movable_joints()[i]].name);

  // Region about the base's vertical axis, centred on the goal's azimuth.
  const Vector3d p_WBase = X_WBase.translation();
  const Vector3d to_goal = context.p_goal_W - p_WBase;
  const double goal_azimuth_rad = std::atan2(to_goal.y(), to_goal.x());
  const bool ring_axis_up = HeldPoseInHand(context, context.q_seed).linear().col(2).z() >= 0.0;
  ThrownFlight flight = MakeThrownFlight(scene);
  flight.h_s = context.time_step_s;

  std::mt19937_64 rng(options.rng_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  SampledThrowStats stats;
  stats.best_violation = HUGE_VAL;
  bool out_of_time = false;
  auto finish_stats = [&] {
    if (!std::isfinite(stats.best_violation)) stats.best_violation = 0.0;
    if (stats_out) *stats_out = stats;
  };

  while (stats.optimizations < options.max_tries && stats.samples < options.max_samples) {
    if (RemainingMs(deadline) <= 0.0) {
      out_of_time = true;
      break;
    }
    // 1. Release position (every draw uses the generator the same way, so a seed fixes the sequence).
    const double r_m = std::sqrt(kRegionMinRadius_m * kRegionMinRadius_m +
                                 unit(rng) * (kRegionMaxRadius_m * kRegionMaxRadius_m -
                                              kRegionMinRadius_m * kRegionMinRadius_m));
    const double azimuth_rad = goal_azimuth_rad + (2.0 * unit(rng) - 1.0) * kRegionHalfAngle_rad;
    const double z_m = kRegionMinHeight_m + unit(rng) * (kRegionMaxHeight_m - kRegionMinHeight_m);
    const std::uint64_t ik_seed = rng();
    ++stats.samples;
    const Vector3d p_r_W = p_WBase + Vector3d(r_m * std::cos(azimuth_rad), r_m * std::sin(azimuth_rad), z_m);

    // 2–3. Release velocity and the ring's release pose.
    Vector3d v_r_W = DiscreteReleaseVelocity(p_r_W, context.p_goal_W, scene.gravity_W,
                                                          options.flight_time_s, context.time_step_s);
    Vector3d throw_dir_W(v_r_W.x(), v_r_W.y(), 0.0);
    if ((context.p_goal_W - p_r_W).head<2>().norm() < kMinHorizontalReach_m || throw_dir_W.norm() < 1e-9) {
      stats.last_failure_kind = PlanFailure::kGoalTooClose;
      stats.last_failure = "release point too close to the goal horizontally";
      continue;
    }
    // 4. IK for the release and the pre-release poses (first, with air, a probe of the vacuum's
    // release pose: the air turns it by ~1e-4 rad, and shooting costs as much as the IK).
    PoseIkOptions ik_options;
    ik_options.max_attempts = kIkAttempts;
    ik_options.timeout_ms = std::max(RemainingMs(deadline), 0.0);
    ik_options.rng_seed = ik_seed;
    auto release_unreachable = [&](const PoseIkResult& best) {
      ++stats.ik_failures;
      stats.last_failure_kind = PlanFailure::kOutOfReach;
      stats.last_failure = "release pose unreachable (IK error " + Fixed(best.position_error_m, 4) + " m, " +
                           Fixed(best.orientation_error_rad, 4) + " rad)";
    };
    std::optional<PoseIkResult> probe;
    if (flight.air.enabled) {
      probe = ik.Solve(RingReleasePose(p_r_W, throw_dir_W.normalized(), context.grasp_style, ring_axis_up), context.q_seed,
                       ik_options);
      if (!probe->solved) {
        release_unreachable(*probe);
        continue;
      }
    }
    std::optional<AirAim> air_aim;
    if (flight.air.enabled) {
      // The release through air: the ring leaves without spin, its pose turned with the velocity.
      auto release_of = [&](const Vector3d& v_W) {
        ReleaseState r;
        r.X_WH = RingReleasePose(p_r_W, Vector3d(v_W.x(), v_W.y(), 0.0).normalized(), context.grasp_style, ring_axis_up);
        r.v_W = v_W;
        return r;
      };
      try {
        air_aim.emplace();
        v_r_W = AimThroughAir(flight, release_of, v_r_W, context.p_goal_W, options.flight_time_s,
                              ThrownObjectName(scene.game), *air_aim);
      } catch (const PlanError& e) {
        ++stats.air_unreachable;
        stats.air_failure = e.what();
        stats.last_failure_kind = e.failure();
        stats.last_failure = e.what();
        continue;
      }
      throw_dir_W = Vector3d(v_r_W.x(), v_r_W.y(), 0.0);
    }
    throw_dir_W.normalize();
    const Isometry3d X_WRing_r = RingReleasePose(p_r_W, throw_dir_W, context.grasp_style, ring_axis_up);
    Isometry3d X_WRing_pre = X_WRing_r;
    X_WRing_pre.translation() = p_r_W - options.prerelease_step_s * v_r_W;

    const PoseIkResult release = ik.Solve(X_WRing_r, probe ? probe->q : context.q_seed, ik_options);
    if (!release.solved) {
      release_unreachable(release);
      continue;
    }
    const PoseIkResult pre = ik.Solve(X_WRing_pre, release.q, ik_options);
    if (!pre.solved) {
      ++stats.ik_failures;
      stats.last_failure_kind = PlanFailure::kOutOfReach;
      stats.last_failure = "pre-release pose unreachable";
      continue;
    }
    const VectorXd q_r = Gather(release.q, arm), q_pre = Gather(pre.q, arm);

    // 5. Extrapolated start, clamped into the limits.
    VectorXd q_0 = q_r - options.extrapolation_k * (q_r - q_pre);
    q_0 = q_0.cwiseMax((lower.array() + 2.0 * kPositionMargin_rad).matrix())
              .cwiseMin((upper.array() - 2.0 * kPositionMargin_rad).matrix());

    // 6. u_r: J_arm u = (v_r, 0), minimum norm in velocity-limit units.
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J_full =
        ComputeGeometricJacobian(robot, release.q, context.held_in_hand.link, context.held_in_hand.X_LF.translation(),
                                 X_WBase);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J_arm(6, n_arm);
    for (int a = 0; a < n_arm; ++a) J_arm.col(a) = J_full.col(arm[a]);
    VectorXd unit_scale(n_arm);
    for (int a = 0; a < n_arm; ++a) unit_scale(a) = std::isfinite(vlim(a)) ? vlim(a) : 1.0;
    Eigen::Matrix<double, 6, 1> V_desired;
    V_desired << v_r_W, Vector3d::Zero();
    const Eigen::MatrixXd JD = J_arm * unit_scale.asDiagonal();
    const VectorXd u_r = unit_scale.cwiseProduct(JD.completeOrthogonalDecomposition().solve(V_desired));
    if ((J_arm * u_r - V_desired).norm() > 1e-9 * std::max(1.0, V_desired.norm())) {
      ++stats.ik_failures;
      stats.last_failure_kind = PlanFailure::kNoTrajectory;
      stats.last_failure = "release twist not reachable (singular Jacobian)";
      continue;
    }
    if (((u_r.cwiseAbs().array()) > kLimitMargin * vlim.array()).any()) {
      ++stats.ik_failures;
      Eigen::Index worst = 0;
      (u_r.cwiseAbs().array() / vlim.array()).maxCoeff(&worst);
      stats.last_failure_kind = PlanFailure::kVelocityLimit;
      stats.last_failure = "release joint velocity over its limit (" + joint_names[worst] + " " +
                           Fixed(u_r(worst)) + " rad/s, limit " + Fixed(vlim(worst)) + ")";
      continue;
    }

    // 7. Trajectory optimisation.
    ++stats.optimizations;
    const ThrowTrajectoryProblem problem(q_0, q_r, u_r, lower, upper, vlim, alim);
    const unsigned n = static_cast<unsigned>(problem.num_variables());
    NloptHandle handle(n);
    std::vector<double> lo, hi;
    problem.Bounds(lo, hi);
    nlopt_set_lower_bounds(handle.opt, lo.data());
    nlopt_set_upper_bounds(handle.opt, hi.data());
    nlopt_set_min_objective(handle.opt, &NloptObjective, const_cast<ThrowTrajectoryProblem*>(&problem));
    const std::vector<double> tol(problem.num_constraints(), 1e-8);
    nlopt_add_inequality_mconstraint(handle.opt, static_cast<unsigned>(problem.num_constraints()), &NloptConstraints,
                                     const_cast<ThrowTrajectoryProblem*>(&problem), tol.data());
    nlopt_set_maxeval(handle.opt, kMaxOptimizerEvaluations);
    nlopt_set_ftol_rel(handle.opt, 1e-6);
    nlopt_set_xtol_rel(handle.opt, 1e-6);
    nlopt_set_maxtime(handle.opt, std::max(RemainingMs(deadline), 1.0) / 1000.0);
    std::vector<double> x = problem.InitialGuess(0.02 * options.extrapolation_k);
    double cost = 0.0;
    const nlopt_result status = nlopt_optimize(handle.opt, x.data(), &cost);
    const double violation = problem.MaxViolation(x);
    stats.best_violation = std::min(stats.best_violation, violation);
    if (status < 0 || violation > kFeasibleViolation) {
      stats.last_failure_kind = PlanFailure::kNoTrajectory;
      stats.last_failure = "trajectory optimisation: limits exceeded by " + Fixed(100.0 * violation, 2) +
                           " % (NLopt status " + std::to_string(static_cast<int>(status)) + ")";
      continue;
    }

    // 8. Independent verification on the trajectory the controller will follow.
    const JointTrajectory trajectory(robot, joint_names, problem.Knots(x));
    // The throw ends moving (the follow-through continues it), so the step from the release
    // velocity to the hold after the last knot is expected; CheckLimits reports it only after
    // every sample passed.
    const std::optional<LimitViolation> v = trajectory.CheckLimits(robot);
    if (v && !(v->kind == LimitKind::kVelocityStep && v->t_s == trajectory.end_time_s())) {
      stats.best_violation = std::min(stats.best_violation, std::max(violation, 1e-6));
      stats.last_failure_kind = LimitFailure(v->kind);
      stats.last_failure = "trajectory check: " + DescribeLimitViolation(*v, robot);
      continue;
    }
    const JointSample end = trajectory.Sample(trajectory.end_time_s());
    // Sample() holds zero velocity after the end; the end knot carries the release velocity.
    const VectorXd q_release = Scatter(context.q_seed, arm, end.q);
    const VectorXd qd_release = Scatter(VectorXd::Zero(robot.num_positions()), arm, trajectory.knots().back().qd);
    const Isometry3d X_WRing = HeldPoseInHand(context, q_release);
    const FrameVelocity V_ring = HeldVelocityInHand(context, q_release, qd_release);
    const double pose_error_m = (X_WRing.translation() - p_r_W).norm();
    const double angle_error_rad = Eigen::AngleAxisd(X_WRing.linear().transpose() * X_WRing_r.linear()).angle();
    const double velocity_error_m_s = (V_ring.v_W - v_r_W).norm();
    if (pose_error_m > kVerifyPosition_m || angle_error_rad > kVerifyOrientation_rad ||
        velocity_error_m_s > kVerifyVelocity_m_s) {
      stats.last_failure_kind = PlanFailure::kNoTrajectory;
      stats.last_failure = "release state off: " + Fixed(pose_error_m, 6) + " m, " + Fixed(angle_error_rad, 6) +
                           " rad, " + Fixed(velocity_error_m_s, 6) + " m/s";
      continue;
    }

    ThrowPlan plan;
    plan.strategy = ThrowStrategy::kSampled;
    plan.grasp_style = context.grasp_style;
    plan.joint_names = joint_names;
    plan.knots = trajectory.knots();
    plan.duration_s = trajectory.duration_s();
    plan.q_start = Scatter(context.q_seed, arm, q_0);
    plan.q_release = q_release;
    plan.qd_release = qd_release;
    plan.X_WHeld_release = X_WRing;
    plan.v_release_W = V_ring.v_W;
    plan.w_release_W = V_ring.w_W;
    plan.flight_time_s = options.flight_time_s;
    plan.air = air_aim;
    if (context.candidate_filter) {
      const PlanRejection why = context.candidate_filter(plan);
      if (!why.empty()) {
        stats.last_failure_kind = why.failure;
        stats.last_failure = why.reason;
        continue;
      }
    }
    ++stats.successes;
    stats.best_violation = 0.0;
    plan.sampled = stats;
    finish_stats();
    return plan;
  }

  finish_stats();
  std::string why = out_of_time ? "the " + Fixed(options.timeout_ms, 0) + " ms budget ran out"
                                : (stats.optimizations >= options.max_tries ? "tries used up" : "samples used up");
  if (!out_of_time && stats.optimizations == 0 && stats.air_unreachable > 0) {
    // No sample got past the aim but for the air's refusals: that is the reason, not the last miss.
    throw PlanError(PlanFailure::kAirUnreachable, "sampled throw: no release reaches the goal through the air (" +
                    std::to_string(stats.air_unreachable) + " of " + std::to_string(stats.samples) +
                    " samples aimed in vain, the rest unreachable or too close): " + stats.air_failure);
  }
  throw PlanError(out_of_time ? PlanFailure::kTimeBudget : stats.last_failure_kind,
                  "sampled throw: no trajectory met every constraint (" + why + "): " +
                  std::to_string(stats.successes) + " of " + std::to_string(stats.optimizations) +
                  " optimisations succeeded, " + std::to_string(stats.samples) + " samples, " +
                  std::to_string(stats.ik_failures) + " IK failures, best violation " +
                  Fixed(100.0 * stats.best_violation, 2) + " %; last failure: " + stats.last_failure);
}

}  // namespace ringtoss
