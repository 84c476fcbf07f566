// Planning latency and whole-toss simulation speed on the default scene (scenes/ring_toss.yaml),
// from the scene's initial configuration, with the default options (time step from the scene):
//   grasp:    PlanGrasp (antipodal grasp selection, IK on pregrasp, grasp and lift);
//   circular: PlanCircularThrow from the grasp's throw context (MakeThrowContext, push grasp);
//   sampled:  PlanSampledThrow, default SampledThrowOptions, same context; counters: tries
//             (optimisations started), successes, samples drawn, IK failures;
//   toss:     PlanToss with the circular strategy (grasp + throw + assembly and limit check);
//   execute:  the whole circular toss (~26 s simulated, 1 ms steps) run by ExecuteTossPlan in a
//             fresh PhysicsWorld, real grasp (contact and friction) and ideal grasp (welded). Only
//             ExecuteTossPlan is timed (manual time; building the world is not): counters
//             sim_s_per_wall_s (the real-time factor) and steps_per_s, and the outcome of the
//             timed run (landing_error_mm, over_peg, released, max_slip_mm), so the figure is that
//             of a valid toss. One iteration per repetition, 3 repetitions: read the median.
// The plan benchmarks loop as Google Benchmark decides (wall time per plan, ms; at least ~0.5 s
// per repetition, so the circular plan and the full plan run once per repetition), 3 repetitions.
// The planners are deterministic: each plan benchmark compares its last plan with a reference
// (counter same_plan, 1 when equal): the plan made before the timing, or for the sampled throw
// the first timed one. A planning failure aborts the benchmark with SkipWithError.
//
// Run: build-rel/tests/bench/plan_bench (Release; RINGTOSS_BUILD_BENCH=ON), ~35 s on 2 cores.
// Medians only: plan_bench --benchmark_report_aggregates_only=true. Google Benchmark's "Library
// was built as DEBUG" warning is about the distribution's libbenchmark, not this code.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <chrono>
#include <exception>
#include <string>

#include "core/execution/toss_execution.h"
#include "core/physics/physics_world.h"
#include "core/planning/circular_throw.h"
#include "core/planning/grasp_plan.h"
#include "core/planning/sampled_throw.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

using Clock = std::chrono::steady_clock;
using Eigen::VectorXd;

const std::string kScenePath = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

// Everything the benchmarks share, built once (untimed) on first use: the scene, the start q, the
// options, and the reference plans the timed ones are compared with.
struct Fixture {
  LoadedScene loaded;
  VectorXd q_start;
  TossPlanOptions options;
  GraspPlan grasp;
  ThrowContext context;
  ThrowPlan circular;
  TossPlan toss;

  Fixture() : loaded(LoadSceneFile(kScenePath)) {
    q_start = InitialPositions(loaded.scene, loaded.robot);
    options.strategy = ThrowStrategy::kCircular;
    grasp = PlanGrasp(loaded.scene, loaded.robot, q_start, options.grasp);
    context = MakeThrowContext(loaded.scene, loaded.robot, grasp, options.grasp_style.value_or(GraspStyle::kPush));
    circular = PlanCircularThrow(context, options.circular);
    toss = PlanToss(loaded.scene, loaded.robot, q_start, options);
  }
};

const Fixture& GetFixture() {
  static const Fixture fixture;
  return fixture;
}

bool SameThrow(const ThrowPlan& a, const ThrowPlan& b) {
  return a.joint_names == b.joint_names && a.q_start == b.q_start && a.q_release == b.q_release &&
         a.v_release_W == b.v_release_W && a.X_WHeld_release.matrix() == b.X_WHeld_release.matrix();
}

bool SameToss(const TossPlan& a, const TossPlan& b) {
  if (a.knots.size() != b.knots.size() || a.release_time_s != b.release_time_s || a.end_time_s != b.end_time_s) {
    return false;
  }
  for (std::size_t i = 0; i < a.knots.size(); ++i) {
    if (a.knots[i].t_s != b.knots[i].t_s || a.knots[i].q != b.knots[i].q || a.knots[i].qd != b.knots[i].qd) {
      return false;
    }
  }
  return SameThrow(a.throw_plan, b.throw_plan);
}

void BM_PlanGrasp(benchmark::State& state) {
  const Fixture& f = GetFixture();
  GraspPlan grasp;
  try {
    for (auto _ : state) {
      grasp = PlanGrasp(f.loaded.scene, f.loaded.robot, f.q_start, f.options.grasp);
      benchmark::DoNotOptimize(grasp);
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["candidates_tried"] = grasp.candidates_tried;
  state.counters["same_plan"] = (grasp.q_grasp == f.grasp.q_grasp && grasp.q_lift == f.grasp.q_lift &&
                                 grasp.azimuth_rad == f.grasp.azimuth_rad && grasp.flipped == f.grasp.flipped)
                                    ? 1.0
                                    : 0.0;
}

void BM_PlanCircularThrow(benchmark::State& state) {
  const Fixture& f = GetFixture();
  ThrowPlan plan;
  try {
    for (auto _ : state) {
      plan = PlanCircularThrow(f.context, f.options.circular);
      benchmark::DoNotOptimize(plan);
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["radius_m"] = plan.circle ? plan.circle->radius_m : 0.0;
  state.counters["same_plan"] = SameThrow(plan, f.circular) ? 1.0 : 0.0;
}

void BM_PlanSampledThrow(benchmark::State& state) {
  const Fixture& f = GetFixture();
  ThrowPlan plan, first;
  SampledThrowStats stats;
  bool have_first = false;
  try {
    for (auto _ : state) {
      stats = SampledThrowStats{};
      plan = PlanSampledThrow(f.context, f.options.sampled, &stats);
      benchmark::DoNotOptimize(plan);
      if (!have_first) {
        state.PauseTiming();
        first = plan;
        have_first = true;
        state.ResumeTiming();
      }
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["tries"] = stats.optimizations;
  state.counters["successes"] = stats.successes;
  state.counters["samples"] = stats.samples;
  state.counters["ik_failures"] = stats.ik_failures;
  state.counters["same_plan"] = SameThrow(plan, first) ? 1.0 : 0.0;
}

void BM_PlanToss(benchmark::State& state) {
  const Fixture& f = GetFixture();
  TossPlan plan;
  try {
    for (auto _ : state) {
      plan = PlanToss(f.loaded.scene, f.loaded.robot, f.q_start, f.options);
      benchmark::DoNotOptimize(plan);
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["knots"] = static_cast<double>(plan.knots.size());
  state.counters["plan_duration_s"] = plan.end_time_s;
  state.counters["same_plan"] = SameToss(plan, f.toss) ? 1.0 : 0.0;
}

void BM_ExecuteToss(benchmark::State& state, bool ideal_grasp) {
  const Fixture& f = GetFixture();
  ExecutionOptions options;
  options.ideal_grasp = ideal_grasp;
  ExecutionReport report;
  double sim_s = 0.0, wall_s = 0.0;
  long long steps = 0;
  try {
    for (auto _ : state) {
      PhysicsWorld world(f.loaded.scene, f.loaded.robot, f.q_start, PhysicsSettings{});
      const double t0 = world.time_s();
      const long long steps0 = world.step_count();
      const auto start = Clock::now();
      report = ExecuteTossPlan(world, f.loaded.scene, f.loaded.robot, f.toss, options);
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      state.SetIterationTime(elapsed);
      sim_s += world.time_s() - t0;
      steps += world.step_count() - steps0;
      wall_s += elapsed;
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["sim_s"] = sim_s / static_cast<double>(state.iterations());
  state.counters["sim_s_per_wall_s"] = sim_s / wall_s;
  state.counters["steps_per_s"] = static_cast<double>(steps) / wall_s;
  state.counters["landing_error_mm"] = report.landing_error_m * 1e3;
  state.counters["over_peg"] = report.over_peg.over_peg ? 1.0 : 0.0;
  state.counters["released"] = report.released ? 1.0 : 0.0;
  state.counters["max_slip_mm"] = report.max_slip_m * 1e3;
}

BENCHMARK(BM_PlanGrasp)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCircularThrow)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanSampledThrow)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanToss)->Repetitions(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExecuteToss, real_grasp, false)
    ->Iterations(1)->Repetitions(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExecuteToss, ideal_grasp, true)
    ->Iterations(1)->Repetitions(3)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ringtoss

BENCHMARK_MAIN();
