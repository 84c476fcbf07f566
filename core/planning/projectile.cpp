#include "core/planning/projectile.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

void RequireFinite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw InputError(std::string("projectile: ") + what + " must be finite");
}

// Height of the release above the goal, measured against gravity.
double DropAlongGravity(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W, const Eigen::Vector3d& g_W) {
  RequireFinite(p_init_W, "release position");
  RequireFinite(p_goal_W, "goal position");
  RequireFinite(g_W, "gravity");
  const double g_mps2 = g_W.norm();
  if (g_mps2 == 0.0) throw InputError("projectile: a level release needs gravity (g = 0)");
  const double drop_m = (p_goal_W - p_init_W).dot(g_W) / g_mps2;
  if (!(drop_m > 0.0)) {
    throw PlanError(PlanFailure::kGoalTooHigh, "a level release must be above its goal: the release is " + ShortestText(-drop_m) +
                    " m from the goal's height along gravity (needs < 0)");
  }
  return drop_m;
}

}  // namespace

Eigen::Vector3d ReleaseVelocity(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                                const Eigen::Vector3d& g_W, double flight_time_s) {
  RequireFinite(p_init_W, "release position");
  RequireFinite(p_goal_W, "goal position");
  RequireFinite(g_W, "gravity");
  if (!std::isfinite(flight_time_s) || flight_time_s <= 0.0) {
    throw InputError("projectile: flight time must be > 0 s, got " + ShortestText(flight_time_s));
  }
  return (p_goal_W - p_init_W) / flight_time_s - 0.5 * g_W * flight_time_s;
}

Eigen::Vector3d DiscreteReleaseVelocity(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                                        const Eigen::Vector3d& g_W, double flight_time_s, double h_s) {
  if (!std::isfinite(h_s) || h_s <= 0.0) throw InputError("projectile: time step must be > 0 s, got " + ShortestText(h_s));
  return ReleaseVelocity(p_init_W, p_goal_W, g_W, flight_time_s) - 0.5 * g_W * h_s;
}

double LevelReleaseFlightTime(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                              const Eigen::Vector3d& g_W) {
  const double drop_m = DropAlongGravity(p_init_W, p_goal_W, g_W);
  return std::sqrt(2.0 * drop_m / g_W.norm());
}

double DiscreteLevelReleaseFlightTime(const Eigen::Vector3d& p_init_W, const Eigen::Vector3d& p_goal_W,
                                      const Eigen::Vector3d& g_W, double h_s) {
  if (!std::isfinite(h_s) || h_s <= 0.0) throw InputError("projectile: time step must be > 0 s, got " + ShortestText(h_s));
  const double drop_m = DropAlongGravity(p_init_W, p_goal_W, g_W);
  const double g_mps2 = g_W.norm();
  // ½ g T² + ½ g h T − Δz = 0, the positive root (in the cancellation-free form).
  const double b = 0.5 * g_mps2 * h_s;
  const double disc = b * b + 2.0 * g_mps2 * drop_m;
  return 2.0 * drop_m / (b + std::sqrt(disc));
}

LandingPrediction PredictLanding(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& v0_W, const Eigen::Vector3d& g_W,
                                 double h_s, const Eigen::Vector3d& p_goal_W, double max_time_s) {
  LandingPrediction prediction;
  prediction.crossing = PredictDescendingCrossing(p0_W, v0_W, g_W, h_s, p_goal_W.z(), max_time_s);
  prediction.landing_error_m = prediction.crossing ? (prediction.crossing->p_W - p_goal_W).norm()
                                                   : std::numeric_limits<double>::quiet_NaN();
  return prediction;
}

}  // namespace ringtoss
