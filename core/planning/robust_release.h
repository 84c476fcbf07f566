#pragma once
// plan --robust: among the releases that hit, the one with the largest timing margin
// (release_margin.h). Every candidate release the strategy would try is planned on its own as a
// whole toss — the circular throw's (release height, circle radius) pairs, the sampled throw's
// searches from kRobustSampledSeeds seeds — and the plan whose margin in ms of release timing is
// the largest is kept (the first of equals: the default plan's when it is the best). Costs one
// whole plan per candidate that plans.

#include <Eigen/Core>

#include "core/model/robot_model.h"
#include "core/planning/release_margin.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

inline constexpr int kRobustSampledSeeds = 4;

struct RobustPlanStats {
  int candidates = 0;  // tried
  int planned = 0;     // that gave a whole toss
  int chosen = -1;     // the kept one's place among the candidates (0-based); -1: the default plan
  ReleaseMargin margin;
};

// Throws the first candidate's PlanError when none plans.
TossPlan PlanRobustToss(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                        const TossPlanOptions& options, RobustPlanStats* stats = nullptr);

}  // namespace ringtoss
