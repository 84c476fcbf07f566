#pragma once
// Trials over random scenes: the target (the peg, or the ring in peg_into_ring) placed uniformly
// at random in a band around the robot base, one toss each, in parallel; the success rate with a
// 95 % Wilson interval and the landing errors' distribution. Each trial draws from a random
// stream of its own, seeded from the run's seed and the trial's index, so a trial's scene does not
// depend on the thread count, on which other trials run (shards) or on their order.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include "core/parallel/parallel_work.h"
#include "core/experiments/perturbation.h"
#include "core/experiments/sweep.h"
#include "core/experiments/toss_trial.h"

namespace ringtoss {

// A sector around the robot base's vertical axis, at the target's own height: uniform by area
// (the distance's square uniform), the azimuth from world x towards y.
struct TrialBand {
  double min_distance_m = 0.0;
  double max_distance_m = 0.0;
  double min_azimuth_rad = 0.0;
  double max_azimuth_rad = 0.0;
};
// The band the default planner reaches on the default scenes (measured: README, Experiments).
TrialBand DefaultTrialBand();
// Throws InputError for a band that is empty, reversed, not finite or beyond 5 m / a full turn.
void CheckTrialBand(const TrialBand& band);

inline constexpr std::uint64_t kDefaultTrialSeed = 1;
inline constexpr long long kMaxTrials = 100000;

// Trial `index`'s own generator: std::mt19937_64 seeded with SplitMix64 of the seed and the index.
std::mt19937_64 TrialGenerator(std::uint64_t seed, std::size_t index);
// Trial `index`'s target offset (its stream's first two draws: distance, then azimuth).
BaseOffset DrawTrialOffset(const TrialBand& band, std::uint64_t seed, std::size_t index);
// The first n (the first n of any longer run with the same seed).
std::vector<BaseOffset> DrawTrialOffsets(const TrialBand& band, std::uint64_t seed, std::size_t n);

// Which trials of a run one process does: those whose 0-based index i has i mod count == index.
struct TrialShard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool Has(std::size_t trial_index) const { return trial_index % count == index; }
};
// Throws InputError unless 1 <= count <= kMaxTrials and index < count.
void CheckTrialShard(const TrialShard& shard);

struct TrialRecord {
  BaseOffset offset;
  Perturbation perturbation;  // drawn from the seed (identity without a PerturbSpec)
  bool done = false;
  TossTrialResult result;
};

struct TrialsResult {
  std::uint64_t seed = kDefaultTrialSeed;
  TrialBand band;
  bool ideal_grasp = false;
  PerturbSpec perturb;
  std::vector<TrialRecord> trials;
  bool cancelled = false;
};

struct TrialsRunOptions {
  TrialShard shard;
  // The world's errors after planning, drawn per trial (DrawPerturbation with the run's seed and
  // the trial's index); empty: none, and every draw as without it.
  PerturbSpec perturb;
  // Results already known (0-based index -> result, e.g. from a file being resumed): taken as
  // done, not run again. Their offsets are drawn as for the others.
  std::map<std::size_t, TossTrialResult> known;
  // Called once per trial that ran to the end, as it ends, one call at a time (under a lock:
  // it needs no locking of its own). What it throws stops the run and is rethrown.
  std::function<void(std::size_t index, const TrialRecord& record)> on_trial_done;
};

// Runs trials 0..count-1 that the shard has and that are not known; the result holds all count
// records, done for those that ran or were known.
TrialsResult RunTrials(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                       const TossTrialSetup& setup, std::size_t count, std::uint64_t seed, const TrialBand& band,
                       const WorkControl& control = {}, const TrialsRunOptions& options = {});

// The Wilson score interval for k successes in n trials at normal quantile z (1.96: 95 %).
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
Interval WilsonInterval(std::size_t successes, std::size_t n, double z = 1.959963984540054);

// Landing-error histogram bins (upper edges, m); the last bin is everything above the last edge.
inline const std::vector<double>& LandingHistogramEdges_m() {
  static const std::vector<double> kEdges = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1};
  return kEdges;
}

struct TrialsSummary {
  std::size_t done = 0;  // trials finished (all of them unless interrupted)
  std::size_t successes = 0;
  std::size_t plan_failures = 0;
  std::size_t simulation_failures = 0;
  std::size_t misses = 0;  // ran, not a success (ExecutionReport::success)
  std::size_t robot_scene_contacts = 0;  // ran with the robot touching the scene
  std::size_t robot_self_contacts = 0;
  double success_rate = 0.0;  // successes / done
  Interval interval;          // 95 % Wilson, of successes / done
  // Over the trials that ran and came down through the goal's height (`landed` of them).
  std::size_t landed = 0;
  double median_m = 0.0, mean_m = 0.0, p90_m = 0.0, max_m = 0.0;  // p90: nearest rank
  std::vector<std::size_t> histogram;  // LandingHistogramEdges_m().size() + 1 bins
};
TrialsSummary Summarize(const TrialsResult& result);

// Success by perturbation size: per key of the run's PerturbSpec (and, last, by the largest of a
// trial's sizes: key nullopt), the trials done in each bin of the drawn size in sigmas
// (PerturbationSize): [0, 1), [1, 2), [2, 3] (draws are cut at 3 sigma).
inline constexpr std::size_t kPerturbSizeBins = 3;
struct PerturbSuccessRow {
  std::optional<PerturbKey> key;
  std::array<std::size_t, kPerturbSizeBins> done{}, successes{};
};
std::vector<PerturbSuccessRow> SuccessByPerturbationSize(const TrialsResult& result);

}  // namespace ringtoss
