#pragma once
// A small SVG chart writer of our own (no dependency): a figure of one or more panels laid out in
// a grid; each panel has axes with round-valued ticks, axis labels (with units), a title, line and
// marker series, reference lines (dashed limits), shaded bands, shapes (circles, segments and
// arrows, rectangles, polygons) in data coordinates, text notes and a legend. An equal-aspect panel
// (one metre as long on both axes) draws geometric views (top-down, side). Output is deterministic
// text (every coordinate with fixed decimals), so charts can be golden-tested.
//
// Building a chart:
//   plot::Figure figure;
//   figure.title = "slip margin";
//   plot::Panel& panel = figure.AddPanel("margin over time", "time (s)", "margin (N)");
//   panel.lines.push_back({.label = "pad 1", .colour = plot::kPalette[0], .points = {{0, 1}, {1, 2}}});
//   panel.markers.push_back({.label = "release", .colour = "#d62728", .points = {{0.5, 1.5}}});
//   panel.references.push_back({.axis = plot::Axis::kY, .value = 0.0, .label = "limit", .colour = "#000000"});
//   plot::WriteSvg("slip.svg", figure);   // or RenderSvg(figure) for the text
// Layout(figure) gives every panel's data->pixel mapping (what tests check pixels against).

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ringtoss::plot {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct Range {
  double min = 0.0;
  double max = 1.0;
};

enum class Axis { kX, kY };
enum class Dash { kSolid, kDashed, kDotted };
enum class MarkerShape { kCircle, kSquare, kCross, kDiamond };
enum class Anchor { kStart, kMiddle, kEnd };
enum class LegendPlace { kTopRight, kTopLeft, kBottomRight, kBottomLeft, kOutsideRight, kNone };

// Ten distinguishable colours (the Tableau 10 palette), "#rrggbb".
extern const std::array<const char*, 10> kPalette;

struct LineSeries {
  std::string label{};  // empty: not in the legend
  std::string colour = "#1f77b4";
  std::vector<Point> points{};
  double width_px = 1.5;
  Dash dash = Dash::kSolid;
};

struct MarkerSeries {
  std::string label{};
  std::string colour = "#1f77b4";
  std::vector<Point> points{};
  MarkerShape shape = MarkerShape::kCircle;
  double size_px = 7.0;  // the marker's width
};

// A line across the whole panel at x = value (Axis::kX) or y = value (Axis::kY).
struct ReferenceLine {
  Axis axis = Axis::kY;
  double value = 0.0;
  std::string label{};  // legend entry; empty: none
  std::string colour = "#000000";
  Dash dash = Dash::kDashed;
  double width_px = 1.0;
};

// A shaded strip across the whole panel between from and to, on x (vertical strip) or y.
struct Band {
  Axis axis = Axis::kX;
  double from = 0.0;
  double to = 0.0;
  std::string label{};
  std::string colour = "#cccccc";
  double opacity = 0.35;
};

// Shapes in data coordinates (their size scales with the axes: true to scale on an equal-aspect
// panel). fill "none": outline only; stroke "none": no outline.
struct CircleShape {
  Point centre{};
  double radius = 0.0;
  std::string stroke = "#000000";
  std::string fill = "none";
  double width_px = 1.0;
  Dash dash = Dash::kSolid;
  std::string label{};
  double fill_opacity = 1.0;
};

struct SegmentShape {
  Point from{};
  Point to{};
  std::string colour = "#000000";
  double width_px = 1.0;
  Dash dash = Dash::kSolid;
  bool arrow = false;  // an arrowhead at `to`
  std::string label{};
};

struct RectShape {
  Point min{};
  Point max{};
  std::string stroke = "#000000";
  std::string fill = "none";
  double width_px = 1.0;
  std::string label{};
  double fill_opacity = 1.0;
};

struct PolygonShape {
  std::vector<Point> points{};  // closed
  std::string stroke = "#000000";
  std::string fill = "none";
  double width_px = 1.0;
  std::string label{};
  double fill_opacity = 1.0;
};

struct TextNote {
  Point at{};  // data coordinates
  std::string text{};
  std::string colour = "#000000";
  Anchor anchor = Anchor::kStart;
  double dx_px = 4.0;  // offset from `at` (pixels; +y down)
  double dy_px = -4.0;
  double size_px = 11.0;
};

struct Panel {
  std::string title{};
  std::string x_label{};  // with its unit, e.g. "time (s)"
  std::string y_label{};
  // One data unit is as long on both axes; the ranges grow to fill the plot area.
  bool equal_aspect = false;
  // Fixed ranges; unset: from the data (padded, and widened to round ticks unless equal_aspect).
  std::optional<Range> x_range{};
  std::optional<Range> y_range{};
  LegendPlace legend = LegendPlace::kTopRight;
  bool grid = true;
  // x ticks with names of their own (bins, categories) in place of numbers; empty: numeric ticks.
  std::vector<std::pair<double, std::string>> x_tick_labels{};
  // Counts: y ticks at whole numbers only (no half a trial).
  bool y_whole_ticks = false;

  // Drawn in this order: bands, shapes, reference lines, lines, markers, notes.
  std::vector<Band> bands{};
  std::vector<PolygonShape> polygons{};
  std::vector<RectShape> rects{};
  std::vector<CircleShape> circles{};
  std::vector<SegmentShape> segments{};
  std::vector<ReferenceLine> references{};
  std::vector<LineSeries> lines{};
  std::vector<MarkerSeries> markers{};
  std::vector<TextNote> notes{};
};

struct Figure {
  std::string title{};
  std::vector<Panel> panels{};
  int columns = 1;                 // panels per row
  double panel_width_px = 720.0;   // each panel's cell, axes and margins included
  double panel_height_px = 420.0;

  Panel& AddPanel(std::string title, std::string x_label, std::string y_label);
};

// Where a panel's plot area lies in the SVG, and its data ranges: the data->pixel mapping.
struct PanelLayout {
  double left_px = 0.0;  // plot area, SVG pixels (y down)
  double top_px = 0.0;
  double width_px = 0.0;
  double height_px = 0.0;
  Range x{};
  Range y{};
  std::vector<double> x_ticks{};
  std::vector<double> y_ticks{};
  double PixelX(double x_data) const;
  double PixelY(double y_data) const;
};

struct FigureLayout {
  double width_px = 0.0;
  double height_px = 0.0;
  std::vector<PanelLayout> panels{};
};

// A round tick spacing (1, 2 or 5 times a power of ten) giving about `target` intervals over span.
// span > 0 and finite, target >= 1; else InputError.
double NiceStep(double span, int target);
// The multiples of NiceStep(max - min, target) within [min, max] (a tolerance of 1e-9 steps).
std::vector<double> NiceTicks(double min, double max, int target);
// Decimals that show every multiple of step exactly (0 for step >= 1).
int TickDecimals(double step);

// Throws InputError for a figure without panels, a non-finite coordinate or an empty range.
FigureLayout Layout(const Figure& figure);
std::string RenderSvg(const Figure& figure);
// Writes RenderSvg(figure) to path. Throws InputError when the file cannot be written.
void WriteSvg(const std::filesystem::path& path, const Figure& figure);

}  // namespace ringtoss::plot
