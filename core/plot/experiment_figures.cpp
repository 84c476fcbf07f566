#include "core/plot/experiment_figures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.h"

namespace ringtoss::plot {
namespace {

constexpr const char* kOnTarget = "#2ca02c";
constexpr const char* kMissed = "#d62728";
constexpr const char* kNotRun = "#7f7f7f";
constexpr int kMaxLinePoints = 2000;  // long series are thinned to about this many points

// A bin edge in mm, as short as it is exact: 1, 2, 5, 10, 100 (0.5 where it has a fraction).
std::string BinMillimetres(double m) {
  const double mm = 1e3 * m;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(std::abs(mm - std::round(mm)) < 1e-9 ? 0 : 1);
  s << mm;
  return s.str();
}

// Every k-th point so that a series has at most about kMaxLinePoints, always keeping the last.
template <typename Sample, typename Get>
std::vector<Point> Thinned(const std::vector<Sample>& samples, Get get) {
  std::vector<Point> points;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / kMaxLinePoints);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i % stride != 0 && i + 1 != samples.size()) continue;
    const Point p = get(samples[i]);
    if (std::isfinite(p.x) && std::isfinite(p.y)) points.push_back(p);
  }
  return points;
}

// The same, cut into runs of finite points: a value that cannot be drawn (an infinite ratio) breaks
// the line instead of being bridged as if it lay between its neighbours.
template <typename Sample, typename Get>
std::vector<std::vector<Point>> FiniteRuns(const std::vector<Sample>& samples, Get get) {
  std::vector<std::vector<Point>> runs(1);
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / kMaxLinePoints);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Point p = get(samples[i]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    // Thinned, but keeping each run's ends.
    const bool last_of_run = i + 1 == samples.size() || !std::isfinite(get(samples[i + 1]).y);
    if (i % stride != 0 && !last_of_run && !runs.back().empty()) continue;
    runs.back().push_back(p);
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

// One series drawn as several lines (its label on the first only).
void AddRuns(Panel& panel, const std::string& label, const char* colour, std::vector<std::vector<Point>> runs) {
  bool first = true;
  for (std::vector<Point>& run : runs) {
    panel.lines.push_back({.label = first ? label : "", .colour = colour, .points = std::move(run)});
    first = false;
  }
  if (first) panel.lines.push_back({.label = label, .colour = colour, .points = {}});  // still in the legend
}

// Shades the stretches of samples where `unbounded` holds, labelling the first.
template <typename Unbounded>
void ShadeStretches(Panel& panel, const std::vector<SlipSample>& samples, Unbounded unbounded, const std::string& label) {
  bool labelled = false;
  for (std::size_t i = 0; i < samples.size();) {
    if (!unbounded(samples[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < samples.size() && unbounded(samples[j + 1])) ++j;
    panel.bands.push_back({.axis = Axis::kX, .from = samples[i].t_s, .to = samples[j].t_s,
                           .label = labelled ? "" : label, .colour = kMissed, .opacity = 0.25});
    labelled = true;
    i = j + 1;
  }
}

}  // namespace

Figure SlipFigure(const SlipAnalysis& analysis, const ExecutionReport* execution) {
  if (analysis.samples.empty()) throw InputError("the slip analysis has no samples");
  Figure figure;
  figure.title = "grasp slip: demand against what the two pads can give";
  figure.panel_height_px = 300;
  figure.AddPanel("margin (1 - combined demand/capacity; slip predicted below 0)", "plan time (s)", "margin");
  figure.AddPanel("each component's demand over capacity", "plan time (s)", "demand / capacity");
  if (execution && !execution->grasp_slip.empty()) {
    figure.AddPanel("the simulation: the ring against the hand", "plan time (s)", "slip (mm), turn (deg)");
  }
  Panel& margin = figure.panels[0];  // references taken after every panel is added: the vector grows
  Panel& ratios = figure.panels[1];
  AddRuns(margin, "margin", kPalette[0],
          FiniteRuns(analysis.samples, [](const SlipSample& s) { return Point{s.t_s, s.margin}; }));
  margin.references.push_back({.axis = Axis::kY, .value = 0.0, .label = "slip limit", .colour = kMissed});
  // Stretches where the margin is unbounded below (a demand with no capacity at all) cannot be
  // drawn as a line: shaded instead, and the line breaks there.
  ShadeStretches(margin, analysis.samples, [](const SlipSample& s) { return !std::isfinite(s.margin); },
                 "margin unbounded below (no capacity)");
  bool any_margin = false;
  for (const LineSeries& line : margin.lines) any_margin = any_margin || !line.points.empty();
  if (!any_margin) margin.y_range = Range{-1.0, 1.0};
  // The whole analysed span on every panel (the automatic range would end with the finite margins),
  // a little wider on the left so that a line at the first sample (an onset at once) is not hidden
  // under the frame.
  const Range span{analysis.samples.front().t_s, analysis.samples.back().t_s};
  if (span.max > span.min) {
    const Range shown{span.min - 0.02 * (span.max - span.min), span.max};
    for (Panel& panel : figure.panels) panel.x_range = shown;
  }
  if (analysis.onset_time_s) {
    margin.references.push_back({.axis = Axis::kX, .value = *analysis.onset_time_s, .label = "predicted onset",
                                 .colour = kMissed, .dash = Dash::kDotted});
  }
  margin.legend = LegendPlace::kBottomLeft;

  const struct {
    const char* label;
    double SlipSample::*ratio;
  } components[] = {{"sliding", &SlipSample::sliding}, {"torsion", &SlipSample::torsion},
                    {"tilt", &SlipSample::tilt}, {"squeeze", &SlipSample::squeeze}};
  for (std::size_t k = 0; k < std::size(components); ++k) {
    const auto ratio = components[k].ratio;
    AddRuns(ratios, components[k].label, kPalette[k + 1],
            FiniteRuns(analysis.samples, [&](const SlipSample& s) { return Point{s.t_s, s.*ratio}; }));
  }
  // An infinite ratio is no 0: its stretch is shaded and the line breaks.
  ShadeStretches(ratios, analysis.samples,
                 [&](const SlipSample& s) {
                   return !std::isfinite(s.sliding) || !std::isfinite(s.torsion) || !std::isfinite(s.tilt) ||
                          !std::isfinite(s.squeeze);
                 },
                 "a ratio unbounded (demand on no capacity)");
  ratios.legend = LegendPlace::kTopLeft;

  if (execution && !execution->grasp_slip.empty()) {
    Panel& slip = figure.panels[2];
    slip.lines.push_back({.label = "displacement (mm)", .colour = kPalette[0],
                          .points = Thinned(execution->grasp_slip, [](const GraspSlipSample& s) {
                            return Point{s.t_s, 1e3 * s.slip_m};
                          })});
    slip.lines.push_back({.label = "turn (deg)", .colour = kPalette[3],
                          .points = Thinned(execution->grasp_slip, [](const GraspSlipSample& s) {
                            return Point{s.t_s, s.slip_rotation_rad * 180.0 / std::numbers::pi};
                          })});
    slip.references.push_back({.axis = Axis::kY, .value = 1.0, .label = "1 mm / 1 deg", .colour = "#000000"});
    slip.legend = LegendPlace::kTopLeft;
  }
  return figure;
}

Figure SweepFigure(const SweepResult& sweep) {
  if (sweep.points.empty()) throw InputError("the sweep has no values");
  const SweepParameterInfo& info = Info(sweep.parameter);
  const bool categorical = sweep.parameter == SweepParameter::kProfile;
  std::string x_label = info.name;
  if (*info.unit) x_label += std::string(" (") + info.unit + ")";
  Figure figure;
  figure.title = std::string("sweep of ") + info.name + (sweep.ideal_grasp ? " (ideal grasp)" : " (real grasp)");
  figure.panel_height_px = 320;
  figure.AddPanel("landing error", x_label, "landing error (mm)");
  figure.AddPanel("the ring in the grasp before the release", x_label, "slip (mm), turn (deg)");
  Panel& landing = figure.panels[0];  // references taken after both are added: the vector grows
  Panel& slip = figure.panels[1];
  MarkerSeries on{.label = "on target", .colour = kOnTarget, .points = {}};
  MarkerSeries off{.label = "missed", .colour = kMissed, .points = {}, .shape = MarkerShape::kCross, .size_px = 9};
  LineSeries error_line{.label = "", .colour = "#aaaaaa", .points = {}};
  LineSeries slip_line{.label = "max slip (mm)", .colour = kPalette[0], .points = {}};
  LineSeries turn_line{.label = "max turn (deg)", .colour = kPalette[3], .points = {}};
  std::vector<double> not_run;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const SweepPoint& p = sweep.points[i];
    const double x = categorical ? double(i) : p.value.number;
    if (categorical) {
      landing.notes.push_back({.at = {x, 0.0}, .text = SweepValueText(sweep.parameter, p.value), .anchor = Anchor::kMiddle,
                               .dx_px = 0, .dy_px = 14});
    }
    if (!p.done || p.result.status != TrialStatus::kRan || !std::isfinite(p.result.landing_error_m)) {
      not_run.push_back(x);
      continue;
    }
    const Point e{x, 1e3 * p.result.landing_error_m};
    error_line.points.push_back(e);
    (p.result.on_target ? on : off).points.push_back(e);
    slip_line.points.push_back({x, 1e3 * p.result.max_slip_m});
    turn_line.points.push_back({x, p.result.max_slip_rotation_rad * 180.0 / std::numbers::pi});
  }
  if (!categorical) landing.lines.push_back(error_line);
  landing.markers.push_back(on);
  landing.markers.push_back(off);
  // A value without a landing is no perfect hit at 0 mm: a vertical line at its x, on both panels.
  for (std::size_t k = 0; k < not_run.size(); ++k) {
    for (Panel* panel : {&landing, &slip}) {
      panel->references.push_back({.axis = Axis::kX, .value = not_run[k],
                                   .label = k == 0 && panel == &landing ? "not planned / not run" : "",
                                   .colour = kNotRun, .dash = Dash::kDashed, .width_px = 2.0});
    }
  }
  slip.lines.push_back(slip_line);
  slip.lines.push_back(turn_line);
  if (categorical) {
    for (Panel* panel : {&landing, &slip}) panel->x_range = Range{-0.5, double(sweep.points.size()) - 0.5};
    for (LineSeries& l : slip.lines) {
      MarkerSeries m{.label = l.label, .colour = l.colour, .points = l.points};
      slip.markers.push_back(m);
    }
    slip.lines.clear();
  }
  if (!categorical) {
    // Room beside the first and last value, so their markers are not cut in half by the frame.
    double lo = sweep.points.front().value.number, hi = lo;
    for (const SweepPoint& p : sweep.points) {
      lo = std::min(lo, p.value.number);
      hi = std::max(hi, p.value.number);
    }
    const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(0.05 * std::abs(lo), 1e-3);
    for (Panel* panel : {&landing, &slip}) panel->x_range = Range{lo - pad, hi + pad};
  }
  // Nothing to scale an axis by (every value failed): a unit range.
  if (on.points.empty() && off.points.empty()) landing.y_range = Range{0.0, 1.0};
  if (slip_line.points.empty()) slip.y_range = Range{0.0, 1.0};
  return figure;
}

Figure TrialsFigure(const Scene& scene, const TrialsResult& trials) {
  if (trials.trials.empty()) throw InputError("the trials have no targets");
  Figure figure;
  std::size_t done = 0;
  for (const TrialRecord& t : trials.trials) done += t.done ? 1 : 0;
  // An interrupted run says how much of it there is.
  const std::string count = done == trials.trials.size()
                                ? std::to_string(done) + " targets"
                                : std::to_string(done) + " of " + std::to_string(trials.trials.size()) +
                                      " targets (interrupted)";
  figure.title = "trials: " + count + ", seed " + std::to_string(trials.seed) +
                 (trials.ideal_grasp ? " (ideal grasp)" : " (real grasp)");
  figure.columns = 2;
  figure.panel_width_px = 560;
  figure.panel_height_px = 520;
  figure.AddPanel("targets seen from above", "x (m)", "y (m)");
  figure.AddPanel("landing errors", "landing error (mm)", "trials");
  Panel& map = figure.panels[0];  // references taken after both are added: the vector grows
  Panel& histogram = figure.panels[1];
  map.equal_aspect = true;
  const Eigen::Vector3d base = scene.robot.X_WBase.translation();
  map.circles.push_back({.centre = {base.x(), base.y()}, .radius = 0.1, .stroke = "#000000", .fill = "#dddddd",
                         .label = "robot base"});
  // The band: its two arcs and two edges.
  const TrialBand& band = trials.band;
  for (const double r : {band.min_distance_m, band.max_distance_m}) {
    LineSeries arc{.label = "", .colour = "#999999", .points = {}, .width_px = 1.0, .dash = Dash::kDashed};
    for (int k = 0; k <= 60; ++k) {
      const double a = band.min_azimuth_rad + (band.max_azimuth_rad - band.min_azimuth_rad) * k / 60.0;
      arc.points.push_back({base.x() + r * std::cos(a), base.y() + r * std::sin(a)});
    }
    map.lines.push_back(arc);
  }
  map.lines.front().label = "band";
  MarkerSeries on{.label = "on target", .colour = kOnTarget, .points = {}};
  MarkerSeries off{.label = "missed", .colour = kMissed, .points = {}, .shape = MarkerShape::kCross, .size_px = 9};
  MarkerSeries failed{.label = "plan or simulation failed", .colour = kNotRun, .points = {}, .shape = MarkerShape::kSquare};
  std::vector<int> counts(LandingHistogramEdges_m().size() + 1, 0);
  for (const TrialRecord& t : trials.trials) {
    if (!t.done) continue;
    const Point p{base.x() + t.offset.distance_m * std::cos(t.offset.azimuth_rad),
                  base.y() + t.offset.distance_m * std::sin(t.offset.azimuth_rad)};
    if (t.result.status != TrialStatus::kRan) {
      failed.points.push_back(p);
      continue;
    }
    (t.result.on_target ? on : off).points.push_back(p);
    if (!std::isfinite(t.result.landing_error_m)) continue;
    const auto& edges = LandingHistogramEdges_m();
    const std::size_t bin = std::upper_bound(edges.begin(), edges.end(), t.result.landing_error_m) - edges.begin();
    ++counts[bin];
  }
  for (MarkerSeries* m : {&on, &off, &failed}) {
    if (!m->points.empty()) map.markers.push_back(*m);
  }
  map.legend = LegendPlace::kTopLeft;

  const auto& edges = LandingHistogramEdges_m();
  int highest = 1;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    highest = std::max(highest, counts[b]);
    const double x = double(b);
    if (counts[b] > 0) {
      histogram.rects.push_back({.min = {x - 0.4, 0.0}, .max = {x + 0.4, double(counts[b])}, .stroke = "#1f77b4",
                                 .fill = "#1f77b4"});
    }
    // Each bar is named by its bin under the axis (not by its index): "<1", "1-2", ..., ">100" mm.
    std::string text;
    if (b == 0) text = "<" + BinMillimetres(edges[0]);
    else if (b < edges.size()) text = BinMillimetres(edges[b - 1]) + "-" + BinMillimetres(edges[b]);
    else text = ">" + BinMillimetres(edges.back());
    histogram.x_tick_labels.push_back({x, text});
  }
  histogram.x_range = Range{-0.5, double(counts.size()) - 0.5};
  histogram.y_range = Range{0.0, double(highest) * 1.1};
  histogram.y_whole_ticks = true;
  histogram.grid = true;
  histogram.legend = LegendPlace::kNone;
  return figure;
}

}  // namespace ringtoss::plot
