// What the air costs (docs/air.md), on scenes/ring_toss_air.yaml (the 0.107 kg ring, 1 ms step):
// 1. Steps per second of PhysicsWorld with the air on and off (the same scene, air.enabled
//    flipped): the ring in free flight 3 m up, thrown upwards so that it is back after 1 s, each
//    round a fresh 1000-step throw. The air's share is largest here (nothing else to solve), so
//    this bounds its cost from above. Interleaved: 9 rounds, the order alternating (A B, B A, ...);
//    the figure is the median of the per-round ratios steps/s(air) ÷ steps/s(vacuum).
// 2. PlanToss with the air on and off (circular, then sampled), interleaved the same way over 5
//    rounds: the median of the per-round ratios of plan time air ÷ vacuum, and the shooting solve
//    of one release alone (SolveReleaseThroughAir, level release from the plan's release pose)
//    against one flight prediction through air (PredictThrownCrossing).
// Sanity (printed; "FAILED" if not): the flights with air and without differ (the air is on),
// and the world's flight with air crosses 3 m where PredictThrownCrossing predicts (< 1e-6 m).
// Afterwards Google Benchmark times one Step() each way and the single solves (absolute figures).
//
// Run: build/tests/bench/air_bench (Release), about a minute on 2 cores.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/flight/air_flight.h"
#include "core/physics/air_wrench.h"
#include "core/physics/physics_world.h"
#include "core/planning/thrown_flight.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kFlightSteps = 1000;
const std::string kScenePath = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss_air.yaml";

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Scene WithAir(const SceneState& state, bool on) {
  Scene scene = state.scene();
  scene.air.enabled = on;
  return scene;
}

// 3 m up, rising at 4.905 m/s and spinning: back at 3 m after 1 s in vacuum.
BodyState Throw() {
  BodyState s;
  s.X_WB.translation() = Eigen::Vector3d(-1.0, 0.0, 3.0);
  s.v_WB = Eigen::Vector3d(0.5, 0.2, 4.905);
  s.w_WB = Eigen::Vector3d(0.0, 0.0, 3.0);
  return s;
}

double TimeFlight(PhysicsWorld& world) {
  world.SetBodyState(SceneBody::kRing, Throw());
  const auto t0 = Clock::now();
  world.Step(kFlightSteps);
  return Seconds(t0, Clock::now());
}

void StepsPerSecond(const SceneState& state) {
  const Scene air = WithAir(state, true), vacuum = WithAir(state, false);
  PhysicsWorld world_air(air, state.robot(), state.q(), PhysicsSettings{});
  PhysicsWorld world_vacuum(vacuum, state.robot(), state.q(), PhysicsSettings{});
  // Sanity: the air world flies as predicted, and not as the vacuum.
  const ThrownFlight flight = MakeThrownFlight(air);
  ReleaseState release;
  release.X_WH = Throw().X_WB;
  release.v_W = Throw().v_WB;
  release.w_W = Throw().w_WB;
  const std::vector<FreeBodyState> predicted = ThrownAirStates(flight, release, kFlightSteps);
  TimeFlight(world_air);
  TimeFlight(world_vacuum);
  const double gap_m = (world_air.body_state(SceneBody::kRing).X_WB.translation() - HeldOrigin(flight, predicted.back())).norm();
  const double air_effect_m =
      (world_air.body_state(SceneBody::kRing).X_WB.translation() - world_vacuum.body_state(SceneBody::kRing).X_WB.translation()).norm();
  std::printf("sanity: after %d steps the air world is %.3g m from the air flight predicted (%s), %.3g m from "
              "the vacuum world (%s)\n",
              kFlightSteps, gap_m, gap_m < 1e-6 ? "ok" : "FAILED", air_effect_m, air_effect_m > 1e-3 ? "ok" : "FAILED");
  std::vector<double> ratios, air_sps, vacuum_sps;
  for (int round = 0; round < 9; ++round) {
    double a = 0.0, v = 0.0;
    if (round % 2 == 0) {
      a = TimeFlight(world_air);
      v = TimeFlight(world_vacuum);
    } else {
      v = TimeFlight(world_vacuum);
      a = TimeFlight(world_air);
    }
    air_sps.push_back(kFlightSteps / a);
    vacuum_sps.push_back(kFlightSteps / v);
    ratios.push_back(v / a);
  }
  std::printf("free flight: %.0f steps/s with air, %.0f without (medians of 9 rounds); steps/s air / vacuum: "
              "median %.3f (range %.3f-%.3f)\n",
              Median(air_sps), Median(vacuum_sps), Median(ratios), *std::min_element(ratios.begin(), ratios.end()),
              *std::max_element(ratios.begin(), ratios.end()));
}

void PlanTimes(const SceneState& state, ThrowStrategy strategy) {
  const Scene air = WithAir(state, true), vacuum = WithAir(state, false);
  TossPlanOptions options;
  options.strategy = strategy;
  std::vector<double> ratios, air_s, vacuum_s;
  TossPlan last_air;
  for (int round = 0; round < 5; ++round) {
    auto time = [&](const Scene& scene, TossPlan* out) {
      const auto t0 = Clock::now();
      TossPlan plan = PlanToss(scene, state.robot(), state.q(), options);
      const double s = Seconds(t0, Clock::now());
      if (out) *out = std::move(plan);
      return s;
    };
    double a = 0.0, v = 0.0;
    if (round % 2 == 0) {
      a = time(air, &last_air);
      v = time(vacuum, nullptr);
    } else {
      v = time(vacuum, nullptr);
      a = time(air, &last_air);
    }
    air_s.push_back(a);
    vacuum_s.push_back(v);
    ratios.push_back(a / v);
  }
  std::printf("PlanToss %s: %.1f ms with air, %.1f ms without (medians of 5 rounds); time air / vacuum: median "
              "%.3f (range %.3f-%.3f); %d Newton steps\n",
              ThrowStrategyName(strategy), 1e3 * Median(air_s), 1e3 * Median(vacuum_s), Median(ratios),
              *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()),
              last_air.throw_plan.air ? last_air.throw_plan.air->iterations : -1);
}

// The planned circular release as a level shooting problem (the solver alone).
struct Solve {
  ThrownFlight flight;
  ShootingProblem problem;
  ReleaseState release;
  Eigen::Vector3d p_goal_W;
};

const Solve& GetSolve() {
  static const Solve solve = [] {
    const SceneState state = SceneState::LoadFile(kScenePath);
    const TossPlan plan = PlanToss(state.scene(), state.robot(), state.q(), TossPlanOptions{});
    Solve s;
    s.flight = MakeThrownFlight(state.scene());
    s.release = PlannedRelease(plan.throw_plan);
    s.problem.release = BodyAtRelease(s.flight, s.release);
    s.problem.p_goal_W = plan.p_goal_W;
    s.problem.rule = ReleaseRule::kLevel;
    s.p_goal_W = plan.p_goal_W;
    return s;
  }();
  return solve;
}

void ShootingAgainstOneFlight() {
  const Solve& s = GetSolve();
  std::vector<double> ratios, solve_ms, fly_ms;
  int iterations = 0;
  for (int round = 0; round < 9; ++round) {
    const auto t0 = Clock::now();
    const ShootingSolution solution = SolveReleaseThroughAir(s.flight.air, s.flight.body, s.problem, s.flight.g_W, s.flight.h_s);
    const auto t1 = Clock::now();
    const auto crossing = PredictThrownCrossing(s.flight, s.release, s.p_goal_W.z(), 10.0);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(crossing);
    iterations = solution.iterations;
    solve_ms.push_back(1e3 * Seconds(t0, t1));
    fly_ms.push_back(1e3 * Seconds(t1, t2));
    ratios.push_back(Seconds(t0, t1) / Seconds(t1, t2));
  }
  std::printf("shooting solve (level release, %d Newton steps): %.2f ms; one flight prediction through air "
              "%.3f ms (medians of 9 rounds); solve / flight: median %.1f\n",
              iterations, Median(solve_ms), Median(fly_ms), Median(ratios));
}

void BM_Step(benchmark::State& st, bool air_on) {
  static const SceneState state = SceneState::LoadFile(kScenePath);
  const Scene scene = WithAir(state, air_on);
  PhysicsWorld world(scene, state.robot(), state.q(), PhysicsSettings{});
  int k = 0;
  world.SetBodyState(SceneBody::kRing, Throw());
  for (auto _ : st) {
    world.Step();
    if (++k == kFlightSteps) {
      st.PauseTiming();
      world.SetBodyState(SceneBody::kRing, Throw());
      k = 0;
      st.ResumeTiming();
    }
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Step, air, true);
BENCHMARK_CAPTURE(BM_Step, vacuum, false);

void BM_ShootingSolve(benchmark::State& st) {
  const Solve& s = GetSolve();
  for (auto _ : st) {
    benchmark::DoNotOptimize(SolveReleaseThroughAir(s.flight.air, s.flight.body, s.problem, s.flight.g_W, s.flight.h_s));
  }
}
BENCHMARK(BM_ShootingSolve)->Unit(benchmark::kMillisecond);

void BM_PredictThrownCrossing(benchmark::State& st) {
  const Solve& s = GetSolve();
  for (auto _ : st) benchmark::DoNotOptimize(PredictThrownCrossing(s.flight, s.release, s.p_goal_W.z(), 10.0));
}
BENCHMARK(BM_PredictThrownCrossing)->Unit(benchmark::kMillisecond);

int Main(int argc, char** argv) {
  const SceneState state = SceneState::LoadFile(kScenePath);
  StepsPerSecond(state);
  PlanTimes(state, ThrowStrategy::kCircular);
  PlanTimes(state, ThrowStrategy::kSampled);
  ShootingAgainstOneFlight();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace ringtoss

int main(int argc, char** argv) { return ringtoss::Main(argc, argv); }
