// The SVG chart writer: tick rounding, the data->pixel mapping, and every figure rasterised by an
// independent renderer (librsvg, linked into the tests only): the image is not blank, and key
// elements (the peg, the release point, the reach cells) have their colour at the pixel the chart's
// own mapping puts them.

#include <gtest/gtest.h>
#include <librsvg/rsvg.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <tuple>

#include "core/errors.h"
#include "core/execution/toss_execution.h"
#include "core/plot/chart.h"
#include "core/plot/experiment_figures.h"
#include "core/plot/reach_figure.h"
#include "core/plot/toss_figures.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss::plot {
namespace {

const char* const kScenePath = RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml";

struct Rgb {
  int r = 0, g = 0, b = 0;
};

Rgb Hex(const std::string& hex) {
  const unsigned long v = std::stoul(hex.substr(1), nullptr, 16);
  return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff), static_cast<int>(v & 0xff)};
}

bool Near(const Rgb& a, const Rgb& b, int tolerance = 12) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

// An SVG rasterised at its own size (1 px per SVG unit) on a white background.
class Raster {
 public:
  explicit Raster(const std::string& svg) {
    GError* error = nullptr;
    RsvgHandle* handle =
        rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), static_cast<gsize>(svg.size()), &error);
    if (!handle) {
      const std::string message = error ? error->message : "unknown";
      if (error) g_error_free(error);
      throw std::runtime_error("librsvg cannot parse the SVG: " + message);
    }
    gdouble w = 0, h = 0;
    if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &w, &h)) throw std::runtime_error("SVG without a size");
    width_ = static_cast<int>(std::lround(w));
    height_ = static_cast<int>(std::lround(h));
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
    cairo_t* cr = cairo_create(surface_);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const RsvgRectangle viewport{0, 0, w, h};
    const bool ok = rsvg_handle_render_document(handle, cr, &viewport, &error);
    cairo_destroy(cr);
    g_object_unref(handle);
    if (!ok) {
      const std::string message = error ? error->message : "unknown";
      if (error) g_error_free(error);
      throw std::runtime_error("librsvg cannot render the SVG: " + message);
    }
    cairo_surface_flush(surface_);
  }
  ~Raster() { cairo_surface_destroy(surface_); }
  Raster(const Raster&) = delete;
  Raster& operator=(const Raster&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb At(double x_px, double y_px) const {
    const int x = static_cast<int>(std::floor(x_px)), y = static_cast<int>(std::floor(y_px));
    if (x < 0 || y < 0 || x >= width_ || y >= height_) throw std::out_of_range("pixel outside the image");
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    const std::uint32_t p = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
    return {static_cast<int>((p >> 16) & 0xff), static_cast<int>((p >> 8) & 0xff), static_cast<int>(p & 0xff)};
  }
  // Fraction of pixels that are not white.
  double InkFraction() const {
    long long ink = 0;
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const Rgb c = At(x, y);
        ink += !(c.r > 250 && c.g > 250 && c.b > 250);
      }
    }
    return static_cast<double>(ink) / (static_cast<double>(width_) * height_);
  }
  // How many pixels in a rectangle are near a colour.
  int Count(const Rgb& colour, double x0, double y0, double x1, double y1) const {
    int n = 0;
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      for (int x = static_cast<int>(x0); x < static_cast<int>(x1); ++x) n += Near(At(x, y), colour, 20);
    }
    return n;
  }

 private:
  int width_ = 0, height_ = 0;
  cairo_surface_t* surface_ = nullptr;
};

// --- ticks and mapping ---

TEST(ChartTicksTest, StepsAreOneTwoOrFiveTimesAPowerOfTenNearTheTarget) {
  EXPECT_DOUBLE_EQ(NiceStep(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(NiceStep(10.0, 4), 2.0);  // raw 2.5 -> 2
  EXPECT_DOUBLE_EQ(NiceStep(0.013, 4), 0.005);  // raw 0.00325 -> 5e-3
  EXPECT_DOUBLE_EQ(NiceStep(7.3, 5), 1.0);  // raw 1.46 -> 1
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  for (int i = 0; i < 500; ++i) {
    const double span = std::pow(10.0, exponent(rng));
    const int target = 2 + i % 9;
    const double step = NiceStep(span, target);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9 ||
                std::abs(mantissa - 10) < 1e-9)
        << step;
    // Within a factor 2.5 of the requested spacing (1 -> 2 -> 5 -> 10).
    EXPECT_GT(step, span / target / 1.5 - 1e-15 * span) << span << " " << target;
    EXPECT_LT(step, span / target * 2.5) << span << " " << target;
  }
  EXPECT_THROW(NiceStep(0.0, 5), InputError);
  EXPECT_THROW(NiceStep(std::nan(""), 5), InputError);
  EXPECT_THROW(NiceStep(1.0, 0), InputError);
}

TEST(ChartTicksTest, TicksAreMultiplesOfTheStepInsideTheRange) {
  const std::vector<double> t = NiceTicks(-0.07, 0.33, 4);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_FALSE(std::signbit(t[0]));  // no "-0"
  EXPECT_NEAR(t[3], 0.3, 1e-15);
  const std::vector<double> u = NiceTicks(-2.9671, 2.9671, 5);  // joint 1's limits
  ASSERT_EQ(u.size(), 5u);
  EXPECT_DOUBLE_EQ(u.front(), -2.0);
  EXPECT_DOUBLE_EQ(u.back(), 2.0);
  EXPECT_EQ(TickDecimals(0.05), 2);
  EXPECT_EQ(TickDecimals(0.2), 1);
  EXPECT_EQ(TickDecimals(1.0), 0);
  EXPECT_EQ(TickDecimals(50.0), 0);
}

TEST(ChartLayoutTest, MapsDataRangesLinearlyOntoThePlotArea) {
  Figure f;
  Panel& p = f.AddPanel("t", "x", "y");
  p.x_range = Range{0.0, 10.0};
  p.y_range = Range{-1.0, 1.0};
  p.lines.push_back({.points = {{0, -1}, {10, 1}}});
  const FigureLayout layout = Layout(f);
  const PanelLayout& L = layout.panels[0];
  EXPECT_DOUBLE_EQ(L.PixelX(0.0), L.left_px);
  EXPECT_DOUBLE_EQ(L.PixelX(10.0), L.left_px + L.width_px);
  EXPECT_DOUBLE_EQ(L.PixelX(2.5), L.left_px + 0.25 * L.width_px);
  EXPECT_DOUBLE_EQ(L.PixelY(-1.0), L.top_px + L.height_px);  // y up
  EXPECT_DOUBLE_EQ(L.PixelY(1.0), L.top_px);
  EXPECT_DOUBLE_EQ(L.PixelY(0.0), L.top_px + 0.5 * L.height_px);
  EXPECT_LE(L.left_px + L.width_px, layout.width_px);
  EXPECT_LE(L.top_px + L.height_px, layout.height_px);
}

TEST(ChartLayoutTest, AutomaticRangesHoldTheDataAndEndOnTicks) {
  Figure f;
  Panel& p = f.AddPanel("t", "x", "y");
  p.lines.push_back({.points = {{0.13, -3.7}, {4.2, 11.9}}});
  const PanelLayout L = Layout(f).panels[0];
  EXPECT_LE(L.x.min, 0.13);
  EXPECT_GE(L.x.max, 4.2);
  EXPECT_LE(L.y.min, -3.7);
  EXPECT_GE(L.y.max, 11.9);
  EXPECT_NEAR(L.x_ticks.front(), L.x.min, 1e-9);
  EXPECT_NEAR(L.x_ticks.back(), L.x.max, 1e-9);
}

TEST(ChartLayoutTest, EqualAspectPanelsHaveOneScaleOnBothAxes) {
  Figure f;
  f.panel_width_px = 800;
  f.panel_height_px = 400;
  Panel& p = f.AddPanel("t", "x (m)", "y (m)");
  p.equal_aspect = true;
  p.circles.push_back({.centre = {0.5, 0.2}, .radius = 0.3});
  p.markers.push_back({.points = {{-1.0, 0.0}}});
  const PanelLayout L = Layout(f).panels[0];
  const double sx = L.width_px / (L.x.max - L.x.min), sy = L.height_px / (L.y.max - L.y.min);
  EXPECT_NEAR(sx, sy, 1e-9 * sx);
  EXPECT_LE(L.x.min, -1.0);
  EXPECT_GE(L.x.max, 0.8);
  EXPECT_LE(L.y.min, -0.1);
  EXPECT_GE(L.y.max, 0.5);
}

TEST(ChartLayoutTest, RefusesBadFigures) {
  Figure empty;
  EXPECT_THROW(Layout(empty), InputError);
  Figure inf;
  inf.AddPanel("t", "x", "y").markers.push_back({.points = {{0.0, INFINITY}}});
  EXPECT_THROW(Layout(inf), InputError);
  Figure range;
  range.AddPanel("t", "x", "y").x_range = Range{1.0, 1.0};
  EXPECT_THROW(Layout(range), InputError);
  Figure fine;
  fine.AddPanel("t", "x", "y").markers.push_back({.points = {{0.0, 0.0}}});
  EXPECT_THROW(WriteSvg("/no/such/folder/x.svg", fine), InputError);
}

TEST(ChartRenderTest, OutputIsDeterministicAndEscapesText) {
  Figure f;
  f.title = "a < b & c";
  Panel& p = f.AddPanel("t", "x", "y");
  p.lines.push_back({.label = "\"q\"", .points = {{0, 0}, {1, 1}, {std::nan(""), 0}, {2, 0}, {3, 1}}});
  const std::string svg = RenderSvg(f);
  EXPECT_EQ(svg, RenderSvg(f));
  EXPECT_NE(svg.find("a &lt; b &amp; c"), std::string::npos);
  EXPECT_NE(svg.find("&quot;q&quot;"), std::string::npos);
  // The NaN splits the line into two polylines.
  std::size_t polylines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u);
  Raster raster(svg);  // librsvg parses it
  EXPECT_GT(raster.InkFraction(), 0.01);
}

TEST(ChartRenderTest, ShapesLandWhereTheMappingSays) {
  Figure f;
  Panel& p = f.AddPanel("shapes", "x (m)", "y (m)");
  p.equal_aspect = true;
  p.circles.push_back({.centre = {1.0, 2.0}, .radius = 0.2, .stroke = "none", .fill = "#ff0000"});
  p.rects.push_back({.min = {-1.0, -1.0}, .max = {-0.5, -0.5}, .stroke = "none", .fill = "#0000ff"});
  p.polygons.push_back({.points = {{2, -1}, {3, -1}, {2.5, 0}}, .stroke = "none", .fill = "#00ff00"});
  p.legend = LegendPlace::kNone;
  const PanelLayout L = Layout(f).panels[0];
  Raster r(RenderSvg(f));
  EXPECT_TRUE(Near(r.At(L.PixelX(1.0), L.PixelY(2.0)), Hex("#ff0000")));
  EXPECT_TRUE(Near(r.At(L.PixelX(1.15), L.PixelY(2.0)), Hex("#ff0000")));
  EXPECT_FALSE(Near(r.At(L.PixelX(1.25), L.PixelY(2.0)), Hex("#ff0000")));  // outside the radius
  EXPECT_TRUE(Near(r.At(L.PixelX(-0.75), L.PixelY(-0.75)), Hex("#0000ff")));
  EXPECT_TRUE(Near(r.At(L.PixelX(2.5), L.PixelY(-0.7)), Hex("#00ff00")));
  EXPECT_FALSE(Near(r.At(L.PixelX(2.1), L.PixelY(-0.2)), Hex("#00ff00")));  // outside the triangle
}

// --- the toss figures, on the default scene's plan ---

class TossFigureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedScene(LoadSceneFile(kScenePath));
    TossPlanOptions options;
    plan_ = new TossPlan(PlanToss(loaded_->scene, loaded_->robot, InitialPositions(loaded_->scene, loaded_->robot),
                                  options));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete loaded_;
  }
  static LoadedScene* loaded_;
  static TossPlan* plan_;
};
LoadedScene* TossFigureTest::loaded_ = nullptr;
TossPlan* TossFigureTest::plan_ = nullptr;

// Pixels of a disc of data radius r around (x, y), at 0.6 r along the four axis directions (a
// cross marker at the centre covers the diagonals).
int DiscHits(const Raster& raster, const PanelLayout& L, double x, double y, double r, const Rgb& colour) {
  int hits = 0;
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 2;
    hits += Near(raster.At(L.PixelX(x + 0.6 * r * std::cos(a)), L.PixelY(y + 0.6 * r * std::sin(a))), colour);
  }
  return hits;
}

TEST_F(TossFigureTest, CircleFigureShowsThePegAndTheReleasePointWhereTheyAre) {
  const Scene& scene = loaded_->scene;
  const Figure figure = ThrowCircleFigure(scene, loaded_->robot, *plan_);
  const PanelLayout L = Layout(figure).panels[0];
  Raster raster(RenderSvg(figure));
  EXPECT_GT(raster.InkFraction(), 0.05);
  const Eigen::Vector3d peg = scene.peg.X_WCylinder.translation();
  // The peg, drawn to scale in its colour (the landing cross covers its centre, so the disc around it).
  EXPECT_GE(DiscHits(raster, L, peg.x(), peg.y(), scene.peg.radius_m, Hex("#5d4037")), 3);
  EXPECT_GT(L.PixelX(peg.x() + scene.peg.radius_m) - L.PixelX(peg.x()), 4.0);  // large enough to see
  const Eigen::Vector3d release = plan_->throw_plan.X_WHeld_release.translation();
  EXPECT_TRUE(Near(raster.At(L.PixelX(release.x()), L.PixelY(release.y())), Hex("#2ca02c")));
  // The robot base (grey disc, 0.1 m) at the origin, away from every other element.
  EXPECT_GE(DiscHits(raster, L, 0.0, 0.0, 0.1, Hex("#9e9e9e")), 3);
  // The throw circle passes through the release point: the circle's radius in the plan.
  ASSERT_TRUE(plan_->throw_plan.circle);
  const ThrowCircle& c = *plan_->throw_plan.circle;
  const Eigen::Vector3d off = release - c.centre_W;
  EXPECT_NEAR(std::hypot(off.x(), off.y()), c.radius_m, 1e-6);
}

TEST_F(TossFigureTest, FlightFigureDrawsThePegToScaleBelowTheCrossing) {
  const Scene& scene = loaded_->scene;
  // With a simulated flight (ideal grasp: the quickest way to one).
  PhysicsWorld world(scene, loaded_->robot, InitialPositions(scene, loaded_->robot), PhysicsSettings{});
  ExecutionOptions exec;
  exec.ideal_grasp = true;
  const ExecutionReport report = ExecuteTossPlan(world, scene, loaded_->robot, *plan_, exec);
  ASSERT_FALSE(report.flight.empty());
  const Figure figure = FlightFigure(scene, *plan_, &report);
  const FigureLayout layout = Layout(figure);
  ASSERT_EQ(layout.panels.size(), 3u);  // side view, top-down, differences in mm
  const PanelLayout& side = layout.panels[0];
  const PanelLayout& top = layout.panels[1];
  Raster raster(RenderSvg(figure));
  EXPECT_GT(raster.InkFraction(), 0.03);
  const ThrowDirection dir = SideViewDirection(scene, *plan_);
  const Eigen::Vector3d peg = scene.peg.X_WCylinder.translation();
  // Side view: the peg's rectangle at its distance along the throw, from the ground to its top.
  const double s_peg = dir.Along(peg);
  EXPECT_NEAR(s_peg, plan_->throw_plan.circle->tangent_length_m, 1e-6);  // the tangent passes through it
  EXPECT_TRUE(Near(raster.At(side.PixelX(s_peg), side.PixelY(0.5 * scene.peg.length_m * 0.5)), Hex("#5d4037")));
  EXPECT_TRUE(Near(raster.At(side.PixelX(s_peg), side.PixelY(0.5 * scene.peg.length_m * 1.5)), Hex("#5d4037")));
  EXPECT_FALSE(Near(raster.At(side.PixelX(s_peg + 3 * scene.peg.radius_m), side.PixelY(0.06)), Hex("#5d4037")));
  // Top-down: the peg at the centre of the right panel.
  EXPECT_GE(DiscHits(raster, top, peg.x(), peg.y(), scene.peg.radius_m, Hex("#5d4037")), 3);
  // The differences panel: the parabola lies g h t / 2 above the discrete flight, 1.49 mm at 0.3 s
  // for h = 1 ms (core/flight/flight.h), so its y range holds that.
  const PanelLayout& dev = layout.panels[2];
  const double t_cross = plan_->predicted.crossing->t_s;
  EXPECT_GE(dev.y.max, 1000.0 * 9.81 * 0.001 * t_cross / 2 - 1e-9);
  // The simulated flight (red) is drawn in the side view.
  EXPECT_GT(raster.Count(Hex("#d62728"), side.left_px, side.top_px, side.left_px + side.width_px,
                         side.top_px + side.height_px),
            50);
}

TEST_F(TossFigureTest, JointsFigureDrawsEveryJointInItsColourOnThreePanels) {
  const Figure figure = JointsFigure(loaded_->robot, *plan_);
  const FigureLayout layout = Layout(figure);
  // Rows q, qd, qdd; columns the whole plan and the throw with the follow-through.
  ASSERT_EQ(layout.panels.size(), 6u);
  Raster raster(RenderSvg(figure));
  EXPECT_GT(raster.InkFraction(), 0.05);
  for (std::size_t p = 0; p < layout.panels.size(); ++p) {
    const PanelLayout& L = layout.panels[p];
    EXPECT_NEAR(L.x.min, p % 2 == 0 ? 0.0 : plan_->throw_start_time_s - 0.3, 1e-9);
    EXPECT_GE(L.x.max, plan_->end_time_s - 1e-9);
    for (int j = 0; j < 7; ++j) {
      EXPECT_GT(raster.Count(Hex(kPalette[j]), L.left_px, L.top_px, L.left_px + L.width_px, L.top_px + L.height_px), 10)
          << "joint " << j + 1 << " panel " << p;
    }
  }
  // Joint 3's velocity limit (1.745 rad/s; joint 1's is hidden under joint 2's, both 1.4835) is a
  // dashed line at its height.
  const PanelLayout& v = layout.panels[2];
  const double y = v.PixelY(loaded_->robot.joints()[loaded_->robot.GetJointIndex("iiwa_joint_3")].limits.velocity);
  // Columns with a greenish pixel (#2ca02c, anti-aliased over white) within a pixel of that height.
  int on = 0;
  for (int x = static_cast<int>(v.left_px) + 1; x < static_cast<int>(v.left_px + v.width_px) - 1; ++x) {
    bool marked = false;
    for (double dy : {-1.0, 0.0, 1.0}) {
      const Rgb c = raster.At(x, y + dy);
      marked = marked || (c.g > c.r + 40 && c.g > c.b + 40);
    }
    on += marked;
  }
  EXPECT_GT(on, 0.3 * v.width_px);  // dashed 6 on 4 off: about 60 %
  EXPECT_LT(on, 0.9 * v.width_px);
}

TEST(ReachFigureTest, CellsHaveTheirResultsColourWhereTheyAre) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  ReachMap map;
  map.grid = {.distance_min_m = 0.5, .distance_max_m = 0.9, .distance_steps = 3, .azimuth_min_rad = M_PI / 3,
              .azimuth_max_rad = 2 * M_PI / 3, .azimuth_steps = 2};
  map.strategies = {ThrowStrategy::kCircular};
  for (int ia = 0; ia < 2; ++ia) {
    for (int id = 0; id < 3; ++id) {
      ReachCell c;
      c.distance_m = 0.5 + 0.2 * id;
      c.azimuth_rad = M_PI / 3 * (1 + ia);
      c.p_target_W = Eigen::Vector3d(c.distance_m * std::cos(c.azimuth_rad), c.distance_m * std::sin(c.azimuth_rad), 0.125);
      c.results = {ReachResult{id == 1, id == 1 ? "ok" : "joint velocity limit", "", 0.0}};
      map.cells.push_back(c);
    }
  }
  const Figure figure = ReachFigure(loaded.scene, map);
  const PanelLayout L = Layout(figure).panels[0];
  Raster raster(RenderSvg(figure));
  for (const ReachCell& c : map.cells) {
    // Beside the cell's centre dot, inside its patch.
    const double r = c.distance_m + 0.05;
    const Rgb expected = Hex(ReachCategoryColour(c.results[0].category));
    EXPECT_TRUE(Near(raster.At(L.PixelX(r * std::cos(c.azimuth_rad)), L.PixelY(r * std::sin(c.azimuth_rad))), expected))
        << c.distance_m << " " << c.azimuth_rad;
  }
  EXPECT_NE(ReachCategoryColour("ok"), ReachCategoryColour("joint velocity limit"));
}

// With RINGTOSS_PLOT_DIR set, the SVGs the tests rasterise are written there too, to look at.
std::string Dumped(const std::string& name, const std::string& svg) {
  if (const char* dir = std::getenv("RINGTOSS_PLOT_DIR")) std::ofstream(std::string(dir) + "/" + name + ".svg") << svg;
  return svg;
}

// Count of pixels near `colour` within r px of a data point of a panel.
int HitsNear(const Raster& raster, const PanelLayout& L, double x, double y, double r_px, const Rgb& colour) {
  return raster.Count(colour, L.PixelX(x) - r_px, L.PixelY(y) - r_px, L.PixelX(x) + r_px, L.PixelY(y) + r_px);
}

// The throwing envelope's bound is drawn as a curve at its radius over the azimuths it has, in its
// own colour, and only where the map has one.
TEST(ReachFigureTest, TheEnvelopeCurveLiesAtItsBound) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  ReachMap map;
  map.grid = {.distance_min_m = 0.5, .distance_max_m = 0.9, .distance_steps = 3, .azimuth_min_rad = M_PI / 3,
              .azimuth_max_rad = 2 * M_PI / 3, .azimuth_steps = 2};
  map.strategies = {ThrowStrategy::kCircular};
  for (int ia = 0; ia < 2; ++ia) {
    ReachCell c;
    c.distance_m = 0.7;
    c.azimuth_rad = M_PI / 3 * (1 + ia);
    c.p_target_W = Eigen::Vector3d(0.7 * std::cos(c.azimuth_rad), 0.7 * std::sin(c.azimuth_rad), 0.125);
    c.results = {ReachResult{true, "ok", "", 0.0}};
    map.cells.push_back(c);
  }
  const Rgb colour = Hex(kEnvelopeColour);
  // Pixels of the curve's colour in small boxes along the arc at 1.5 m, both figures on the same axes.
  auto curve_pixels = [&](const ReachMap& m) {
    Figure figure = ReachFigure(loaded.scene, m);
    figure.panels[0].x_range = Range{-2.0, 2.0};
    figure.panels[0].y_range = Range{-0.5, 2.0};
    const PanelLayout L = Layout(figure).panels[0];
    Raster raster(Dumped(m.envelope.empty() ? "reach_without_envelope" : "reach_envelope", RenderSvg(figure)));
    int n = 0;
    for (int k = 0; k <= 20; ++k) {
      const double a = M_PI / 4 + (M_PI / 2) * k / 20;
      const double x = L.PixelX(1.5 * std::cos(a)), y = L.PixelY(1.5 * std::sin(a));
      n += raster.Count(colour, x - 3, y - 3, x + 3, y + 3);
    }
    return n;
  };
  const int without = curve_pixels(map);
  for (int k = 0; k <= 18; ++k) {
    EnvelopeBound b;
    b.azimuth_rad = M_PI / 4 + (M_PI / 2) * k / 18;
    b.bound_m = 1.5;
    map.envelope.push_back(b);
  }
  EXPECT_EQ(without, 0);
  EXPECT_GT(curve_pixels(map), 100);  // a dashed 2 px line through every one of the 21 boxes
}

TEST(ExperimentFigureTest, SweepMarksEachValueWhereItsLandingErrorIs) {
  SweepResult sweep;
  sweep.parameter = SweepParameter::kFriction;
  for (const auto& [mu, error_m, on] : {std::tuple{0.3, 0.050, false}, {1.0, 0.001, true}, {10.0, 0.004, true}}) {
    SweepPoint p;
    p.value.number = mu;
    p.done = true;
    p.result.landing_error_m = error_m;
    p.result.on_target = on;
    p.result.max_slip_m = error_m / 2;
    sweep.points.push_back(p);
  }
  const Figure figure = SweepFigure(sweep);
  ASSERT_EQ(figure.panels.size(), 2u);
  const PanelLayout L = Layout(figure).panels[0];
  Raster raster(RenderSvg(figure));
  EXPECT_GT(raster.InkFraction(), 0.01);
  EXPECT_GT(HitsNear(raster, L, 1.0, 1.0, 3, Hex("#2ca02c")), 4);    // on target, green
  EXPECT_GT(HitsNear(raster, L, 0.3, 50.0, 4, Hex("#d62728")), 4);   // missed, red
  EXPECT_EQ(HitsNear(raster, L, 0.3, 50.0, 4, Hex("#2ca02c")), 0);
}

TEST(ExperimentFigureTest, TrialsPutEachTargetAtItsPlaceAndCountTheHistogram) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  TrialsResult trials;
  trials.band = DefaultTrialBand();
  const Eigen::Vector3d base = loaded.scene.robot.X_WBase.translation();
  for (int k = 0; k < 3; ++k) {
    TrialRecord t;
    t.offset = {.distance_m = 0.7, .azimuth_rad = 1.0 + k};
    t.done = true;
    t.result.on_target = k != 2;
    t.result.landing_error_m = k == 2 ? 0.2 : 0.0005;
    trials.trials.push_back(t);
  }
  const Figure figure = TrialsFigure(loaded.scene, trials);
  const FigureLayout layout = Layout(figure);
  Raster raster(RenderSvg(figure));
  for (const TrialRecord& t : trials.trials) {
    const double x = base.x() + 0.7 * std::cos(t.offset.azimuth_rad), y = base.y() + 0.7 * std::sin(t.offset.azimuth_rad);
    EXPECT_GT(HitsNear(raster, layout.panels[0], x, y, 4, Hex(t.result.on_target ? "#2ca02c" : "#d62728")), 4);
  }
  // Two landings below 1 mm (bin 0), one above 100 mm (the last bin): bars of height 2 and 1.
  const PanelLayout& H = layout.panels[1];
  EXPECT_GT(HitsNear(raster, H, 0.0, 1.0, 3, Hex("#1f77b4")), 4);
  EXPECT_GT(HitsNear(raster, H, double(LandingHistogramEdges_m().size()), 0.5, 3, Hex("#1f77b4")), 4);
  EXPECT_EQ(HitsNear(raster, H, 3.0, 0.5, 3, Hex("#1f77b4")), 0);
}

TEST(ExperimentFigureTest, SlipMarginLineAndNoCapacityStretch) {
  SlipAnalysis a;
  for (int i = 0; i <= 100; ++i) {
    SlipSample s;
    s.t_s = 0.01 * i;
    s.margin = i < 50 ? 0.5 : -INFINITY;
    s.tilt = 0.5;
    a.samples.push_back(s);
  }
  a.onset_time_s = 0.5;
  ExecutionReport execution;
  for (int i = 0; i <= 100; ++i) execution.grasp_slip.push_back({.t_s = 0.01 * i, .slip_m = 1e-5 * i, .slip_rotation_rad = 0});
  const Figure figure = SlipFigure(a, &execution);
  ASSERT_EQ(figure.panels.size(), 3u);
  const PanelLayout L = Layout(figure).panels[0];
  Raster raster(RenderSvg(figure));
  EXPECT_GT(HitsNear(raster, L, 0.25, 0.5, 2, Hex(kPalette[0])), 2);  // the finite margin's line
  // The -inf stretch is shaded red from the onset on: a pink pixel in its middle, none before.
  const Rgb shade = raster.At(L.PixelX(0.75), L.PixelY(0.25));
  EXPECT_TRUE(shade.r > 220 && shade.g < 220 && shade.b < 220) << shade.r << " " << shade.g << " " << shade.b;
  const Rgb clear = raster.At(L.PixelX(0.43), L.PixelY(0.31));  // right of the legend (bottom left)
  EXPECT_TRUE(clear.r > 240 && clear.g > 240 && clear.b > 240);
}


// Item 15 of issue 16: plots that misled.

// A histogram names its bins under the bars (it showed bin indexes 0..8, the names overlapping
// along the top), counts whole trials on its y axis (it had ticks at 0.5), and an interrupted run's
// title says how many of the targets were done.
TEST(ExperimentFigureTest, TrialsHistogramNamesItsBinsAndCountsWholeTrials) {
  const LoadedScene loaded = LoadSceneFile(kScenePath);
  TrialsResult trials;
  trials.band = DefaultTrialBand();
  for (int k = 0; k < 4; ++k) {
    TrialRecord t;
    t.offset = {.distance_m = 0.7, .azimuth_rad = 1.0 + k};
    t.done = k < 3;
    t.result.on_target = true;
    t.result.landing_error_m = 0.0005 + 0.004 * k;  // bins <1, 2-5 and 5-10 mm
    trials.trials.push_back(t);
  }
  const Figure figure = TrialsFigure(loaded.scene, trials);
  EXPECT_EQ(figure.title, "trials: 3 of 4 targets (interrupted), seed 1 (real grasp)");
  const std::string svg = Dumped("trials_histogram", RenderSvg(figure));
  for (const char* bin : {">&lt;1<", ">1-2<", ">2-5<", ">50-100<", ">&gt;100<"}) {
    EXPECT_NE(svg.find(bin), std::string::npos) << bin;
  }
  const FigureLayout layout = Layout(figure);
  const PanelLayout& H = layout.panels[1];
  for (const double t : H.y_ticks) EXPECT_EQ(t, std::round(t)) << "a tick at " << t << " trials";
  EXPECT_EQ(H.x_ticks.size(), LandingHistogramEdges_m().size() + 1);
  Raster raster(RenderSvg(figure));
  // Each bin's name is under its bar, and the names do not touch: ink under every tick, and a
  // clear column between neighbours.
  const double bottom = H.top_px + H.height_px;
  for (std::size_t b = 0; b < H.x_ticks.size(); ++b) {
    const double x = H.PixelX(H.x_ticks[b]);
    EXPECT_GT(raster.Count(Hex("#000000"), x - 8, bottom + 7, x + 8, bottom + 20), 3) << "no name under bin " << b;
    if (b + 1 < H.x_ticks.size()) {
      const double mid = 0.5 * (x + H.PixelX(H.x_ticks[b + 1]));
      EXPECT_EQ(raster.Count(Hex("#000000"), mid, bottom + 7, mid + 1, bottom + 20), 0) << "names touch after bin " << b;
    }
  }
  // Nothing written across the top of the bars any more.
  EXPECT_EQ(raster.Count(Hex("#000000"), H.left_px + 2, H.top_px + 2, H.left_px + H.width_px - 2, H.top_px + 14), 0);
}

// The first and last swept values are drawn whole (the range ended at them, cutting their markers
// in half), and a value that did not run is a grey line at its x, not a point at 0 mm.
TEST(ExperimentFigureTest, SweepDrawsEndValuesWholeAndFailedValuesAsNoLanding) {
  SweepResult sweep;
  sweep.parameter = SweepParameter::kTravelDeg;
  for (const double travel : {60.0, 90.0, 120.0, 150.0, 180.0}) {
    SweepPoint p;
    p.value.number = travel;
    p.done = true;
    p.result.status = travel == 120.0 ? TrialStatus::kPlanFailed : TrialStatus::kRan;
    p.result.landing_error_m = 0.002;
    p.result.on_target = true;
    sweep.points.push_back(p);
  }
  const Figure figure = SweepFigure(sweep);
  const PanelLayout L = Layout(figure).panels[0];
  Raster raster(Dumped("sweep_ends", RenderSvg(figure)));
  const Rgb green = Hex("#2ca02c");
  // An end marker has as much green as an inner one (cut in half, it had about half).
  const int inner = HitsNear(raster, L, 90.0, 2.0, 6, green);
  ASSERT_GT(inner, 10);
  for (const double end : {60.0, 180.0}) {
    EXPECT_GT(HitsNear(raster, L, end, 2.0, 6, green), 0.8 * inner) << "value " << end;
  }
  // The failed value: grey along its x in the middle of the panel; no marker at 0 mm.
  const double x = L.PixelX(120.0);
  EXPECT_GT(raster.Count(Hex("#7f7f7f"), x - 2, L.top_px + 0.3 * L.height_px, x + 2, L.top_px + 0.7 * L.height_px), 20);
  EXPECT_GT(L.y.min, 1.0);  // nothing drawn at 0 mm pulled the axis down there
}

// An infinite ratio breaks its line and is shaded (the line bridged it at the neighbours' 0), and an
// onset at the first sample shows (its line lay under the frame).
TEST(ExperimentFigureTest, SlipPlotShowsUnboundedRatiosAndAnOnsetAtTheStart) {
  SlipAnalysis a;
  for (int i = 0; i <= 100; ++i) {
    SlipSample s;
    s.t_s = 0.01 * i;
    s.torsion = i >= 30 && i <= 70 ? INFINITY : 0.0;
    s.margin = i >= 30 && i <= 70 ? -INFINITY : 0.9;
    s.tilt = 0.5;
    s.sliding = 0.2;
    s.squeeze = 0.3;
    a.samples.push_back(s);
  }
  a.onset_time_s = 0.0;
  const Figure figure = SlipFigure(a, nullptr);
  const FigureLayout layout = Layout(figure);
  const PanelLayout& M = layout.panels[0];
  const PanelLayout& R = layout.panels[1];
  Raster raster(Dumped("slip_unbounded", RenderSvg(figure)));
  const Rgb torsion = Hex(kPalette[2]);
  EXPECT_GT(HitsNear(raster, R, 0.1, 0.0, 2, torsion), 2);  // where it is 0
  EXPECT_EQ(HitsNear(raster, R, 0.5, 0.0, 2, torsion), 0);  // where it is infinite: no line at 0
  const Rgb shade = raster.At(R.PixelX(0.5), R.PixelY(0.25));
  EXPECT_TRUE(shade.r > 220 && shade.g < 220 && shade.b < 220) << shade.r << " " << shade.g << " " << shade.b;
  // The onset line at t = 0, inside the frame and visible.
  const double x = M.PixelX(0.0);
  EXPECT_GT(x, M.left_px + 3);
  int reddish = 0;  // a dotted 1 px line: anti-aliased, so reddish rather than exactly its colour
  for (double y = M.top_px + 2; y < M.top_px + M.height_px - 2; ++y) {
    for (double dx = -1; dx <= 1; ++dx) {
      const Rgb c = raster.At(x + dx, y);
      reddish += c.r - c.g > 60 && c.r - c.b > 60;
    }
  }
  EXPECT_GT(reddish, 20);
}

}  // namespace
}  // namespace ringtoss::plot
