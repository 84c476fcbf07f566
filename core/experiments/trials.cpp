#include "core/experiments/trials.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <atomic>
#include <mutex>
#include <random>

#include "core/errors.h"
#include "core/experiments/trial_random.h"
#include "core/text/number_text.h"

namespace ringtoss {

TrialBand DefaultTrialBand() {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  // Measured on scenes/ring_toss.yaml with `sweep peg_distance` and `sweep peg_azimuth_deg`
  // (--ideal-grasp): the planner reaches 0.62 .. 0.75 m (0.76 m: no circular throw works); below
  // 0.66 m the hand touches the ring after the release. Every azimuth plans; within ~5 deg of 0
  // the peg would stand in the platform, so the band leaves 30 deg either side of it.
  return {.min_distance_m = 0.66, .max_distance_m = 0.75, .min_azimuth_rad = 30.0 * kRadPerDeg,
          .max_azimuth_rad = 330.0 * kRadPerDeg};
}

void CheckTrialBand(const TrialBand& b) {
  for (double v : {b.min_distance_m, b.max_distance_m, b.min_azimuth_rad, b.max_azimuth_rad}) {
    if (!std::isfinite(v)) throw InputError("the trial band must be finite");
  }
  if (!(b.min_distance_m > 0.0) || !(b.max_distance_m >= b.min_distance_m) || b.max_distance_m > 5.0) {
    throw InputError("the trial band's distances must satisfy 0 < min <= max <= 5 m, got " +
                     ShortestText(b.min_distance_m) + " .. " + ShortestText(b.max_distance_m));
  }
  if (!(b.max_azimuth_rad >= b.min_azimuth_rad) || b.max_azimuth_rad - b.min_azimuth_rad > 2 * std::numbers::pi + 1e-12) {
    throw InputError("the trial band's azimuths must satisfy min <= max, at most a full turn apart");
  }
}

std::mt19937_64 TrialGenerator(std::uint64_t seed, std::size_t index) {
  // SplitMix64 of the pair: nearby seeds and indices give unrelated streams, which consecutive
  // raw seeds to mt19937_64 would not guarantee.
  return std::mt19937_64(SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(index)));
}

BaseOffset DrawTrialOffset(const TrialBand& band, std::uint64_t seed, std::size_t index) {
  std::mt19937_64 generator = TrialGenerator(seed, index);
  const double r2_lo = band.min_distance_m * band.min_distance_m;
  const double r2_hi = band.max_distance_m * band.max_distance_m;
  const double u_r = UnitDraw(generator);  // drawn in this order: distance, then azimuth
  const double u_a = UnitDraw(generator);
  return {std::sqrt(r2_lo + u_r * (r2_hi - r2_lo)),
          band.min_azimuth_rad + u_a * (band.max_azimuth_rad - band.min_azimuth_rad)};
}

std::vector<BaseOffset> DrawTrialOffsets(const TrialBand& band, std::uint64_t seed, std::size_t n) {
  std::vector<BaseOffset> offsets;
  offsets.reserve(n);
  for (std::size_t i = 0; i < n; ++i) offsets.push_back(DrawTrialOffset(band, seed, i));
  return offsets;
}

void CheckTrialShard(const TrialShard& shard) {
  if (shard.count < 1 || shard.count > static_cast<std::size_t>(kMaxTrials) || shard.index >= shard.count) {
    throw InputError("a shard must be I/K with 0 <= I < K <= " + std::to_string(kMaxTrials) + ", got " +
                     std::to_string(shard.index) + "/" + std::to_string(shard.count));
  }
}

TrialsResult RunTrials(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                       const TossTrialSetup& setup, std::size_t count, std::uint64_t seed, const TrialBand& band,
                       const WorkControl& control, const TrialsRunOptions& options) {
  CheckTrialBand(band);
  CheckTrialShard(options.shard);
  if (count == 0 || count > static_cast<std::size_t>(kMaxTrials)) {
    throw InputError("the number of trials must be 1.." + std::to_string(kMaxTrials) + ", got " + std::to_string(count));
  }
  TrialsResult result;
  result.seed = seed;
  result.band = band;
  result.ideal_grasp = setup.execution.ideal_grasp;
  result.perturb = options.perturb;
  const std::vector<BaseOffset> offsets = DrawTrialOffsets(band, seed, count);
  const std::size_t n_arm_joints = ArmQIndices(robot, scene).size();
  result.trials.resize(count);
  std::vector<std::size_t> to_run;  // the trials this call runs, in index order
  for (std::size_t i = 0; i < count; ++i) {
    result.trials[i].offset = offsets[i];
    if (!options.perturb.empty()) {
      result.trials[i].perturbation = DrawPerturbation(options.perturb, seed, i, n_arm_joints);
    }
    if (const auto known = options.known.find(i); known != options.known.end()) {
      result.trials[i].result = known->second;
      result.trials[i].done = true;
    } else if (options.shard.Has(i)) {
      to_run.push_back(i);
    }
  }
  std::mutex done_mutex;
  std::atomic<bool> stop{false};  // on_trial_done threw: start no more trials
  const ParallelOutcome outcome = ParallelFor(
      to_run.size(),
      [&](std::size_t k) {
        if (stop.load()) return;
        const std::size_t i = to_run[k];
        Scene trial_scene = scene;
        MoveTarget(trial_scene, offsets[i]);
        TrialRecord& record = result.trials[i];
        TossTrialSetup trial_setup = setup;
        trial_setup.perturbation = record.perturbation;
        record.result = RunTossTrial(trial_scene, robot, q_start, trial_setup);
        record.done = true;  // the callback's view; kept below only if the task ended normally
        if (options.on_trial_done) {
          const std::lock_guard lock(done_mutex);
          try {
            options.on_trial_done(i, record);
          } catch (...) {
            stop.store(true);
            throw;
          }
        }
      },
      control);
  for (std::size_t k = 0; k < to_run.size(); ++k) {
    if (outcome.errors[k]) std::rethrow_exception(outcome.errors[k]);
    TrialRecord& record = result.trials[to_run[k]];
    record.done = record.done && outcome.done[k] != 0;
  }
  result.cancelled = outcome.cancelled;
  return result;
}

Interval WilsonInterval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

TrialsSummary Summarize(const TrialsResult& result) {
  TrialsSummary s;
  s.histogram.assign(LandingHistogramEdges_m().size() + 1, 0);
  std::vector<double> errors;
  for (const TrialRecord& t : result.trials) {
    if (!t.done) continue;
    ++s.done;
    switch (t.result.status) {
      case TrialStatus::kPlanFailed:
        ++s.plan_failures;
        continue;
      case TrialStatus::kSimulationFailed:
        ++s.simulation_failures;
        continue;
      case TrialStatus::kRan:
        break;
    }
    if (t.result.success) {
      ++s.successes;
    } else {
      ++s.misses;
    }
    if (t.result.robot_scene_contact) ++s.robot_scene_contacts;
    if (t.result.robot_self_contact) ++s.robot_self_contacts;
    if (std::isfinite(t.result.landing_error_m)) errors.push_back(t.result.landing_error_m);
  }
  s.success_rate = s.done ? static_cast<double>(s.successes) / static_cast<double>(s.done) : 0.0;
  s.interval = WilsonInterval(s.successes, s.done);
  s.landed = errors.size();
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    const std::size_t n = errors.size();
    s.median_m = n % 2 ? errors[n / 2] : 0.5 * (errors[n / 2 - 1] + errors[n / 2]);
    s.mean_m = std::accumulate(errors.begin(), errors.end(), 0.0) / static_cast<double>(n);
    const std::size_t rank = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(n)));
    s.p90_m = errors[std::max<std::size_t>(rank, 1) - 1];
    s.max_m = errors.back();
    const std::vector<double>& edges = LandingHistogramEdges_m();
    for (double e : errors) {
      const auto bin = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), e) - edges.begin());
      ++s.histogram[bin];
    }
  }
  return s;
}

std::vector<PerturbSuccessRow> SuccessByPerturbationSize(const TrialsResult& result) {
  std::vector<PerturbSuccessRow> rows;
  if (result.perturb.empty()) return rows;
  for (const auto& [key, sigma] : result.perturb.sigma) rows.push_back({.key = key});
  rows.push_back({.key = std::nullopt});
  auto bin = [](double size) { return std::min<std::size_t>(static_cast<std::size_t>(std::max(size, 0.0)), kPerturbSizeBins - 1); };
  for (const TrialRecord& t : result.trials) {
    if (!t.done) continue;
    double largest = 0.0;
    for (PerturbSuccessRow& row : rows) {
      const double size = row.key ? PerturbationSize(*row.key, t.perturbation, result.perturb) : largest;
      largest = std::max(largest, size);
      const std::size_t b = bin(size);
      ++row.done[b];
      if (t.result.success) ++row.successes[b];
    }
  }
  return rows;
}

}  // namespace ringtoss
