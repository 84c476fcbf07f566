#include "core/planning/release_margin.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/planning/thrown_flight.h"

namespace ringtoss {
namespace {

double Tilt(const Eigen::Matrix3d& R_W, const Eigen::Vector3d& up_W) {
  return std::acos(std::clamp(std::abs(R_W.col(2).dot(up_W)), 0.0, 1.0));
}

// The planner's own landing prediction (thrown_flight.h: the discrete flight, through the scene's
// air when it is on; in vacuum PredictLanding bit for bit).
LandingPrediction Predict(const ThrownFlight& flight, const ReleaseSample& s, const Eigen::Vector3d& v_W,
                          const Eigen::Vector3d& p_goal_W) {
  ReleaseState release;
  release.X_WH.linear() = s.R_W;
  release.X_WH.translation() = s.p_W;
  release.v_W = v_W;
  release.w_W = s.w_W;
  return PredictThrownLanding(flight, release, p_goal_W);
}

// Landing point (the crossing of the goal's height); nullopt when it never comes down through it.
std::optional<Eigen::Vector3d> Landing(const ThrownFlight& flight, const ReleaseSample& s, const Eigen::Vector3d& v_W,
                                       const Eigen::Vector3d& p_goal_W) {
  const LandingPrediction l = Predict(flight, s, v_W, p_goal_W);
  if (!l.crossing) return std::nullopt;
  return l.crossing->p_W;
}

double Ratio(double margin, double sensitivity) {
  if (sensitivity > 0.0) return margin / sensitivity;
  return margin >= 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

double TiltedTolerance(const Scene& scene, double tilt_rad) {
  const double hole_m = scene.ring.major_radius_m - scene.ring.minor_radius_m;
  const double seen_m = hole_m * std::cos(tilt_rad) - scene.ring.minor_radius_m * std::sin(tilt_rad);
  return std::max(0.0, seen_m - scene.peg.radius_m);
}

ReleaseMargin ComputeReleaseMargin(const Scene& scene, const std::function<ReleaseSample(double)>& state_at,
                                   const Eigen::Vector3d& p_goal_W) {
  const ThrownFlight flight = MakeThrownFlight(scene);
  const ReleaseSample s0 = state_at(0.0);
  const LandingPrediction l0 =
      Predict(flight, s0, s0.v_W, p_goal_W);
  if (!l0.crossing) throw PlanError(PlanFailure::kOther, "the release never comes down through the goal's height");
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  ReleaseMargin m;
  m.hole_clearance_m = scene.ring.major_radius_m - scene.ring.minor_radius_m - scene.peg.radius_m;
  // Turning at the release's angular velocity until the crossing (free of torque; the precession
  // of a non-principal spin is left out).
  const double turn_rad = s0.w_W.norm() * l0.crossing->t_s;
  const Eigen::Matrix3d R_cross =
      turn_rad > 0.0 ? Eigen::AngleAxisd(turn_rad, s0.w_W.normalized()).toRotationMatrix() * s0.R_W : s0.R_W;
  m.tilt_rad = Tilt(R_cross, up_W);
  m.tolerance_m = TiltedTolerance(scene, m.tilt_rad);
  m.planned_error_m = l0.landing_error_m;
  m.landing_margin_m = m.tolerance_m - m.planned_error_m;

  const Eigen::Vector3d L0 = l0.crossing->p_W;
  // Timing: the worse one-sided slope (the hand accelerates before the release, drops away after).
  double timing = 0.0;
  for (double dt : {kMarginTimeStep_s, -kMarginTimeStep_s}) {
    const ReleaseSample s = state_at(dt);
    const std::optional<Eigen::Vector3d> L = Landing(flight, s, s.v_W, p_goal_W);
    timing = std::max(timing, L ? (*L - L0).norm() / kMarginTimeStep_s : std::numeric_limits<double>::infinity());
  }
  m.timing_sensitivity_m_per_s = timing;
  // Velocity: central differences per axis, the Jacobian's largest singular value.
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  bool all_land = true;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d dv = kMarginVelocityStep_mps * Eigen::Vector3d::Unit(i);
    const std::optional<Eigen::Vector3d> plus = Landing(flight, s0, s0.v_W + dv, p_goal_W);
    const std::optional<Eigen::Vector3d> minus = Landing(flight, s0, s0.v_W - dv, p_goal_W);
    if (!plus || !minus) {
      all_land = false;
      break;
    }
    J.col(i) = (*plus - *minus) / (2 * kMarginVelocityStep_mps);
  }
  m.velocity_sensitivity_s =
      all_land ? Eigen::JacobiSVD<Eigen::Matrix3d>(J).singularValues()(0) : std::numeric_limits<double>::infinity();
  m.timing_margin_s = Ratio(m.landing_margin_m, m.timing_sensitivity_m_per_s);
  m.velocity_margin_mps = Ratio(m.landing_margin_m, m.velocity_sensitivity_s);
  return m;
}

ReleaseMargin PlanReleaseMargin(const Scene& scene, const RobotModel& robot, const TossPlan& plan) {
  const ThrowContext context = MakeThrowContext(scene, robot, plan.grasp, plan.throw_plan.grasp_style);
  const JointTrajectory trajectory = plan.Trajectory(robot);
  auto state_at = [&](double dt_s) {
    const JointSample sample = trajectory.Sample(plan.release_time_s + dt_s);
    Eigen::VectorXd q = plan.throw_plan.q_release;
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
    for (std::size_t i = 0; i < plan.arm_q_indices.size(); ++i) {
      q(plan.arm_q_indices[i]) = sample.q(static_cast<Eigen::Index>(i));
      qd(plan.arm_q_indices[i]) = sample.qd(static_cast<Eigen::Index>(i));
    }
    const Eigen::Isometry3d X_WHeld = HeldPoseInHand(context, q);
    const FrameVelocity V = HeldVelocityInHand(context, q, qd);
    return ReleaseSample{.p_W = X_WHeld.translation(), .v_W = V.v_W, .w_W = V.w_W, .R_W = X_WHeld.linear()};
  };
  return ComputeReleaseMargin(scene, state_at, plan.p_goal_W);
}

}  // namespace ringtoss
