#include "core/plot/chart.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "core/text/file_write.h"
#include "core/text/number_text.h"
#include "core/text/markup_escape.h"

namespace ringtoss::plot {

const std::array<const char*, 10> kPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                              "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

namespace {

// Pixel sizes of a panel's cell.
constexpr double kMarginLeft = 74.0;
constexpr double kMarginRight = 18.0;
constexpr double kMarginTop = 30.0;
constexpr double kMarginBottom = 48.0;
constexpr double kFigureTitle = 30.0;
constexpr double kTextSize = 11.0;
constexpr double kCharWidth = 0.6;  // average glyph width / font size (DejaVu Sans, an estimate)
constexpr double kLegendRow = 16.0;
constexpr double kLegendSwatch = 22.0;

std::string Px(double v) { return FixedText(v, 2); }

const char* DashArray(Dash dash) {
  switch (dash) {
    case Dash::kDashed: return " stroke-dasharray=\"6 4\"";
    case Dash::kDotted: return " stroke-dasharray=\"2 3\"";
    case Dash::kSolid: break;
  }
  return "";
}

const char* AnchorName(Anchor anchor) {
  switch (anchor) {
    case Anchor::kMiddle: return "middle";
    case Anchor::kEnd: return "end";
    case Anchor::kStart: break;
  }
  return "start";
}

double TextWidth(const std::string& text, double size_px) {
  // Count UTF-8 code points, not bytes.
  std::size_t chars = 0;
  for (unsigned char c : text) chars += (c & 0xC0) != 0x80;
  return static_cast<double>(chars) * size_px * kCharWidth;
}

// Extent of finite values on one axis.
struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void Add(double v, const char* what) {
    if (!std::isfinite(v)) throw InputError(std::string("plot: a non-finite coordinate in ") + what);
    min = std::min(min, v);
    max = std::max(max, v);
  }
  bool empty() const { return !(min <= max); }
};

void AddPoint(Extent& x, Extent& y, const Point& p, const char* what) {
  x.Add(p.x, what);
  y.Add(p.y, what);
}

void DataExtents(const Panel& panel, Extent& x, Extent& y) {
  for (const Band& b : panel.bands) {
    Extent& e = b.axis == Axis::kX ? x : y;
    e.Add(b.from, "a band");
    e.Add(b.to, "a band");
  }
  for (const PolygonShape& s : panel.polygons) {
    for (const Point& p : s.points) AddPoint(x, y, p, "a polygon");
  }
  for (const RectShape& s : panel.rects) {
    AddPoint(x, y, s.min, "a rectangle");
    AddPoint(x, y, s.max, "a rectangle");
  }
  for (const CircleShape& s : panel.circles) {
    if (!std::isfinite(s.radius) || s.radius < 0.0) throw InputError("plot: a circle's radius must be finite and >= 0");
    AddPoint(x, y, {s.centre.x - s.radius, s.centre.y - s.radius}, "a circle");
    AddPoint(x, y, {s.centre.x + s.radius, s.centre.y + s.radius}, "a circle");
  }
  for (const SegmentShape& s : panel.segments) {
    AddPoint(x, y, s.from, "a segment");
    AddPoint(x, y, s.to, "a segment");
  }
  for (const ReferenceLine& r : panel.references) (r.axis == Axis::kX ? x : y).Add(r.value, "a reference line");
  // Lines may carry NaN points (gaps); infinities are errors.
  for (const LineSeries& s : panel.lines) {
    for (const Point& p : s.points) {
      if (std::isnan(p.x) || std::isnan(p.y)) continue;
      AddPoint(x, y, p, "a line series");
    }
  }
  for (const MarkerSeries& s : panel.markers) {
    for (const Point& p : s.points) AddPoint(x, y, p, "a marker series");
  }
  for (const TextNote& n : panel.notes) AddPoint(x, y, n.at, "a text note");
}

Range Padded(const Extent& e, double fraction) {
  if (e.empty()) return {0.0, 1.0};
  double lo = e.min, hi = e.max;
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double half = std::abs(lo) > 1e-12 ? 0.1 * std::abs(lo) : 0.5;
    return {lo - half, hi + half};
  }
  const double pad = fraction * (hi - lo);
  return {lo - pad, hi + pad};
}

// The range widened to multiples of its tick step; step_out gets the step.
Range SnapToTicks(Range r, int target, double& step_out) {
  const double step = NiceStep(r.max - r.min, target);
  step_out = step;
  return {std::floor(r.min / step + 1e-9) * step, std::ceil(r.max / step - 1e-9) * step};
}

std::vector<double> TicksWithStep(double min, double max, double step) {
  std::vector<double> ticks;
  const long long first = static_cast<long long>(std::ceil(min / step - 1e-9));
  const long long last = static_cast<long long>(std::floor(max / step + 1e-9));
  for (long long k = first; k <= last; ++k) {
    const double t = static_cast<double>(k) * step;
    ticks.push_back(t == 0.0 ? 0.0 : t);  // no -0
  }
  return ticks;
}

void CheckRange(const Range& r, const char* axis) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max) || !(r.max > r.min)) {
    throw InputError(std::string("plot: the ") + axis + " range must be finite with max > min");
  }
}

int TickTarget(double pixels, double per_tick) { return std::max(2, static_cast<int>(pixels / per_tick)); }

// A legend entry: what its swatch looks like.
struct LegendEntry {
  enum Kind { kLine, kFill, kMarker } kind = kLine;
  std::string label;
  std::string colour;
  Dash dash = Dash::kSolid;
  MarkerShape shape = MarkerShape::kCircle;
  double opacity = 1.0;
};

std::vector<LegendEntry> LegendEntries(const Panel& panel) {
  std::vector<LegendEntry> entries;
  auto add = [&](LegendEntry e) {
    if (e.label.empty()) return;
    for (const LegendEntry& old : entries) {
      if (old.label == e.label) return;
    }
    entries.push_back(std::move(e));
  };
  auto filled = [](const std::string& fill) { return fill != "none"; };
  for (const Band& b : panel.bands) add({LegendEntry::kFill, b.label, b.colour, Dash::kSolid, {}, b.opacity});
  for (const PolygonShape& s : panel.polygons) {
    add({filled(s.fill) ? LegendEntry::kFill : LegendEntry::kLine, s.label, filled(s.fill) ? s.fill : s.stroke,
         Dash::kSolid, {}, s.fill_opacity});
  }
  for (const RectShape& s : panel.rects) {
    add({filled(s.fill) ? LegendEntry::kFill : LegendEntry::kLine, s.label, filled(s.fill) ? s.fill : s.stroke,
         Dash::kSolid, {}, s.fill_opacity});
  }
  for (const CircleShape& s : panel.circles) {
    add({filled(s.fill) ? LegendEntry::kFill : LegendEntry::kLine, s.label, filled(s.fill) ? s.fill : s.stroke, s.dash,
         {}, s.fill_opacity});
  }
  for (const SegmentShape& s : panel.segments) add({LegendEntry::kLine, s.label, s.colour, s.dash});
  for (const ReferenceLine& r : panel.references) add({LegendEntry::kLine, r.label, r.colour, r.dash});
  for (const LineSeries& s : panel.lines) add({LegendEntry::kLine, s.label, s.colour, s.dash});
  for (const MarkerSeries& s : panel.markers) add({LegendEntry::kMarker, s.label, s.colour, Dash::kSolid, s.shape});
  return entries;
}

double LegendWidth(const std::vector<LegendEntry>& entries) {
  double text = 0.0;
  for (const LegendEntry& e : entries) text = std::max(text, TextWidth(e.label, kTextSize));
  return 8.0 + kLegendSwatch + 6.0 + text + 8.0;
}

class SvgWriter {
 public:
  std::ostringstream out;

  void Marker(const MarkerSeries& s, double px, double py) {
    const double h = s.size_px / 2.0;
    switch (s.shape) {
      case MarkerShape::kCircle:
        out << "<circle cx=\"" << Px(px) << "\" cy=\"" << Px(py) << "\" r=\"" << Px(h) << "\" fill=\"" << s.colour
            << "\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
        break;
      case MarkerShape::kSquare:
        out << "<rect x=\"" << Px(px - h) << "\" y=\"" << Px(py - h) << "\" width=\"" << Px(2 * h) << "\" height=\""
            << Px(2 * h) << "\" fill=\"" << s.colour << "\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
        break;
      case MarkerShape::kDiamond:
        out << "<polygon points=\"" << Px(px) << "," << Px(py - h) << " " << Px(px + h) << "," << Px(py) << " "
            << Px(px) << "," << Px(py + h) << " " << Px(px - h) << "," << Px(py) << "\" fill=\"" << s.colour
            << "\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
        break;
      case MarkerShape::kCross:
        out << "<path d=\"M" << Px(px - h) << "," << Px(py - h) << " L" << Px(px + h) << "," << Px(py + h) << " M"
            << Px(px - h) << "," << Px(py + h) << " L" << Px(px + h) << "," << Px(py - h) << "\" stroke=\""
            << s.colour << "\" stroke-width=\"2\" fill=\"none\"/>\n";
        break;
    }
  }

  void Text(double x, double y, const std::string& text, double size, const char* anchor,
            const std::string& colour = "#000000", const std::string& extra = "") {
    out << "<text x=\"" << Px(x) << "\" y=\"" << Px(y) << "\" font-size=\"" << Px(size) << "\" text-anchor=\""
        << anchor << "\" fill=\"" << colour << "\"" << extra << ">" << EscapeMarkup(text) << "</text>\n";
  }
};

std::string Opacity(const char* attribute, double opacity) {
  if (opacity >= 1.0) return "";
  std::ostringstream s;
  s << " " << attribute << "=\"" << FixedText(std::clamp(opacity, 0.0, 1.0), 3) << "\"";
  return s.str();
}

void RenderPanel(SvgWriter& w, const Panel& panel, const PanelLayout& L, int index) {
  std::ostream& out = w.out;
  const double left = L.left_px, top = L.top_px, right = L.left_px + L.width_px, bottom = L.top_px + L.height_px;
  out << "<g id=\"panel" << index << "\">\n";
  out << "<clipPath id=\"clip" << index << "\"><rect x=\"" << Px(left) << "\" y=\"" << Px(top) << "\" width=\""
      << Px(L.width_px) << "\" height=\"" << Px(L.height_px) << "\"/></clipPath>\n";
  out << "<rect x=\"" << Px(left) << "\" y=\"" << Px(top) << "\" width=\"" << Px(L.width_px) << "\" height=\""
      << Px(L.height_px) << "\" fill=\"#ffffff\" stroke=\"none\"/>\n";
  if (panel.grid) {
    for (double t : L.x_ticks) {
      out << "<line x1=\"" << Px(L.PixelX(t)) << "\" y1=\"" << Px(top) << "\" x2=\"" << Px(L.PixelX(t)) << "\" y2=\""
          << Px(bottom) << "\" stroke=\"#e6e6e6\" stroke-width=\"1\"/>\n";
    }
    for (double t : L.y_ticks) {
      out << "<line x1=\"" << Px(left) << "\" y1=\"" << Px(L.PixelY(t)) << "\" x2=\"" << Px(right) << "\" y2=\""
          << Px(L.PixelY(t)) << "\" stroke=\"#e6e6e6\" stroke-width=\"1\"/>\n";
    }
  }

  out << "<g clip-path=\"url(#clip" << index << ")\">\n";
  for (const Band& b : panel.bands) {
    if (b.axis == Axis::kX) {
      const double x0 = L.PixelX(std::min(b.from, b.to)), x1 = L.PixelX(std::max(b.from, b.to));
      out << "<rect x=\"" << Px(x0) << "\" y=\"" << Px(top) << "\" width=\"" << Px(x1 - x0) << "\" height=\""
          << Px(L.height_px) << "\" fill=\"" << b.colour << "\"" << Opacity("fill-opacity", b.opacity) << "/>\n";
    } else {
      const double y0 = L.PixelY(std::max(b.from, b.to)), y1 = L.PixelY(std::min(b.from, b.to));
      out << "<rect x=\"" << Px(left) << "\" y=\"" << Px(y0) << "\" width=\"" << Px(L.width_px) << "\" height=\""
          << Px(y1 - y0) << "\" fill=\"" << b.colour << "\"" << Opacity("fill-opacity", b.opacity) << "/>\n";
    }
  }
  for (const PolygonShape& s : panel.polygons) {
    out << "<polygon points=\"";
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      out << (i ? " " : "") << Px(L.PixelX(s.points[i].x)) << "," << Px(L.PixelY(s.points[i].y));
    }
    out << "\" fill=\"" << s.fill << "\"" << Opacity("fill-opacity", s.fill_opacity) << " stroke=\"" << s.stroke
        << "\" stroke-width=\"" << Px(s.width_px) << "\"/>\n";
  }
  for (const RectShape& s : panel.rects) {
    const double x0 = L.PixelX(std::min(s.min.x, s.max.x)), x1 = L.PixelX(std::max(s.min.x, s.max.x));
    const double y0 = L.PixelY(std::max(s.min.y, s.max.y)), y1 = L.PixelY(std::min(s.min.y, s.max.y));
    out << "<rect x=\"" << Px(x0) << "\" y=\"" << Px(y0) << "\" width=\"" << Px(x1 - x0) << "\" height=\""
        << Px(y1 - y0) << "\" fill=\"" << s.fill << "\"" << Opacity("fill-opacity", s.fill_opacity) << " stroke=\""
        << s.stroke << "\" stroke-width=\"" << Px(s.width_px) << "\"/>\n";
  }
  for (const CircleShape& s : panel.circles) {
    // An ellipse: on a panel that is not equal-aspect the circle's two radii differ in pixels.
    const double rx = std::abs(L.PixelX(s.centre.x + s.radius) - L.PixelX(s.centre.x));
    const double ry = std::abs(L.PixelY(s.centre.y + s.radius) - L.PixelY(s.centre.y));
    out << "<ellipse cx=\"" << Px(L.PixelX(s.centre.x)) << "\" cy=\"" << Px(L.PixelY(s.centre.y)) << "\" rx=\""
        << Px(rx) << "\" ry=\"" << Px(ry) << "\" fill=\"" << s.fill << "\"" << Opacity("fill-opacity", s.fill_opacity)
        << " stroke=\"" << s.stroke << "\" stroke-width=\"" << Px(s.width_px) << "\"" << DashArray(s.dash) << "/>\n";
  }
  for (const SegmentShape& s : panel.segments) {
    const double x0 = L.PixelX(s.from.x), y0 = L.PixelY(s.from.y), x1 = L.PixelX(s.to.x), y1 = L.PixelY(s.to.y);
    out << "<line x1=\"" << Px(x0) << "\" y1=\"" << Px(y0) << "\" x2=\"" << Px(x1) << "\" y2=\"" << Px(y1)
        << "\" stroke=\"" << s.colour << "\" stroke-width=\"" << Px(s.width_px) << "\"" << DashArray(s.dash) << "/>\n";
    const double len = std::hypot(x1 - x0, y1 - y0);
    if (s.arrow && len > 1e-9) {
      const double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
      const double head = 10.0 + 2.0 * s.width_px, half = 0.4 * head;
      const double bx = x1 - head * ux, by = y1 - head * uy;
      out << "<polygon points=\"" << Px(x1) << "," << Px(y1) << " " << Px(bx - half * uy) << "," << Px(by + half * ux)
          << " " << Px(bx + half * uy) << "," << Px(by - half * ux) << "\" fill=\"" << s.colour << "\"/>\n";
    }
  }
  for (const ReferenceLine& r : panel.references) {
    if (r.axis == Axis::kX) {
      const double x = L.PixelX(r.value);
      out << "<line x1=\"" << Px(x) << "\" y1=\"" << Px(top) << "\" x2=\"" << Px(x) << "\" y2=\"" << Px(bottom);
    } else {
      const double y = L.PixelY(r.value);
      out << "<line x1=\"" << Px(left) << "\" y1=\"" << Px(y) << "\" x2=\"" << Px(right) << "\" y2=\"" << Px(y);
    }
    out << "\" stroke=\"" << r.colour << "\" stroke-width=\"" << Px(r.width_px) << "\"" << DashArray(r.dash) << "/>\n";
  }
  for (const LineSeries& s : panel.lines) {
    // One polyline per run of finite points; points that land on the previous pixel are dropped.
    std::string run;
    std::string last;
    int count = 0;
    auto flush = [&] {
      if (count >= 2) {
        out << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << Px(s.width_px)
            << "\" stroke-linejoin=\"round\"" << DashArray(s.dash) << " points=\"" << run << "\"/>\n";
      }
      run.clear();
      last.clear();
      count = 0;
    };
    for (const Point& p : s.points) {
      if (std::isnan(p.x) || std::isnan(p.y)) {
        flush();
        continue;
      }
      const std::string xy = Px(L.PixelX(p.x)) + "," + Px(L.PixelY(p.y));
      if (xy == last) continue;
      if (count) run += ' ';
      run += xy;
      last = xy;
      ++count;
    }
    flush();
  }
  for (const MarkerSeries& s : panel.markers) {
    for (const Point& p : s.points) w.Marker(s, L.PixelX(p.x), L.PixelY(p.y));
  }
  for (const TextNote& n : panel.notes) {
    w.Text(L.PixelX(n.at.x) + n.dx_px, L.PixelY(n.at.y) + n.dy_px, n.text, n.size_px, AnchorName(n.anchor), n.colour);
  }
  out << "</g>\n";

  // Frame, ticks, labels, title.
  out << "<rect x=\"" << Px(left) << "\" y=\"" << Px(top) << "\" width=\"" << Px(L.width_px) << "\" height=\""
      << Px(L.height_px) << "\" fill=\"none\" stroke=\"#444444\" stroke-width=\"1\"/>\n";
  const int x_decimals = L.x_ticks.size() > 1 && panel.x_tick_labels.empty() ? TickDecimals(L.x_ticks[1] - L.x_ticks[0]) : 2;
  const int y_decimals = L.y_ticks.size() > 1 ? TickDecimals(L.y_ticks[1] - L.y_ticks[0]) : 2;
  for (std::size_t k = 0; k < L.x_ticks.size(); ++k) {
    const double x = L.PixelX(L.x_ticks[k]);
    out << "<line x1=\"" << Px(x) << "\" y1=\"" << Px(bottom) << "\" x2=\"" << Px(x) << "\" y2=\"" << Px(bottom + 5)
        << "\" stroke=\"#444444\" stroke-width=\"1\"/>\n";
    const std::string text =
        panel.x_tick_labels.empty() ? FixedText(L.x_ticks[k], x_decimals) : panel.x_tick_labels[k].second;
    w.Text(x, bottom + 17, text, kTextSize, "middle");
  }
  for (double t : L.y_ticks) {
    const double y = L.PixelY(t);
    out << "<line x1=\"" << Px(left - 5) << "\" y1=\"" << Px(y) << "\" x2=\"" << Px(left) << "\" y2=\"" << Px(y)
        << "\" stroke=\"#444444\" stroke-width=\"1\"/>\n";
    w.Text(left - 8, y + 4, FixedText(t, y_decimals), kTextSize, "end");
  }
  if (!panel.x_label.empty()) w.Text((left + right) / 2, bottom + 36, panel.x_label, 12.0, "middle");
  if (!panel.y_label.empty()) {
    const double x = left - 56, y = (top + bottom) / 2;
    w.Text(x, y, panel.y_label, 12.0, "middle", "#000000",
           " transform=\"rotate(-90 " + Px(x) + " " + Px(y) + ")\"");
  }
  if (!panel.title.empty()) w.Text((left + right) / 2, top - 10, panel.title, 13.0, "middle", "#000000", " font-weight=\"bold\"");

  // Legend.
  const std::vector<LegendEntry> entries = LegendEntries(panel);
  if (!entries.empty() && panel.legend != LegendPlace::kNone) {
    const double lw = LegendWidth(entries), lh = 6.0 + kLegendRow * static_cast<double>(entries.size());
    double lx = right - lw - 8, ly = top + 8;
    switch (panel.legend) {
      case LegendPlace::kTopLeft: lx = left + 8; break;
      case LegendPlace::kBottomRight: ly = bottom - lh - 8; break;
      case LegendPlace::kBottomLeft: lx = left + 8; ly = bottom - lh - 8; break;
      case LegendPlace::kOutsideRight: lx = right + 10; ly = top; break;
      default: break;
    }
    out << "<g id=\"legend" << index << "\">\n";
    out << "<rect x=\"" << Px(lx) << "\" y=\"" << Px(ly) << "\" width=\"" << Px(lw) << "\" height=\"" << Px(lh)
        << "\" fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#999999\" stroke-width=\"0.8\"/>\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const LegendEntry& e = entries[i];
      const double cy = ly + 3.0 + kLegendRow * (static_cast<double>(i) + 0.5);
      const double sx = lx + 8;
      switch (e.kind) {
        case LegendEntry::kLine:
          out << "<line x1=\"" << Px(sx) << "\" y1=\"" << Px(cy) << "\" x2=\"" << Px(sx + kLegendSwatch) << "\" y2=\""
              << Px(cy) << "\" stroke=\"" << e.colour << "\" stroke-width=\"2\"" << DashArray(e.dash) << "/>\n";
          break;
        case LegendEntry::kFill:
          out << "<rect x=\"" << Px(sx) << "\" y=\"" << Px(cy - 5) << "\" width=\"" << Px(kLegendSwatch)
              << "\" height=\"10\" fill=\"" << e.colour << "\"" << Opacity("fill-opacity", e.opacity)
              << " stroke=\"#666666\" stroke-width=\"0.5\"/>\n";
          break;
        case LegendEntry::kMarker: {
          MarkerSeries m;
          m.colour = e.colour;
          m.shape = e.shape;
          w.Marker(m, sx + kLegendSwatch / 2, cy);
          break;
        }
      }
      w.Text(sx + kLegendSwatch + 6, cy + 4, e.label, kTextSize, "start");
    }
    out << "</g>\n";
  }
  out << "</g>\n";
}

}  // namespace

double NiceStep(double span, int target) {
  if (!std::isfinite(span) || !(span > 0.0) || target < 1) {
    throw InputError("plot: tick spacing needs a finite span > 0 and a target of at least 1 tick");
  }
  const double raw = span / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double nice = norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0;
  return nice * magnitude;
}

std::vector<double> NiceTicks(double min, double max, int target) {
  return TicksWithStep(min, max, NiceStep(max - min, target));
}

int TickDecimals(double step) {
  if (!(step > 0.0) || step >= 1.0 - 1e-12) return 0;
  return static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
}

double PanelLayout::PixelX(double x_data) const { return left_px + (x_data - x.min) / (x.max - x.min) * width_px; }

double PanelLayout::PixelY(double y_data) const {
  return top_px + height_px - (y_data - y.min) / (y.max - y.min) * height_px;
}

Panel& Figure::AddPanel(std::string title_text, std::string x_label, std::string y_label) {
  Panel panel;
  panel.title = std::move(title_text);
  panel.x_label = std::move(x_label);
  panel.y_label = std::move(y_label);
  panels.push_back(std::move(panel));
  return panels.back();
}

FigureLayout Layout(const Figure& figure) {
  if (figure.panels.empty()) throw InputError("plot: a figure needs at least one panel");
  if (figure.columns < 1) throw InputError("plot: a figure needs at least one column");
  if (!(figure.panel_width_px >= 200.0) || !(figure.panel_height_px >= 150.0) || !std::isfinite(figure.panel_width_px) ||
      !std::isfinite(figure.panel_height_px)) {
    throw InputError("plot: panels must be at least 200 x 150 px");
  }
  FigureLayout layout;
  const int columns = std::min<int>(figure.columns, static_cast<int>(figure.panels.size()));
  const int rows = (static_cast<int>(figure.panels.size()) + columns - 1) / columns;
  const double title_px = figure.title.empty() ? 0.0 : kFigureTitle;
  // Every cell of a column is as wide as the widest one there (legends outside widen a cell).
  std::vector<double> cell_width(columns, figure.panel_width_px);
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const Panel& p = figure.panels[i];
    if (p.legend == LegendPlace::kOutsideRight) {
      const std::vector<LegendEntry> entries = LegendEntries(p);
      if (!entries.empty()) {
        const int c = static_cast<int>(i) % columns;
        cell_width[c] = std::max(cell_width[c], figure.panel_width_px + LegendWidth(entries) + 12.0);
      }
    }
  }
  std::vector<double> column_left(columns, 0.0);
  for (int c = 1; c < columns; ++c) column_left[c] = column_left[c - 1] + cell_width[c - 1];
  layout.width_px = column_left.back() + cell_width.back();
  layout.height_px = title_px + rows * figure.panel_height_px;

  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const Panel& panel = figure.panels[i];
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    PanelLayout L;
    L.left_px = column_left[c] + kMarginLeft;
    L.top_px = title_px + r * figure.panel_height_px + kMarginTop;
    L.width_px = figure.panel_width_px - kMarginLeft - kMarginRight;
    L.height_px = figure.panel_height_px - kMarginTop - kMarginBottom;
    Extent ex, ey;
    DataExtents(panel, ex, ey);
    const int x_target = TickTarget(L.width_px, 90.0), y_target = TickTarget(L.height_px, 55.0);
    std::optional<double> x_step, y_step;  // the ticks of a snapped range are its own multiples
    if (panel.equal_aspect) {
      Range x = panel.x_range ? *panel.x_range : Padded(ex, 0.05);
      Range y = panel.y_range ? *panel.y_range : Padded(ey, 0.05);
      CheckRange(x, "x");
      CheckRange(y, "y");
      const double scale = std::min(L.width_px / (x.max - x.min), L.height_px / (y.max - y.min));  // px per unit
      const double grow_x = (L.width_px / scale - (x.max - x.min)) / 2, grow_y = (L.height_px / scale - (y.max - y.min)) / 2;
      L.x = {x.min - grow_x, x.max + grow_x};
      L.y = {y.min - grow_y, y.max + grow_y};
    } else {
      // x (usually time) is not padded: a series starting at 0 starts at the frame.
      double step = 0.0;
      if (panel.x_range) {
        L.x = *panel.x_range;
      } else {
        L.x = SnapToTicks(Padded(ex, 0.0), x_target, step);
        x_step = step;
      }
      if (panel.y_range) {
        L.y = *panel.y_range;
      } else {
        L.y = SnapToTicks(Padded(ey, 0.04), y_target, step);
        y_step = step;
      }
      CheckRange(L.x, "x");
      CheckRange(L.y, "y");
    }
    L.x_ticks = x_step ? TicksWithStep(L.x.min, L.x.max, *x_step) : NiceTicks(L.x.min, L.x.max, x_target);
    L.y_ticks = y_step ? TicksWithStep(L.y.min, L.y.max, *y_step) : NiceTicks(L.y.min, L.y.max, y_target);
    if (!panel.x_tick_labels.empty()) {
      L.x_ticks.clear();
      for (const auto& [x, label] : panel.x_tick_labels) L.x_ticks.push_back(x);
    }
    if (panel.y_whole_ticks) {
      L.y_ticks = TicksWithStep(L.y.min, L.y.max, std::max(1.0, std::round(NiceStep(L.y.max - L.y.min, y_target))));
    }
    layout.panels.push_back(std::move(L));
  }
  return layout;
}

std::string RenderSvg(const Figure& figure) {
  const FigureLayout layout = Layout(figure);
  SvgWriter w;
  w.out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Px(layout.width_px) << "\" height=\""
        << Px(layout.height_px) << "\" viewBox=\"0 0 " << Px(layout.width_px) << " " << Px(layout.height_px)
        << "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
        << "<rect x=\"0\" y=\"0\" width=\"" << Px(layout.width_px) << "\" height=\"" << Px(layout.height_px)
        << "\" fill=\"#ffffff\"/>\n";
  if (!figure.title.empty()) {
    w.Text(layout.width_px / 2, 20, figure.title, 15.0, "middle", "#000000", " font-weight=\"bold\"");
  }
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    RenderPanel(w, figure.panels[i], layout.panels[i], static_cast<int>(i));
  }
  w.out << "</svg>\n";
  return w.out.str();
}

void WriteSvg(const std::filesystem::path& path, const Figure& figure) {
  WriteFileAtomically(path, RenderSvg(figure), "the plot");
}

}  // namespace ringtoss::plot
