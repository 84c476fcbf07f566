#include "core/planning/robust_release.h"

#include <optional>
#include <vector>

#include "core/errors.h"

namespace ringtoss {

TossPlan PlanRobustToss(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                        const TossPlanOptions& options, RobustPlanStats* stats) {
  // The candidates: the options narrowed to one release each, in the order the planner tries them.
  std::vector<TossPlanOptions> candidates;
  if (options.strategy == ThrowStrategy::kCircular) {
    for (double height_m : options.circular.release_heights_m) {
      for (double radius_m : options.circular.radii_m) {
        TossPlanOptions o = options;
        o.circular.release_heights_m = {height_m};
        o.circular.radii_m = {radius_m};
        candidates.push_back(std::move(o));
      }
    }
  } else {
    for (int k = 0; k < kRobustSampledSeeds; ++k) {
      TossPlanOptions o = options;
      o.sampled.rng_seed = options.sampled.rng_seed + static_cast<std::uint64_t>(k);
      candidates.push_back(std::move(o));
    }
  }
  // The first plan (it checks the start and plans the grasp the candidates share).
  const TossPlan first = PlanToss(scene, robot, q_start, options);
  std::optional<TossPlan> best;
  RobustPlanStats s;
  auto consider = [&](TossPlan plan, int index) {
    ++s.planned;
    const ReleaseMargin margin = PlanReleaseMargin(scene, robot, plan);
    if (!best || margin.timing_margin_s > s.margin.timing_margin_s) {
      best = std::move(plan);
      s.margin = margin;
      s.chosen = index;
    }
  };
  consider(first, -1);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    ++s.candidates;
    try {
      consider(PlanThrowAndAssemble(scene, robot, q_start, first.grasp, candidates[i]), static_cast<int>(i));
    } catch (const PlanError&) {
      // This release does not work: the others may.
    }
  }
  if (stats) *stats = s;
  return std::move(*best);
}

}  // namespace ringtoss
