// Joint trajectories: knot validation, the clamped spline's knot velocities, per-segment Hermite
// polynomials and the dense limit check.

#include "core/trajectory/joint_trajectory.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/errors.h"
#include "core/text/number_text.h"

namespace ringtoss {

namespace {

// Limit checks allow this much (rad, rad/s, rad/s² or the metric equivalents): CSV files carry 9
// decimals, so a value written at a limit may read back up to 5e-10 beyond it.
constexpr double kLimitTolerance = 1e-9;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;



std::string KnotName(std::size_t k, double t_s) {
  return "knots[" + std::to_string(k) + "] (t_s " + ShortestText(t_s) + ")";
}

std::string MovableJointList(const RobotModel& robot) {
  std::string out;
  for (const std::string& name : robot.position_names()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// The movable joint `name` of `robot`; throws InputError otherwise.
const Joint& MovableJoint(const RobotModel& robot, const std::string& name) {
  const std::optional<int> index = robot.FindJoint(name);
  if (!index) {
    throw InputError(name + " is not a joint of " + robot.name() + " (movable joints: " + MovableJointList(robot) +
                     ")");
  }
  const Joint& joint = robot.joints()[*index];
  if (joint.q_index < 0) {
    throw InputError(name + " is a fixed joint (movable joints of " + robot.name() + ": " + MovableJointList(robot) +
                     ")");
  }
  return joint;
}

void CheckVector(const Eigen::VectorXd& v, const char* what, std::size_t k, double t_s, int num_joints,
                 const std::vector<std::string>& names) {
  if (v.size() != num_joints) {
    throw InputError(KnotName(k, t_s) + ": " + what + " has " + std::to_string(v.size()) + " entries, expected " +
                     std::to_string(num_joints) + " (one per joint)");
  }
  for (int j = 0; j < num_joints; ++j) {
    if (!std::isfinite(v(j))) {
      throw InputError(KnotName(k, t_s) + ": " + what + " of " + names[j] + " must be finite, got " + ShortestText(v(j)));
    }
  }
}

}  // namespace

const char* TrajectoryInterpolationName(TrajectoryInterpolation interpolation) {
  switch (interpolation) {
    case TrajectoryInterpolation::kClampedCubicSpline: return "clamped cubic spline";
    case TrajectoryInterpolation::kCubicHermite: return "cubic Hermite";
    case TrajectoryInterpolation::kQuinticHermite: return "quintic Hermite";
  }
  return "unknown";
}

const char* LimitKindName(LimitKind kind) {
  switch (kind) {
    case LimitKind::kPosition: return "position";
    case LimitKind::kVelocity: return "velocity";
    case LimitKind::kAcceleration: return "acceleration";
    case LimitKind::kVelocityStep: return "velocity step";
  }
  return "unknown";
}

bool IsValidPhaseLabel(const std::string& phase) {
  return std::all_of(phase.begin(), phase.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

std::string DescribeLimitViolation(const LimitViolation& violation, const RobotModel& robot) {
  const std::optional<int> index = robot.FindJoint(violation.joint_name);
  const bool prismatic = index && robot.joints()[*index].type == JointType::kPrismatic;
  const std::string unit = prismatic ? "m" : "rad";
  const std::string at = " at t = " + FixedText(violation.t_s) + " s";
  const std::string& name = violation.joint_name;
  switch (violation.kind) {
    case LimitKind::kPosition: {
      const JointLimits limits = index ? robot.joints()[*index].limits : JointLimits{};
      std::string text = name + " position " + FixedText(violation.value) + " " + unit;
      // Degrees beside radians: users often think in degrees.
      if (!prismatic) text += " (" + FixedText(violation.value * kDegPerRad, 2) + " deg)";
      text += " is outside its limits [" + FixedText(limits.lower) + ", " + FixedText(limits.upper) + "] " + unit;
      if (!prismatic) {
        text += " (" + FixedText(limits.lower * kDegPerRad, 2) + " to " + FixedText(limits.upper * kDegPerRad, 2) + " deg)";
      }
      return text + at;
    }
    case LimitKind::kVelocity:
      return name + " velocity " + FixedText(violation.value) + " " + unit + "/s exceeds its limit " +
             FixedText(violation.limit) + " " + unit + "/s" + at;
    case LimitKind::kAcceleration:
      return name + " acceleration " + FixedText(violation.value) + " " + unit + "/s^2 exceeds its limit " +
             FixedText(violation.limit) + " " + unit + "/s^2" + at;
    case LimitKind::kVelocityStep:
      return name + " velocity " + FixedText(violation.value) + " " + unit + "/s" + at +
             " (an end knot) steps to the zero velocity of the hold beside it; end knots need zero velocity";
  }
  return name + " limit violation" + at;
}

JointTrajectory::JointTrajectory(const RobotModel& robot, std::vector<std::string> joint_names,
                                 std::vector<TrajectoryKnot> knots)
    : joint_names_(std::move(joint_names)), knots_(std::move(knots)) {
  if (joint_names_.empty()) throw InputError("a trajectory needs at least one joint");
  for (std::size_t j = 0; j < joint_names_.size(); ++j) {
    const std::string& name = joint_names_[j];
    for (std::size_t other = 0; other < j; ++other) {
      if (joint_names_[other] == name) throw InputError("joint " + name + " is listed twice in the trajectory");
    }
    q_indices_.push_back(MovableJoint(robot, name).q_index);
  }
  if (knots_.empty()) throw InputError("a trajectory needs at least one knot");

  const int n = num_joints();
  const bool with_qd = knots_.front().qd.size() > 0;
  const bool with_qdd = knots_.front().qdd.size() > 0;
  for (std::size_t k = 0; k < knots_.size(); ++k) {
    const TrajectoryKnot& knot = knots_[k];
    if (!std::isfinite(knot.t_s)) throw InputError("knots[" + std::to_string(k) + "]: t_s must be finite");
    if (k > 0 && !(knot.t_s > knots_[k - 1].t_s)) {
      throw InputError(KnotName(k, knot.t_s) + ": t_s must be after the previous knot's " +
                       ShortestText(knots_[k - 1].t_s));
    }
    CheckVector(knot.q, "q", k, knot.t_s, n, joint_names_);
    if ((knot.qd.size() > 0) != with_qd || (knot.qdd.size() > 0) != with_qdd) {
      throw InputError(KnotName(k, knot.t_s) + ": every knot must carry the same derivatives as knots[0] (" +
                       (with_qd ? (with_qdd ? "qd and qdd" : "qd only") : "none") + ")");
    }
    if (with_qdd && !with_qd) throw InputError(KnotName(k, knot.t_s) + ": qdd is given without qd");
    if (with_qd) CheckVector(knot.qd, "qd", k, knot.t_s, n, joint_names_);
    if (with_qdd) CheckVector(knot.qdd, "qdd", k, knot.t_s, n, joint_names_);
    if (!std::isnan(knot.gripper_width_m) && !(std::isfinite(knot.gripper_width_m) && knot.gripper_width_m >= 0.0)) {
      throw InputError(KnotName(k, knot.t_s) + ": gripper_width_m must be >= 0 (or NaN for no command), got " +
                       ShortestText(knot.gripper_width_m));
    }
    if (!IsValidPhaseLabel(knot.phase)) {
      throw InputError(KnotName(k, knot.t_s) + ": phase \"" + knot.phase +
                       "\" may hold only letters, digits, '_', '-' and '.'");
    }
  }

  double width_m = std::numeric_limits<double>::quiet_NaN();
  int phase_knot = -1;
  for (std::size_t k = 0; k < knots_.size(); ++k) {
    if (!std::isnan(knots_[k].gripper_width_m)) width_m = knots_[k].gripper_width_m;
    if (!knots_[k].phase.empty()) phase_knot = static_cast<int>(k);
    active_gripper_width_m_.push_back(width_m);
    active_phase_knot_.push_back(phase_knot);
  }

  if (with_qd) {
    for (const TrajectoryKnot& knot : knots_) knot_qd_.push_back(knot.qd);
    return;
  }
  // Clamped cubic spline: knot velocities v_i with v_0 = v_last = 0 and continuous acceleration at
  // every interior knot i (h_k = t_k+1 - t_k, d_k = (q_k+1 - q_k) / h_k):
  //   h_i v_i-1 + 2 (h_i-1 + h_i) v_i + h_i-1 v_i+1 = 3 (h_i d_i-1 + h_i-1 d_i).
  // Strictly diagonally dominant, so the Thomas algorithm needs no pivoting.
  const std::size_t count = knots_.size();
  knot_qd_.assign(count, Eigen::VectorXd::Zero(n));
  if (count < 3) return;
  const std::size_t m = count - 2;
  std::vector<double> c_prime(m);
  std::vector<Eigen::VectorXd> d_prime(m);
  for (std::size_t r = 0; r < m; ++r) {
    const std::size_t i = r + 1;
    const double h_prev = knots_[i].t_s - knots_[i - 1].t_s;
    const double h_next = knots_[i + 1].t_s - knots_[i].t_s;
    const Eigen::VectorXd d_prev = (knots_[i].q - knots_[i - 1].q) / h_prev;
    const Eigen::VectorXd d_next = (knots_[i + 1].q - knots_[i].q) / h_next;
    const double a = h_next;  // coefficient of v_i-1
    const double b = 2.0 * (h_prev + h_next);
    const double c = h_prev;  // coefficient of v_i+1
    const Eigen::VectorXd rhs = 3.0 * (h_next * d_prev + h_prev * d_next);
    const double denominator = r == 0 ? b : b - a * c_prime[r - 1];
    c_prime[r] = c / denominator;
    d_prime[r] = r == 0 ? Eigen::VectorXd(rhs / denominator)
                        : Eigen::VectorXd((rhs - a * d_prime[r - 1]) / denominator);
  }
  knot_qd_[m] = d_prime[m - 1];
  for (std::size_t r = m - 1; r-- > 0;) knot_qd_[r + 1] = d_prime[r] - c_prime[r] * knot_qd_[r + 2];
}

TrajectoryInterpolation JointTrajectory::interpolation() const {
  if (has_accelerations()) return TrajectoryInterpolation::kQuinticHermite;
  if (has_velocities()) return TrajectoryInterpolation::kCubicHermite;
  return TrajectoryInterpolation::kClampedCubicSpline;
}

bool JointTrajectory::has_gripper_commands() const {
  return std::any_of(knots_.begin(), knots_.end(),
                     [](const TrajectoryKnot& knot) { return !std::isnan(knot.gripper_width_m); });
}

bool JointTrajectory::has_phases() const {
  return std::any_of(knots_.begin(), knots_.end(), [](const TrajectoryKnot& knot) { return !knot.phase.empty(); });
}

double JointTrajectory::GripperWidthAt_m(double t_s) const {
  const int k = LastKnotAtOrBefore(t_s);
  return k < 0 ? std::numeric_limits<double>::quiet_NaN() : active_gripper_width_m_[k];
}

std::string JointTrajectory::PhaseAt(double t_s) const {
  const int k = LastKnotAtOrBefore(t_s);
  return k < 0 || active_phase_knot_[k] < 0 ? std::string() : knots_[active_phase_knot_[k]].phase;
}

int JointTrajectory::LastKnotAtOrBefore(double t_s) const {
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), t_s,
                                      [](double t, const TrajectoryKnot& knot) { return t < knot.t_s; });
  return static_cast<int>(after - knots_.begin()) - 1;
}

int JointTrajectory::SegmentAt(double t_s) const {
  return std::clamp(LastKnotAtOrBefore(t_s), 0, static_cast<int>(knots_.size()) - 2);
}

void JointTrajectory::EvaluateSegment(int i, double tau_s, JointSample& out) const {
  const TrajectoryKnot& k0 = knots_[i];
  const TrajectoryKnot& k1 = knots_[i + 1];
  const double T = k1.t_s - k0.t_s;
  const Eigen::ArrayXd h = (k1.q - k0.q).array();
  const Eigen::ArrayXd v0 = knot_qd_[i].array();
  const Eigen::ArrayXd v1 = knot_qd_[i + 1].array();
  const double tau = tau_s;
  if (has_accelerations()) {
    // q(τ) = p0 + v0 τ + a0/2 τ² + c3 τ³ + c4 τ⁴ + c5 τ⁵ matching p, v, a at τ = 0 and τ = T.
    const Eigen::ArrayXd a0 = k0.qdd.array();
    const Eigen::ArrayXd a1 = k1.qdd.array();
    const double T2 = T * T;
    const Eigen::ArrayXd c2 = 0.5 * a0;
    const Eigen::ArrayXd c3 = (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T2 * T);
    const Eigen::ArrayXd c4 = (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T2 * T2);
    const Eigen::ArrayXd c5 = (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T2 * T2 * T);
    out.q = (k0.q.array() + tau * (v0 + tau * (c2 + tau * (c3 + tau * (c4 + tau * c5))))).matrix();
    out.qd = (v0 + tau * (2.0 * c2 + tau * (3.0 * c3 + tau * (4.0 * c4 + tau * 5.0 * c5)))).matrix();
    out.qdd = (2.0 * c2 + tau * (6.0 * c3 + tau * (12.0 * c4 + tau * 20.0 * c5))).matrix();
  } else {
    // q(τ) = p0 + v0 τ + c2 τ² + c3 τ³ matching p, v at τ = 0 and τ = T.
    const Eigen::ArrayXd c2 = (3.0 * h / T - 2.0 * v0 - v1) / T;
    const Eigen::ArrayXd c3 = (-2.0 * h / T + v0 + v1) / (T * T);
    out.q = (k0.q.array() + tau * (v0 + tau * (c2 + tau * c3))).matrix();
    out.qd = (v0 + tau * (2.0 * c2 + tau * 3.0 * c3)).matrix();
    out.qdd = (2.0 * c2 + tau * 6.0 * c3).matrix();
  }
}

JointSample JointTrajectory::Sample(double t_s) const {
  if (std::isnan(t_s)) throw InputError("trajectory sample time must not be NaN");
  JointSample out;
  const bool before = t_s < start_time_s();
  const bool after = t_s > end_time_s();
  if (knots_.size() == 1 || before || after) {
    out.q = before || knots_.size() == 1 ? knots_.front().q : knots_.back().q;
    out.qd = Eigen::VectorXd::Zero(num_joints());
    out.qdd = Eigen::VectorXd::Zero(num_joints());
    return out;
  }
  const int i = SegmentAt(t_s);
  EvaluateSegment(i, t_s - knots_[i].t_s, out);
  return out;
}

std::optional<LimitViolation> JointTrajectory::CheckLimits(const RobotModel& robot, double step_s) const {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) {
    throw InputError("trajectory limit check step must be > 0 s, got " + ShortestText(step_s));
  }
  std::vector<JointLimits> limits;
  for (const std::string& name : joint_names_) limits.push_back(MovableJoint(robot, name).limits);

  auto check_step = [&](const Eigen::VectorXd& qd, double t_s) -> std::optional<LimitViolation> {
    for (int j = 0; j < num_joints(); ++j) {
      if (std::abs(qd(j)) > kLimitTolerance) {
        return LimitViolation{LimitKind::kVelocityStep, joint_names_[j], j, t_s, qd(j), 0.0};
      }
    }
    return std::nullopt;
  };
  auto check_sample = [&](const JointSample& s, double t_s) -> std::optional<LimitViolation> {
    for (int j = 0; j < num_joints(); ++j) {
      const JointLimits& l = limits[j];
      if (s.q(j) < l.lower - kLimitTolerance) {
        return LimitViolation{LimitKind::kPosition, joint_names_[j], j, t_s, s.q(j), l.lower};
      }
      if (s.q(j) > l.upper + kLimitTolerance) {
        return LimitViolation{LimitKind::kPosition, joint_names_[j], j, t_s, s.q(j), l.upper};
      }
      if (std::abs(s.qd(j)) > l.velocity + kLimitTolerance) {
        return LimitViolation{LimitKind::kVelocity, joint_names_[j], j, t_s, s.qd(j), l.velocity};
      }
      if (std::abs(s.qdd(j)) > l.acceleration + kLimitTolerance) {
        return LimitViolation{LimitKind::kAcceleration, joint_names_[j], j, t_s, s.qdd(j), l.acceleration};
      }
    }
    return std::nullopt;
  };

  if (auto v = check_step(knot_qd_.front(), start_time_s())) return v;
  if (knots_.size() == 1) {
    JointSample hold{knots_.front().q, Eigen::VectorXd::Zero(num_joints()), Eigen::VectorXd::Zero(num_joints())};
    return check_sample(hold, start_time_s());
  }
  JointSample s;
  for (int i = 0; i + 1 < static_cast<int>(knots_.size()); ++i) {
    const double T = knots_[i + 1].t_s - knots_[i].t_s;
    // Evaluated on this segment's own polynomial at both ends: accelerations may jump at knots.
    const long long samples = std::max(1LL, static_cast<long long>(std::ceil(T / step_s)));
    for (long long k = 0; k <= samples; ++k) {
      const double tau = k == samples ? T : T * static_cast<double>(k) / static_cast<double>(samples);
      EvaluateSegment(i, tau, s);
      if (auto v = check_sample(s, knots_[i].t_s + tau)) return v;
    }
  }
  return check_step(knot_qd_.back(), end_time_s());
}

}  // namespace ringtoss
