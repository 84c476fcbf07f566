#include "core/planning/throw_envelope.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/errors.h"
#include "core/flight/flight.h"
#include "core/kinematics/kinematics.h"
#include "core/planning/grasp_plan.h"
#include "core/scene/robot_roles.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoLanding = -std::numeric_limits<double>::infinity();

double Yaw(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

// The arm as the envelope samples it: limits per arm joint, a full q to write into.
class EnvelopeArm {
 public:
  EnvelopeArm(const RobotModel& robot, const EnvelopeProblem& problem) : robot_(&robot), problem_(&problem) {
    const int n = static_cast<int>(problem.arm_q_indices.size());
    if (n == 0) throw InputError("throwing envelope: the arm has no joints");
    if (problem.link < 0 || problem.link >= static_cast<int>(robot.links().size())) {
      throw InputError("throwing envelope: the thrown point's link is not a link of the robot");
    }
    if (!problem.p_LPoint.allFinite() || !std::isfinite(problem.target_height_m) || !problem.gravity_W.allFinite()) {
      throw InputError("throwing envelope: the point, the target height and gravity must be finite");
    }
    g_ = -problem.gravity_W.z();
    if (!(g_ > 0.0) || problem.gravity_W.head<2>().norm() > 1e-9 * g_) {
      throw InputError("throwing envelope: gravity must point along the world's -z");
    }
    lower_.resize(n);
    upper_.resize(n);
    qd_max_.resize(n);
    q_full_ = Eigen::VectorXd::Zero(robot.num_positions());
    for (int i = 0; i < n; ++i) {
      const int qi = problem.arm_q_indices[i];
      if (qi < 0 || qi >= robot.num_positions()) throw InputError("throwing envelope: an arm index is not a q index");
      const Joint& joint = robot.joints()[robot.movable_joints()[qi]];
      const JointLimits& lim = joint.limits;
      if (!std::isfinite(lim.velocity) || !(lim.velocity > 0.0)) {
        throw InputError("throwing envelope: joint " + joint.name + " has no finite speed limit");
      }
      lower_(i) = std::isfinite(lim.lower) ? lim.lower : -kPi;
      upper_(i) = std::isfinite(lim.upper) ? lim.upper : kPi;
      qd_max_(i) = lim.velocity;
    }
    // The other joints (fingers) at a position within their limits; they do not move the point.
    for (int qi = 0; qi < robot.num_positions(); ++qi) {
      const JointLimits& lim = robot.joints()[robot.movable_joints()[qi]].limits;
      q_full_(qi) = std::clamp(0.0, std::isfinite(lim.lower) ? lim.lower : 0.0, std::isfinite(lim.upper) ? lim.upper : 0.0);
    }
    yaw_ = Yaw(problem.X_WBase);
  }

  int size() const { return static_cast<int>(qd_max_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& qd_max() const { return qd_max_; }
  double g() const { return g_; }
  double yaw() const { return yaw_; }

  // The point's position and arm Jacobian at q_arm.
  void At(const Eigen::VectorXd& q_arm, Eigen::Vector3d* p_W, Eigen::Matrix3Xd* J_v) {
    for (int i = 0; i < size(); ++i) q_full_(problem_->arm_q_indices[i]) = q_arm(i);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
        ComputeGeometricJacobian(*robot_, q_full_, problem_->link, problem_->p_LPoint, problem_->X_WBase);
    J_v->resize(3, size());
    for (int i = 0; i < size(); ++i) J_v->col(i) = J.block<3, 1>(0, problem_->arm_q_indices[i]);
    *p_W = ComputeLinkPose(*robot_, q_full_, problem_->link, problem_->X_WBase) * problem_->p_LPoint;
  }

  // The vacuum range of the throw s(d)·d, d at world azimuth alpha and elevation theta, from p_W
  // down (or up) to the target height.
  std::optional<double> Range(const Eigen::Vector3d& p_W, const Eigen::Matrix3Xd& J_v, double alpha, double theta) const {
    const Eigen::Vector3d d(std::cos(theta) * std::cos(alpha), std::cos(theta) * std::sin(alpha), std::sin(theta));
    return BallisticRange(DirectionalSpeedLimit(J_v, qd_max_, d), theta, p_W.z() - problem_->target_height_m, g_);
  }
  // Where that throw crosses the target height, projected on the world azimuth az_W from the base
  // axis: >= the distance of any landing at az_W.
  double Landing(const Eigen::Vector3d& p_W, double range, double az_W, double alpha) const {
    const Eigen::Vector2d rel = p_W.head<2>() - problem_->X_WBase.translation().head<2>();
    return rel.x() * std::cos(az_W) + rel.y() * std::sin(az_W) + range * std::cos(alpha - az_W);
  }
  double Landing(const Eigen::Vector3d& p_W, const Eigen::Matrix3Xd& J_v, double az_W, double alpha, double theta) const {
    const std::optional<double> range = Range(p_W, J_v, alpha, theta);
    return range ? Landing(p_W, *range, az_W, alpha) : kNoLanding;
  }

  Eigen::VectorXd Sample(std::mt19937_64& rng) const {
    Eigen::VectorXd q(size());
    for (int i = 0; i < size(); ++i) q(i) = std::uniform_real_distribution<double>(lower_(i), upper_(i))(rng);
    return q;
  }

 private:
  const RobotModel* robot_;
  const EnvelopeProblem* problem_;
  Eigen::VectorXd lower_, upper_, qd_max_, q_full_;
  double g_ = 9.81;
  double yaw_ = 0.0;
};

struct Candidate {
  double value = kNoLanding;
  Eigen::VectorXd q_arm;
  double alpha = 0.0, theta = 0.0;
};

// The direction grid's best (alpha, theta) for each world azimuth at one sample.
void SearchDirections(const EnvelopeArm& arm, const Eigen::Vector3d& p_W, const Eigen::Matrix3Xd& J_v,
                      const std::vector<double>& az_W, const ThrowEnvelopeOptions& o, std::vector<Candidate>* best) {
  const int na = o.direction_azimuth_steps, ne = o.direction_elevation_steps;
  best->assign(az_W.size(), Candidate{});
  for (int ie = 0; ie < ne; ++ie) {
    const double theta = -0.5 * kPi + kPi * ie / (ne - 1);
    for (int ia = 0; ia < na; ++ia) {
      const double alpha = 2.0 * kPi * ia / na;
      // The range does not depend on the azimuth asked: one per direction.
      const std::optional<double> range = arm.Range(p_W, J_v, alpha, theta);
      if (!range) continue;
      for (std::size_t k = 0; k < az_W.size(); ++k) {
        const double f = arm.Landing(p_W, *range, az_W[k], alpha);
        if (f > (*best)[k].value) (*best)[k] = {f, Eigen::VectorXd(), alpha, theta};
      }
    }
  }
}

struct RefineData {
  EnvelopeArm* arm;
  double az_W;
  Eigen::Vector3d p_W;
  Eigen::Matrix3Xd J_v;
};

double RefineObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free
  RefineData& r = *static_cast<RefineData*>(data);
  const int nq = static_cast<int>(n) - 2;
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x, nq);
  r.arm->At(q, &r.p_W, &r.J_v);
  const double f = r.arm->Landing(r.p_W, r.J_v, r.az_W, x[nq], x[nq + 1]);
  return std::isfinite(f) ? f : -1e6;
}

// Local maximisation over (q, alpha, theta) from a sample (Subplex, within the position limits).
Candidate Refine(EnvelopeArm& arm, double az_W, const Candidate& start) {
  const int nq = arm.size();
  std::vector<double> x(nq + 2), lo(nq + 2), hi(nq + 2);
  for (int i = 0; i < nq; ++i) {
    x[i] = start.q_arm(i);
    lo[i] = arm.lower()(i);
    hi[i] = arm.upper()(i);
  }
  x[nq] = start.alpha;
  lo[nq] = start.alpha - kPi;
  hi[nq] = start.alpha + kPi;
  x[nq + 1] = start.theta;
  lo[nq + 1] = -0.5 * kPi;
  hi[nq + 1] = 0.5 * kPi;
  RefineData data{&arm, az_W, Eigen::Vector3d::Zero(), Eigen::Matrix3Xd(3, nq)};
  nlopt_opt opt = nlopt_create(NLOPT_LN_SBPLX, static_cast<unsigned>(nq + 2));
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_max_objective(opt, RefineObjective, &data);
  nlopt_set_xtol_rel(opt, 1e-12);
  nlopt_set_ftol_abs(opt, 1e-13);
  nlopt_set_maxeval(opt, 6000);
  std::vector<double> step(nq + 2, 0.05);
  nlopt_set_initial_step(opt, step.data());
  double f = kNoLanding;
  nlopt_optimize(opt, x.data(), &f);  // any stop keeps the best point found
  nlopt_destroy(opt);
  Candidate out = start;
  const double f_x = RefineObjective(static_cast<unsigned>(nq + 2), x.data(), nullptr, &data);
  if (f_x > start.value) {
    out.value = f_x;
    out.q_arm = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
    out.alpha = x[nq];
    out.theta = x[nq + 1];
  }
  return out;
}

EnvelopeBound Describe(EnvelopeArm& arm, const EnvelopeProblem& problem, double azimuth_rad, double sampled_m,
                       const Candidate& c) {
  EnvelopeBound b;
  b.azimuth_rad = azimuth_rad;
  b.bound_m = c.value;
  b.sampled_m = sampled_m;
  Eigen::Vector3d p;
  Eigen::Matrix3Xd J;
  arm.At(c.q_arm, &p, &J);
  const Eigen::Vector3d d(std::cos(c.theta) * std::cos(c.alpha), std::cos(c.theta) * std::sin(c.alpha), std::sin(c.theta));
  b.release_speed_mps = DirectionalSpeedLimit(J, arm.qd_max(), d);
  b.release_height_m = p.z();
  b.release_distance_m = (p.head<2>() - problem.X_WBase.translation().head<2>()).norm();
  b.release_elevation_rad = c.theta;
  b.q_arm = c.q_arm;
  return b;
}

}  // namespace

double DirectionalSpeedLimit(const Eigen::Matrix3Xd& J_v, const Eigen::VectorXd& qd_max_rad_s, const Eigen::Vector3d& d) {
  return ((d.transpose() * J_v).cwiseAbs().transpose().array() * qd_max_rad_s.array()).sum();
}

std::optional<double> BallisticRange(double speed_mps, double elevation_rad, double drop_m, double g_mps2) {
  const double vz = speed_mps * std::sin(elevation_rad), vh = speed_mps * std::cos(elevation_rad);
  const double disc = vz * vz + 2.0 * g_mps2 * drop_m;
  if (disc < 0.0) return std::nullopt;
  const double t = (vz + std::sqrt(disc)) / g_mps2;  // the descending crossing
  if (t < 0.0) return std::nullopt;
  return vh * t;
}

void ValidateThrowEnvelopeOptions(const ThrowEnvelopeOptions& o) {
  if (o.samples < 1 || o.samples > 1000000) throw InputError("throwing envelope: samples must be 1 to 1000000");
  if (o.refine_starts < 0 || o.refine_starts > o.samples) {
    throw InputError("throwing envelope: refinement starts must be 0 to the number of samples");
  }
  if (o.direction_azimuth_steps < 4 || o.direction_elevation_steps < 4) {
    throw InputError("throwing envelope: the direction grid needs at least 4 steps each way");
  }
}

EnvelopeProblem SceneEnvelopeProblem(const Scene& scene, const RobotModel& robot) {
  const ResolvedRoles roles = ResolveRobotRoles(robot, scene.robot.roles);
  const IkFrame held = scene.game == Game::kPegIntoRing ? HeldPegFrame(robot, roles, scene.robot.X_WBase)
                                                         : HeldRingFrame(robot, roles, scene.robot.X_WBase, scene.ring);
  EnvelopeProblem p;
  p.arm_q_indices = roles.arm_q_indices;
  p.link = held.link;
  p.p_LPoint = held.X_LF.translation();
  p.X_WBase = scene.robot.X_WBase;
  p.gravity_W = scene.gravity_W;
  p.target_height_m = ThrowGoal(scene).z();
  return p;
}

ThrowEnvelope ComputeThrowEnvelope(const RobotModel& robot, const EnvelopeProblem& problem,
                                   const std::vector<double>& azimuths_rad, const ThrowEnvelopeOptions& options) {
  ValidateThrowEnvelopeOptions(options);
  for (double a : azimuths_rad) {
    if (!std::isfinite(a)) throw InputError("throwing envelope: azimuths must be finite");
  }
  EnvelopeArm arm(robot, problem);
  std::vector<double> az_W;
  for (double a : azimuths_rad) az_W.push_back(a + arm.yaw());

  // Every sample's best direction per azimuth; the best few samples per azimuth kept.
  const std::size_t keep = static_cast<std::size_t>(std::max(1, options.refine_starts));
  std::vector<std::vector<Candidate>> top(az_W.size());
  std::mt19937_64 rng(options.seed);
  std::vector<Candidate> here;
  Eigen::Vector3d p;
  Eigen::Matrix3Xd J;
  for (int i = 0; i < options.samples; ++i) {
    const Eigen::VectorXd q = arm.Sample(rng);
    arm.At(q, &p, &J);
    SearchDirections(arm, p, J, az_W, options, &here);
    for (std::size_t k = 0; k < az_W.size(); ++k) {
      if (!std::isfinite(here[k].value)) continue;
      here[k].q_arm = q;
      std::vector<Candidate>& t = top[k];
      if (t.size() < keep || here[k].value > t.back().value) {
        t.push_back(here[k]);
        std::sort(t.begin(), t.end(), [](const Candidate& a, const Candidate& b) { return a.value > b.value; });
        if (t.size() > keep) t.pop_back();
      }
    }
  }

  ThrowEnvelope envelope;
  envelope.options = options;
  envelope.target_height_m = problem.target_height_m;
  for (std::size_t k = 0; k < az_W.size(); ++k) {
    if (top[k].empty()) {
      throw InputError("throwing envelope: no sampled throw reaches the target height " +
                       FixedText(problem.target_height_m, 3) + " m");
    }
    Candidate best = top[k].front();
    const double sampled = best.value;
    for (int s = 0; s < options.refine_starts && s < static_cast<int>(top[k].size()); ++s) {
      const Candidate refined = Refine(arm, az_W[k], top[k][s]);
      if (refined.value > best.value) best = refined;
    }
    envelope.bounds.push_back(Describe(arm, problem, azimuths_rad[k], sampled, best));
  }
  return envelope;
}

EnvelopeCheck CheckThrowEnvelope(const RobotModel& robot, const EnvelopeProblem& problem, const Eigen::Vector3d& p_goal_W,
                                 const ThrowEnvelopeOptions& options) {
  ValidateThrowEnvelopeOptions(options);
  EnvelopeArm arm(robot, problem);
  EnvelopeCheck check;
  const Eigen::Vector2d rel = p_goal_W.head<2>() - problem.X_WBase.translation().head<2>();
  check.distance_m = rel.norm();
  const double az_W = std::atan2(rel.y(), rel.x());
  check.azimuth_rad = std::remainder(az_W - arm.yaw(), 2.0 * kPi);
  // Within the margin of a sample: inside (no need for the whole bound).
  const double enough = check.distance_m / (1.0 + kEnvelopeMargin);
  std::mt19937_64 rng(options.seed);
  std::vector<Candidate> here;
  Eigen::Vector3d p;
  Eigen::Matrix3Xd J;
  for (int i = 0; i < options.samples; ++i) {
    arm.At(arm.Sample(rng), &p, &J);
    SearchDirections(arm, p, J, {az_W}, options, &here);
    if (here[0].value >= enough) return check;
  }
  const ThrowEnvelope envelope = ComputeThrowEnvelope(robot, problem, {check.azimuth_rad}, options);
  check.bound_m = envelope.bounds[0].bound_m;
  if (check.distance_m <= (1.0 + kEnvelopeMargin) * check.bound_m) return check;
  check.beyond = true;
  check.message = "target " + FixedText(check.distance_m, 3) + " m from the base is beyond the throwing envelope's bound " +
                  FixedText(check.bound_m, 3) + " m at azimuth " + FixedText(check.azimuth_rad * 180.0 / kPi, 1) +
                  " deg (joint speed limits alone, " + ShortestText(100.0 * kEnvelopeMargin) + " % margin)";
  return check;
}

}  // namespace ringtoss
