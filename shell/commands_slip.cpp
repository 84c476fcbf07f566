// analyze slip, export slip: the grasp's slip margin along the plan (core/analysis/slip_analysis.h)
// beside the slip the simulation shows, and what would keep the ring from slipping.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/analysis/slip_analysis.h"
#include "core/errors.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"
#include "shell/commands.h"
#include "shell/current_plan.h"
#include "shell/format.h"
#include "shell/recorded_execution.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

// A simulated slip this large (or this turn) counts as the ring having slipped.
constexpr double kSimSlip_m = 0.001;
constexpr double kSimSlip_rad = std::numbers::pi / 180.0;

// The execution's slip sample at or just before plan time t (nullptr without one).
const GraspSlipSample* SimSlipAt(const ExecutionReport* run, double t_s) {
  if (!run || run->grasp_slip.empty() || t_s < run->grasp_slip.front().t_s - 1e-9) return nullptr;
  auto it = std::upper_bound(run->grasp_slip.begin(), run->grasp_slip.end(), t_s + 1e-9,
                             [](double t, const GraspSlipSample& s) { return t < s.t_s; });
  return &*(it - 1);
}

std::string SlipText(const GraspSlipSample* s) {
  if (!s) return "none";
  std::ostringstream out;
  out << "t_s " << Fixed(s->t_s) << " slip_m " << Fixed(s->slip_m) << " rotation_rad " << Fixed(s->slip_rotation_rad);
  return out.str();
}

std::string OnsetText(const SlipAnalysis& a) {
  if (!a.onset_time_s) return "none";
  const SlipSample& s = a.samples[a.onset_sample];
  std::ostringstream out;
  out << "t_s " << Fixed(*a.onset_time_s) << " phase " << s.phase << " critical " << SlipComponentName(s.critical);
  return out.str();
}

// A ratio demand / capacity; a demand on zero capacity is infinite and prints as `unbounded`.
std::string RatioText(double ratio) {
  if (std::isinf(ratio)) return ratio > 0 ? "unbounded" : "-unbounded";
  return FixedOrNone(ratio);
}

std::string Summary(const SlipAnalysis& a) {
  std::ostringstream out;
  out << "min_margin " << RatioText(a.min_margin) << " onset " << OnsetText(a);
  return out.str();
}

std::string ThresholdText(const std::optional<double>& v) { return v ? Fixed(*v, 9) : std::string("none"); }

struct Thresholds {
  std::optional<double> values[4];
};

Thresholds AllThresholds(const GraspDemands& demands, const GraspContactModel& contact) {
  Thresholds t;
  for (int k = 0; k < 4; ++k) t.values[k] = SlipThreshold(demands, contact, static_cast<SlipKnob>(k));
  return t;
}

std::string ThresholdsText(const Thresholds& t) {
  std::ostringstream out;
  for (int k = 0; k < 4; ++k) {
    out << (k ? " " : "") << SlipKnobName(static_cast<SlipKnob>(k)) << " " << ThresholdText(t.values[k]);
  }
  return out.str();
}

// The study's question answered from the thresholds without torsional friction: which single
// change gives a positive margin again.
std::string Answer(const SlipAnalysis& bare, const Thresholds& t, const GraspContactModel& contact) {
  std::ostringstream out;
  if (bare.min_margin > 0.0) {
    out << "the grasp holds even without torsional friction (min margin " << Fixed(bare.min_margin) << ")";
    return out.str();
  }
  out << "without torsional friction slip is predicted from " << OnsetText(bare) << ";";
  const char* what[] = {"a grip force", "a friction coefficient", "a torsional friction", "an acceleration scale"};
  bool any_fix = false;
  std::string no_fix;
  for (int k = 0; k < 4; ++k) {
    const SlipKnob knob = static_cast<SlipKnob>(k);
    if (t.values[k]) {
      out << " fixed by " << what[k] << (knob == SlipKnob::kAcceleration ? " below " : " above ")
          << Fixed(*t.values[k], 9) << (knob == SlipKnob::kSpinningFriction ? " m" : "")
          << (knob == SlipKnob::kGripForce ? " N" : "") << ";";
      any_fix = true;
    } else {
      no_fix += std::string(no_fix.empty() ? "" : ", ") + SlipKnobName(knob);
    }
  }
  if (!any_fix) out << " no single change fixes it;";
  if (!no_fix.empty()) out << " not by " << no_fix << " alone";
  out << " (the pads' contact line gives mu*L/4 = " << Fixed(contact.friction * contact.pad_width_m / 4.0, 6) << " m)";
  return out.str();
}

void AnalyzeSlipCommand(CommandContext& c) {
  Session& session = c.session;
  const TossPlan& plan = RequireCurrentPlan(session);
  double every_s = 0.01;
  const bool table = c.args.flag("--table");
  if (c.args.has("--every") && !table) throw InputError("--every S sets the rows of --table; give --table too");
  if (c.args.has("--every")) {
    every_s = c.args.number("--every");
    if (!(every_s > 0.0) || every_s > 3600.0) throw InputError("--every must be > 0 and <= 3600 s, got " + ShortestText(every_s));
  }
  const SceneState& state = session.RequireScene();
  // Everything that can fail on input before anything changes.
  const GraspDemands demands = ComputeGraspDemands(plan, state.robot(), state.scene());
  if (c.args.flag("--execute")) {
    ExecuteAndRecord(session, plan, ExecutionOptions{});
  }
  const GraspContactModel contact = ContactModelFromWorld(session.RequireWorld(), plan);
  SlipAnalysis analysis = EvaluateSlip(demands, contact);
  GraspContactModel bare_contact = contact;
  bare_contact.spinning_friction_m = 0.0;
  const SlipAnalysis bare = EvaluateSlip(demands, bare_contact);
  const ExecutionReport* executed = session.OfLastPlan(session.execution);
  const ExecutionReport* run = executed && !executed->ideal_grasp ? executed : nullptr;

  std::ostream& out = session.out;
  const SlipSample& worst = analysis.samples[analysis.min_margin_sample];
  const double worst_ratio = std::max({worst.sliding, worst.torsion, worst.tilt, worst.squeeze});
  out << "slip.samples: " << analysis.samples.size() << " every_s " << Fixed(analysis.sample_period_s) << " from_s "
      << Fixed(analysis.samples.front().t_s) << " to_s " << Fixed(analysis.samples.back().t_s) << "\n"
      << "slip.contact: grip_force_N " << Fixed(contact.grip_force_N) << " friction " << Fixed(contact.friction)
      << " spinning_friction_m " << Fixed(contact.spinning_friction_m) << " pad_separation_m "
      << Fixed(contact.pad_separation_m) << " pad_width_m " << Fixed(contact.pad_width_m) << "\n"
      << "slip.capacity: sliding_N " << Fixed(analysis.capacity.sliding_N) << " torsion_Nm "
      << Fixed(analysis.capacity.torsion_Nm) << " tilt_Nm " << Fixed(analysis.capacity.tilt_Nm) << " squeeze_N "
      << Fixed(analysis.capacity.squeeze_N) << "\n"
      << "slip.min_margin: " << RatioText(analysis.min_margin) << " t_s " << Fixed(worst.t_s) << " phase " << worst.phase
      << "\n"
      << "slip.critical: " << SlipComponentName(worst.critical) << " ratio " << RatioText(worst_ratio) << "\n"
      << "slip.predicted_onset: " << OnsetText(analysis) << "\n";
  if (run) {
    const GraspSlipSample* at_onset = analysis.onset_time_s ? SimSlipAt(run, *analysis.onset_time_s) : nullptr;
    const GraspSlipSample* first = nullptr;
    for (const GraspSlipSample& s : run->grasp_slip) {
      if (s.slip_m > kSimSlip_m || s.slip_rotation_rad > kSimSlip_rad) {
        first = &s;
        break;
      }
    }
    out << "sim.slip_at_onset: " << SlipText(at_onset) << "\n"
        << "sim.slip_at_release: " << SlipText(run->grasp_slip.empty() ? nullptr : &run->grasp_slip.back()) << "\n"
        << "sim.max_slip: slip_m " << Fixed(run->max_slip_m) << " rotation_rad " << Fixed(run->max_slip_rotation_rad)
        << "\n"
        << "sim.slip_onset: " << SlipText(first) << "\n";
  } else {
    out << "sim: none (" << (executed ? "the last execution welded the ring: ideal grasp" : "nothing executed")
        << "; run 'execute' or 'analyze slip --execute')\n";
  }
  // What-if: one change at a time.
  auto scaled = [&](GraspContactModel m, double force, double friction, double spinning) {
    m.grip_force_N *= force;
    m.friction *= friction;
    m.spinning_friction_m *= spinning;
    return m;
  };
  GraspContactModel line_contact = contact;
  line_contact.spinning_friction_m = contact.friction * contact.pad_width_m / 4.0;
  out << "what_if.current: " << Summary(analysis) << "\n"
      << "what_if.no_torsion: " << Summary(bare) << "\n"
      << "what_if.no_torsion_grip_force_x2: " << Summary(EvaluateSlip(demands, scaled(bare_contact, 2, 1, 1))) << "\n"
      << "what_if.no_torsion_friction_x2: " << Summary(EvaluateSlip(demands, scaled(bare_contact, 1, 2, 1))) << "\n"
      << "what_if.no_torsion_acceleration_x0.5: " << Summary(EvaluateSlip(demands, bare_contact, 0.5)) << "\n"
      << "what_if.line_contact_torsion: " << Summary(EvaluateSlip(demands, line_contact)) << "\n";
  const Thresholds bare_thresholds = AllThresholds(demands, bare_contact);
  out << "threshold.current: " << ThresholdsText(AllThresholds(demands, contact)) << "\n"
      << "threshold.no_torsion: " << ThresholdsText(bare_thresholds) << "\n"
      << "answer: " << Answer(bare, bare_thresholds, contact) << "\n";

  session.slip = session.Stamp(analysis);
  if (!table) return;
  // The table: a row every --every seconds (on the sample grid).
  const long long stride = std::max(1LL, std::llround(every_s / analysis.sample_period_s));
  out << "table: t_s phase Fx_N Fy_N Fz_N Mx_Nm My_Nm Mz_Nm sliding torsion tilt squeeze combined margin critical"
      << (run ? " sim_slip_m sim_rotation_rad" : "") << "\n";
  const long long n = static_cast<long long>(analysis.samples.size());
  for (long long k = 0; k < n; ++k) {
    if (k % stride != 0 && k != n - 1) continue;
    const SlipSample& s = analysis.samples[k];
    out << Fixed(s.t_s, 3) << " " << s.phase << " " << FixedList(s.force_C_N, 6) << " " << FixedList(s.moment_C_Nm, 9)
        << " " << RatioText(s.sliding) << " " << RatioText(s.torsion) << " " << RatioText(s.tilt) << " "
        << RatioText(s.squeeze) << " " << RatioText(s.combined) << " " << RatioText(s.margin) << " "
        << SlipComponentName(s.critical);
    if (run) {
      const GraspSlipSample* sim = SimSlipAt(run, s.t_s);
      out << " " << (sim ? Fixed(sim->slip_m) : "none") << " " << (sim ? Fixed(sim->slip_rotation_rad) : "none");
    }
    out << "\n";
  }
}

void ExportSlipCommand(CommandContext& c) {
  Session& session = c.session;
  const SlipAnalysis* slip = session.OfLastPlan(session.slip);
  if (!slip) throw InputError("no slip analysis yet: run 'analyze slip' first");
  const std::string& file = c.args.word("FILE");
  if (file.size() < 4 || file.compare(file.size() - 4, 4, ".csv") != 0) {
    throw InputError("FILE must end in .csv, got " + QuotedWord(file));
  }
  const SlipAnalysis& a = *slip;
  const ExecutionReport* executed = session.OfLastPlan(session.execution);
  const ExecutionReport* run = executed && !executed->ideal_grasp ? executed : nullptr;
  std::ostringstream text;
  text << "# ringtoss slip analysis: the pads' required wrench on the held object about the pinch, pinch frame C\n"
       << "# (z squeeze, x towards the wrist); ratios are demand / capacity; margin = 1 - combined; sim_*: the\n"
       << "# simulated slip against the hand (empty without an execution). Units: s, N, N*m, m, rad\n"
       << "time_s,phase,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm,sliding,torsion,tilt,squeeze,combined,margin,critical,"
          "sim_slip_m,sim_rotation_rad\n";
  for (const SlipSample& s : a.samples) {
    text << Fixed(s.t_s) << "," << s.phase;
    for (int i = 0; i < 3; ++i) text << "," << Fixed(s.force_C_N(i), 9);
    for (int i = 0; i < 3; ++i) text << "," << Fixed(s.moment_C_Nm(i), 12);
    for (const double v : {s.sliding, s.torsion, s.tilt, s.squeeze, s.combined, s.margin}) text << "," << Fixed(v, 9);
    text << "," << SlipComponentName(s.critical) << ",";
    const GraspSlipSample* sim = SimSlipAt(run, s.t_s);
    if (sim) text << Fixed(sim->slip_m, 9) << "," << Fixed(sim->slip_rotation_rad, 9);
    else text << ",";
    text << "\n";
  }
  session.WriteOutputFile(file, text.str(), "the slip samples");
  session.out << "exported " << a.samples.size() << " slip samples to " << file << "\n";
}

}  // namespace

void RegisterSlipCommands(CommandTable& table) {
  table.Add({.name = "analyze slip",
             .options = {{.name = "--execute", .takes_value = false},
                         {.name = "--table", .takes_value = false},
                         {.name = "--every", .kind = ArgKind::kNumber, .value_name = "S"}},
             .summary = "the grasp's slip margin along the plan, the predicted slip onset, and what fixes it",
             .help =
                 "From the end of the close to the release, every time step: the wrench the two finger pads\n"
                 "must apply to keep the ring fixed in the hand (m (a - g), and I alpha + w x I w plus the\n"
                 "lever of its centre from the pinch), in the pinch frame (z along the squeeze, x towards\n"
                 "the wrist, origin midway between the pads), against what two pad contacts give with the\n"
                 "world's values now (set gripper force, set friction; Bullet's combined coefficients):\n"
                 "sliding |F_xy| / (2 mu F), torsion |M_z| / (2 s F) (s: the pads' spinning friction),\n"
                 "tilt |M_xy| / (mu d F) (the friction couple over the tube's thickness d), squeeze\n"
                 "|F_z| / (2 F), and a combined per-pad check |f| / (mu N) + |tau| / (s N) <= 1. margin =\n"
                 "1 - combined; the predicted onset is the first time it is below 0. Beside it the slip of\n"
                 "the last real-grasp execution (--execute runs one first): the ring against the hand, and\n"
                 "when it first moved more than 1 mm or turned more than 1 deg (sim.slip_onset).\n"
                 "what_if: the same without torsional friction (spinning 0, the study's grasp), with one\n"
                 "change each (the acceleration scale runs the same path slower: a grasp what-if, not a\n"
                 "throw that reaches the peg); threshold: the value of each at which the smallest margin\n"
                 "reaches 0 (none: no value does). A ratio on zero capacity prints as unbounded (its margin\n"
                 "-unbounded). --table adds the samples, a row every --every S (default 0.01 s).\n"
                 "Note: execute rebuilds the world, which keeps set friction but not set gripper force.",
             .handler = AnalyzeSlipCommand});
  table.Add({.name = "export slip",
             .args = {{.name = "FILE", .kind = ArgKind::kPath}},
             .summary = "write the last slip analysis, every sample, as CSV",
             .help = "One row per sample: time_s, phase, the required force and moment in the pinch frame,\n"
                     "each ratio, combined, margin, critical component, and the simulated slip (if any).",
             .handler = ExportSlipCommand});
}

}  // namespace ringtoss::shell
