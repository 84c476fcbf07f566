// plot circle|flight|joints|reach|slip|sweep|trials FILE.svg, analyze reach. The figures are built in
// core/plot and written as SVG; the commands print one line saying what was written.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <ostream>
#include <sstream>

#include "core/analysis/reach_map.h"
#include "core/errors.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"
#include "core/plot/chart.h"
#include "core/plot/experiment_figures.h"
#include "core/plot/reach_figure.h"
#include "core/plot/toss_figures.h"
#include "shell/commands.h"
#include "shell/current_plan.h"
#include "shell/format.h"
#include "shell/long_work.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Checks the name before any work, writes the figure, prints what was written.
void WriteFigure(Session& session, const std::string& kind, const std::string& file, const plot::Figure& figure) {
  const std::string svg = plot::RenderSvg(figure);
  const plot::FigureLayout layout = plot::Layout(figure);
  session.WriteOutputFile(file, svg, "the plot");
  session.out << "plot " << kind << ": " << file << " (" << figure.panels.size()
              << (figure.panels.size() == 1 ? " panel, " : " panels, ") << Fixed(layout.width_px, 0) << " x "
              << Fixed(layout.height_px, 0) << " px, " << svg.size() << " bytes)\n";
}

const std::string& SvgFile(const Args& args) {
  const std::string& file = args.word("FILE");
  if (!EndsWith(file, ".svg")) throw InputError("FILE must end in .svg, got " + QuotedWord(file));
  return file;
}

void PlotCircleCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const TossPlan& plan = RequireCurrentPlan(c.session);
  const SceneState& state = *c.session.scene;
  WriteFigure(c.session, "circle", file, plot::ThrowCircleFigure(state.scene(), state.robot(), plan));
}

void PlotFlightCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const TossPlan& plan = RequireCurrentPlan(c.session);
  const ExecutionReport* execution = c.session.OfLastPlan(c.session.execution);
  WriteFigure(c.session, "flight", file, plot::FlightFigure(c.session.scene->scene(), plan, execution));
}

void PlotJointsCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const TossPlan& plan = RequireCurrentPlan(c.session);
  WriteFigure(c.session, "joints", file, plot::JointsFigure(c.session.scene->robot(), plan));
}

void PlotSlipCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const SlipAnalysis* slip = c.session.OfLastPlan(c.session.slip);
  if (!slip) throw InputError("no slip analysis yet: run 'analyze slip' first");
  const ExecutionReport* execution = c.session.OfLastPlan(c.session.execution);
  WriteFigure(c.session, "slip", file, plot::SlipFigure(*slip, execution));
}

void PlotSweepCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const SweepResult* sweep = c.session.OfThisLoad(c.session.sweep);
  if (!sweep) throw InputError("no sweep yet: run 'sweep' first");
  WriteFigure(c.session, "sweep", file, plot::SweepFigure(*sweep));
}

void PlotTrialsCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const SceneState& state = c.session.RequireScene();
  const TrialsResult* trials = c.session.OfThisLoad(c.session.trials);
  if (!trials) throw InputError("no trials yet: run 'trials' first");
  WriteFigure(c.session, "trials", file, plot::TrialsFigure(state.scene(), *trials));
}

void PlotReachCommand(CommandContext& c) {
  const std::string& file = SvgFile(c.args);
  const SceneState& state = c.session.RequireScene();
  const ReachMap* reach = c.session.OfThisLoad(c.session.reach);
  if (!reach) throw InputError("no reach map yet: run 'analyze reach' first");
  WriteFigure(c.session, "reach", file, plot::ReachFigure(state.scene(), *reach));
}

// STEPS given as a number: a whole number >= 1.
int Steps(double value, const char* option) {
  if (!(value >= 1.0) || value > 200.0 || value != std::floor(value)) {
    throw InputError(std::string(option) + " STEPS must be a whole number from 1 to 200, got " + ShortestText(value));
  }
  return static_cast<int>(value);
}

std::string Deg(double rad) { return Fixed(RadToDeg(rad), 3); }

void AnalyzeReachCommand(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const Scene& scene = state.scene();
  ReachOptions options;
  // Out to the throwing envelope's bound unless the distances are given (the bound costs a second).
  options.grid = c.args.has("--distance") ? DefaultReachGrid(scene) : DefaultReachGrid(scene, state.robot());
  if (c.args.has("--distance")) {
    const std::vector<double> v = c.args.numbers("--distance");
    options.grid.distance_min_m = v[0];
    options.grid.distance_max_m = v[1];
    options.grid.distance_steps = Steps(v[2], "--distance");
  }
  if (c.args.has("--azimuth")) {
    const std::vector<double> v = c.args.numbers("--azimuth");
    options.grid.azimuth_min_rad = DegToRad(v[0]);
    options.grid.azimuth_max_rad = DegToRad(v[1]);
    options.grid.azimuth_steps = Steps(v[2], "--azimuth");
  }
  ValidateReachGrid(options.grid);
  const std::string strategy = c.args.has("--strategy") ? c.args.word("--strategy") : "both";
  if (strategy == "both") {
    options.strategies = {ThrowStrategy::kCircular, ThrowStrategy::kSampled};
  } else {
    options.strategies = {ParseThrowStrategy(strategy)};
  }
  const unsigned threads = ThreadsFromArgs(c.args);
  options.plan.sampled = ReachSampledOptions();

  ReachMap map;
  {
    LongWork work(c.session, "analyze reach");
    work.set_threads(threads);
    map = ComputeReachMap(scene, state.robot(), state.q(), options, work.control());
  }
  std::ostream& out = c.session.out;
  const ReachGrid& g = map.grid;
  out << "reach.grid: distance " << Fixed(g.distance_min_m, 3) << " " << Fixed(g.distance_max_m, 3) << " m, "
      << g.distance_steps << " steps; azimuth " << Deg(g.azimuth_min_rad) << " " << Deg(g.azimuth_max_rad) << " deg, "
      << g.azimuth_steps << " steps\n"
      << "reach.target_height_m: " << Fixed(map.cells.front().p_target_W.z(), 3) << "\n"
      << "reach.hit_tolerance_m: " << Fixed(map.hit_tolerance_m) << "\n";
  // The table.
  std::vector<std::size_t> widths;
  for (std::size_t s = 0; s < map.strategies.size(); ++s) {
    std::size_t w = std::string(ThrowStrategyName(map.strategies[s])).size();
    for (const ReachCell& cell : map.cells) w = std::max(w, cell.results[s].category.size());
    widths.push_back(w + 2);
  }
  out << Pad("x_m", 8, false) << Pad("y_m", 8, false) << Pad("distance_m", 12, false) << Pad("azimuth_deg", 13, false)
      << "  ";
  for (std::size_t s = 0; s < map.strategies.size(); ++s) out << Pad(ThrowStrategyName(map.strategies[s]), widths[s]);
  out << "\n";
  for (const ReachCell& cell : map.cells) {
    out << Pad(Fixed(cell.p_target_W.x(), 3), 8, false) << Pad(Fixed(cell.p_target_W.y(), 3), 8, false)
        << Pad(Fixed(cell.distance_m, 3), 12, false) << Pad(Deg(cell.azimuth_rad), 13, false) << "  ";
    for (std::size_t s = 0; s < map.strategies.size(); ++s) out << Pad(cell.results[s].category, widths[s]);
    out << "\n";
  }
  if (c.args.flag("--reasons")) {
    for (const ReachCell& cell : map.cells) {
      for (std::size_t s = 0; s < map.strategies.size(); ++s) {
        if (cell.results[s].reason.empty()) continue;
        out << "reason: " << Fixed(cell.p_target_W.x(), 3) << " " << Fixed(cell.p_target_W.y(), 3) << " "
            << ThrowStrategyName(map.strategies[s]) << ": " << cell.results[s].reason << "\n";
      }
    }
  }
  // The summary: per strategy, the reachable cells, the outcomes, the band at the target's azimuth.
  const Eigen::Vector3d rel = (scene.game == Game::kPegIntoRing ? Eigen::Vector3d(scene.ring.X_WRing.translation())
                                                                 : Eigen::Vector3d(scene.peg.X_WCylinder.translation())) -
                              map.p_base_W;
  const double target_azimuth = std::atan2(rel.y(), rel.x()) - map.base_yaw_rad;
  double nearest_azimuth = map.cells.front().azimuth_rad;
  for (const ReachCell& cell : map.cells) {
    const double off = std::abs(std::remainder(cell.azimuth_rad - target_azimuth, 2 * std::numbers::pi));
    if (off < std::abs(std::remainder(nearest_azimuth - target_azimuth, 2 * std::numbers::pi)) - 1e-12) {
      nearest_azimuth = cell.azimuth_rad;
    }
  }
  for (std::size_t s = 0; s < map.strategies.size(); ++s) {
    const std::string name = std::string("reach.") + ThrowStrategyName(map.strategies[s]);
    out << name << ".reachable_cells: " << map.Reachable(s) << " of " << map.cells.size() << "\n";
    std::vector<std::pair<std::string, int>> counts;
    for (const ReachCell& cell : map.cells) {
      const std::string& cat = cell.results[s].category;
      auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == cat; });
      if (it == counts.end()) {
        counts.push_back({cat, 1});
      } else {
        ++it->second;
      }
    }
    out << name << ".outcomes:";
    for (std::size_t i = 0; i < counts.size(); ++i) {
      out << (i ? ", " : " ") << counts[i].first << " " << counts[i].second;
    }
    out << "\n";
    double band_min = std::numeric_limits<double>::infinity(), band_max = -band_min;
    int band_cells = 0;
    for (const ReachCell& cell : map.cells) {
      if (cell.azimuth_rad != nearest_azimuth || !cell.results[s].reachable) continue;
      band_min = std::min(band_min, cell.distance_m);
      band_max = std::max(band_max, cell.distance_m);
      ++band_cells;
    }
    out << name << ".distance_band_m: ";
    if (band_cells == 0) {
      out << "none";
    } else {
      out << Fixed(band_min, 3) << " " << Fixed(band_max, 3) << " (" << band_cells << " cells)";
    }
    out << " at azimuth " << Deg(nearest_azimuth) << " deg\n";
  }
  for (const EnvelopeBound& b : map.envelope) {
    if (b.azimuth_rad != nearest_azimuth) continue;
    out << "reach.envelope_bound_m: " << Fixed(b.bound_m, 3) << " at azimuth " << Deg(nearest_azimuth)
        << " deg (joint speed limits alone)\n";
    break;
  }
  if (map.cancelled) out << "reach.cancelled: yes (cells not run say 'not run')\n";
  const bool interrupted = map.cancelled;
  const std::size_t cells = map.cells.size();
  std::size_t run = 0;
  for (const ReachCell& cell : map.cells) run += cell.results.empty() || cell.results[0].category != "not run";
  c.session.reach = c.session.Stamp(std::move(map));
  if (interrupted) ReportInterrupt(c.session, "analyze reach", run, cells);
}

}  // namespace

void RegisterPlotCommands(CommandTable& table) {
  const std::vector<ArgSpec> file = {{.name = "FILE", .kind = ArgKind::kPath}};
  table.Add({.name = "plot circle",
             .args = file,
             .summary = "draw the plan's throw seen from above (the study's Fig. 7) as SVG",
             .help = "Top-down, to scale: the robot base, the platform, the held ring's centre during the throw\n"
                     "(and the throw circle for the circular strategy), the release point and velocity, the\n"
                     "tangent line on to the peg, the peg, the ring at release and at the predicted landing,\n"
                     "and the predicted landing point. Needs a plan. FILE must end in .svg.",
             .handler = PlotCircleCommand});
  table.Add({.name = "plot flight",
             .args = file,
             .summary = "draw the ring's planned (and simulated) flight, side view and from above, as SVG",
             .help = "Left, to scale: distance along the throw (horizontal, from the release towards the peg)\n"
                     "against height: the planned discrete flight (the simulator's), the exact parabola, the\n"
                     "peg, the ring's tube at release and where it crosses the peg-top height. After\n"
                     "'execute' or 'toss' also the simulated flight and its crossing. Right: the same\n"
                     "seen from above within 0.3 m of the peg. Needs a plan. FILE must end in .svg.",
             .handler = PlotFlightCommand});
  table.Add({.name = "plot joints",
             .args = file,
             .summary = "draw the arm joints' position, velocity and acceleration over the plan as SVG",
             .help = "Three panels (q, qd, qdd of iiwa_joint_1..7 over the plan's time), each joint's URDF\n"
                     "and scene limits as dashed lines in its colour, the throw shaded and the release\n"
                     "instant dotted. Needs a plan. FILE must end in .svg.",
             .handler = PlotJointsCommand});
  table.Add({.name = "plot reach",
             .args = file,
             .summary = "draw the last reach map from above, one panel per strategy, as SVG",
             .help = "Each grid cell of 'analyze reach' as its patch of the polar grid, green where the\n"
                     "strategy hits a peg there, else coloured by why not; the robot base, the platform,\n"
                     "the scene's peg, and the throwing envelope's bound ('analyze envelope') as a dashed\n"
                     "curve. FILE must end in .svg.",
             .handler = PlotReachCommand});
  table.Add({.name = "plot slip",
             .args = file,
             .summary = "draw the last slip analysis (margin, each component, the simulated slip) as SVG",
             .help = "Three panels over plan time: the margin of 'analyze slip' (slip predicted below 0; where no\n"
                     "capacity meets a demand the margin is -inf, shaded), each component's demand over\n"
                     "capacity (sliding, torsion, tilt, squeeze), and after 'execute' (or analyze slip\n"
                     "--execute) the ring's displacement and turn against the hand in the simulation.\n"
                     "FILE must end in .svg.",
             .handler = PlotSlipCommand});
  table.Add({.name = "plot sweep",
             .args = file,
             .summary = "draw the last sweep (landing error and slip per value) as SVG",
             .help = "Two panels against the swept value: the landing error (on target and missed apart, the\n"
                     "values not planned or not run at 0), and the largest slip (mm) and turn (deg) in the\n"
                     "grasp. A profile sweep puts the profiles side by side. FILE must end in .svg.",
             .handler = PlotSweepCommand});
  table.Add({.name = "plot trials",
             .args = file,
             .summary = "draw the last trials (targets by outcome, landing-error histogram) as SVG",
             .help = "Left, from above: the robot base, the band the targets were drawn from, every target\n"
                     "coloured by its outcome. Right: how many landings fell in each landing-error bin\n"
                     "(those of 'trials'). FILE must end in .svg.",
             .handler = PlotTrialsCommand});
  table.Add({.name = "analyze reach",
             .options = {{.name = "--strategy", .kind = ArgKind::kChoice, .value_name = "circular|sampled|both",
                          .choices = {"circular", "sampled", "both"}},
                         {.name = "--distance", .kind = ArgKind::kNumber, .value_name = "MIN MAX STEPS", .value_count = 3},
                         {.name = "--azimuth", .kind = ArgKind::kNumber, .value_name = "MIN_DEG MAX_DEG STEPS",
                          .value_count = 3},
                         {.name = "--threads", .kind = ArgKind::kInteger, .value_name = "N"},
                         {.name = "--reasons", .takes_value = false}},
             .summary = "the peg positions each throw strategy can hit within the joint limits",
             .help = "Moves the peg (in game peg_into_ring, the ring) over a polar grid around the robot base at\n"
                     "its own height and plans the whole toss for every cell and strategy (the grasp once).\n"
                     "A cell is ok when the plan keeps every joint limit and its predicted landing lies\n"
                     "within 1 mm of the peg-top centre; else the planner's reason, in short. The sampled\n"
                     "strategy gets 4 optimisations and 150 samples per cell and no time budget.\n"
                     "Defaults: --strategy both, --distance from 0.3 m every 0.1 m out to the throwing\n"
                     "envelope's bound at the peg's azimuth ('analyze envelope'; m from the base axis),\n"
                     "--azimuth (the peg's azimuth -60 and +60) 7 (deg from the base's +x), --threads: every\n"
                     "core. The result does not depend on the thread count. Prints one row per cell (x, y,\n"
                     "distance, azimuth, each strategy's result), then per strategy the reachable cells,\n"
                     "the outcomes and the reachable distance band at the grid azimuth nearest the peg's,\n"
                     "and the envelope's bound there.\n"
                     "--reasons also prints the planner's whole message for every cell that is not ok.\n"
                     "'plot reach FILE.svg' draws it.",
             .handler = AnalyzeReachCommand});
}

}  // namespace ringtoss::shell
