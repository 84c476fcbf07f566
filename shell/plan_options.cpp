#include "shell/plan_options.h"

#include <numbers>

#include "core/errors.h"
#include "core/text/number_text.h"
#include "shell/format.h"

namespace ringtoss::shell {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}  // namespace

std::vector<OptionSpec> PlanOptionSpecs() {
  return {{.name = "--strategy", .kind = ArgKind::kChoice, .value_name = "circular|sampled", .choices = {"circular", "sampled"}},
          {.name = "--joint", .kind = ArgKind::kJoint, .value_name = "NAME"},
          {.name = "--travel", .kind = ArgKind::kNumber, .value_name = "DEG"},
          {.name = "--grasp", .kind = ArgKind::kChoice, .value_name = "auto|push|sling", .choices = {"auto", "push", "sling"}},
          {.name = "--min-clearance", .kind = ArgKind::kNumber, .value_name = "M"},
          {.name = "--ignore-limits", .takes_value = false}};
}

const char* const kPlanOptionsHelp =
    "Options: --strategy circular|sampled (default circular: one joint turns, the study's best;\n"
    "sampled: the study's Algorithm 1, release positions sampled near the robot and a spline\n"
    "trajectory optimised with NLopt), --joint NAME (the circular throw's joint, default\n"
    "robot.throw_joints), --travel DEG (its angular travel; default as much of its range as is left,\n"
    "up to half a turn), --grasp auto|push|sling (the gripper behind the ring along the throw, or\n"
    "ahead of it; auto, the default, plans both and keeps the one whose hand stays further from\n"
    "the ring's predicted flight), --min-clearance M (the closest the robot may come to the scene, to\n"
    "itself and to the held ring, in m; default the scene's planning.min_clearance, 0.01; a plan\n"
    "closer is repaired or refused), --ignore-limits (keep a plan that breaks a joint limit).";

TossPlanOptions OptionsFromArgs(const Session& session, const Args& args) {
  TossPlanOptions o;
  if (args.has("--strategy")) o.strategy = ParseThrowStrategy(args.word("--strategy"));
  if (args.has("--joint")) o.circular.joint_name = args.word("--joint");
  if (args.has("--travel")) {
    const double travel_deg = args.number("--travel");
    if (!(travel_deg > 0.0) || travel_deg > 720.0) {
      throw InputError("--travel must be > 0 and <= 720 deg, got " + ShortestText(travel_deg));
    }
    o.circular.travel_rad = travel_deg * kRadPerDeg;
  }
  if (args.has("--grasp") && args.word("--grasp") != "auto") o.grasp_style = ParseGraspStyle(args.word("--grasp"));
  o.min_clearance_m = session.scene->scene().min_clearance_m;
  if (args.has("--min-clearance")) {
    const double m = args.number("--min-clearance");
    if (!(m >= 0.0 && m <= 1.0)) throw InputError("--min-clearance must be >= 0 and <= 1 m, got " + Fixed(m));
    o.min_clearance_m = m;
  }
  o.ignore_limits = args.flag("--ignore-limits");
  o.circular.ignore_limits = o.ignore_limits;
  return o;
}

}  // namespace ringtoss::shell
