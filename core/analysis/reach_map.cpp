#include "core/analysis/reach_map.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/flight/flight.h"
#include "core/errors.h"
#include "core/planning/grasp_plan.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

double BaseYaw(const Scene& scene) {
  const Eigen::Vector3d x = scene.robot.X_WBase.linear().col(0);
  return std::atan2(x.y(), x.x());
}

Eigen::Vector3d TargetOrigin(const Scene& scene) {
  return scene.game == Game::kPegIntoRing ? Eigen::Vector3d(scene.ring.X_WRing.translation())
                                          : Eigen::Vector3d(scene.peg.X_WCylinder.translation());
}

}  // namespace

ReachGrid DefaultReachGrid(const Scene& scene) {
  ReachGrid grid;
  const Eigen::Vector3d rel = TargetOrigin(scene) - scene.robot.X_WBase.translation();
  const double azimuth = std::atan2(rel.y(), rel.x()) - BaseYaw(scene);
  // Whole degrees, so the table's azimuths are round.
  const double centre_deg = std::round(std::remainder(azimuth, 2.0 * std::numbers::pi) / kRadPerDeg);
  grid.azimuth_min_rad = (centre_deg - 60.0) * kRadPerDeg;
  grid.azimuth_max_rad = (centre_deg + 60.0) * kRadPerDeg;
  grid.azimuth_steps = 7;
  return grid;
}

ReachGrid DefaultReachGrid(const Scene& scene, const RobotModel& robot) {
  ReachGrid grid = DefaultReachGrid(scene);
  const double centre = 0.5 * (grid.azimuth_min_rad + grid.azimuth_max_rad);
  const double bound_m =
      ComputeThrowEnvelope(robot, SceneEnvelopeProblem(scene, robot), {centre}).bounds.front().bound_m;
  const double step_m = 0.1;
  const int steps = static_cast<int>(std::ceil((bound_m - grid.distance_min_m) / step_m - 1e-9)) + 1;
  grid.distance_steps = std::clamp(steps, 2, 200);
  grid.distance_max_m = grid.distance_min_m + step_m * (grid.distance_steps - 1);
  return grid;
}

void ValidateReachGrid(const ReachGrid& g) {
  auto range = [](double min, double max, int steps, const char* what) {
    if (!std::isfinite(min) || !std::isfinite(max)) throw InputError(std::string("reach grid: ") + what + " must be finite");
    if (min > max) throw InputError(std::string("reach grid: ") + what + " MIN must be <= MAX");
    if (steps < 1 || steps > 200) throw InputError(std::string("reach grid: ") + what + " STEPS must be 1 to 200");
    if (steps == 1 && min != max) {
      throw InputError(std::string("reach grid: ") + what + " with 1 step needs MIN == MAX");
    }
  };
  range(g.distance_min_m, g.distance_max_m, g.distance_steps, "distance");
  range(g.azimuth_min_rad, g.azimuth_max_rad, g.azimuth_steps, "azimuth");
  if (!(g.distance_min_m > 0.0)) throw InputError("reach grid: distances must be > 0 m");
  if (g.azimuth_max_rad - g.azimuth_min_rad > 2.0 * std::numbers::pi + 1e-9) {
    throw InputError("reach grid: the azimuth range must be at most 360 deg");
  }
}

double GridValue(double min, double max, int steps, int i) {
  return steps == 1 ? min : min + (max - min) * i / (steps - 1);
}

SampledThrowOptions ReachSampledOptions() {
  SampledThrowOptions o;
  o.max_tries = 4;
  o.max_samples = 150;
  o.timeout_ms = 1e12;
  return o;
}

int ReachMap::Reachable(std::size_t strategy_index) const {
  int n = 0;
  for (const ReachCell& c : cells) n += strategy_index < c.results.size() && c.results[strategy_index].reachable;
  return n;
}

ReachMap ComputeReachMap(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                         const ReachOptions& options, const WorkControl& control) {
  ValidateReachGrid(options.grid);
  if (options.strategies.empty()) throw InputError("reach map: no strategy to try");
  if (!(options.hit_tolerance_m > 0.0) || !std::isfinite(options.hit_tolerance_m)) {
    throw InputError("reach map: the hit tolerance must be > 0 m");
  }
  ReachMap map;
  map.grid = options.grid;
  map.strategies = options.strategies;
  map.hit_tolerance_m = options.hit_tolerance_m;
  map.p_base_W = scene.robot.X_WBase.translation();
  map.base_yaw_rad = BaseYaw(scene);
  const ReachGrid& g = options.grid;
  const Eigen::Vector3d p_target0_W = TargetOrigin(scene);
  for (int ia = 0; ia < g.azimuth_steps; ++ia) {
    for (int id = 0; id < g.distance_steps; ++id) {
      ReachCell cell;
      cell.distance_m = GridValue(g.distance_min_m, g.distance_max_m, g.distance_steps, id);
      cell.azimuth_rad = GridValue(g.azimuth_min_rad, g.azimuth_max_rad, g.azimuth_steps, ia);
      const double world_azimuth = cell.azimuth_rad + map.base_yaw_rad;
      cell.p_target_W = Eigen::Vector3d(map.p_base_W.x() + cell.distance_m * std::cos(world_azimuth),
                                        map.p_base_W.y() + cell.distance_m * std::sin(world_azimuth), p_target0_W.z());
      cell.results.assign(options.strategies.size(), ReachResult{false, "not run", "", std::nan("")});
      map.cells.push_back(std::move(cell));
    }
  }

  if (options.envelope) {
    // Every grid azimuth, each interval cut to 5° or less, and half a step (5° alone) beyond the ends.
    const double max_step = 5.0 * kRadPerDeg;
    std::vector<double> azimuths;
    const double half = g.azimuth_steps > 1 ? 0.5 * (g.azimuth_max_rad - g.azimuth_min_rad) / (g.azimuth_steps - 1) : max_step;
    auto span = [&](double a0, double a1, bool last) {
      const int pieces = std::max(1, static_cast<int>(std::ceil((a1 - a0) / max_step - 1e-9)));
      for (int k = 0; k < pieces + (last ? 1 : 0); ++k) azimuths.push_back(a0 + (a1 - a0) * k / pieces);
    };
    span(g.azimuth_min_rad - half, g.azimuth_min_rad, false);
    for (int ia = 0; ia + 1 < g.azimuth_steps; ++ia) {
      span(GridValue(g.azimuth_min_rad, g.azimuth_max_rad, g.azimuth_steps, ia),
           GridValue(g.azimuth_min_rad, g.azimuth_max_rad, g.azimuth_steps, ia + 1), false);
    }
    span(g.azimuth_max_rad, g.azimuth_max_rad + half, true);
    map.envelope = ComputeThrowEnvelope(robot, SceneEnvelopeProblem(scene, robot), azimuths, options.envelope_options).bounds;
  }

  // The grasp depends on the thrown object and the platform only: plan it once.
  const GraspPlan grasp = PlanGrasp(scene, robot, q_start, options.plan.grasp);

  const std::size_t columns = options.strategies.size();
  const ParallelOutcome outcome = ParallelFor(
      map.cells.size() * columns,
      [&](std::size_t task) {
        ReachCell& cell = map.cells[task / columns];
        ReachResult& result = cell.results[task % columns];
        Scene moved = scene;
        if (scene.game == Game::kPegIntoRing) {
          moved.ring.X_WRing.translation() = cell.p_target_W;
        } else {
          moved.peg.X_WCylinder.translation() = cell.p_target_W;
        }
        TossPlanOptions plan_options = options.plan;
        plan_options.strategy = options.strategies[task % columns];
        try {
          const TossPlan plan = PlanThrowAndAssemble(moved, robot, q_start, grasp, plan_options);
          result.landing_error_m = plan.predicted.landing_error_m;
          if (plan.limit_violation) {
            result.category = "breaks a limit";
            result.reason = "the plan breaks a limit: " + DescribeLimitViolation(*plan.limit_violation, robot);
          } else if (!(plan.predicted.landing_error_m <= options.hit_tolerance_m)) {
            result.category = "landing miss";
            result.reason = "the predicted landing is " + FixedText(plan.predicted.landing_error_m, 6) +
                            " m from the goal (tolerance " + FixedText(options.hit_tolerance_m, 6) + " m)";
          } else {
            result.reachable = true;
            result.category = "ok";
          }
        } catch (const PlanError& e) {
          result.reason = e.what();
          result.category = PlanFailureName(e.failure());
        }
      },
      control);
  map.cancelled = outcome.cancelled;
  // A task that threw something other than a PlanError (a bug or bad options) is not a cell result.
  for (std::size_t i = 0; i < outcome.errors.size(); ++i) {
    if (outcome.errors[i]) std::rethrow_exception(outcome.errors[i]);
  }
  return map;
}

}  // namespace ringtoss
