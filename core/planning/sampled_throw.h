#pragma once
// The sampled strategy (the study's Algorithm 1): draw release positions near the robot, compute
// the release velocity for a chosen flight time, solve IK for the release and pre-release ring
// poses, extrapolate a throw start, then optimise a spline joint trajectory with NLopt under the
// start-pose, final-pose and final joint-velocity constraints and the joint limits. Reports how
// many optimisations were tried and how many met every constraint (the study's Drake solver: 0 of
// 28). Randomness only from std::mt19937_64 seeded with SampledThrowOptions::rng_seed.

#include <cstdint>

#include "core/planning/throw_plan.h"

namespace ringtoss {

struct SampledThrowOptions {
  int max_tries = 28;            // trajectory optimisations at most (the study's count)
  int max_samples = 500;         // release positions drawn at most
  // T of the release velocity v0 = (p_goal − p_r)/T − ½ g T. 0.36 s: close to a level release
  // from the release region (level T = 0.30–0.39 s from 0.70–1.00 m down to the 0.25 m peg top).
  // At 0.45 s the ring must leave rising at 0.5–1.2 m/s: in the default scene none of 5000 samples
  // (10 seeds) had a reachable release pose whose release joint velocity kept the limits (mostly
  // the elbow's 1.31 rad/s); at 0.36 s 20 of 20 seeds succeeded at their first optimisation.
  double flight_time_s = 0.36;
  double prerelease_step_s = 0.01;  // p_r' = p_r − 0.01 v_r (the study's pre-release)
  double extrapolation_k = 20.0;    // q_0 = q_r − k (q_r − q_r'); the guess lasts 0.01 k s
  std::uint64_t rng_seed = 1;
  double timeout_ms = 20000.0;   // wall-clock budget of the whole search
};

// Throws PlanError when no try succeeds (the message carries the stats); InputError for bad
// options. The returned plan has strategy kSampled and `sampled` filled.
ThrowPlan PlanSampledThrow(const ThrowContext& context, const SampledThrowOptions& options,
                           SampledThrowStats* stats_out = nullptr);

}  // namespace ringtoss
