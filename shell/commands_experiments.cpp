// sweep, trials, merge: many tosses, each in its own world, in parallel (core/experiments), as tables
// or as data (JSON Lines files, JSON summaries).
// Long work: progress on a terminal, Ctrl-C prints what finished (shell/long_work.h).

#include <cmath>
#include <numbers>
#include <ostream>
#include <sstream>

#include "core/errors.h"
#include "core/experiments/perturbation.h"
#include "core/experiments/sweep.h"
#include "core/experiments/trials.h"
#include "core/experiments/trials_jsonl.h"
#include "core/text/json_write.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/long_work.h"
#include "shell/plan_options.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::vector<OptionSpec> ExperimentOptionSpecs() {
  std::vector<OptionSpec> o = PlanOptionSpecs();
  o.push_back({.name = "--ideal-grasp", .takes_value = false});
  o.push_back({.name = "--robust", .takes_value = false});
  o.push_back({.name = "--threads", .kind = ArgKind::kInteger, .value_name = "N"});
  return o;
}

const char* const kExperimentOptionsHelp =
    "--ideal-grasp: weld the thrown object to the hand until the release (as 'execute\n"
    "--ideal-grasp'); --robust: plan each toss as 'plan --robust' does (the release with the largest\n"
    "margin; a whole plan per candidate); --threads N: run on N threads (default: every core; the\n"
    "numbers are the same for any N). Each toss plans and executes in a world of its own, built\n"
    "like the shell's: the scene as posed now, 'set timestep', 'set solver ...', 'set control ...'\n"
    "and 'set friction'. The fingers squeeze with the scene's gripper_force_limit ('set gripper\n"
    "force' changes only the live world). The plan options are 'plan's:\n";

// The setup the shell's own plan + execute would use.
TossTrialSetup SetupFromArgs(const Session& session, const Args& args) {
  TossTrialSetup setup;
  setup.world = session.CurrentWorldSetup();
  setup.plan = OptionsFromArgs(session, args);
  setup.execution.ideal_grasp = args.flag("--ideal-grasp");
  setup.robust = args.flag("--robust");
  return setup;
}


std::string TargetKey(Game game) { return game == Game::kPegIntoRing ? "in_ring" : "over_peg"; }

// A table: header names and rows of cells; numbers right-aligned, words left-aligned.
struct Table {
  std::vector<std::string> header;
  std::vector<bool> right;  // per column
  std::vector<std::vector<std::string>> rows;

  void Print(std::ostream& out) const {
    std::vector<std::size_t> width(header.size(), 0);
    for (std::size_t c = 0; c < header.size(); ++c) {
      width[c] = header[c].size();
      for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
    }
    auto line = [&](const std::vector<std::string>& cells) {
      std::string text;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const bool last = c + 1 == cells.size();
        text += last && !right[c] ? cells[c] : Pad(cells[c], width[c], !right[c]);
        if (!last) text += "  ";
      }
      out << text << "\n";
    };
    line(header);
    for (const auto& row : rows) line(row);
  }
};

// The cells of one toss: status, planned and landing error, on target, success (on target and
// no robot contact), the plan's clearance, the robot's largest force on the scene, slip, slip turn,
// touch after the release, throw acceleration, why it was no success.
std::vector<std::string> TrialCells(const TossTrialResult& r) {
  if (r.status == TrialStatus::kPlanFailed) {
    return {TrialStatusName(r.status), "-", "-", "-", "-", "-", "-", "-", "-", "-", "-", r.error};
  }
  if (r.status == TrialStatus::kSimulationFailed) {
    return {TrialStatusName(r.status), Fixed(r.planned_landing_error_m), "-", "-", "no", Fixed(r.min_clearance_m, 4),
            "-", "-", "-", "-", Fixed(r.throw_joint_acceleration_rad_s2, 3), r.error};
  }
  return {TrialStatusName(r.status),
          Fixed(r.planned_landing_error_m),
          Fixed(r.landing_error_m),
          r.on_target ? "yes" : "no",
          r.success ? "yes" : "no",
          Fixed(r.min_clearance_m, 4),
          r.robot_scene_contact ? Fixed(r.max_robot_scene_force_N, 1) : "-",
          Fixed(r.max_slip_m),
          Fixed(r.max_slip_rotation_rad * kDegPerRad, 3),
          r.robot_touched_after_release ? "yes" : "no",
          Fixed(r.throw_joint_acceleration_rad_s2, 3),
          r.miss_reason.empty() ? "-" : r.miss_reason};
}

std::vector<std::string> TrialHeader(Game game) {
  return {"status",       "planned_error_m", "landing_error_m", TargetKey(game),    "success",    "clearance_m",
          "scene_force_N", "max_slip_m",     "slip_turn_deg",   "robot_touch", "throw_accel_radps2", "miss_reason"};
}
const std::vector<bool> kTrialRight = {false, true, true, false, false, true, true, true, true, false, true, false};

void SweepCommand(CommandContext& c) {
  Session& session = c.session;
  const SceneState& state = session.RequireScene();
  const SweepParameter parameter = ParseSweepParameter(c.args.word("PARAM"));
  const std::vector<std::string>& words = c.args.words("VALUES");
  std::vector<SweepValue> values;
  if (c.args.has("--steps")) {
    values = ParseSweepRange(parameter, words, c.args.integer("--steps"));
  } else {
    values = ParseSweepValues(parameter, words);
  }
  for (const SweepValue& value : values) CheckSweepValue(parameter, value, state.scene(), state.robot());
  const TossTrialSetup setup = SetupFromArgs(session, c.args);
  const unsigned threads = ThreadsFromArgs(c.args);

  const SweepParameterInfo& info = Info(parameter);
  SweepResult result;
  bool interrupted = false;
  {
    LongWork work(session, std::string("sweep ") + info.name);
    work.set_threads(threads);
    result = RunSweep(state.scene(), state.robot(), state.q(), setup, parameter, values, work.control());
    interrupted = work.interrupted() && result.completed() < values.size();
  }
  session.sweep = session.Stamp(result);
  if (c.args.has("--jsonl") || c.args.flag("--json")) {
    // One trial object per value, with the parameter and its value (a number, or a profile's name).
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < result.points.size(); ++i) {
      const SweepPoint& point = result.points[i];
      if (!point.done) continue;
      Scene scene = state.scene();
      TossTrialSetup point_setup = setup;
      ApplySweepValue(parameter, point.value, scene, point_setup);
      const Eigen::Vector3d p_WTarget = TargetPosition(scene);
      const TrialRecord record{.offset = OffsetFromBase(scene, p_WTarget),
                               .perturbation = point_setup.perturbation,
                               .done = true,
                               .result = point.result};
      const std::string value = point.value.profile ? JsonQuote(SweepValueText(parameter, point.value))
                                                    : JsonNumber(point.value.number);
      lines.push_back(TrialJson(i, record, p_WTarget, ", \"parameter\": " + JsonQuote(info.name) + ", \"value\": " + value));
    }
    const std::string head = std::string("{\"type\": \"sweep\", \"parameter\": ") + JsonQuote(info.name) +
                             ", \"unit\": " + JsonQuote(info.unit) + ", \"values\": " + std::to_string(values.size()) +
                             ", \"grasp\": " + (setup.execution.ideal_grasp ? "\"ideal\"" : "\"real\"") +
                             ", \"game\": " + JsonQuote(GameName(state.scene().game)) +
                             ", \"scene\": " + JsonQuote(state.scene().source_path.string());
    if (c.args.has("--jsonl")) {
      std::string text = head + "}\n";
      for (const std::string& line : lines) text += line + "\n";
      session.WriteOutputFile(c.args.word("--jsonl"), text, "the sweep file");
    }
    if (c.args.flag("--json")) {
      std::string text = head + ", \"points\": [";
      for (std::size_t i = 0; i < lines.size(); ++i) text += (i ? ", " : "") + lines[i];
      session.out << text << "]}\n";
      if (interrupted) ReportInterrupt(session, "sweep", result.completed(), values.size());
      return;
    }
  }

  std::ostream& out = session.out;
  out << "sweep.parameter: " << info.name << (*info.unit ? std::string(" (") + info.unit + ")" : std::string()) << "\n"
      << "sweep.grasp: " << (setup.execution.ideal_grasp ? "ideal" : "real") << "\n"
      << "sweep.values: " << values.size() << "\n";
  Table table;
  table.header = TrialHeader(state.scene().game);
  table.header.insert(table.header.begin(), info.name);
  table.right = kTrialRight;
  table.right.insert(table.right.begin(), parameter != SweepParameter::kProfile);
  for (const SweepPoint& point : result.points) {
    if (!point.done) continue;
    std::vector<std::string> row = TrialCells(point.result);
    row.insert(row.begin(), SweepValueText(parameter, point.value));
    table.rows.push_back(std::move(row));
  }
  table.Print(out);
  if (interrupted) ReportInterrupt(session, "sweep", result.completed(), values.size());
}

// A perturbed run's columns: the drawn values, one per key (the target's x and y; the joint
// offset's root mean square over the joints, its values in the --jsonl file).
std::vector<std::string> PerturbHeader(const PerturbSpec& spec) {
  std::vector<std::string> header;
  for (const auto& [key, sigma] : spec.sigma) {
    switch (key) {
      case PerturbKey::kPegMm:
        header.insert(header.end(), {"peg_dx_mm", "peg_dy_mm"});
        break;
      case PerturbKey::kJointOffsetMrad:
        header.push_back("joint_offset_rms_mrad");
        break;
      default:
        header.push_back(Info(key).name);
    }
  }
  return header;
}

std::vector<std::string> PerturbCells(const PerturbSpec& spec, const Perturbation& p) {
  std::vector<std::string> cells;
  for (const auto& [key, sigma] : spec.sigma) {
    const std::vector<double> values = PerturbationValues(key, p);
    if (key == PerturbKey::kJointOffsetMrad) {
      double sum = 0.0;
      for (double v : values) sum += v * v;
      cells.push_back(Fixed(values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size())), 3));
    } else {
      for (double v : values) cells.push_back(Fixed(v, 3));
    }
  }
  return cells;
}

void PrintSuccessBySize(std::ostream& out, const TrialsResult& result) {
  const std::vector<PerturbSuccessRow> rows = SuccessByPerturbationSize(result);
  if (rows.empty()) return;
  out << "perturb: " << PerturbSpecText(result.perturb) << " (sigmas; Gaussian, cut at "
      << Fixed(kPerturbCut_sigma, 0) << " sigma)\n"
      << "success_by_size: successes/trials by the drawn size in sigmas (rms over a key's draws)\n";
  Table table;
  table.header = {"perturbation", "size_0..1", "size_1..2", "size_2..3"};
  table.right = {false, true, true, true};
  for (const PerturbSuccessRow& row : rows) {
    std::vector<std::string> cells = {row.key ? Info(*row.key).name : "largest"};
    for (std::size_t b = 0; b < kPerturbSizeBins; ++b) {
      cells.push_back(std::to_string(row.successes[b]) + "/" + std::to_string(row.done[b]));
    }
    table.rows.push_back(std::move(cells));
  }
  table.Print(out);
}

// The header lines, the table, the summary: the same for a run, a resumed run and a merge.
void PrintTrials(std::ostream& out, const TrialsRun& run, Game game, const TrialsResult& result,
                 const TrialsSummary& s) {
  const TrialBand& band = run.band;
  out << "trials: " << run.count << "\n"
      << "trials.seed: " << run.seed << "\n"
      << "trials.target: " << TargetObjectName(game) << "\n"
      << "trials.band: distance " << Fixed(band.min_distance_m, 3) << " .. " << Fixed(band.max_distance_m, 3)
      << " m, azimuth " << Fixed(band.min_azimuth_rad * kDegPerRad, 3) << " .. "
      << Fixed(band.max_azimuth_rad * kDegPerRad, 3) << " deg\n"
      << "trials.grasp: " << (run.ideal_grasp ? "ideal" : "real") << "\n";
  Table table;
  table.header = TrialHeader(game);
  const std::vector<std::string> perturb_header = PerturbHeader(run.perturb);
  table.header.insert(table.header.begin(), perturb_header.begin(), perturb_header.end());
  table.header.insert(table.header.begin(), {"trial", "distance_m", "azimuth_deg"});
  table.right = kTrialRight;
  table.right.insert(table.right.begin(), perturb_header.size(), true);
  table.right.insert(table.right.begin(), {true, true, true});
  for (std::size_t i = 0; i < result.trials.size(); ++i) {
    const TrialRecord& t = result.trials[i];
    if (!t.done) continue;
    std::vector<std::string> row = TrialCells(t.result);
    const std::vector<std::string> perturb_cells = PerturbCells(run.perturb, t.perturbation);
    row.insert(row.begin(), perturb_cells.begin(), perturb_cells.end());
    row.insert(row.begin(), {std::to_string(i + 1), Fixed(t.offset.distance_m, 4), Fixed(t.offset.azimuth_rad * kDegPerRad, 3)});
    table.rows.push_back(std::move(row));
  }
  table.Print(out);
  out << "trials.done: " << s.done << "\n"
      << "successes: " << s.successes << "\n"
      << "success_rate: " << Fixed(s.success_rate, 4) << "\n"
      << "success_rate_ci95: " << Fixed(s.interval.lo, 4) << " " << Fixed(s.interval.hi, 4) << " (Wilson)\n"
      << "misses: " << s.misses << "\n"
      << "robot_scene_contacts: " << s.robot_scene_contacts << "\n"
      << "robot_self_contacts: " << s.robot_self_contacts << "\n"
      << "plan_failures: " << s.plan_failures << "\n"
      << "simulation_failures: " << s.simulation_failures << "\n"
      << "landing_error.landed: " << s.landed << "\n";
  if (s.landed > 0) {
    out << "landing_error.median_m: " << Fixed(s.median_m) << "\n"
        << "landing_error.mean_m: " << Fixed(s.mean_m) << "\n"
        << "landing_error.p90_m: " << Fixed(s.p90_m) << "\n"
        << "landing_error.max_m: " << Fixed(s.max_m) << "\n";
    const std::vector<double>& edges = LandingHistogramEdges_m();
    for (std::size_t b = 0; b < s.histogram.size(); ++b) {
      std::ostringstream bin;
      bin << "landing_error.histogram: ";
      const std::string lo = b == 0 ? "0" : Fixed(edges[b - 1] * 1000, 0);
      if (b < edges.size()) {
        bin << Pad(lo, 3, false) << " .. " << Pad(Fixed(edges[b] * 1000, 0), 3, false) << " mm";
      } else {
        bin << Pad(lo, 3, false) << " mm ..   ";
      }
      bin << "  " << Pad(std::to_string(s.histogram[b]), 5, false);
      if (s.histogram[b] > 0) bin << "  " << std::string(s.histogram[b], '#');
      out << bin.str() << "\n";
    }
  }
  PrintSuccessBySize(out, result);
}

// The summary as one JSON object (numbers to the bit; null where nothing landed).
void PrintTrialsJson(std::ostream& out, const TrialsRun& run, const TrialsSummary& s) {
  std::string histogram = "[";
  const std::vector<double>& edges = LandingHistogramEdges_m();
  for (std::size_t b = 0; b < s.histogram.size(); ++b) {
    histogram += std::string(b ? ", " : "") + "{\"below_m\": " + (b < edges.size() ? JsonNumber(edges[b]) : "null") +
                 ", \"count\": " + std::to_string(s.histogram[b]) + "}";
  }
  histogram += "]";
  const auto landed = [&](double v) { return s.landed > 0 ? JsonNumber(v) : std::string("null"); };
  out << "{\"run\": " << TrialsRunJson(run) << ", \"done\": " << s.done << ", \"successes\": " << s.successes
      << ", \"success_rate\": " << JsonNumber(s.success_rate) << ", \"success_rate_ci95\": ["
      << JsonNumber(s.interval.lo) << ", " << JsonNumber(s.interval.hi) << "], \"misses\": " << s.misses
      << ", \"robot_scene_contacts\": " << s.robot_scene_contacts
      << ", \"robot_self_contacts\": " << s.robot_self_contacts << ", \"plan_failures\": " << s.plan_failures
      << ", \"simulation_failures\": " << s.simulation_failures << ", \"landing_error\": {\"landed\": " << s.landed
      << ", \"median_m\": " << landed(s.median_m) << ", \"mean_m\": " << landed(s.mean_m)
      << ", \"p90_m\": " << landed(s.p90_m) << ", \"max_m\": " << landed(s.max_m) << ", \"histogram\": " << histogram
      << "}}\n";
}

Game GameFromName(const std::string& name, const std::string& where) {
  for (Game g : {Game::kRingOverPeg, Game::kPegIntoRing}) {
    if (name == GameName(g)) return g;
  }
  throw InputError(where, "unknown game \"" + name + "\"");
}

// "--shard I/K".
TrialShard ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto whole = [&](const std::string& part) -> std::size_t {
    if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos) {
      throw InputError("--shard must be I/K (0 <= I < K), got '" + text + "'");
    }
    return static_cast<std::size_t>(std::stoul(part));
  };
  if (slash == std::string::npos) throw InputError("--shard must be I/K (0 <= I < K), got '" + text + "'");
  TrialShard shard{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
  CheckTrialShard(shard);
  return shard;
}

void TrialsCommand(CommandContext& c) {
  Session& session = c.session;
  const SceneState& state = session.RequireScene();
  const long long n = c.args.integer("N");
  if (n < 1 || n > kMaxTrials) throw InputError("N must be 1.." + std::to_string(kMaxTrials) + ", got " + std::to_string(n));
  std::uint64_t seed = kDefaultTrialSeed;
  if (c.args.has("--seed")) {
    const long long s = c.args.integer("--seed");
    if (s < 0 || static_cast<std::uint64_t>(s) > kMaxTrialSeed) {
      throw InputError("--seed must be 0.." + std::to_string(kMaxTrialSeed) + ", got " + std::to_string(s));
    }
    seed = static_cast<std::uint64_t>(s);
  }
  TrialBand band = DefaultTrialBand();
  if (c.args.has("--min-distance")) band.min_distance_m = c.args.number("--min-distance");
  if (c.args.has("--max-distance")) band.max_distance_m = c.args.number("--max-distance");
  if (c.args.has("--min-azimuth")) band.min_azimuth_rad = c.args.number("--min-azimuth") / kDegPerRad;
  if (c.args.has("--max-azimuth")) band.max_azimuth_rad = c.args.number("--max-azimuth") / kDegPerRad;
  CheckTrialBand(band);
  TrialsRunOptions options;
  if (c.args.has("--shard")) options.shard = ParseShard(c.args.word("--shard"));
  if (c.args.has("--jsonl") && c.args.has("--resume")) {
    throw InputError("--resume FILE appends to FILE: give it without --jsonl");
  }
  if (c.args.has("--perturb")) options.perturb = ParsePerturbSpec(c.args.word("--perturb"));
  const TossTrialSetup setup = SetupFromArgs(session, c.args);
  const unsigned threads = ThreadsFromArgs(c.args);
  const Game game = state.scene().game;
  const TrialsRun run{.count = static_cast<std::size_t>(n),
                      .seed = seed,
                      .band = band,
                      .ideal_grasp = setup.execution.ideal_grasp,
                      .game = GameName(game),
                      .scene = state.scene().source_path.string(),
                      .setup_fingerprint = TrialsSetupFingerprint(state.scene(), setup),
                      .perturb = options.perturb};

  // The results file, and (resume) what it already holds; checked before any trial runs.
  std::optional<TrialsFile> resumed;
  std::optional<TrialsFileAppender> file;
  if (c.args.has("--resume")) {
    // A file that is not there yet is started (a Slurm task's first run and its requeue alike).
    const std::filesystem::path path = session.ResolvePath(c.args.word("--resume"));
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      resumed = ReadTrialsFile(path);
      for (const auto& [index, record] : resumed->trials) options.known.emplace(index, record.result);
    }
    file.emplace(path, run, resumed ? &*resumed : nullptr);
  } else if (c.args.has("--jsonl")) {
    file.emplace(session.ResolvePath(c.args.word("--jsonl")), run, nullptr);
  }
  if (file) {
    options.on_trial_done = [&](std::size_t index, const TrialRecord& record) {
      const Eigen::Vector3d p_WTarget = PointAtOffset(state.scene(), TargetPosition(state.scene()), record.offset);
      file->Append(TrialJson(index, record, p_WTarget));
    };
  }

  TrialsResult result;
  bool interrupted = false;
  {
    LongWork work(session, "trials");
    work.set_threads(threads);
    result = RunTrials(state.scene(), state.robot(), state.q(), setup, static_cast<std::size_t>(n), seed, band,
                       work.control(), options);
    interrupted = work.interrupted() && result.cancelled;
  }
  session.trials = session.Stamp(result);
  const TrialsSummary s = Summarize(result);
  if (c.args.flag("--json")) {
    PrintTrialsJson(session.out, run, s);
  } else {
    PrintTrials(session.out, run, game, result, s);
  }
  if (interrupted) ReportInterrupt(session, "trials", s.done, static_cast<std::size_t>(n));
}

void MergeCommand(CommandContext& c) {
  Session& session = c.session;
  std::vector<TrialsFile> files;
  for (const std::string& word : c.args.words("FILE")) files.push_back(ReadTrialsFile(session.ResolvePath(word)));
  const TrialsResult result = MergeTrialsFiles(files);
  const TrialsRun& run = files.front().run;
  const Game game = GameFromName(run.game, files.front().path.string());
  const TrialsSummary s = Summarize(result);
  if (c.args.flag("--json")) {
    PrintTrialsJson(session.out, run, s);
  } else {
    PrintTrials(session.out, run, game, result, s);
  }
  if (s.done < run.count) {
    session.out << "warning: " << run.count - s.done << " of the run's " << run.count << " trials are in none of the files\n";
  }
}

std::string SweepParameterHelp() {
  std::ostringstream text;
  for (const SweepParameterInfo& info : SweepParameters()) {
    std::string name = info.name;
    if (*info.unit) name += std::string(" (") + info.unit + ")";
    text << "  " << Pad(name, 24) << info.description << "\n";
  }
  return text.str();
}

std::string PerturbKeyHelp() {
  std::ostringstream text;
  for (const PerturbKeyInfo& info : PerturbKeys()) {
    text << "  " << Pad(std::string(info.name) + " (<= " + Fixed(info.max_sigma, 0) + ")", 27) << info.description << "\n";
  }
  return text.str();
}

std::vector<std::string> SweepParameterNames() {
  std::vector<std::string> names;
  for (const SweepParameterInfo& info : SweepParameters()) names.push_back(info.name);
  return names;
}

}  // namespace

void RegisterExperimentCommands(CommandTable& table) {
  table.Add({.name = "sweep",
             .args = {{.name = "PARAM", .kind = ArgKind::kChoice, .choices = SweepParameterNames()},
                      {.name = "VALUES", .kind = ArgKind::kWord, .repeated = true}},
             .options = [] {
               std::vector<OptionSpec> o = ExperimentOptionSpecs();
               o.push_back({.name = "--steps", .kind = ArgKind::kInteger, .value_name = "N"});
               o.push_back({.name = "--jsonl", .kind = ArgKind::kPath, .value_name = "FILE"});
               o.push_back({.name = "--json", .takes_value = false});
               return o;
             }(),
             .summary = "toss once per value of a parameter: landing error, on target and slip per value",
             .help = std::string("sweep PARAM V1 V2 ...        the values listed\n"
                                 "sweep PARAM FROM TO --steps N  N evenly spaced values, FROM and TO included\n"
                                 "Each value: plan and execute the toss with PARAM set to it (the rest as now),\n"
                                 "one table row: status (ran, plan_failed, simulation_failed), planned and measured\n"
                                 "landing error, over_peg (in_ring in game peg_into_ring), max_slip_m and its turn\n"
                                 "(as 'report'), whether the robot touched the thrown object after the release, the\n"
                                 "throw's constant joint acceleration, and why it missed (or the plan's error).\n"
                                 "--jsonl FILE also writes the sweep, then one JSON object per value (as 'trials\n"
                                 "--jsonl' writes a trial, with parameter and value); --json prints them as one\n"
                                 "JSON object instead of the table.\n"
                                 "Parameters:\n") +
                     SweepParameterHelp() + kExperimentOptionsHelp + kPlanOptionsHelp +
                     "\nCtrl-C stops after the running values and prints the rows done.",
             .handler = SweepCommand});
  table.Add({.name = "trials",
             .args = {{.name = "N", .kind = ArgKind::kInteger}},
             .options = [] {
               std::vector<OptionSpec> o = ExperimentOptionSpecs();
               o.push_back({.name = "--seed", .kind = ArgKind::kInteger, .value_name = "S"});
               o.push_back({.name = "--min-distance", .kind = ArgKind::kNumber, .value_name = "M"});
               o.push_back({.name = "--max-distance", .kind = ArgKind::kNumber, .value_name = "M"});
               o.push_back({.name = "--min-azimuth", .kind = ArgKind::kNumber, .value_name = "DEG"});
               o.push_back({.name = "--max-azimuth", .kind = ArgKind::kNumber, .value_name = "DEG"});
               o.push_back({.name = "--jsonl", .kind = ArgKind::kPath, .value_name = "FILE"});
               o.push_back({.name = "--resume", .kind = ArgKind::kPath, .value_name = "FILE"});
               o.push_back({.name = "--shard", .kind = ArgKind::kWord, .value_name = "I/K"});
               o.push_back({.name = "--perturb", .kind = ArgKind::kWord, .value_name = "KEY=SIGMA,..."});
               o.push_back({.name = "--json", .takes_value = false});
               return o;
             }(),
             .summary = "N tosses with the target placed at random: success rate (95 % interval), landing errors",
             .help = std::string("Places the target (the peg; the ring in game peg_into_ring) uniformly at random\n"
                                 "(by area) in a sector around the robot base at its own height, N times, and tosses\n"
                                 "once each: a row per trial (as 'sweep'), then the success rate with its 95 % Wilson\n"
                                 "interval, misses and plan failures apart, and the landing errors' median, mean,\n"
                                 "p90 (nearest rank), max and histogram over the trials that came down through the\n"
                                 "goal's height. --seed S (0 .. 2^53, default 1) and the trial's number seed each\n"
                                 "trial's own std::mt19937_64: the same seed, the same scenes and numbers, whichever\n"
                                 "trials run where. The band: --min-distance M\n"
                                 "--max-distance M (default 0.66 .. 0.75) and --min-azimuth DEG --max-azimuth DEG\n"
                                 "(from world x towards y about the base; default 30 .. 330), where the default\n"
                                 "planner reaches on the default scene (README, Experiments).\n"
                                 "As data: --jsonl FILE writes the run, then one JSON object per trial as it ends\n"
                                 "(its target, status, every report key, miss_code and miss_reason; docs/trials-jsonl.md);\n"
                                 "--json prints the summary as one JSON object instead of the table. Across processes\n"
                                 "or machines: --shard I/K runs only the trials whose number minus 1 is I mod K\n"
                                 "(0 <= I < K), 'merge' adds the shards' files up; --resume FILE runs the trials FILE\n"
                                 "lacks and appends them to it (after a kill; give the run's other options again), or\n"
                                 "starts FILE when there is none.\n"
                                 "--perturb KEY=SIGMA,... plans on the scene as it is, then executes in a world with\n"
                                 "errors: per trial and key a draw from the seed (sigma times a standard normal, cut\n"
                                 "at 3 sigma; a key's draws do not depend on the other keys), printed in the trial's\n"
                                 "row (and --jsonl line); the summary adds the successes by the drawn size in sigmas.\n"
                                 "Keys (sigma in the key's unit):\n") +
                     PerturbKeyHelp() + kExperimentOptionsHelp + kPlanOptionsHelp +
                     "\nCtrl-C stops after the running trials and prints the rows and figures of those done\n"
                     "(their lines are in the --jsonl file; --resume goes on).",
             .handler = TrialsCommand});
  table.Add({.name = "merge",
             .args = {{.name = "FILE", .kind = ArgKind::kPath, .repeated = true}},
             .options = {{.name = "--json", .takes_value = false}},
             .summary = "the trials files of one run's shards as one: the table and summary 'trials' prints",
             .help = "Reads the JSON Lines files that 'trials --jsonl' (or --resume) wrote, one per shard,\n"
                     "checks they hold the same run (trials, seed, band, grasp, scene and setup), and prints\n"
                     "what one 'trials' process running them all prints, byte for byte (--json: its JSON\n"
                     "summary). A trial in two files must be the same in both; trials in none are left out\n"
                     "(and counted in a warning). No scene is needed.",
             .handler = MergeCommand});
}

}  // namespace ringtoss::shell
