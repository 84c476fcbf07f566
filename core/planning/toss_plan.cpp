#include "core/planning/toss_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/flight/flight.h"
#include "core/grasp/pad_shape.h"
#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/physics/finger_loop.h"
#include "core/physics/physics_world.h"
#include "core/physics/ring_shape.h"
#include "core/planning/plan_clearance.h"
#include "core/planning/throw_envelope.h"
#include "core/planning/thrown_flight.h"
#include "core/planning/transit_planner.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// A quintic from rest to rest over T peaks at 15/8 Δ/T (velocity) and 10/√3 Δ/T² (acceleration).
constexpr double kQuinticPeakVelocity = 15.0 / 8.0;
constexpr double kQuinticPeakAcceleration = 5.773502691896258;
constexpr double kMinMoveDuration_s = 0.2;
// The throw starts accelerating: the settle's last piece ramps the acceleration up over this.
constexpr double kAccelerationRamp_s = 0.05;
// The drop-away may use this much of each joint's acceleration limit.
constexpr double kDropAwayAccelerationFraction = 0.9;
constexpr double kDropAwayRamp_s = 0.02;  // from zero to full acceleration
constexpr double kStopTimeConstant_s = 0.1;
constexpr double kSpeedBound_s = 0.05;
// The clearance check covers the first part of the flight, while the hand is near the ring.
constexpr double kClearanceWindow_s = 0.3;
// The pads are on the tube (by design) until they have opened this far from it.
constexpr double kPadsLeftTube_m = 2e-3;
// The flight must keep this far from the hand and fingers: the real release is not exactly the
// planned one (the grasp's slip; the pads let go a step late, the ring then 10 µm lower and
// falling at g h).
constexpr double kRingClearanceFloor_m = 1e-3;
constexpr double kMaxStop_s = 5.0;
constexpr double kFollowThroughMargin_m = 5e-4;

class KnotBuilder {
 public:
  KnotBuilder(const RobotModel& robot, std::vector<int> arm) : robot_(&robot), arm_(std::move(arm)) {}

  Eigen::VectorXd Arm(const Eigen::VectorXd& full) const {
    Eigen::VectorXd out(arm_.size());
    for (size_t i = 0; i < arm_.size(); ++i) out(i) = full(arm_[i]);
    return out;
  }
  double now_s() const { return knots_.empty() ? 0.0 : knots_.back().t_s; }
  const TrajectoryKnot& last() const { return knots_.back(); }

  TrajectoryKnot& Add(double t_s, const Eigen::VectorXd& q_arm, const Eigen::VectorXd& qd_arm,
                      const Eigen::VectorXd& qdd_arm, const std::string& phase = "") {
    TrajectoryKnot k;
    k.t_s = t_s;
    k.q = q_arm;
    k.qd = qd_arm;
    k.qdd = qdd_arm;
    k.phase = phase;
    knots_.push_back(k);
    return knots_.back();
  }
  TrajectoryKnot& Rest(double t_s, const Eigen::VectorXd& q_arm, const std::string& phase = "") {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q_arm.size());
    return Add(t_s, q_arm, zero, zero, phase);
  }

  // Duration of a rest-to-rest quintic over Δq within the given fractions of the limits.
  double MoveDuration(const Eigen::VectorXd& from_arm, const Eigen::VectorXd& to_arm, double fv, double fa) const {
    double T = kMinMoveDuration_s;
    for (size_t i = 0; i < arm_.size(); ++i) {
      const JointLimits& lim = robot_->joints()[robot_->movable_joints()[arm_[i]]].limits;
      const double dq = std::abs(to_arm(i) - from_arm(i));
      if (std::isfinite(lim.velocity)) T = std::max(T, kQuinticPeakVelocity * dq / (fv * lim.velocity));
      if (std::isfinite(lim.acceleration)) T = std::max(T, std::sqrt(kQuinticPeakAcceleration * dq / (fa * lim.acceleration)));
    }
    return T;
  }

  // Rest to rest through waypoints (arm positions), evenly timed over T, velocities at the
  // interior waypoints from central differences, accelerations 0 there.
  void Through(const std::vector<Eigen::VectorXd>& waypoints_arm, double T) {
    const double t0 = now_s();
    const int n = static_cast<int>(waypoints_arm.size());
    const double dt = T / n;
    for (int i = 0; i < n; ++i) {
      const double t = t0 + (i + 1) * dt;
      if (i + 1 == n) {
        Rest(t, waypoints_arm[i], "");
      } else {
        const Eigen::VectorXd& prev = i == 0 ? last().q : waypoints_arm[i - 1];
        const Eigen::VectorXd qd = (waypoints_arm[i + 1] - prev) / (2.0 * dt);
        Add(t, waypoints_arm[i], qd, Eigen::VectorXd::Zero(qd.size()));
      }
    }
  }

  std::vector<TrajectoryKnot>& knots() { return knots_; }

 private:
  const RobotModel* robot_;  // a pointer, so that builders can be assigned
  std::vector<int> arm_;
  std::vector<TrajectoryKnot> knots_;
};

// IK waypoints of the held-ring frame along a straight line (orientation fixed), seeded one from
// the next; the last is q_to itself.
std::vector<Eigen::VectorXd> StraightLine(const RobotModel& robot, const Scene& scene, const GraspPlan& grasp,
                                          const Eigen::Isometry3d& X_WFrom, const Eigen::Isometry3d& X_WTo,
                                          const Eigen::VectorXd& q_from, const Eigen::VectorXd& q_to, int pieces,
                                          const KnotBuilder& b) {
  PoseIkSolver solver(robot, grasp.held_in_hand, scene.robot.X_WBase);
  PoseIkOptions ik;
  ik.timeout_ms = 1000.0;
  ik.max_attempts = 40;
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd seed = q_from;
  for (int i = 1; i < pieces; ++i) {
    Eigen::Isometry3d X = X_WTo;
    X.translation() = X_WFrom.translation() + (X_WTo.translation() - X_WFrom.translation()) * (double(i) / pieces);
    const PoseIkResult r = solver.Solve(X, seed, ik);
    if (!r.solved) {
      throw PlanError(PlanFailure::kOutOfReach, "the straight move of the hand is out of reach at " + std::to_string(i) + "/" +
                      std::to_string(pieces) + " of the way (" + ShortestText(r.position_error_m) + " m off)");
    }
    seed = r.q;
    out.push_back(b.Arm(r.q));
  }
  out.push_back(b.Arm(q_to));
  return out;
}

// "during the lift" for a plan time.
std::string SegmentAtText(const TossPlan& plan, double t_s) {
  for (const PlanSegment& s : plan.segments) {
    if (t_s >= s.start_time_s - 1e-12 && t_s <= s.end_time_s + 1e-12) return std::string("during the ") + PlanPhaseName(s.phase);
  }
  return "after the plan";
}

double PathLength(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}


// The follow-through: a drop-away, then every joint stops. A level-released ring falls out of the fingers onto the lower pad unless the hand
// gets out from under it (it must slide 7 cm along the pads to clear them, while falling 3 cm
// reaches the open lower pad in 78 ms). So for drop_away_s the hand's point at the ring's centre
// accelerates with gravity (falling with the ring, the opening pads part from it) and backs off
// along the throw, its orientation held: joint accelerations by damped least squares on the
// Jacobian, scaled into the limits, integrated every time step and recorded as knots every 5 ms.
void FollowThrough(const RobotModel& robot, const Scene& scene, const GraspPlan& grasp, const ThrowPlan& throw_plan,
                   const std::vector<int>& arm, const TossPlanOptions& options, double fall_fraction,
                   double backoff_mps2, KnotBuilder& b) {
  const int n = static_cast<int>(arm.size());
  const double h = scene.simulation.time_step_s;
  const int link = grasp.held_in_hand.link;
  const Eigen::Vector3d p_LH = grasp.held_in_hand.X_LF.translation();
  Eigen::VectorXd q = throw_plan.q_release;
  Eigen::VectorXd qd = throw_plan.qd_release;
  Eigen::Vector3d back_W = -throw_plan.v_release_W;
  back_W -= back_W.dot(scene.gravity_W.normalized()) * scene.gravity_W.normalized();
  back_W = back_W.norm() > 1e-9 ? back_W.normalized() : Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> a_des;
  a_des << fall_fraction * scene.gravity_W + backoff_mps2 * back_W, Eigen::Vector3d::Zero();
  auto arm_jacobian = [&](const Eigen::VectorXd& q_full) {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = ComputeGeometricJacobian(robot, q_full, link, p_LH, scene.robot.X_WBase);
    Eigen::Matrix<double, 6, Eigen::Dynamic> Ja(6, n);
    for (int i = 0; i < n; ++i) Ja.col(i) = J.col(arm[i]);
    return Ja;
  };
  const int drop_steps = static_cast<int>(std::round(options.drop_away_s / h));
  const int max_steps = drop_steps + static_cast<int>(std::round(kMaxStop_s / h));
  const int record_every = std::max(1, static_cast<int>(std::round(0.005 / h)));
  const double t0 = b.now_s();
  Eigen::VectorXd qdd_arm(n);
  Eigen::VectorXd qdd_prev = b.last().qdd;
  for (int k = 1; k <= max_steps; ++k) {
    Eigen::VectorXd qd_arm(n);
    for (int i = 0; i < n; ++i) qd_arm(i) = qd(arm[i]);
    const bool dropping = k <= drop_steps;
    if (dropping) {
      // Position only (the hand may turn): the three rows, min-norm.
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J = arm_jacobian(q);
      const double eps = 1e-6;
      const Eigen::Matrix<double, 6, 1> Jdot_qd = (arm_jacobian(q + eps * qd) - J) / eps * qd_arm;
      const Eigen::Matrix<double, 3, Eigen::Dynamic> Jv = J.topRows<3>();
      const Eigen::Matrix3d JJt = Jv * Jv.transpose() + 1e-4 * Eigen::Matrix3d::Identity();
      qdd_arm = Jv.transpose() * JJt.ldlt().solve(Eigen::Vector3d(a_des.head<3>() - Jdot_qd.head<3>()));
    } else {
      // Stop: each joint slows at most at half its limit, smoothly as its speed runs out.
      for (int i = 0; i < n; ++i) {
        const JointLimits& lim = robot.joints()[robot.movable_joints()[arm[i]]].limits;
        qdd_arm(i) = std::clamp(-qd_arm(i) / kStopTimeConstant_s, -0.5 * lim.acceleration, 0.5 * lim.acceleration);
      }
    }
    for (int i = 0; i < n; ++i) {
      const JointLimits& lim = robot.joints()[robot.movable_joints()[arm[i]]].limits;
      const double a_max = kDropAwayAccelerationFraction * lim.acceleration;
      // Speed bounds: below the velocity limit, and never faster than the joint can still stop
      // before its position limit at a third of its acceleration limit. Approached smoothly
      // (acceleration towards the bound over kSpeedBound_s), never enforced by a jump.
      const double a_stop = lim.acceleration / 3.0;
      const double room_up = std::max(0.0, lim.upper - 0.05 - q(arm[i]));
      const double room_down = std::max(0.0, q(arm[i]) - (lim.lower + 0.05));
      const double v_up = std::min(0.9 * lim.velocity, std::sqrt(2.0 * a_stop * room_up));
      const double v_down = std::min(0.9 * lim.velocity, std::sqrt(2.0 * a_stop * room_down));
      const double qdd_hi = std::max((v_up - qd(arm[i])) / kSpeedBound_s, -a_max);
      const double qdd_lo = std::min((-v_down - qd(arm[i])) / kSpeedBound_s, a_max);
      double qdd = std::clamp(qdd_arm(i), -a_max, a_max);
      qdd = std::clamp(qdd, std::min(qdd_lo, qdd_hi), std::max(qdd_lo, qdd_hi));
      // Ramp the acceleration (the knots' quintics then follow it without overshoot).
      const double max_change = a_max * h / kDropAwayRamp_s;
      qdd_arm(i) = std::clamp(qdd, qdd_prev(i) - max_change, qdd_prev(i) + max_change);
      // Exact for an acceleration held over the step (the knots' positions must be the integral
      // of their velocities, or the quintics between them bend to make up the difference).
      q(arm[i]) += qd(arm[i]) * h + 0.5 * qdd_arm(i) * h * h;
      qd(arm[i]) += qdd_arm(i) * h;
    }
    qdd_prev = qdd_arm;
    const bool stopped = !dropping && b.Arm(qd).cwiseAbs().maxCoeff() < 1e-5 && qdd_arm.cwiseAbs().maxCoeff() < 1e-3;
    if (k % record_every == 0 || stopped) {
      if (stopped) {
        b.Rest(t0 + k * h, b.Arm(q));
        return;
      }
      b.Add(t0 + k * h, b.Arm(q), b.Arm(qd), qdd_arm);
    }
  }
  throw PlanError(PlanFailure::kNoRoomToStop, "the arm does not come to rest within " + ShortestText(kMaxStop_s) + " s after the drop-away");
}


// Signed distance from p to the torus (ring frame: centre at the origin, axis z), m.
double TorusDistance(const Eigen::Vector3d& p_R, double R, double r) {
  const double rho = std::hypot(p_R.x(), p_R.y());
  return std::hypot(rho - R, p_R.z()) - r;
}

// Signed distance from p to a solid cylinder (its frame: centre at the origin, axis z), m.
double CylinderDistance(const Eigen::Vector3d& p_C, double radius_m, double length_m) {
  const double dr = std::hypot(p_C.x(), p_C.y()) - radius_m;
  const double dz = std::abs(p_C.z()) - 0.5 * length_m;
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

// Distance from p (in the held frame) to the thrown body: the peg's cylinder, or the ring's solid:
// the torus cut to |z| <= h(φ) by its profile (flats, the notch). For the cut, max(torus, slab) is
// a lower bound on the distance (exact off the cut's edges): conservative.
double HeldBodyDistance(const Scene& scene, const Eigen::Vector3d& p_H) {
  if (scene.game == Game::kPegIntoRing) return CylinderDistance(p_H, scene.peg.radius_m, scene.peg.length_m);
  const double torus_m = TorusDistance(p_H, scene.ring.major_radius_m, scene.ring.minor_radius_m);
  if (scene.ring.profile == RingProfile::kRound) return torus_m;
  const double h_m = RingProfileHalfHeight(scene.ring, RingShapeOptions{}, std::atan2(p_H.y(), p_H.x()));
  return std::max(torus_m, std::abs(p_H.z()) - h_m);
}

// The arm's knots from t_s on, without gripper commands or phases: the follow-through alone.
std::vector<TrajectoryKnot> KnotsFrom(const std::vector<TrajectoryKnot>& knots, double t_s) {
  std::vector<TrajectoryKnot> tail;
  for (const TrajectoryKnot& k : knots) {
    if (k.t_s >= t_s - 1e-12) {
      tail.push_back(k);
      tail.back().gripper_width_m = std::numeric_limits<double>::quiet_NaN();
      tail.back().phase.clear();
    }
  }
  return tail;
}

}  // namespace

std::vector<double> PlannedFingerOpening(const RobotModel& robot, const Scene& scene, const GraspPlan& grasp, int steps) {
  const ResolvedRoles roles = ResolveRobotRoles(robot, scene.robot.roles);
  const PhysicsSettings world;  // the world's finger loop gains (the planner builds worlds with these)
  FingerLoop loop;
  loop.stiffness_N_per_m = world.finger_stiffness_N_per_m;
  loop.damping_Ns_per_m = world.finger_damping_Ns_per_m;
  loop.mass_kg = 0.5 * (FingerMass_kg(robot, roles.fingers[0].joint) + FingerMass_kg(robot, roles.fingers[1].joint));
  loop.time_step_s = scene.simulation.time_step_s;
  // Finger q with the pads on the tube, and commanded open: the gap is 2 q + (closed gap).
  const double q_on_tube = 0.5 * (grasp.held_width_m - grasp.closed_width_m);
  const double q_open = 0.5 * (grasp.open_width_m - grasp.closed_width_m);
  return FingerOpening(loop, q_on_tube, q_open, scene.simulation.gripper_open_speed_mps, scene.robot.gripper_force_limit_N,
                       steps);
}

// The smallest distance between the flying body (the release state's discrete flight, spinning
// as released) and the hand and fingers (their shapes, sampled on their surfaces: pad_shape.h),
// from the release on for kClearanceWindow_s, the fingers opening as the world's finger loop
// opens them (finger_loop.h: from the tube, lagging their reference by about c/k). The pads,
// which touch the tube by design, are left out only until they have opened kPadsLeftTube_m.
// The follow-through's knots are `knots` (absolute times; the release at t_release, the open
// command at t_command).
FlightClearance FollowThroughClearance(const RobotModel& robot, const Scene& scene, const GraspPlan& grasp,
                                       const ThrowPlan& throw_plan, const std::vector<std::string>& joint_names,
                                       const std::vector<int>& arm, const std::vector<TrajectoryKnot>& knots,
                                       double t_release_s, double t_command_s) {
  const std::vector<TrajectoryKnot> tail = KnotsFrom(knots, t_release_s);
  FlightClearance nearest;
  if (tail.size() < 2) return nearest;
  const JointTrajectory traj(robot, joint_names, tail);
  // The hand link, the finger links and the pad links with every collision shape.
  const ResolvedRoles roles = ResolveRobotRoles(robot, scene.robot.roles);
  std::vector<int> links = {grasp.hand_link};
  for (const FingerRole& f : roles.fingers) {
    for (const int link : {robot.joints()[f.joint].child_link, f.pad_link}) {
      if (std::find(links.begin(), links.end(), link) == links.end()) links.push_back(link);
    }
  }
  const std::vector<int>& finger_q = grasp.finger_q_indices;
  struct Point {
    int link;
    Eigen::Vector3d p_L;
    bool pad;
  };
  std::vector<Point> points;
  for (int link : links) {
    const bool pad = link == roles.fingers[0].pad_link || link == roles.fingers[1].pad_link;
    for (const CollisionShape& shape : robot.links()[link].collisions) {
      for (const Eigen::Vector3d& p_S : ShapeSamplePoints(shape)) points.push_back({link, shape.X_LS * p_S, pad});
    }
  }
  const double h = scene.simulation.time_step_s;
  const int steps = static_cast<int>(std::round(kClearanceWindow_s / h));
  const int command_steps = std::max(0, static_cast<int>(std::round((t_release_s - t_command_s) / h)));
  const std::vector<double> q_finger = PlannedFingerOpening(robot, scene, grasp, steps + command_steps);
  const double q_on_tube = q_finger.front();
  Eigen::VectorXd q = throw_plan.q_release;
  const Eigen::Vector3d p0 = throw_plan.X_WHeld_release.translation();
  // With air the flight through it (thrown_flight.h), its poses after each step.
  const ThrownFlight flight = MakeThrownFlight(scene);
  std::vector<FreeBodyState> air_states;
  if (flight.air.enabled) air_states = ThrownAirStates(flight, PlannedRelease(throw_plan), steps + 1);
  for (int step = 0; step <= steps; ++step) {
    const double t = step * h;
    const JointSample s = traj.Sample(std::min(t_release_s + t, traj.end_time_s()));
    for (size_t i = 0; i < arm.size(); ++i) q(arm[i]) = s.q(i);
    const double q_now = q_finger[static_cast<size_t>(step + command_steps)];
    for (int k : finger_q) q(k) = q_now;
    const bool pads_on_tube = q_now - q_on_tube < kPadsLeftTube_m;
    const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(robot, q, scene.robot.X_WBase);
    Eigen::Isometry3d X_WRing = throw_plan.X_WHeld_release;
    X_WRing.translation() = DiscreteFlightPosition(p0, throw_plan.v_release_W, scene.gravity_W, h, step);
    const double w = throw_plan.w_release_W.norm();
    if (w > 0) X_WRing.linear() = Eigen::AngleAxisd(w * t, throw_plan.w_release_W / w).toRotationMatrix() * X_WRing.linear();
    if (!air_states.empty()) {
      const FreeBodyState& state = air_states[std::min<std::size_t>(step, air_states.size() - 1)];
      X_WRing = state.X_WB * Eigen::Translation3d(-flight.p_HCm_m);
    }
    const Eigen::Isometry3d X_RingW = X_WRing.inverse();
    for (const Point& p : points) {
      if (p.pad && pads_on_tube) continue;
      const double d_m = HeldBodyDistance(scene, X_RingW * (X_WL[p.link] * p.p_L));
      if (d_m < nearest.distance_m) nearest = {d_m, t, p.link};
    }
  }
  return nearest;
}

namespace {

void CheckMinClearance(double min_clearance_m) {
  if (!(min_clearance_m >= 0.0 && min_clearance_m <= 1.0)) {
    throw InputError("minimum clearance must be >= 0 and <= 1 m, got " + ShortestText(min_clearance_m));
  }
}

// Refuses a start pose that already breaks the clearance (a model whose links start in the box).
void CheckStartPose(const CollisionModel& model, const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q,
                    double min_clearance_m) {
  const ClearanceEvent e = ConfigurationClearance(model, robot, q, scene.robot.X_WBase);
  if (e.found() && e.distance_m < min_clearance_m) {
    throw PlanError(PlanFailure::kClearance, "the robot's start pose " +
                    (e.distance_m < 0.0 ? "already has " + e.name_a + " " + FixedText(-e.distance_m) + " m inside " + e.name_b
                                        : "brings " + e.name_a + " within " + FixedText(e.distance_m) + " m of " + e.name_b) +
                    " (minimum clearance " + ShortestText(min_clearance_m) + " m)");
  }
}

}  // namespace

std::vector<int> ArmQIndices(const RobotModel& robot, const Scene& scene) {
  return ResolveRobotRoles(robot, scene.robot.roles).arm_q_indices;
}

ThrowContext MakeThrowContext(const Scene& scene, const RobotModel& robot, const GraspPlan& grasp,
                              GraspStyle grasp_style) {
  ThrowContext c;
  c.robot = &robot;
  c.scene = &scene;
  c.held_in_hand = grasp.held_in_hand;
  c.q_seed = grasp.q_lift;
  c.arm_q_indices = ArmQIndices(robot, scene);
  c.p_goal_W = ThrowGoal(scene);
  c.time_step_s = scene.simulation.time_step_s;
  c.grasp_style = grasp_style;
  return c;
}

ThrowPlan PlanThrow(const ThrowContext& context, const TossPlanOptions& options) {
  switch (options.strategy) {
    case ThrowStrategy::kCircular: return PlanCircularThrow(context, options.circular);
    case ThrowStrategy::kSampled: return PlanSampledThrow(context, options.sampled);
  }
  throw InputError("unknown throw strategy");
}

TossPlan AssembleTossPlan(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                          const GraspPlan& grasp, const ThrowPlan& throw_plan, const TossPlanOptions& options,
                          AssemblyCache* cache) {
  const double fv = options.move_velocity_fraction, fa = options.move_acceleration_fraction;
  if (!(fv > 0.0 && fv <= 1.0) || !(fa > 0.0 && fa <= 1.0)) {
    throw InputError("move limit fractions must be in (0, 1]");
  }
  CheckSimulationSettings(scene.simulation);
  CheckMinClearance(options.min_clearance_m);
  TossPlan plan;
  plan.options = options;
  plan.simulation = scene.simulation;
  plan.grasp = grasp;
  plan.throw_plan = throw_plan;
  plan.arm_q_indices = ArmQIndices(robot, scene);
  for (int k : plan.arm_q_indices) plan.joint_names.push_back(robot.joints()[robot.movable_joints()[k]].name);
  if (plan.joint_names != throw_plan.joint_names) {
    throw InputError("the throw plan commands other joints than the arm's");
  }
  plan.p_goal_W = ThrowGoal(scene);
  KnotBuilder b(robot, plan.arm_q_indices);
  auto segment = [&](PlanPhase phase) { plan.segments.push_back({phase, b.now_s(), b.now_s()}); };
  auto close_segment = [&] { plan.segments.back().end_time_s = b.now_s(); };
  // The hand straight from one held-frame pose to another, at the approach speed (or slower, to
  // stay within the move limits).
  auto straight_move = [&](const Eigen::Isometry3d& X_WFrom, const Eigen::Isometry3d& X_WTo,
                           const Eigen::VectorXd& q_from, const Eigen::VectorXd& q_to) {
    const double T = std::max(PathLength(X_WFrom, X_WTo) / options.approach_speed_mps,
                              b.MoveDuration(b.Arm(q_from), b.Arm(q_to), fv, fa));
    const AssemblyCache::Straight* known = nullptr;
    if (cache) {
      for (const AssemblyCache::Straight& m : cache->straights) {
        if (m.q_from == q_from && m.q_to == q_to) known = &m;
      }
    }
    if (!known) {
      AssemblyCache::Straight m{q_from, q_to, StraightLine(robot, scene, grasp, X_WFrom, X_WTo, q_from, q_to, 4, b)};
      if (!cache) {
        b.Through(m.waypoints_arm, T);
        return;
      }
      cache->straights.push_back(std::move(m));
      known = &cache->straights.back();
    }
    b.Through(known->waypoints_arm, T);
  };

  // A move between two rests: straight in joint space when that keeps the clearance, else around
  // the obstacles through OMPL's waypoints (transit_planner.h), rest to rest between each.
  const CollisionModel collision_model(scene, robot);
  CheckStartPose(collision_model, scene, robot, q_start, options.min_clearance_m);
  auto transit = [&](const Eigen::VectorXd& q_from, const Eigen::VectorXd& q_to, bool holding, const char* what) {
    TransitQuery query;
    query.model = &collision_model;
    query.robot = &robot;
    query.X_WBase = scene.robot.X_WBase;
    query.arm_q_indices = plan.arm_q_indices;
    query.q_from = q_from;
    query.q_to = q_to;
    query.holding = holding;
    query.hand_link = grasp.held_in_hand.link;
    query.X_LH = grasp.held_in_hand.X_LF;
    query.min_clearance_m = options.min_clearance_m;
    const AssemblyCache::Transit* known = nullptr;
    if (cache) {
      for (const AssemblyCache::Transit& t : cache->transits) {
        if (t.holding == holding && t.q_from == q_from && t.q_to == q_to) known = &t;
      }
    }
    AssemblyCache::Transit planned{q_from, q_to, holding, {b.Arm(q_from), b.Arm(q_to)}, false, 0.0};
    if (!known) {
      if (!TransitMoveClear(query, q_from, q_to)) {
        const std::optional<TransitResult> r = PlanTransit(query, options.transit);
        if (r) {
          planned.waypoints_arm = r->waypoints_arm;
          planned.repaired = true;
          planned.duration_s = r->duration_s;
        } else {
          planned.waypoints_arm.clear();
        }
      }
      if (cache) cache->transits.push_back(planned);
      known = &planned;
    }
    if (known->waypoints_arm.empty()) {
      throw PlanError(PlanFailure::kClearance, std::string("no move ") + what + " keeps " + ShortestText(options.min_clearance_m) +
                      " m of clearance (OMPL RRTConnect found no path)");
    }
    const std::vector<Eigen::VectorXd> waypoints = known->waypoints_arm;
    if (known->repaired) {
      ++plan.transit_repairs;
      plan.transit_repair_durations_s.push_back(known->duration_s);
    }
    for (size_t i = 1; i < waypoints.size(); ++i) {
      b.Rest(b.now_s() + std::max(kMinMoveDuration_s, b.MoveDuration(waypoints[i - 1], waypoints[i], fv, fa)), waypoints[i]);
    }
  };

  // pregrasp: open the fingers, move to the pregrasp pose.
  b.Rest(0.0, b.Arm(q_start), PlanPhaseName(PlanPhase::kPregrasp)).gripper_width_m = grasp.open_width_m;
  segment(PlanPhase::kPregrasp);
  // Opening takes (open − current gap)/speed at most; wait for it before moving.
  {
    Eigen::VectorXd q_open = q_start;
    for (int k : grasp.finger_q_indices) q_open(k) = grasp.q_pregrasp(k);
    transit(q_open, grasp.q_pregrasp, false, "to the pregrasp");
  }
  close_segment();

  // grasp: straight in along the fingers.
  segment(PlanPhase::kGrasp);
  b.knots().back().phase = PlanPhaseName(PlanPhase::kGrasp);
  straight_move(grasp.X_WHeld_pregrasp, grasp.X_WHeld_grasp, grasp.q_pregrasp, grasp.q_grasp);
  close_segment();

  // close: squeeze; the fingers travel (open − ring)/2 each at the gripper speed, then settle.
  segment(PlanPhase::kClose);
  b.knots().back().phase = PlanPhaseName(PlanPhase::kClose);
  b.knots().back().gripper_width_m = grasp.closed_width_m;
  const double close_s = 0.5 * (grasp.open_width_m - grasp.held_width_m) / scene.simulation.gripper_speed_mps + options.close_settle_s;
  b.Rest(b.now_s() + close_s, b.Arm(grasp.q_grasp));
  close_segment();

  // lift: straight up.
  segment(PlanPhase::kLift);
  b.knots().back().phase = PlanPhaseName(PlanPhase::kLift);
  straight_move(grasp.X_WHeld_grasp, grasp.X_WHeld_lift, grasp.q_grasp, grasp.q_lift);
  close_segment();

  // pre-throw: slowly to the throw's start, then settle there.
  segment(PlanPhase::kPreThrow);
  b.knots().back().phase = PlanPhaseName(PlanPhase::kPreThrow);
  const Eigen::VectorXd q_throw0 = b.Arm(throw_plan.q_start);
  {
    Eigen::VectorXd q_to = grasp.q_lift;
    for (size_t i = 0; i < plan.arm_q_indices.size(); ++i) q_to(plan.arm_q_indices[i]) = q_throw0(static_cast<Eigen::Index>(i));
    transit(grasp.q_lift, q_to, true, "to the throw's start");
    b.knots().back().phase = PlanPhaseName(PlanPhase::kSettle);
  }
  close_segment();
  segment(PlanPhase::kSettle);
  // The throw starts on the simulator's step grid, so that its release does too.
  {
    const double h = scene.simulation.time_step_s;
    const double throw_start_s = std::ceil((b.now_s() + std::max(options.prethrow_settle_s, kAccelerationRamp_s)) / h - 1e-9) * h;
    b.Rest(throw_start_s - kAccelerationRamp_s, q_throw0);
  }
  close_segment();

  // throw: the strategy's knots, shifted to start after the acceleration ramp.
  const TrajectoryKnot& first = throw_plan.knots.front();
  if ((first.q - q_throw0).cwiseAbs().maxCoeff() > 1e-9 || first.qd.cwiseAbs().maxCoeff() > 1e-9) {
    throw InputError("the throw plan does not start at rest at its q_start");
  }
  plan.throw_start_time_s = b.now_s() + kAccelerationRamp_s;
  segment(PlanPhase::kThrow);
  const double lag_s = options.release_lag_s < 0.0 ? scene.simulation.time_step_s : options.release_lag_s;
  const JointTrajectory throw_traj(robot, throw_plan.joint_names, throw_plan.knots);
  const double t_release_rel = throw_plan.duration_s;
  const double t_command_rel = std::max(0.0, t_release_rel - lag_s);
  bool command_added = false;
  auto add_release_command = [&] {
    const JointSample s = throw_traj.Sample(t_command_rel);
    TrajectoryKnot& k = b.Add(plan.throw_start_time_s + t_command_rel, s.q, s.qd, s.qdd, PlanPhaseName(PlanPhase::kRelease));
    k.gripper_width_m = grasp.open_width_m;
    command_added = true;
  };
  for (size_t i = 0; i < throw_plan.knots.size(); ++i) {
    TrajectoryKnot k = throw_plan.knots[i];
    const double t_rel = k.t_s;
    if (!command_added && t_rel > t_command_rel + 1e-12 && i > 0) {
      plan.segments.back().end_time_s = plan.throw_start_time_s + t_command_rel;
      add_release_command();
      segment(PlanPhase::kRelease);
    }
    k.t_s = plan.throw_start_time_s + t_rel;
    k.phase = i == 0 ? PlanPhaseName(PlanPhase::kThrow)
                     : (i + 1 == throw_plan.knots.size() ? PlanPhaseName(PlanPhase::kFollowThrough) : "");
    k.gripper_width_m = std::numeric_limits<double>::quiet_NaN();
    if (i + 1 == throw_plan.knots.size() && !command_added) {  // command at the release instant itself
      k.phase = PlanPhaseName(PlanPhase::kRelease);
      k.gripper_width_m = grasp.open_width_m;
      b.knots().push_back(k);
      plan.segments.back().end_time_s = k.t_s;
      segment(PlanPhase::kRelease);
      command_added = true;
      continue;
    }
    b.knots().push_back(k);
  }
  plan.release_time_s = plan.throw_start_time_s + t_release_rel;
  plan.release_command_time_s = plan.throw_start_time_s + t_command_rel;
  close_segment();

  // follow-through: first the hand drops away from the ring, then every joint stops.
  segment(PlanPhase::kFollowThrough);
  // The drop-away's back-off that keeps the fingers furthest from the flying ring.
  // Among those that keep the arm clear of the scene (fingers fully open: the widest they get).
  {
    struct Option {
      KnotBuilder knots;
      double fall_fraction, backoff_mps2, ring_clearance_m;
      FlightClearance nearest;
    };
    std::vector<Option> tried;
    for (double fall_fraction : options.drop_away_fall_fractions)
    for (double backoff_mps2 : options.drop_away_backoffs_mps2) {
      KnotBuilder trial = b;
      FollowThrough(robot, scene, grasp, throw_plan, plan.arm_q_indices, options, fall_fraction, backoff_mps2, trial);
      const FlightClearance nearest = FollowThroughClearance(robot, scene, grasp, throw_plan, plan.joint_names,
                                                             plan.arm_q_indices, trial.knots(), plan.release_time_s,
                                                             plan.release_command_time_s);
      tried.push_back({std::move(trial), fall_fraction, backoff_mps2, nearest.distance_m, nearest});
    }
    // Largest ring clearance first (ties within 1 nm: the earlier).
    std::vector<size_t> order(tried.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
      return tried[x].ring_clearance_m > tried[y].ring_clearance_m + 1e-9;
    });
    Eigen::VectorXd q_open = q_start;
    for (int k : grasp.finger_q_indices) {
      q_open(k) = robot.joints()[robot.movable_joints()[k]].limits.upper;
    }
    std::optional<size_t> chosen;
    ClearanceEvent nearest_scene;  // of the options tried, for the refusal
    // The hand must stay off the flying ring (the flight check), then clear of the scene.
    const double ring_floor_m = kRingClearanceFloor_m;
    for (size_t i : order) {
      if (tried[i].ring_clearance_m < ring_floor_m) break;
      const std::vector<TrajectoryKnot> tail = KnotsFrom(tried[i].knots.knots(), plan.release_time_s);
      if (tail.size() < 2) break;
      const JointTrajectory traj(robot, plan.joint_names, tail);
      MotionToCheck m;
      m.arm = &traj;
      m.q_other = q_open;
      m.segments = {{PlanPhaseName(PlanPhase::kFollowThrough), tail.front().t_s, tail.back().t_s}};
      m.X_WBase = scene.robot.X_WBase;
      m.time_step_s = scene.simulation.time_step_s;
      // With a little to spare: the whole plan's check samples the motion differently.
      m.threshold_m = options.min_clearance_m + kFollowThroughMargin_m;
      m.skip_thrown = true;
      const ClearanceReport r = CheckMotionClearance(collision_model, robot, m);
      if (!r.first_violation.found()) {
        chosen = i;
        break;
      }
      if (!nearest_scene.found()) nearest_scene = r.first_violation;
    }
    if (!chosen && !nearest_scene.found()) {
      // Every drop-away tried brings the hand onto the flying object: no scene pair to name.
      const FlightClearance& best = tried[order.front()].nearest;
      const double best_m = best.distance_m;
      throw PlanError(PlanFailure::kClearance, "no follow-through keeps the hand off the flying " +
                                                   std::string(ThrownObjectName(scene.game)) + " (" +
                                                   std::to_string(tried.size()) + " drop-aways tried; the best " +
                                                   (best_m < 0.0 ? "overlaps it by " + FixedText(-best_m)
                                                                 : "comes within " + FixedText(best_m)) +
                                                   " m: " + robot.links()[best.link].name + ", " + FixedText(best.t_s, 3) +
                                                   " s after the release)");
    }
    if (!chosen) {
      throw PlanError(PlanFailure::kClearance, "no follow-through that keeps the hand off the flying " + std::string(ThrownObjectName(scene.game)) +
                      " keeps the clearance: " + nearest_scene.name_a + " within " + FixedText(nearest_scene.distance_m) +
                      " m of " + nearest_scene.name_b + " at t = " + FixedText(nearest_scene.t_s) + " s (minimum clearance " +
                      ShortestText(options.min_clearance_m) + " m, with " + ShortestText(kFollowThroughMargin_m) +
                      " m to spare)");
    }
    plan.drop_away_backoff_mps2 = tried[*chosen].backoff_mps2;
    plan.drop_away_fall_fraction = tried[*chosen].fall_fraction;
    plan.follow_through_clearance_m = tried[*chosen].ring_clearance_m;
    b = std::move(tried[*chosen].knots);
  }
  close_segment();
  plan.end_time_s = b.now_s();
  plan.knots = std::move(b.knots());

  const JointTrajectory whole = plan.Trajectory(robot);
  plan.limit_violation = whole.CheckLimits(robot, scene.simulation.time_step_s);
  if (plan.limit_violation && !options.ignore_limits) {
    throw PlanError(LimitFailure(plan.limit_violation->kind), "the plan breaks a limit: " + DescribeLimitViolation(*plan.limit_violation, robot) +
                    " (plan with --ignore-limits to keep it anyway)");
  }
  {
    const CollisionModel& model = collision_model;
    plan.clearance = CheckMotionClearance(model, robot, TossPlanMotion(scene, robot, plan, whole, q_start, options.min_clearance_m));
    if (plan.clearance.first_violation.found()) {
      const ClearanceEvent& e = plan.clearance.first_violation;
      throw PlanError(PlanFailure::kClearance, "the plan brings " + e.name_a + " within " + FixedText(e.distance_m) + " m of " + e.name_b +
                      " at t = " + FixedText(e.t_s) + " s (" + SegmentAtText(plan, e.t_s) + "; minimum clearance " +
                      ShortestText(options.min_clearance_m) + " m)");
    }
  }
  plan.predicted = PredictThrownLanding(MakeThrownFlight(scene), PlannedRelease(throw_plan), plan.p_goal_W);
  return plan;
}

TossPlan PlanThrowAndAssemble(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                              const GraspPlan& grasp, const TossPlanOptions& options) {
  // A goal the joint speed limits cannot throw to is said as such, not as the planners' failure.
  // Not with ignore_limits (the speed limits may be broken), nor in air (buoyancy lightens the
  // throw; the bound is the vacuum's).
  if (!options.ignore_limits && !scene.air.enabled) {
    const EnvelopeCheck check = CheckThrowEnvelope(robot, SceneEnvelopeProblem(scene, robot), ThrowGoal(scene));
    if (check.beyond) throw PlanError(PlanFailure::kBeyondEnvelope, check.message);
  }
  std::vector<GraspStyle> styles;
  if (options.grasp_style) {
    styles = {*options.grasp_style};
  } else {
    styles = {GraspStyle::kPush, GraspStyle::kSling};
  }
  std::optional<TossPlan> best;
  std::optional<PlanError> first_error;
  for (GraspStyle style : styles) {
    try {
      ThrowContext context = MakeThrowContext(scene, robot, grasp, style);
      // A throw is taken only if the whole toss around it can be assembled: within the limits,
      // clear of the scene and the robot itself.
      std::optional<TossPlan> assembled;
      AssemblyCache cache;
      const CollisionModel model(scene, robot);
      context.candidate_filter = [&](const ThrowPlan& t) -> PlanRejection {
        // The throw's start posture first (one configuration, the ring held): most refusals.
        ConfigurationQuery held;
        held.X_WThrown = HeldPoseInHand(context, t.q_start);
        held.thrown_touches_fingers = true;
        held.hand_link = grasp.held_in_hand.link;
        held.stop_below_m = options.min_clearance_m;
        const ClearanceEvent e = ConfigurationClearance(model, robot, t.q_start, scene.robot.X_WBase, held);
        if (e.found() && e.distance_m < options.min_clearance_m) {
          return {PlanFailure::kClearance, "the throw's start posture brings " + e.name_a + " within " + FixedText(e.distance_m) + " m of " +
                 e.name_b + " (minimum clearance " + ShortestText(options.min_clearance_m) + " m)"};
        }
        try {
          assembled = AssembleTossPlan(scene, robot, q_start, grasp, t, options, &cache);
          return {};
        } catch (const PlanError& e) {
          assembled.reset();
          return {e.failure(), e.what()};
        }
      };
      const ThrowPlan throw_plan = PlanThrow(context, options);
      TossPlan plan =
          assembled ? std::move(*assembled) : AssembleTossPlan(scene, robot, q_start, grasp, throw_plan, options, &cache);
      if (!best || plan.follow_through_clearance_m > best->follow_through_clearance_m) best = std::move(plan);
    } catch (const PlanError& e) {
      if (!first_error) first_error = e;
    }
  }
  if (!best) throw *first_error;
  return *best;
}

TossPlan PlanToss(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                  const TossPlanOptions& options) {
  CheckMinClearance(options.min_clearance_m);
  CheckStartPose(CollisionModel(scene, robot), scene, robot, q_start, options.min_clearance_m);
  return PlanThrowAndAssemble(scene, robot, q_start, PlanGrasp(scene, robot, q_start, options.grasp), options);
}

}  // namespace ringtoss
