#pragma once
// The figures of the experiments, built on core/plot/chart.h: the slip margin along a plan (with
// the simulated slip beside it), a sweep's outcome per value, and the trials' targets and their
// landing errors.

#include "core/analysis/slip_analysis.h"
#include "core/execution/toss_execution.h"
#include "core/experiments/sweep.h"
#include "core/experiments/trials.h"
#include "core/plot/chart.h"
#include "core/scene/scene.h"

namespace ringtoss::plot {

// Panel 0: the margin (1 - the combined demand/capacity check) over plan time, slip predicted
// below 0; an infinite demand (no capacity at all) is drawn as a shaded stretch. Panel 1: each
// component's demand over capacity. Panel 2 (with an execution): the slip the simulation shows,
// the ring's displacement (mm) and turn (deg) relative to the hand.
Figure SlipFigure(const SlipAnalysis& analysis, const ExecutionReport* execution);

// Panel 0: the landing error (mm) per value, on target and missed apart; panel 1: the largest
// slip (mm) and turn (deg) in the grasp. A profile sweep puts its profiles side by side.
Figure SweepFigure(const SweepResult& sweep);

// Panel 0, top-down: the robot base and every target, coloured by its outcome; panel 1: the
// landing errors' histogram (LandingHistogramEdges_m bins).
Figure TrialsFigure(const Scene& scene, const TrialsResult& trials);

}  // namespace ringtoss::plot
