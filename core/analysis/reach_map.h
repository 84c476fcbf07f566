#pragma once
// The reach map: which goal positions each throw strategy can hit within the joint limits. The
// target (the peg; in game peg_into_ring, the ring) is moved over a polar grid around the robot
// base at its own height, and for every cell and strategy the whole toss is planned (the grasp,
// which does not depend on the target, once for all cells). A cell is reachable by a strategy when
// the plan keeps every joint limit and its predicted landing (the planned discrete flight's
// crossing of the goal's height) lies within hit_tolerance_m of the goal. Otherwise the cell keeps
// the planner's reason, and a short category of it. Cells run in parallel (ParallelFor), each on
// its own copy of the scene: the map does not depend on the thread count.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/parallel/parallel_work.h"
#include "core/model/robot_model.h"
#include "core/planning/throw_envelope.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

// Distance from the robot base's vertical axis (m) and azimuth about it from the base's +x (rad).
struct ReachGrid {
  double distance_min_m = 0.3;
  double distance_max_m = 1.3;
  int distance_steps = 11;
  double azimuth_min_rad = 0.0;
  double azimuth_max_rad = 0.0;
  int azimuth_steps = 1;
};

// The default grid: 0.3 to 1.3 m every 0.1 m, the scene's target azimuth ± 60° every 20°.
ReachGrid DefaultReachGrid(const Scene& scene);
// The same with its distances out to the throwing envelope's bound at the target's azimuth
// (throw_envelope.h, default options), rounded up to the 0.1 m step.
ReachGrid DefaultReachGrid(const Scene& scene, const RobotModel& robot);
// Throws InputError for a grid that is not finite, has min > max, steps < 1 (or > 200), a range
// with one step whose ends differ, or distances <= 0.
void ValidateReachGrid(const ReachGrid& grid);
// The cell's value of step i of n over [min, max] (min when n == 1).
double GridValue(double min, double max, int steps, int i);

struct ReachOptions {
  ReachGrid grid;
  std::vector<ThrowStrategy> strategies = {ThrowStrategy::kCircular, ThrowStrategy::kSampled};
  TossPlanOptions plan;            // strategy is set per column; the rest as given
  double hit_tolerance_m = 0.001;  // predicted landing to the goal
  // The throwing envelope's bound is computed over the grid's azimuths (every 5° or finer, half a
  // step beyond each end) for the map's drawing; false: not computed.
  bool envelope = true;
  ThrowEnvelopeOptions envelope_options;
};

// The sampled planner's options for a reach map: fewer tries and samples than a single plan (a
// far cell would otherwise spend all 28 optimisations) and no wall-clock budget, so that the
// result does not depend on the machine's load.
SampledThrowOptions ReachSampledOptions();

struct ReachResult {
  bool reachable = false;
  std::string category;  // "ok", "breaks a limit", "landing miss", "not run", or PlanFailureName
  std::string reason;    // the planner's message ("" when reachable)
  double landing_error_m = 0.0;  // planned; NaN without a plan or a crossing
};

struct ReachCell {
  double distance_m = 0.0;
  double azimuth_rad = 0.0;
  Eigen::Vector3d p_target_W = Eigen::Vector3d::Zero();  // the target's frame origin in this cell
  std::vector<ReachResult> results;                     // one per strategy, in ReachMap::strategies order
};

struct ReachMap {
  ReachGrid grid;
  std::vector<ThrowStrategy> strategies;
  double hit_tolerance_m = 0.0;
  Eigen::Vector3d p_base_W = Eigen::Vector3d::Zero();
  double base_yaw_rad = 0.0;
  std::vector<ReachCell> cells;  // azimuth-major: cell (i_az, i_d) at i_az * distance_steps + i_d
  bool cancelled = false;        // work stopped early: cells not run have category "not run"
  // The throwing envelope's bound at increasing azimuths over the grid (every grid azimuth among
  // them); empty when not asked for (ReachOptions::envelope).
  std::vector<EnvelopeBound> envelope;
  int Reachable(std::size_t strategy_index) const;
};

// Plans the grasp once (PlanError if it fails: then no cell is reachable), then every cell.
ReachMap ComputeReachMap(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                         const ReachOptions& options, const WorkControl& control = {});

}  // namespace ringtoss
