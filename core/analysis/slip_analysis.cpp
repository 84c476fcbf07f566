#include "core/analysis/slip_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/link_motion.h"
#include "core/grasp/grasp_geometry.h"
#include "core/physics/ring_shape.h"

namespace ringtoss {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxCombined = 10.0;  // Bullet's MAX_FRICTION clamp (btManifoldResult.cpp)
// Demands below this fraction of the object's weight (or of its moment over the lever) count as
// zero against a zero capacity: roundoff and IK residuals, not a load (measured on the default
// toss: |M_z| ~1e-6 of m·g·R while the hand moves straight, ~1e-2 in the throw).
constexpr double kNegligibleDemand = 1e-4;

std::string Text(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

double Ratio(double demand, double capacity, double negligible) {
  if (capacity > 0.0) return demand / capacity;
  return demand > negligible ? kInf : 0.0;
}

// The held object's mass properties in its held frame H: mass, centre of mass, inertia about it.
struct HeldBody {
  double mass_kg = 0.0;
  Eigen::Vector3d p_HCm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_H = Eigen::Matrix3d::Zero();
};

HeldBody HeldBodyOf(const Scene& scene) {
  HeldBody b;
  if (scene.game == Game::kPegIntoRing) {
    // H = Peg·Rz(β) (·Rx(π)): the peg's axis is H's z, its centre of mass H's origin.
    const double m = scene.peg.mass_kg, r = scene.peg.radius_m, L = scene.peg.length_m;
    b.mass_kg = m;
    const double across = m * (3.0 * r * r + L * L) / 12.0;
    b.I_H = Eigen::Vector3d(across, across, 0.5 * m * r * r).asDiagonal();
    return b;
  }
  // H = Ring·Rz(β) (·Rx(π)). The round and flat rings are symmetric about their axis and the dented
  // one is pinched at β = 0 (its centre of mass on x, which Rx(π) keeps), so the ring frame's
  // centre of mass and principal inertia hold in H.
  const RingMassProperties mass = ComputeRingMassProperties(scene.ring, RingShapeOptions{});
  b.mass_kg = mass.mass_kg;
  b.p_HCm = mass.p_RCm_m;
  b.I_H = mass.I_principal_kgm2.asDiagonal();
  return b;
}

}  // namespace

double CombinedFriction(const ContactCoefficients& a, const ContactCoefficients& b) {
  return std::clamp(a.friction * b.friction, -kMaxCombined, kMaxCombined);
}

double CombinedSpinningFriction(const ContactCoefficients& a, const ContactCoefficients& b) {
  return std::clamp(a.spinning_m * b.friction + b.spinning_m * a.friction, -kMaxCombined, kMaxCombined);
}

GraspContactModel ContactModelFromWorld(const PhysicsWorld& world, const TossPlan& plan) {
  const ContactCoefficients pad = world.pad_coefficients();
  const ContactCoefficients object = world.coefficients(world.roles().thrown);
  GraspContactModel c;
  c.grip_force_N = world.gripper_force_limit_N();
  c.friction = CombinedFriction(pad, object);
  c.spinning_friction_m = CombinedSpinningFriction(pad, object);
  c.pad_separation_m = plan.grasp.held_width_m;
  c.pad_width_m = world.gripper_pad_width_m();
  return c;
}

GraspDemands ComputeGraspDemands(const TossPlan& plan, const RobotModel& robot, const Scene& scene,
                                 const SlipAnalysisOptions& options) {
  const double period_s = options.sample_period_s > 0.0 ? options.sample_period_s : plan.simulation.time_step_s;
  if (!(period_s > 0.0) || period_s > 1.0 || !std::isfinite(options.sample_period_s) || options.sample_period_s < 0.0) {
    throw InputError("slip analysis: the sample period must be > 0 and <= 1 s, got " + Text(period_s));
  }
  double t_begin_s = std::numeric_limits<double>::quiet_NaN();
  for (const PlanSegment& s : plan.segments) {
    if (s.phase == PlanPhase::kClose) t_begin_s = s.end_time_s;
  }
  if (std::isnan(t_begin_s)) throw InputError("slip analysis: the plan has no 'close' segment");
  const double t_end_s = plan.release_time_s;
  if (!(t_end_s >= t_begin_s)) throw InputError("slip analysis: the plan releases before its close ends");
  const JointTrajectory trajectory = plan.Trajectory(robot);
  const HeldBody body = HeldBodyOf(scene);
  const int hand = plan.grasp.hand_link;
  const Eigen::Isometry3d& X_LH = plan.grasp.held_in_hand.X_LF;
  const Eigen::Isometry3d& X_WBase = scene.robot.X_WBase;

  // The pinch frame C in the hand (the pads' geometry does not depend on the arm's joints).
  const Eigen::VectorXd q_nominal = robot.nominal_positions();
  const PadGeometry pads = ComputePadGeometry(robot, q_nominal, X_WBase);
  const Eigen::Isometry3d X_LW = ComputeLinkPose(robot, q_nominal, hand, X_WBase).inverse();
  Eigen::Matrix3d R_LC;
  R_LC.col(2) = X_LW.linear() * pads.squeeze_W;
  R_LC.col(0) = -(X_LW.linear() * pads.pointing_W);
  R_LC.col(1) = R_LC.col(2).cross(R_LC.col(0));
  const Eigen::Vector3d p_LC = X_LW * pads.p_WMid;
  const Eigen::Vector3d p_LCm = X_LH * body.p_HCm;
  const Eigen::Matrix3d I_L = X_LH.linear() * body.I_H * X_LH.linear().transpose();
  const Eigen::Vector3d lever_L = p_LCm - p_LC;

  GraspDemands out;
  out.mass_kg = body.mass_kg;
  out.gravity_mps2 = scene.gravity_W.norm();
  out.lever_m = lever_L.norm();
  out.sample_period_s = period_s;
  // The joints the plan does not move keep their values at the throw's start.
  Eigen::VectorXd q = plan.throw_plan.q_start;
  if (q.size() != robot.num_positions()) throw InputError("slip analysis: the plan does not fit the robot");
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(q.size());
  const std::vector<int>& indices = trajectory.q_indices();
  const long long steps = static_cast<long long>(std::floor((t_end_s - t_begin_s) / period_s + 1e-9));
  std::vector<double> times;
  for (long long k = 0; k <= steps; ++k) times.push_back(t_begin_s + static_cast<double>(k) * period_s);
  if (times.back() < t_end_s - 1e-9 * period_s) times.push_back(t_end_s);
  for (const double t_s : times) {
    const JointSample s = trajectory.Sample(t_s);
    for (size_t j = 0; j < indices.size(); ++j) {
      q(indices[j]) = s.q(static_cast<Eigen::Index>(j));
      qd(indices[j]) = s.qd(static_cast<Eigen::Index>(j));
      qdd(indices[j]) = s.qdd(static_cast<Eigen::Index>(j));
    }
    const LinkMotion motion = ComputeLinkMotion(robot, q, qd, qdd, hand, X_WBase);
    const Eigen::Matrix3d& R_WL = motion.X_WL.linear();
    const Eigen::Matrix3d R_CW = (R_WL * R_LC).transpose();
    const Eigen::Matrix3d I_W = R_WL * I_L * R_WL.transpose();
    const Eigen::Vector3d lever_W = R_WL * lever_L;
    const Eigen::Vector3d& w = motion.w_W;
    const Eigen::Vector3d inertial_force_W = body.mass_kg * motion.PointAcceleration_W(p_LCm);
    const Eigen::Vector3d gravity_force_W = -body.mass_kg * scene.gravity_W;
    GraspDemand d;
    d.t_s = t_s;
    // The release instant is where the throw's motion ends (the release segment starts there).
    d.phase = t_s == t_end_s ? std::string(PlanPhaseName(PlanPhase::kRelease)) : trajectory.PhaseAt(t_s);
    d.inertial_force_C_N = R_CW * inertial_force_W;
    d.gravity_force_C_N = R_CW * gravity_force_W;
    d.inertial_moment_C_Nm = R_CW * (I_W * motion.alpha_W + w.cross(I_W * w) + lever_W.cross(inertial_force_W));
    d.gravity_moment_C_Nm = R_CW * lever_W.cross(gravity_force_W);
    out.samples.push_back(std::move(d));
  }
  return out;
}

const char* SlipComponentName(SlipComponent component) {
  switch (component) {
    case SlipComponent::kSliding: return "sliding";
    case SlipComponent::kTorsion: return "torsion";
    case SlipComponent::kTilt: return "tilt";
    case SlipComponent::kSqueeze: return "squeeze";
  }
  return "?";
}

namespace {

void CheckContact(const GraspContactModel& contact, double inertial_scale) {
  for (const double v : {contact.grip_force_N, contact.friction, contact.spinning_friction_m, contact.pad_separation_m,
                         contact.pad_width_m, inertial_scale}) {
    if (!std::isfinite(v) || v < 0.0) throw InputError("slip analysis: contact values must be finite and >= 0, got " + Text(v));
  }
}

SlipCapacity CapacityOf(const GraspContactModel& c) {
  const double F = c.grip_force_N, mu = c.friction;
  return {2.0 * mu * F, 2.0 * c.spinning_friction_m * F, mu * c.pad_separation_m * F, 2.0 * F};
}

// Fills x's wrench, ratios, margin and critical component for one demand (not its time or phase).
void Assess(const GraspDemand& demand, const GraspDemands& demands, const GraspContactModel& contact,
            const SlipCapacity& capacity, double inertial_scale, SlipSample& x) {
  const double F = contact.grip_force_N, mu = contact.friction;
  const double d = contact.pad_separation_m;
  const double weight_N = demands.mass_kg * demands.gravity_mps2;
  const double tiny_force_N = kNegligibleDemand * weight_N;
  const double tiny_moment_Nm = kNegligibleDemand * weight_N * std::max(demands.lever_m, d);
  x.force_C_N = demand.force_C_N(inertial_scale);
  x.moment_C_Nm = demand.moment_C_Nm(inertial_scale);
  const Eigen::Vector3d F_xy(x.force_C_N.x(), x.force_C_N.y(), 0.0);
  const Eigen::Vector3d M_xy(x.moment_C_Nm.x(), x.moment_C_Nm.y(), 0.0);
  const double F_z = x.force_C_N.z(), M_z = x.moment_C_Nm.z();
  x.sliding = Ratio(F_xy.norm(), capacity.sliding_N, tiny_force_N);
  x.torsion = Ratio(std::abs(M_z), capacity.torsion_Nm, tiny_moment_Nm);
  x.tilt = Ratio(M_xy.norm(), capacity.tilt_Nm, tiny_moment_Nm);
  x.squeeze = Ratio(std::abs(F_z), capacity.squeeze_N, tiny_force_N);
  // The split between the pads (the first at z = −d/2, the second at +d/2): f_1 + f_2 = F_xy and
  // (d/2) z × (f_2 − f_1) = M_xy, so f_2 − f_1 = (2/d) M_xy × z; torsion τ_i = M_z N_i / (2F), so
  // |τ_i| / (s N_i) = |M_z| / (2 s F) at both pads: the torsion ratio.
  const Eigen::Vector3d half_difference =
      d > 0.0 ? Eigen::Vector3d(M_xy.cross(Eigen::Vector3d::UnitZ()) / d) : Eigen::Vector3d::Zero();
  const double torsion_share = x.torsion;
  const double tilt_unresisted = d > 0.0 ? 0.0 : x.tilt;  // no couple without a thickness
  x.combined = 0.0;
  // The first pad (sign −1) pushes along +z: N_1 = F + F_z/2, f_1 = F_xy/2 − M_xy × z / d.
  for (const double sign : {-1.0, 1.0}) {
    const double N = F - sign * 0.5 * F_z;
    const Eigen::Vector3d f = 0.5 * F_xy + sign * half_difference;
    const double u = N > 0.0 ? Ratio(f.norm(), mu * N, tiny_force_N) + torsion_share + tilt_unresisted : kInf;
    x.combined = std::max(x.combined, u);
  }
  x.margin = 1.0 - x.combined;
  const double ratios[] = {x.sliding, x.torsion, x.tilt, x.squeeze};
  x.critical = static_cast<SlipComponent>(std::max_element(std::begin(ratios), std::end(ratios)) - std::begin(ratios));
}

double MinMargin(const GraspDemands& demands, const GraspContactModel& contact, double inertial_scale) {
  const SlipCapacity capacity = CapacityOf(contact);
  SlipSample x;
  double worst = kInf;
  for (const GraspDemand& demand : demands.samples) {
    Assess(demand, demands, contact, capacity, inertial_scale, x);
    worst = std::min(worst, x.margin);
  }
  return worst;
}

}  // namespace

SlipAnalysis EvaluateSlip(const GraspDemands& demands, const GraspContactModel& contact, double inertial_scale) {
  CheckContact(contact, inertial_scale);
  if (demands.samples.empty()) throw InputError("slip analysis: no samples");
  SlipAnalysis a;
  a.contact = contact;
  a.inertial_scale = inertial_scale;
  a.sample_period_s = demands.sample_period_s;
  a.capacity = CapacityOf(contact);
  a.samples.reserve(demands.samples.size());
  for (const GraspDemand& demand : demands.samples) {
    SlipSample x;
    x.t_s = demand.t_s;
    x.phase = demand.phase;
    Assess(demand, demands, contact, a.capacity, inertial_scale, x);
    const int index = static_cast<int>(a.samples.size());
    if (a.min_margin_sample < 0 || x.margin < a.min_margin) {
      a.min_margin = x.margin;
      a.min_margin_sample = index;
    }
    if (!a.onset_time_s && x.margin < 0.0) {
      a.onset_time_s = x.t_s;
      a.onset_sample = index;
    }
    a.samples.push_back(std::move(x));
  }
  return a;
}

const char* SlipKnobName(SlipKnob knob) {
  switch (knob) {
    case SlipKnob::kGripForce: return "grip_force_N";
    case SlipKnob::kFriction: return "friction";
    case SlipKnob::kSpinningFriction: return "spinning_friction_m";
    case SlipKnob::kAcceleration: return "acceleration_scale";
  }
  return "?";
}

std::optional<double> SlipThreshold(const GraspDemands& demands, const GraspContactModel& contact, SlipKnob knob) {
  auto margin_at = [&](double value) {
    GraspContactModel c = contact;
    double scale = 1.0;
    switch (knob) {
      case SlipKnob::kGripForce: c.grip_force_N = value; break;
      case SlipKnob::kFriction: c.friction = value; break;
      case SlipKnob::kSpinningFriction: c.spinning_friction_m = value; break;
      case SlipKnob::kAcceleration: scale = value; break;
    }
    return MinMargin(demands, c, scale);
  };
  CheckContact(contact, 1.0);
  if (demands.samples.empty()) throw InputError("slip analysis: no samples");
  constexpr int kBisections = 60;
  if (knob == SlipKnob::kAcceleration) {
    // The largest inertial scale in [0, 1e6] that keeps a positive margin.
    constexpr double kMaxScale = 1e6;
    if (!(margin_at(0.0) > 0.0)) return std::nullopt;
    if (margin_at(kMaxScale) > 0.0) return kMaxScale;
    const bool above_one = margin_at(1.0) > 0.0;
    double lo = above_one ? 1.0 : 0.0, hi = above_one ? kMaxScale : 1.0;
    for (int i = 0; i < kBisections; ++i) {
      const double mid = above_one ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
      (margin_at(mid) > 0.0 ? lo : hi) = mid;
    }
    return lo;
  }
  // The smallest value with a positive margin, bisected in log space.
  const double hi_limit = knob == SlipKnob::kSpinningFriction ? 1e3 : 1e6;
  if (!(margin_at(hi_limit) > 0.0)) return std::nullopt;
  double lo = 1e-12, hi = hi_limit;
  if (margin_at(lo) > 0.0) return lo;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = std::sqrt(lo * hi);
    (margin_at(mid) > 0.0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace ringtoss
