#include "core/planning/circular_throw.h"
#include "core/planning/plan_phase.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/planning/projectile.h"
#include "core/planning/thrown_flight.h"
#include "core/scene/robot_roles.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The default travel's cap. From rest over θ to rate ω, the tangential acceleration is ω²/(2θ)
// per metre of radius against the centripetal ω² at release: 1/(2θ) of it, 16 % at half a turn.
// More travel barely lowers the grasp's load and lengthens the throw and the pre-throw.
constexpr double kDefaultMaxTravel_rad = std::numbers::pi;
constexpr int kIkAttempts = 40;
// Longest throw accepted (s): the default scene's lasts 4.8 s.
constexpr double kMaxThrowDuration_s = 30.0;
// Aiming through air: a release faster than this is out of reach (the arms here throw at ~1 m/s);
// the flight is looked at this long; the crossing is solved to the release pose's IK tolerance.
constexpr double kMaxAirReleaseSpeed_mps = 30.0;
constexpr double kMaxFlight_s = 10.0;
constexpr double kAimTolerance_m = 1e-9;
constexpr int kAimIterations = 40;

struct JointAxis {
  Eigen::Vector3d point_W;
  Eigen::Vector3d axis_W;  // unit, positive joint motion turns about it
};

JointAxis AxisAt(const ThrowContext& context, int joint_index, const Eigen::VectorXd& q) {
  const Joint& joint = context.robot->joints()[joint_index];
  const Eigen::Isometry3d X_WJ =
      ComputeLinkPose(*context.robot, q, joint.parent_link, context.scene->robot.X_WBase) * joint.X_PJ;
  return JointAxis{X_WJ.translation(), (X_WJ.linear() * joint.axis_J).normalized()};
}

std::string Deg(double rad) { return FixedText(rad * kDegPerRad, 2) + " deg"; }

// The circle's release through air: ψ (the release's angle behind the goal's azimuth) and the
// speed, solved by shooting so the crossing of the goal's height is at the goal.
struct CircleAim {
  double psi_rad = 0.0;
  double speed_mps = 0.0;
  HeightCrossing crossing;
  AirAim aim;
};

CircleAim AimCircleThroughAir(const ThrownFlight& flight, const std::function<ReleaseState(double, double)>& release_of,
                              double psi0_rad, double speed0_mps, const Eigen::Vector3d& p_goal_W,
                              const Eigen::Vector3d& up_W, const std::string& thrown) {
  const Eigen::Vector3d e1 = Eigen::Vector3d(p_goal_W - release_of(psi0_rad, speed0_mps).X_WH.translation());
  const Eigen::Vector3d along = (e1 - e1.dot(up_W) * up_W).normalized();
  const Eigen::Vector3d across = up_W.cross(along);
  auto cross = [&](const Eigen::VectorXd& u) {
    if (!(std::abs(u(1)) <= kMaxAirReleaseSpeed_mps)) {
      throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: the " + thrown + " would need a release faster than " +
                      ShortestText(kMaxAirReleaseSpeed_mps) + " m/s");
    }
    const std::optional<HeightCrossing> c = PredictThrownCrossing(flight, release_of(u(0), u(1)), p_goal_W.z(), kMaxFlight_s);
    if (!c) {
      throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: released at " + FixedText(u(1), 3) +
                      " m/s, the " + thrown + " does not come down through the goal's height within " + ShortestText(kMaxFlight_s) +
                      " s (is it lighter than the air it displaces?)");
    }
    return *c;
  };
  auto miss = [&](const Eigen::VectorXd& u) {
    const Eigen::Vector3d d = cross(u).p_W - p_goal_W;
    return Eigen::Vector2d(d.dot(along), d.dot(across));
  };
  const NewtonShooting newton = SolveShooting([&](const Eigen::VectorXd& u) -> Eigen::VectorXd { return miss(u); },
                                              Eigen::Vector2d(psi0_rad, speed0_mps), kAimTolerance_m, kAimIterations);
  if (!newton.converged) {
    throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: shooting did not converge in " +
                    std::to_string(kAimIterations) + " steps (the nearest crossing " +
                    FixedText(newton.miss.norm(), 6) + " m from the goal)");
  }
  CircleAim result;
  result.psi_rad = newton.u(0);
  result.speed_mps = newton.u(1);
  result.crossing = cross(newton.u);
  result.aim.iterations = newton.iterations;
  result.aim.residual_m = newton.miss.norm();
  const ReleaseState vacuum = release_of(psi0_rad, speed0_mps);
  result.aim.p_release_vacuum_W = vacuum.X_WH.translation();
  result.aim.v_release_vacuum_W = vacuum.v_W;
  const std::optional<HeightCrossing> c = PredictThrownCrossing(flight, vacuum, p_goal_W.z(), kMaxFlight_s);
  result.aim.vacuum_landing_error_m = c ? (c->p_W - p_goal_W).norm() : std::numeric_limits<double>::quiet_NaN();
  return result;
}

// PlanCircularThrow about options.joint_name, with options.elbow_joint_name (may be empty).
ThrowPlan PlanCircularThrowAbout(const ThrowContext& context, const CircularThrowOptions& options);

}  // namespace

Eigen::VectorXd ConstantAccelerationFromConstantVelocity(const std::function<Eigen::VectorXd(double)>& traj_cv,
                                                         double constant_velocity_duration_s, double t_s) {
  if (!(constant_velocity_duration_s > 0.0)) throw InputError("T_cv must be > 0 s");
  const Eigen::VectorXd q0 = traj_cv(0.0);
  return q0 + t_s / (2.0 * constant_velocity_duration_s) * (traj_cv(0.5 * t_s) - q0);
}

ThrowPlan PlanCircularThrow(const ThrowContext& context, const CircularThrowOptions& options) {
  if (context.robot == nullptr || context.scene == nullptr) throw InputError("circular throw: no robot or scene");
  if (!options.joint_name.empty() && !options.elbow_joint_name.empty()) return PlanCircularThrowAbout(context, options);
  const ResolvedRoles roles = ResolveRobotRoles(*context.robot, context.scene->robot.roles);
  CircularThrowOptions o = options;
  if (o.elbow_joint_name.empty() && roles.elbow_q_index) {
    o.elbow_joint_name = context.robot->joints()[context.robot->movable_joints()[*roles.elbow_q_index]].name;
  }
  if (!options.joint_name.empty()) return PlanCircularThrowAbout(context, o);
  // The scene's throw joints in turn; the first one's refusal if none works.
  std::optional<PlanError> first_error;
  for (const int j : roles.throw_joints) {
    o.joint_name = context.robot->joints()[j].name;
    try {
      return PlanCircularThrowAbout(context, o);
    } catch (const PlanError& e) {
      if (!first_error) first_error = e;
    }
  }
  throw *first_error;
}

namespace {

ThrowPlan PlanCircularThrowAbout(const ThrowContext& context, const CircularThrowOptions& options) {
  const RobotModel& robot = *context.robot;
  const Scene& scene = *context.scene;
  const std::optional<int> joint_index = robot.FindJoint(options.joint_name);
  if (!joint_index) throw InputError("unknown joint '" + options.joint_name + "'");
  const Joint& joint = robot.joints()[*joint_index];
  if (joint.type != JointType::kRevolute && joint.type != JointType::kContinuous) {
    throw InputError("the circular throw turns a revolute joint; " + joint.name + " is not one");
  }
  const int qj = joint.q_index;
  // The joint that swings the elbow about the shoulder–wrist line (the redundant degree of
  // freedom), for the elbow alternatives; -1: none.
  int elbow_q = -1;
  if (const std::optional<int> e = robot.FindJoint(options.elbow_joint_name)) {
    const int k = robot.joints()[*e].q_index;
    if (k >= 0 && std::find(context.arm_q_indices.begin(), context.arm_q_indices.end(), k) != context.arm_q_indices.end()) {
      elbow_q = k;
    }
  }
  if (std::find(context.arm_q_indices.begin(), context.arm_q_indices.end(), qj) == context.arm_q_indices.end()) {
    throw InputError(joint.name + " is not one of the arm joints the throw may move");
  }
  if (options.travel_rad && (!std::isfinite(*options.travel_rad) || *options.travel_rad <= 0.0)) {
    throw InputError("throw travel must be > 0, got " + Deg(*options.travel_rad));
  }
  std::vector<double> heights_m = options.release_heights_m;
  if (heights_m.empty()) throw InputError("circular throw: no release heights to try");
  for (double h : heights_m) {
    if (!std::isfinite(h)) throw InputError("circular throw: release heights must be finite");
  }
  if (options.radii_m.empty()) throw InputError("circular throw: no radii to try");
  const double a_limit = joint.limits.acceleration;
  const double a_stop = std::isfinite(a_limit) ? options.follow_through_acceleration_fraction * a_limit : 10.0;

  const Eigen::Vector3d& g_W = scene.gravity_W;
  const Eigen::Vector3d up_W = -g_W.normalized();
  const double h_s = context.time_step_s;
  ThrownFlight flight = MakeThrownFlight(scene);
  flight.h_s = h_s;

  PoseIkSolver solver(robot, context.held_in_hand, scene.robot.X_WBase);
  PoseIkOptions ik;
  // A fixed number of attempts, not a wall-clock budget, so the plan is the same on a busy machine;
  // the time budget is only a backstop.
  ik.timeout_ms = options.ik_timeout_ms;
  ik.max_attempts = kIkAttempts;
  ik.rng_seed = options.rng_seed;
  // The release pose to roundoff, so that the tangent passes through the goal exactly.
  PoseIkOptions release_ik = ik;
  release_ik.tol_m = 1e-9;
  release_ik.tol_rad = 1e-9;

  // Why candidates failed: the message gives the first reason of the furthest stage reached
  // (geometry, joint rate, IK, travel and limits after IK, the whole toss's clearance; with air
  // the aim and what follows it rank between IK of the vacuum's release and the travel), the
  // nearest miss.
  enum Stage {
    kStageGeometry = 0, kStageRate = 20, kStageIk = 30, kStageAim = 32, kStageAimedRate = 34, kStageAimedIk = 36,
    kStageTravel = 40, kStageWhole = 50
  };
  PlanRejection why_not;
  int stage = 0;
  PlanRejection best_reason;
  int best_stage = -1;
  int failures = 0;
  auto note = [&] {
    if (why_not.empty()) return;
    ++failures;
    if (stage > best_stage) {
      best_stage = stage;
      best_reason = why_not;
    }
    why_not = {};
  };
  // Candidate (height, radius) pairs, slowest joint rate first: a slower throw loads the grasp less.
  struct Candidate {
    double height_m, radius_m, rate_rad_s;
  };
  std::vector<Candidate> candidates;
  {
    const JointAxis axis = AxisAt(context, *joint_index, context.q_seed);
    for (double height_m : heights_m) {
      for (double radius_m : options.radii_m) {
        if (!(radius_m > 0.0) || !std::isfinite(radius_m)) throw InputError("circular throw: radii must be > 0 m");
        const Eigen::Vector3d centre_W = axis.point_W + (height_m - axis.point_W.dot(up_W)) * up_W;
        const Eigen::Vector3d goal_h = (context.p_goal_W - centre_W) - (context.p_goal_W - centre_W).dot(up_W) * up_W;
        const double d_m = goal_h.norm();
        double rate = std::numeric_limits<double>::infinity();
        if (radius_m < d_m && height_m > context.p_goal_W.dot(up_W)) {
          const Eigen::Vector3d p_W = centre_W + radius_m * goal_h.normalized();
          rate = std::sqrt(d_m * d_m - radius_m * radius_m) /
                 DiscreteLevelReleaseFlightTime(p_W, context.p_goal_W, g_W, h_s) / radius_m;
        }
        candidates.push_back({height_m, radius_m, rate});
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.rate_rad_s < b.rate_rad_s; });
  }
  for (const Candidate& candidate : candidates) {
    const double radius_m = candidate.radius_m;
    const double release_height_m = candidate.height_m;
    std::vector<ThrowPlan> found;
    // The throw about +axis (direction +1: counter-clockwise seen along it) or −axis, with the
    // release posture IK finds from `seed` (the elbow it lands on); nullopt with why_not set.
    auto make_plan = [&](double direction, const Eigen::VectorXd& seed,
                         double travel_cap_rad = kDefaultMaxTravel_rad) -> std::optional<ThrowPlan> {
      note();
      stage = kStageGeometry;
      // The axis as posed at the seed; joints before this one do not move during the throw, so it
      // stays put. It must be vertical for a level, horizontal circle.
      const JointAxis axis = AxisAt(context, *joint_index, context.q_seed);
      const double tilt_rad = std::acos(std::clamp(std::abs(axis.axis_W.dot(up_W)), 0.0, 1.0));
      if (tilt_rad > 1e-3) {
        throw PlanError(PlanFailure::kOther, "the circular throw needs a vertical joint axis; " + joint.name + "'s is " + Deg(tilt_rad) +
                        " from vertical");
      }
      const double axis_sign = axis.axis_W.dot(up_W) > 0 ? 1.0 : -1.0;  // joint + turns about +up?
      // Circle centre at the release height; horizontal offsets from the axis.
      Eigen::Vector3d centre_W = axis.point_W + (release_height_m - axis.point_W.dot(up_W)) * up_W;
      const Eigen::Vector3d goal_h = (context.p_goal_W - centre_W) - (context.p_goal_W - centre_W).dot(up_W) * up_W;
      const double d_m = goal_h.norm();
      if (radius_m >= d_m) {
        why_not.failure = PlanFailure::kGoalTooClose;
        why_not.reason = "radius " + ShortestText(radius_m) + " m is not inside the goal's distance " + FixedText(d_m, 4) +
                  " m from the axis";
        return std::nullopt;
      }
      // Tangent point: ψ = acos(ρ/d) behind the goal's azimuth along the direction of motion.
      const double psi = std::acos(radius_m / d_m);
      const Eigen::Vector3d goal_dir = goal_h / d_m;
      const Eigen::Vector3d p_rel = radius_m * (Eigen::AngleAxisd(-direction * psi, up_W) * goal_dir);
      Eigen::Vector3d p_release_W = centre_W + p_rel;
      Eigen::Vector3d tangent_W = direction * up_W.cross(p_rel.normalized());
      const double tangent_length_m = std::sqrt(d_m * d_m - radius_m * radius_m);
      double flight_time_s = 0.0;
      try {
        flight_time_s = DiscreteLevelReleaseFlightTime(p_release_W, context.p_goal_W, g_W, h_s);
      } catch (const PlanError& e) {
        why_not.failure = e.failure();
        why_not.reason = std::string(e.what()) + " (release height " + ShortestText(release_height_m) + " m)";
        return std::nullopt;
      }
      double speed_mps = tangent_length_m / flight_time_s;
      // The held ring at release: axis up, +x (centre → pinch) against the motion when pushing.
      auto held_pose = [&](const Eigen::Vector3d& p_W, const Eigen::Vector3d& t_W, double flip) {
        const Eigen::Vector3d x_W = context.grasp_style == GraspStyle::kPush ? -t_W : t_W;
        Eigen::Isometry3d X_WHeld = Eigen::Isometry3d::Identity();
        const Eigen::Vector3d z_W = flip * up_W;
        X_WHeld.linear().col(0) = x_W;
        X_WHeld.linear().col(1) = z_W.cross(x_W);
        X_WHeld.linear().col(2) = z_W;
        X_WHeld.translation() = p_W;
        return X_WHeld;
      };
      // With air: the release angle on the circle and the speed by shooting through the air flight,
      // the release state as the arm gives it (the joint turning alone), from the vacuum's aim.
      std::optional<CircleAim> air_aim;
      auto aim_through_air = [&](double flip) {
        stage = kStageAim;
        auto release_of = [&](double psi_rad, double speed) {
          const Eigen::Vector3d p_rel_W = radius_m * (Eigen::AngleAxisd(-direction * psi_rad, up_W) * goal_dir);
          ReleaseState r;
          r.X_WH = held_pose(centre_W + p_rel_W, direction * up_W.cross(p_rel_W.normalized()), flip);
          const double rate = direction * axis_sign * speed / radius_m;
          r.w_W = rate * axis.axis_W;
          r.v_W = r.w_W.cross(Eigen::Vector3d(r.X_WH.translation() - axis.point_W));
          return r;
        };
        try {
          air_aim = AimCircleThroughAir(flight, release_of, psi, speed_mps, context.p_goal_W, up_W,
                                        ThrownObjectName(scene.game));
        } catch (const PlanError& e) {
          why_not.failure = e.failure();
          why_not.reason = std::string(e.what()) + " (radius " + ShortestText(radius_m) + " m, release height " +
                           ShortestText(release_height_m) + " m)";
          return false;
        }
        const Eigen::Vector3d p_rel_W = radius_m * (Eigen::AngleAxisd(-direction * air_aim->psi_rad, up_W) * goal_dir);
        p_release_W = centre_W + p_rel_W;
        tangent_W = direction * up_W.cross(p_rel_W.normalized());
        speed_mps = air_aim->speed_mps;
        flight_time_s = air_aim->crossing.t_s;
        return true;
      };
      auto out_of_reach = [&](const PoseIkResult& best) {
        why_not.failure = PlanFailure::kOutOfReach;
        why_not.reason = "the release at radius " + ShortestText(radius_m) + " m, height " +
                         ShortestText(release_height_m) + " m is out of reach (best IK attempt " +
                         FixedText(best.position_error_m, 4) + " m, " + FixedText(best.orientation_error_rad, 4) +
                         " rad off)";
      };
      // With air, first a probe of the vacuum's release pose: the air moves it by ~1 mm, and most
      // candidates are out of reach, where shooting (~8 ms, air_bench) would be wasted.
      double first_flip = 1.0;
      Eigen::VectorXd ik_seed = seed;
      if (flight.air.enabled) {
        PoseIkResult probe;
        for (double flip : {1.0, -1.0}) {
          probe = solver.Solve(held_pose(p_release_W, tangent_W, flip), seed, release_ik);
          first_flip = flip;
          if (probe.solved) break;
        }
        if (!probe.solved) {
          stage = kStageIk;
          out_of_reach(probe);
          return std::nullopt;
        }
        ik_seed = probe.q;
        if (!aim_through_air(first_flip)) return std::nullopt;
      }
      stage = flight.air.enabled ? kStageAimedRate : kStageRate;
      double rate_rad_s = direction * axis_sign * speed_mps / radius_m;  // joint velocity
      auto over_rate = [&] {
        rate_rad_s = direction * axis_sign * speed_mps / radius_m;
        if (options.ignore_limits || std::abs(rate_rad_s) <= joint.limits.velocity) return false;
        why_not.failure = PlanFailure::kVelocityLimit;
        why_not.reason = "radius " + ShortestText(radius_m) + " m needs " + joint.name + " at " +
                  FixedText(std::abs(rate_rad_s), 4) + " rad/s, over its limit " +
                  FixedText(joint.limits.velocity, 4) + " rad/s";
        return true;
      };
      if (over_rate()) return std::nullopt;
      PoseIkResult release;
      for (double flip : {first_flip, -first_flip}) {  // squeeze up or down: the torus does not mind
        // The air sees the other side up: aim again (the ring's pieces may not be symmetric).
        if (flip != first_flip && flight.air.enabled && (!aim_through_air(flip) || over_rate())) return std::nullopt;
        stage = flight.air.enabled ? kStageAimedIk : kStageIk;
        release = solver.Solve(held_pose(p_release_W, tangent_W, flip), ik_seed, release_ik);
        if (release.solved) break;
      }
      if (!release.solved) {
        out_of_reach(release);
        return std::nullopt;
      }
      stage = kStageTravel;
      const Eigen::VectorXd& q_r = release.q;
      // Room: travel back from the release, stopping distance beyond it.
      const double omega = std::abs(rate_rad_s);
      const double sign = rate_rad_s > 0 ? 1.0 : -1.0;
      const double stop_rad = omega * omega / (2.0 * a_stop);
      const double lower = joint.limits.lower + options.limit_margin_rad;
      const double upper = joint.limits.upper - options.limit_margin_rad;
      const double room_back_rad = sign > 0 ? q_r(qj) - lower : upper - q_r(qj);
      const double room_ahead_rad = sign > 0 ? upper - q_r(qj) : q_r(qj) - lower;
      if (!options.ignore_limits && room_ahead_rad < stop_rad) {
        why_not.failure = PlanFailure::kNoRoomToStop;
        why_not.reason = joint.name + " at release (" + Deg(q_r(qj)) + ") leaves " + Deg(room_ahead_rad) +
                  " to stop, the follow-through needs " + Deg(stop_rad);
        return std::nullopt;
      }
      double travel_rad = options.travel_rad.value_or(std::min(room_back_rad, travel_cap_rad));
      if (!options.ignore_limits && travel_rad > room_back_rad + 1e-12) {
        why_not.failure = PlanFailure::kPositionLimit;
        why_not.reason = "a travel of " + Deg(travel_rad) + " from the release at " + Deg(q_r(qj)) + " would pass " +
                  joint.name + "'s limit (room " + Deg(room_back_rad) + ")";
        return std::nullopt;
      }
      if (!(travel_rad > 0.0)) {
        why_not.failure = PlanFailure::kPositionLimit;
        why_not.reason = joint.name + " at release (" + Deg(q_r(qj)) + ") leaves no travel";
        return std::nullopt;
      }
      // The release falls on the simulator's step grid (the throw starts on it): the travel is
      // trimmed to make T_ca a whole number of steps.
      const double steps = std::floor(2.0 * travel_rad / (omega * h_s) + 1e-9);
      if (steps < 1.0) {
        why_not.failure = PlanFailure::kOther;
        why_not.reason = "a travel of " + Deg(travel_rad) + " is shorter than one time step";
        return std::nullopt;
      }
      travel_rad = 0.5 * omega * steps * h_s;
      const double T_cv = travel_rad / omega;
      const double T_ca = 2.0 * T_cv;
      // A goal just outside the circle leaves a tangent of almost nothing: the throw would crawl
      // for hours (found by the reach map at a goal 1e-16 m beyond a 0.6 m circle).
      if (T_ca > kMaxThrowDuration_s) {
        why_not.failure = PlanFailure::kGoalTooClose;
        why_not.reason = "radius " + ShortestText(radius_m) + " m: the goal is too close to the circle (tangent " +
                  FixedText(tangent_length_m, 6) + " m), the throw would last " + FixedText(T_ca, 1) + " s";
        return std::nullopt;
      }
      const double accel = rate_rad_s / T_ca;  // signed, = ω / (2 T_cv)
      if (!options.ignore_limits && std::abs(accel) > a_limit) {
        why_not.failure = PlanFailure::kAccelerationLimit;
        why_not.reason = "a travel of " + Deg(travel_rad) + " needs " + FixedText(std::abs(accel), 4) + " rad/s², over " +
                  joint.name + "'s limit " + FixedText(a_limit, 4) + " rad/s²";
        return std::nullopt;
      }

      ThrowPlan plan;
      plan.strategy = ThrowStrategy::kCircular;
      plan.grasp_style = context.grasp_style;
      for (int k : context.arm_q_indices) plan.joint_names.push_back(robot.joints()[robot.movable_joints()[k]].name);
      plan.q_release = q_r;
      plan.q_start = q_r;
      plan.q_start(qj) -= sign * travel_rad;
      plan.qd_release = Eigen::VectorXd::Zero(robot.num_positions());
      plan.qd_release(qj) = rate_rad_s;
      plan.duration_s = T_ca;
      const int n = static_cast<int>(context.arm_q_indices.size());
      auto arm = [&](const Eigen::VectorXd& full) {
        Eigen::VectorXd out(n);
        for (int i = 0; i < n; ++i) out(i) = full(context.arm_q_indices[i]);
        return out;
      };
      Eigen::VectorXd qdd_arm = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < n; ++i) {
        if (context.arm_q_indices[i] == qj) qdd_arm(i) = accel;
      }
      // A quadratic in t: the quintic Hermite between these two knots is exactly it.
      TrajectoryKnot start;
      start.t_s = 0.0;
      start.q = arm(plan.q_start);
      start.qd = Eigen::VectorXd::Zero(n);
      start.qdd = qdd_arm;
      start.phase = PlanPhaseName(PlanPhase::kThrow);
      TrajectoryKnot end;
      end.t_s = T_ca;
      end.q = arm(plan.q_release);
      end.qd = arm(plan.qd_release);
      end.qdd = qdd_arm;
      plan.knots = {start, end};

      plan.X_WHeld_release = HeldPoseInHand(context, q_r);
      const FrameVelocity V = HeldVelocityInHand(context, q_r, plan.qd_release);
      plan.v_release_W = V.v_W;
      plan.w_release_W = V.w_W;
      plan.flight_time_s = flight_time_s;
      if (air_aim) plan.air = air_aim->aim;

      ThrowCircle circle;
      circle.joint_name = joint.name;
      circle.axis_point_W = axis.point_W;
      circle.axis_W = axis.axis_W;
      circle.centre_W = centre_W;
      circle.radius_m = (plan.X_WHeld_release.translation() - centre_W).norm();
      circle.travel_rad = travel_rad;
      circle.joint_rate_rad_s = rate_rad_s;
      circle.joint_acceleration_rad_s2 = accel;
      circle.constant_velocity_duration_s = T_cv;
      circle.constant_acceleration_duration_s = T_ca;
      circle.p_release_W = plan.X_WHeld_release.translation();
      circle.tangent_W = plan.v_release_W.normalized();
      const Eigen::Vector3d to_goal = context.p_goal_W - circle.p_release_W;
      const Eigen::Vector3d to_goal_h = to_goal - to_goal.dot(up_W) * up_W;
      const Eigen::Vector3d t_h = (circle.tangent_W - circle.tangent_W.dot(up_W) * up_W).normalized();
      circle.tangent_length_m = to_goal_h.dot(t_h);
      circle.tangent_miss_m = (to_goal_h - circle.tangent_length_m * t_h).norm();
      plan.circle = circle;
      return plan;
    };
    for (double direction : {+1.0, -1.0}) {
      if (std::optional<ThrowPlan> plan = make_plan(direction, context.q_seed)) found.push_back(std::move(*plan));
    }
    // The direction with the gentler acceleration (more travel) first; the first the filter takes.
    if (found.size() == 2 && std::abs(found[1].qd_release(qj) / found[1].duration_s) <
                                 std::abs(found[0].qd_release(qj) / found[0].duration_s)) {
      std::swap(found[0], found[1]);
    }
    for (ThrowPlan& plan : found) {
      if (context.candidate_filter) {
        note();
        stage = kStageWhole;
        why_not = context.candidate_filter(plan);
        if (!why_not.empty()) continue;
      }
      return plan;
    }
    // The whole toss was refused for every plan here (its clearance, or a limit of the moves
    // around the throw): the arm is redundant, so try the same release with the elbow elsewhere
    // (IK seeded with the elbow joint turned), the nearest turn first.
    // Shorter run-ups first (the same posture, a shorter sweep: it may pass beside the platform
    // rather than over it), then the elbow elsewhere.
    struct Alternative {
      double travel_cap_rad;
      double elbow_turn_rad;
    };
    std::vector<Alternative> alternatives;
    if (!options.travel_rad) {
      for (double cap : options.shorter_travels_rad) alternatives.push_back({cap, 0.0});
    }
    if (elbow_q >= 0) {
      for (double turn : options.elbow_turns_rad) alternatives.push_back({kDefaultMaxTravel_rad, turn});
    }
    if (!found.empty() && context.candidate_filter) {
      for (const Alternative& alt : alternatives) {
        for (double direction : {+1.0, -1.0}) {
          Eigen::VectorXd seed = context.q_seed;
          if (alt.elbow_turn_rad != 0.0) seed(elbow_q) += alt.elbow_turn_rad;
          note();
          std::optional<ThrowPlan> plan = make_plan(direction, seed, alt.travel_cap_rad);
          if (!plan) continue;
          // The same posture as before: nothing new to try.
          bool seen = false;
          for (const ThrowPlan& f : found) {
            seen = seen || ((f.q_release - plan->q_release).cwiseAbs().maxCoeff() < 1e-3 &&
                            (f.q_start - plan->q_start).cwiseAbs().maxCoeff() < 1e-3);
          }
          if (seen) continue;
          stage = kStageWhole;
          why_not = context.candidate_filter(*plan);
          if (why_not.empty()) return *plan;
          found.push_back(std::move(*plan));
        }
      }
    }
  }
  note();
  throw PlanError(best_reason.failure, "no circular throw about " + joint.name + " works (" + std::to_string(failures) +
                  " candidate releases tried); the nearest: " + best_reason.reason);
}

}  // namespace

}  // namespace ringtoss
