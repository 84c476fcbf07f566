// analyze envelope: the throwing envelope's bound per azimuth (core/planning/throw_envelope.h).

#include <cmath>
#include <numbers>
#include <ostream>

#include "core/analysis/reach_map.h"
#include "core/errors.h"
#include "core/flight/flight.h"
#include "core/planning/throw_envelope.h"
#include "core/text/number_text.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/long_work.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

int WholeOption(const Args& args, const char* name, long long min, long long max, long long fallback) {
  if (!args.has(name)) return static_cast<int>(fallback);
  const long long v = args.integer(name);
  if (v < min || v > max) {
    throw InputError(std::string(name) + " must be " + std::to_string(min) + " to " + std::to_string(max) + ", got " +
                     std::to_string(v));
  }
  return static_cast<int>(v);
}

void AnalyzeEnvelopeCommand(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const Scene& scene = state.scene();
  ReachGrid grid = DefaultReachGrid(scene);
  if (c.args.has("--azimuth")) {
    const std::vector<double> v = c.args.numbers("--azimuth");
    if (!(v[2] >= 1.0 && v[2] <= 200.0 && v[2] == std::floor(v[2]))) {
      throw InputError("--azimuth STEPS must be a whole number from 1 to 200, got " + ShortestText(v[2]));
    }
    grid.azimuth_min_rad = DegToRad(v[0]);
    grid.azimuth_max_rad = DegToRad(v[1]);
    grid.azimuth_steps = static_cast<int>(v[2]);
  }
  ValidateReachGrid(grid);
  ThrowEnvelopeOptions options;
  options.samples = WholeOption(c.args, "--samples", 1, 1000000, options.samples);
  options.seed = static_cast<std::uint64_t>(WholeOption(c.args, "--seed", 0, 2147483647, 1));
  options.refine_starts = std::min(options.refine_starts, options.samples);
  std::vector<double> azimuths;
  for (int i = 0; i < grid.azimuth_steps; ++i) {
    azimuths.push_back(GridValue(grid.azimuth_min_rad, grid.azimuth_max_rad, grid.azimuth_steps, i));
  }
  const EnvelopeProblem problem = SceneEnvelopeProblem(scene, state.robot());
  ThrowEnvelope envelope;
  {
    LongWork work(c.session, "analyze envelope");
    envelope = ComputeThrowEnvelope(state.robot(), problem, azimuths, options);
  }
  std::ostream& out = c.session.out;
  out << "envelope.model: joint speed limits only (no acceleration, jerk or torque limits, collisions or grasp),\n"
         "  the vacuum parabola to the goal's height; a sampled maximum, refined\n"
      << "envelope.goal_height_m: " << Fixed(envelope.target_height_m, 3) << "\n"
      << "envelope.samples: " << options.samples << " (seed " << options.seed << "), refined from the best "
      << options.refine_starts << " per azimuth\n";
  out << Pad("azimuth_deg", 13, false) << Pad("bound_m", 9, false) << Pad("sampled_m", 11, false)
      << Pad("speed_mps", 11, false) << Pad("height_m", 10, false) << Pad("radius_m", 10, false)
      << Pad("elevation_deg", 15, false) << "  q_rad\n";
  for (const EnvelopeBound& b : envelope.bounds) {
    out << Pad(Fixed(RadToDeg(b.azimuth_rad), 3), 13, false) << Pad(Fixed(b.bound_m, 3), 9, false)
        << Pad(Fixed(b.sampled_m, 3), 11, false) << Pad(Fixed(b.release_speed_mps, 3), 11, false)
        << Pad(Fixed(b.release_height_m, 3), 10, false) << Pad(Fixed(b.release_distance_m, 3), 10, false)
        << Pad(Fixed(RadToDeg(b.release_elevation_rad), 2), 15, false) << "  " << FixedList(b.q_arm, 3) << "\n";
  }
  // The goal now: its distance against the bound at its own azimuth.
  const EnvelopeCheck check = CheckThrowEnvelope(state.robot(), problem, ThrowGoal(scene), options);
  out << "envelope.goal: " << Fixed(check.distance_m, 3) << " m from the base at azimuth "
      << Fixed(RadToDeg(check.azimuth_rad), 3) << " deg: "
      << (check.beyond ? "beyond the bound " + Fixed(check.bound_m, 3) + " m" : std::string("within the bound")) << "\n";
}

}  // namespace

void RegisterEnvelopeCommands(CommandTable& table) {
  table.Add({.name = "analyze envelope",
             .options = {{.name = "--azimuth", .kind = ArgKind::kNumber, .value_name = "MIN_DEG MAX_DEG STEPS",
                          .value_count = 3},
                         {.name = "--samples", .kind = ArgKind::kInteger, .value_name = "N"},
                         {.name = "--seed", .kind = ArgKind::kInteger, .value_name = "S"}},
             .summary = "an upper bound on the throw's landing distance per azimuth, from the joint speed limits",
             .help = "For sampled arm configurations (uniform within the position limits, seeded), the\n"
                     "fastest the held ring's centre (the peg's in game peg_into_ring) can move along each\n"
                     "direction d with every joint within its speed limit (sum of |d.J_i| qdmax_i: the\n"
                     "linear program's optimum, a vertex of the box), thrown on the vacuum parabola down to\n"
                     "the goal's height; the bound at an azimuth is the largest such landing's distance from\n"
                     "the base axis along it, refined by a local optimisation from the best 3 samples.\n"
                     "It ignores acceleration, jerk and torque limits, collisions and the grasp, so a plan\n"
                     "lands inside it; plan refuses a goal more than 5 % beyond it.\n"
                     "Defaults: --azimuth as 'analyze reach' (the peg's azimuth -60 and +60, 7 steps, deg\n"
                     "from the base's +x), --samples 4000, --seed 1. Prints per azimuth the bound, the best\n"
                     "sample's before refinement, the release speed, height (world z), distance from the\n"
                     "base axis and elevation of the throw that attains it, and its arm configuration; then\n"
                     "the goal's distance against the bound at its azimuth.",
             .handler = AnalyzeEnvelopeCommand});
}

}  // namespace ringtoss::shell
