#include "core/plot/reach_figure.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/text/number_text.h"

namespace ringtoss::plot {
namespace {

// Half the spacing between grid values (the patch's half-width), or `alone` for a single step.
double HalfSpacing(double min, double max, int steps, double alone) {
  return steps > 1 ? 0.5 * (max - min) / (steps - 1) : alone;
}

}  // namespace

const char* const kEnvelopeColour = "#000000";  // black: it crosses patches of every colour

std::string ReachCategoryColour(const std::string& category) {
  static const std::pair<const char*, const char*> kColours[] = {
      {"ok", "#2ca02c"},
      {"goal too close", "#aec7e8"},
      {"goal too high", "#c5b0d5"},
      {"release out of reach", "#7f7f7f"},
      {"joint velocity limit", "#d62728"},
      {"joint acceleration limit", "#ff7f0e"},
      {"joint position limit", "#9467bd"},
      {"no room to stop", "#e377c2"},
      {"no trajectory found", "#8c564b"},
      {"landing miss", "#bcbd22"},
      {"breaks a limit", "#ff9896"},
      {"clearance", "#000080"},
      {"beyond throwing envelope", "#dadaeb"},
      {"not run", "#ffffff"},
  };
  for (const auto& [name, colour] : kColours) {
    if (category == name) return colour;
  }
  return "#17becf";  // other
}

Figure ReachFigure(const Scene& scene, const ReachMap& map) {
  Figure figure;
  figure.title = "Reach map: where each strategy can hit the target (seen from above)";
  figure.columns = static_cast<int>(map.strategies.size());
  figure.panel_width_px = 560;
  figure.panel_height_px = 560;
  const ReachGrid& g = map.grid;
  const double half_d = HalfSpacing(g.distance_min_m, g.distance_max_m, g.distance_steps, 0.05);
  const double half_a = HalfSpacing(g.azimuth_min_rad, g.azimuth_max_rad, g.azimuth_steps, 5.0 * std::numbers::pi / 180);
  const bool peg_game = scene.game == Game::kPegIntoRing;
  const Eigen::Vector3d p_target = peg_game ? Eigen::Vector3d(scene.ring.X_WRing.translation())
                                            : Eigen::Vector3d(scene.peg.X_WCylinder.translation());
  for (std::size_t s = 0; s < map.strategies.size(); ++s) {
    Panel& panel = figure.AddPanel(std::string(ThrowStrategyName(map.strategies[s])) + " strategy: " +
                                       std::to_string(map.Reachable(s)) + " of " + std::to_string(map.cells.size()) +
                                       " cells",
                                   "x (m)", "y (m)");
    panel.equal_aspect = true;
    panel.legend = LegendPlace::kOutsideRight;
    // Patches first, in a fixed order of categories for the legend: "ok" first.
    std::vector<std::string> categories = {"ok"};
    for (const ReachCell& c : map.cells) {
      const std::string& cat = c.results[s].category;
      if (std::find(categories.begin(), categories.end(), cat) == categories.end()) categories.push_back(cat);
    }
    for (const std::string& cat : categories) {
      bool labelled = false;
      for (const ReachCell& c : map.cells) {
        if (c.results[s].category != cat) continue;
        PolygonShape patch{.stroke = "#ffffff", .fill = ReachCategoryColour(cat), .width_px = 0.8,
                           .label = labelled ? "" : cat};
        labelled = true;
        const double r0 = std::max(0.0, c.distance_m - half_d), r1 = c.distance_m + half_d;
        const double a0 = c.azimuth_rad + map.base_yaw_rad - half_a, a1 = c.azimuth_rad + map.base_yaw_rad + half_a;
        const int arc = 8;
        for (int k = 0; k <= arc; ++k) {
          const double a = a0 + (a1 - a0) * k / arc;
          patch.points.push_back({map.p_base_W.x() + r1 * std::cos(a), map.p_base_W.y() + r1 * std::sin(a)});
        }
        for (int k = arc; k >= 0; --k) {
          const double a = a0 + (a1 - a0) * k / arc;
          patch.points.push_back({map.p_base_W.x() + r0 * std::cos(a), map.p_base_W.y() + r0 * std::sin(a)});
        }
        panel.polygons.push_back(std::move(patch));
      }
    }
    panel.circles.push_back({.centre = {map.p_base_W.x(), map.p_base_W.y()}, .radius = 0.1, .stroke = "#616161",
                             .fill = "#9e9e9e", .label = "robot base"});
    std::vector<Point> footprint;
    for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Eigen::Vector3d p = scene.platform.X_WBox * Eigen::Vector3d(sx * scene.platform.size_m.x() / 2,
                                                                         sy * scene.platform.size_m.y() / 2, 0.0);
      footprint.push_back({p.x(), p.y()});
    }
    panel.polygons.push_back({.points = footprint, .stroke = "#8d6e63", .fill = "#d8c6a0", .label = "platform"});
    if (!map.envelope.empty()) {
      LineSeries bound{.label = "throwing envelope (speed limits)", .colour = kEnvelopeColour, .width_px = 2.5,
                       .dash = Dash::kDashed};
      for (const EnvelopeBound& b : map.envelope) {
        const double a = b.azimuth_rad + map.base_yaw_rad;
        bound.points.push_back({map.p_base_W.x() + b.bound_m * std::cos(a), map.p_base_W.y() + b.bound_m * std::sin(a)});
      }
      panel.lines.push_back(std::move(bound));
    }
    MarkerSeries cells{.label = "", .colour = "#000000", .shape = MarkerShape::kCircle, .size_px = 2.5};
    for (const ReachCell& c : map.cells) cells.points.push_back({c.p_target_W.x(), c.p_target_W.y()});
    panel.markers.push_back(std::move(cells));
    panel.markers.push_back({.label = std::string("current ") + (peg_game ? "ring" : "peg"), .colour = "#000000",
                             .points = {{p_target.x(), p_target.y()}}, .shape = MarkerShape::kDiamond, .size_px = 11});
  }
  return figure;
}

}  // namespace ringtoss::plot
