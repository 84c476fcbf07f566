#include "core/flight/air_flight.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/math/free_rotation.h"

namespace ringtoss {
namespace {

constexpr double kMaxSteps = 1e7;

std::string Num(double value, const char* format = "%.6g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

void CheckStep(double h_s) {
  if (!std::isfinite(h_s) || h_s <= 0.0) throw InputError("air flight: time step must be > 0, got " + Num(h_s));
}

int StepsWithin(double max_time_s, double h_s) {
  CheckStep(h_s);
  if (!std::isfinite(max_time_s) || max_time_s < 0.0) {
    throw InputError("air flight: max time must be >= 0, got " + Num(max_time_s));
  }
  if (max_time_s / h_s > kMaxSteps) {
    throw InputError("air flight: max time / time step must be <= 1e7, got " + Num(max_time_s / h_s));
  }
  return static_cast<int>(std::floor(max_time_s / h_s)) + 1;
}

Eigen::Matrix3d InertiaW(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& I_B) {
  return R_WB * I_B.asDiagonal() * R_WB.transpose();
}

}  // namespace

FreeBodyState StepAirFlight(const AirSettings& air, const AirBody& body, const FreeBodyState& state,
                            const Eigen::Vector3d& g_W, double h_s) {
  CheckStep(h_s);
  if (!body.I_B_kgm2.allFinite() || body.I_B_kgm2.minCoeff() <= 0.0) {
    throw InputError("air flight: the body's principal inertia must be finite and > 0");
  }
  const AirWrench wrench = ComputeAirWrench(air, body, state, g_W);
  const Eigen::Matrix3d R = state.X_WB.linear();
  const Eigen::Vector3d L_W = InertiaW(R, body.I_B_kgm2) * state.w_WB + wrench.torque_W_Nm * h_s;
  FreeBodyState next;
  next.v_WB = state.v_WB + (g_W + wrench.force_W_N / body.mass_kg) * h_s;
  const Eigen::Matrix3d R_next = RotateFreely(R, L_W, body.I_B_kgm2, h_s);
  next.X_WB.linear() = R_next;
  next.X_WB.translation() = state.X_WB.translation() + next.v_WB * h_s;
  next.w_WB = InertiaW(R_next, body.I_B_kgm2.cwiseInverse()) * L_W;
  return next;
}

std::vector<FreeBodyState> AirFlightStates(const AirSettings& air, const AirBody& body, const FreeBodyState& start,
                                           const Eigen::Vector3d& g_W, double h_s, int steps) {
  if (steps < 0) throw InputError("air flight: steps must be >= 0, got " + std::to_string(steps));
  StepsWithin(steps * h_s, h_s);
  std::vector<FreeBodyState> states{start};
  states.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k < steps; ++k) states.push_back(StepAirFlight(air, body, states.back(), g_W, h_s));
  return states;
}

std::optional<HeightCrossing> PredictAirCrossing(const AirSettings& air, const AirBody& body,
                                                 const FreeBodyState& start, const Eigen::Vector3d& g_W, double h_s,
                                                 double z_m, double max_time_s) {
  if (!std::isfinite(z_m)) throw InputError("air flight: crossing height must be finite");
  const int k_max = StepsWithin(max_time_s, h_s);
  FreeBodyState before = start;
  for (int k = 1; k <= k_max; ++k) {
    const FreeBodyState after = StepAirFlight(air, body, before, g_W, h_s);
    const double above = before.X_WB.translation().z() - z_m;
    const double below = after.X_WB.translation().z() - z_m;
    if (above >= 0.0 && below < 0.0) {
      const double alpha = above / (above - below);
      HeightCrossing crossing;
      crossing.step = k;
      crossing.t_s = (k - 1 + alpha) * h_s;
      if (crossing.t_s > max_time_s) return std::nullopt;
      crossing.v_W = after.v_WB;
      crossing.p_W = before.X_WB.translation() + (alpha * h_s) * after.v_WB;
      crossing.p_W.z() = z_m;
      return crossing;
    }
    before = after;
  }
  return std::nullopt;
}

Eigen::Vector3d AirFlightPositionAt(const AirSettings& air, const AirBody& body, const FreeBodyState& start,
                                    const Eigen::Vector3d& g_W, double h_s, double t_s) {
  const int k_max = StepsWithin(t_s, h_s);
  const int n = std::min(static_cast<int>(std::floor(t_s / h_s)), k_max - 1);
  const double alpha = t_s / h_s - n;
  FreeBodyState state = start;
  for (int k = 0; k < n; ++k) state = StepAirFlight(air, body, state, g_W, h_s);
  const FreeBodyState next = StepAirFlight(air, body, state, g_W, h_s);
  return state.X_WB.translation() + (alpha * h_s) * next.v_WB;
}

namespace {

// The shooting problem as u ↦ residual: v0 = base·u, residual = the miss along the solved axes.
struct Shot {
  bool crossed = false;
  HeightCrossing crossing;
  Eigen::VectorXd residual;
};

class Shooter {
 public:
  Shooter(const AirSettings& air, const AirBody& body, const ShootingProblem& problem, const Eigen::Vector3d& g_W,
          double h_s)
      : air_(air), body_(body), problem_(problem), g_W_(g_W), h_s_(h_s) {
    const Eigen::Vector3d up = -g_W.normalized();
    const Eigen::Vector3d to_goal = problem.p_goal_W - problem.release.X_WB.translation();
    const Eigen::Vector3d along = to_goal - up * up.dot(to_goal);
    switch (problem.rule) {
      case ReleaseRule::kLevel: {
        if (along.norm() < 1e-12) throw InputError("shooting: a level release needs a goal off the vertical through it");
        const Eigen::Vector3d e1 = along.normalized();
        basis_.resize(3, 2);
        basis_ << e1, up.cross(e1);
        axes_ = basis_;
        break;
      }
      case ReleaseRule::kFixedDirection: {
        const Eigen::Vector3d d = problem.direction_W.normalized();
        const Eigen::Vector3d d_h = d - up * up.dot(d);
        if (d_h.norm() < 1e-9) throw InputError("shooting: the release direction must not be vertical");
        basis_ = d;
        axes_ = d_h.normalized();
        break;
      }
      case ReleaseRule::kFixedFlightTime:
        if (!std::isfinite(problem.flight_time_s) || problem.flight_time_s <= 0.0) {
          throw InputError("shooting: the flight time must be > 0 s, got " + Num(problem.flight_time_s));
        }
        basis_ = Eigen::Matrix3d::Identity();
        axes_ = basis_;
        break;
    }
  }

  const Eigen::MatrixXd& basis() const { return basis_; }

  Shot Fly(const Eigen::VectorXd& u) const {
    FreeBodyState start = problem_.release;
    start.v_WB = basis_ * u;
    Shot shot;
    if (problem_.rule == ReleaseRule::kFixedFlightTime) {
      shot.crossed = true;
      shot.crossing.t_s = problem_.flight_time_s;
      shot.crossing.p_W = AirFlightPositionAt(air_, body_, start, g_W_, h_s_, problem_.flight_time_s);
    } else {
      const auto crossing =
          PredictAirCrossing(air_, body_, start, g_W_, h_s_, problem_.p_goal_W.z(), problem_.max_time_s);
      if (!crossing) return shot;
      shot.crossed = true;
      shot.crossing = *crossing;
    }
    shot.residual = axes_.transpose() * (shot.crossing.p_W - problem_.p_goal_W);
    return shot;
  }

  // The vacuum's release (the exact parabola; the air and the step change it little).
  Eigen::VectorXd VacuumGuess() const {
    const double g = g_W_.norm();
    const Eigen::Vector3d up = -g_W_.normalized();
    const Eigen::Vector3d to_goal = problem_.p_goal_W - problem_.release.X_WB.translation();
    const double rise = up.dot(to_goal);
    switch (problem_.rule) {
      case ReleaseRule::kLevel: {
        if (rise >= 0.0) {
          throw PlanError(PlanFailure::kGoalTooHigh, "a level release must be above its goal: it is " + Num(-rise, "%.4f") + " m above it");
        }
        const double T = std::sqrt(-2.0 * rise / g);
        return basis_.transpose() * (to_goal - up * rise) / T;
      }
      case ReleaseRule::kFixedDirection: {
        // Range x and rise z along the direction at elevation θ: s² = g x² / (2 cos²θ (x tanθ − z)).
        const Eigen::Vector3d d = problem_.direction_W.normalized();
        const double x = axes_.col(0).dot(to_goal);
        const double cos_theta = axes_.col(0).dot(d);
        const double tan_theta = up.dot(d) / cos_theta;
        const double lift = x * tan_theta - rise;
        if (x <= 0.0 || lift <= 0.0) {
          throw PlanError(PlanFailure::kOutOfReach, "the goal cannot be reached along the release direction even in vacuum (range " +
                          Num(x, "%.4f") + " m, rise " + Num(rise, "%.4f") + " m)");
        }
        Eigen::VectorXd u(1);
        u(0) = std::sqrt(g * x * x / (2.0 * cos_theta * cos_theta * lift));
        return u;
      }
      case ReleaseRule::kFixedFlightTime: {
        const double T = problem_.flight_time_s;
        return to_goal / T - 0.5 * g_W_ * (T + h_s_);
      }
    }
    return Eigen::VectorXd();
  }

 private:
  const AirSettings& air_;
  const AirBody& body_;
  const ShootingProblem& problem_;
  Eigen::Vector3d g_W_;
  double h_s_;
  Eigen::MatrixXd basis_;  // 3 × unknowns: v0 = basis·u
  Eigen::MatrixXd axes_;   // 3 × unknowns: residual = axesᵀ·(crossing − goal)
};

}  // namespace

ShootingSolution SolveReleaseThroughAir(const AirSettings& air, const AirBody& body, const ShootingProblem& problem,
                                        const Eigen::Vector3d& g_W, double h_s) {
  CheckStep(h_s);
  if (!g_W.allFinite() || g_W.norm() <= 0.0) throw InputError("shooting: gravity must be finite and nonzero");
  if (!problem.p_goal_W.allFinite() || !problem.release.X_WB.matrix().allFinite() ||
      !problem.release.w_WB.allFinite() || !problem.direction_W.allFinite() || problem.direction_W.norm() == 0.0) {
    throw InputError("shooting: the release, goal and direction must be finite (direction nonzero)");
  }
  if (!(problem.max_speed_mps > 0.0) || !(problem.tolerance_m > 0.0) || problem.max_iterations < 1) {
    throw InputError("shooting: max speed and tolerance must be > 0, iterations >= 1");
  }
  const Shooter shooter(air, body, problem, g_W, h_s);
  const std::string thrown = "the thrown body";
  auto check_speed = [&](const Eigen::VectorXd& u) {
    const double speed = (shooter.basis() * u).norm();
    if (!(speed <= problem.max_speed_mps)) {
      throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: " + thrown + " would need a release faster than " +
                      Num(problem.max_speed_mps) + " m/s");
    }
  };
  auto fly = [&](const Eigen::VectorXd& u) {
    Shot shot = shooter.Fly(u);
    if (!shot.crossed) {
      throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: released at " + Num((shooter.basis() * u).norm(), "%.3f") +
                      " m/s, " + thrown + " does not come down through the goal's height within " +
                      Num(problem.max_time_s) + " s (is it lighter than the air it displaces?)");
    }
    return shot;
  };

  const Eigen::VectorXd u0 = shooter.VacuumGuess();
  check_speed(u0);
  const NewtonShooting newton = SolveShooting(
      [&](const Eigen::VectorXd& u) {
        check_speed(u);
        return fly(u).residual;
      },
      u0, problem.tolerance_m, problem.max_iterations);
  const Shot shot = fly(newton.u);
  if (!newton.converged) {
    throw PlanError(PlanFailure::kAirUnreachable, "the air makes the goal unreachable: shooting did not converge (the nearest crossing is " +
                    Num((shot.crossing.p_W - problem.p_goal_W).norm(), "%.3g") + " m from the goal)");
  }
  ShootingSolution solution;
  solution.v0_W = shooter.basis() * newton.u;
  solution.crossing = shot.crossing;
  solution.miss_m = (shot.crossing.p_W - problem.p_goal_W).norm();
  solution.iterations = newton.iterations;
  return solution;
}

AirFlightTerms SummarizeAirFlight(const AirSettings& air, const AirBody& body, const std::vector<FreeBodyState>& states,
                                  const Eigen::Vector3d& g_W) {
  if (states.empty()) throw InputError("air flight: no states to sum up");
  AirFlightTerms terms;
  const Eigen::Vector3d buoyancy_W = air.enabled ? Eigen::Vector3d(-air.density_kg_m3 * body.volume_m3 * g_W)
                                                 : Eigen::Vector3d::Zero();
  terms.buoyancy_N = buoyancy_W.norm();
  for (std::size_t k = 0; k < states.size(); ++k) {
    const AirWrench wrench = ComputeAirWrench(air, body, states[k], g_W);
    const Eigen::Vector3d aero_W = wrench.force_W_N - buoyancy_W;
    const double speed = states[k].v_WB.norm();
    const Eigen::Vector3d along = speed > 0.0 ? Eigen::Vector3d(states[k].v_WB / speed) : Eigen::Vector3d::Zero();
    const double drag_N = -aero_W.dot(along);
    const double lift_N = (aero_W + drag_N * along).norm();
    const double torque_Nm = wrench.torque_W_Nm.norm();
    if (k == 0) {
      terms.drag_at_release_N = drag_N;
      terms.lift_at_release_N = lift_N;
      terms.torque_at_release_Nm = torque_Nm;
    }
    terms.peak_drag_N = std::max(terms.peak_drag_N, drag_N);
    terms.peak_lift_N = std::max(terms.peak_lift_N, lift_N);
    terms.peak_torque_Nm = std::max(terms.peak_torque_Nm, torque_Nm);
  }
  return terms;
}

NewtonShooting SolveShooting(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& miss, Eigen::VectorXd u0,
                             double tolerance, int max_iterations) {
  if (!(tolerance > 0.0) || max_iterations < 1 || u0.size() < 1 || !u0.allFinite()) {
    throw InputError("shooting: tolerance must be > 0, iterations >= 1, the start finite");
  }
  NewtonShooting result;
  result.u = std::move(u0);
  result.miss = miss(result.u);
  const int n = static_cast<int>(result.u.size());
  if (result.miss.size() != n) throw InputError("shooting: the miss must have as many components as the unknowns");
  for (int iteration = 0; iteration <= max_iterations; ++iteration) {
    result.iterations = iteration;
    if (result.miss.norm() <= tolerance) {
      result.converged = true;
      return result;
    }
    if (iteration == max_iterations) break;
    // Central differences: the crossing is smooth in u within a step count, continuous across.
    Eigen::MatrixXd J(n, n);
    const double delta = 1e-6 * std::max(1.0, result.u.norm());
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd du = Eigen::VectorXd::Zero(n);
      du(j) = delta;
      J.col(j) = (miss(result.u + du) - miss(result.u - du)) / (2.0 * delta);
    }
    const Eigen::VectorXd step = J.fullPivLu().solve(result.miss);
    if (!step.allFinite()) break;
    double scale = 1.0;
    for (int halving = 0; halving < 20; ++halving, scale *= 0.5) {
      const Eigen::VectorXd trial = result.u - scale * step;
      Eigen::VectorXd next = miss(trial);
      if (next.norm() < result.miss.norm() || halving == 19) {
        result.u = trial;
        result.miss = std::move(next);
        break;
      }
    }
  }
  return result;
}

}  // namespace ringtoss
