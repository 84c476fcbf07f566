#include "core/experiments/trials.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "core/errors.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// A double in [0, 1) from the generator's top 53 bits: the same on every standard library
// (std::uniform_real_distribution's algorithm is not fixed by the standard).
double Unit(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

}  // namespace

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

std::vector<BaseOffset> DrawTrialOffsets(const TrialBand& band, std::uint64_t seed, std::size_t n) {
  std::mt19937_64 generator(seed);
  std::vector<BaseOffset> offsets;
  offsets.reserve(n);
  const double r2_lo = band.min_distance_m * band.min_distance_m;
  const double r2_hi = band.max_distance_m * band.max_distance_m;
  for (std::size_t i = 0; i < n; ++i) {
    const double u_r = Unit(generator);  // drawn in this order: distance, then azimuth
    const double u_a = Unit(generator);
    offsets.push_back({std::sqrt(r2_lo + u_r * (r2_hi - r2_lo)),
                       band.min_azimuth_rad + u_a * (band.max_azimuth_rad - band.min_azimuth_rad)});
  }
  return offsets;
}

TrialsResult RunTrials(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                       const TossTrialSetup& setup, std::size_t count, std::uint64_t seed, const TrialBand& band,
                       const WorkControl& control) {
  CheckTrialBand(band);
  if (count == 0 || count > static_cast<std::size_t>(kMaxTrials)) {
    throw InputError("the number of trials must be 1.." + std::to_string(kMaxTrials) + ", got " + std::to_string(count));
  }
  TrialsResult result;
  result.seed = seed;
  result.band = band;
  result.ideal_grasp = setup.execution.ideal_grasp;
  const std::vector<BaseOffset> offsets = DrawTrialOffsets(band, seed, count);
  result.trials.resize(count);
  for (std::size_t i = 0; i < count; ++i) result.trials[i].offset = offsets[i];
  const ParallelOutcome outcome = ParallelFor(
      count,
      [&](std::size_t i) {
        Scene trial_scene = scene;
        MoveTarget(trial_scene, offsets[i]);
        result.trials[i].result = RunTossTrial(trial_scene, robot, q_start, setup);
      },
      control);
  for (std::size_t i = 0; i < count; ++i) {
    if (outcome.errors[i]) std::rethrow_exception(outcome.errors[i]);
    result.trials[i].done = outcome.done[i] != 0;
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

}  // namespace ringtoss
