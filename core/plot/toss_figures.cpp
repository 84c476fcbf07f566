#include "core/plot/toss_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/flight/flight.h"
#include "core/kinematics/kinematics.h"
#include "core/text/number_text.h"

namespace ringtoss::plot {
namespace {

// Colours shared by the figures, so a thing looks the same in each.
constexpr const char* kRobotColour = "#9e9e9e";
constexpr const char* kPlatformColour = "#d8c6a0";
constexpr const char* kPegColour = "#5d4037";
constexpr const char* kRingColour = "#ff7f0e";
constexpr const char* kPlannedColour = "#1f77b4";
constexpr const char* kSimulatedColour = "#d62728";
constexpr const char* kReleaseColour = "#2ca02c";
constexpr const char* kGroundColour = "#8d6e63";

Point XY(const Eigen::Vector3d& p) { return {p.x(), p.y()}; }

std::string Mm(double m) { return FixedText(1000.0 * m, 2) + " mm"; }

// The held object's frame along the plan between two trajectory times (FK of the hand).
std::vector<Eigen::Vector3d> HeldPath(const Scene& scene, const RobotModel& robot, const TossPlan& plan, double t0_s,
                                      double t1_s, int samples) {
  const JointTrajectory trajectory = plan.Trajectory(robot);
  Eigen::VectorXd q = plan.throw_plan.q_start;
  std::vector<Eigen::Vector3d> path;
  for (int i = 0; i <= samples; ++i) {
    const double t = t0_s + (t1_s - t0_s) * i / samples;
    const JointSample s = trajectory.Sample(t);
    for (std::size_t j = 0; j < plan.arm_q_indices.size(); ++j) q(plan.arm_q_indices[j]) = s.q(static_cast<int>(j));
    const Eigen::Isometry3d X_WHeld =
        ComputeLinkPose(robot, q, plan.grasp.held_in_hand.link, scene.robot.X_WBase) * plan.grasp.held_in_hand.X_LF;
    path.push_back(X_WHeld.translation());
  }
  return path;
}

// A torus seen from above, lying flat: its outer and inner edges.
void AddRingTopDown(Panel& panel, const Point& centre, const RingSpec& ring, const std::string& colour, Dash dash,
                    const std::string& label) {
  panel.circles.push_back({.centre = centre, .radius = ring.major_radius_m + ring.minor_radius_m, .stroke = colour,
                           .fill = "none", .width_px = 1.5, .dash = dash, .label = label});
  panel.circles.push_back({.centre = centre, .radius = ring.major_radius_m - ring.minor_radius_m, .stroke = colour,
                           .fill = "none", .width_px = 1.5, .dash = dash});
}

// A cylinder seen from above (a standing peg): its top face.
void AddPegTopDown(Panel& panel, const CylinderSpec& peg, const std::string& label) {
  panel.circles.push_back({.centre = XY(peg.X_WCylinder.translation()), .radius = peg.radius_m, .stroke = "#000000",
                           .fill = kPegColour, .width_px = 0.8, .label = label});
}

// The ring's tube cut by the vertical plane of the side view: two circles of the tube radius.
void AddRingSideView(Panel& panel, const ThrowDirection& dir, const Eigen::Isometry3d& X_WRing, const RingSpec& ring,
                     const std::string& colour, Dash dash, const std::string& label) {
  const Eigen::Vector3d n = X_WRing.linear().col(2);
  Eigen::Vector3d d = dir.along_W - dir.along_W.dot(n) * n;  // in the ring's plane, along the view
  if (d.norm() < 1e-9) d = X_WRing.linear().col(0);
  d.normalize();
  const Eigen::Vector3d c = X_WRing.translation();
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector3d p = c + side * ring.major_radius_m * d;
    panel.circles.push_back({.centre = {dir.Along(p), p.z()}, .radius = ring.minor_radius_m, .stroke = colour,
                             .fill = "none", .width_px = 1.5, .dash = dash, .label = side < 0 ? label : ""});
  }
}

std::vector<Point> BoxFootprint(const BoxSpec& box) {
  std::vector<Point> corners;
  for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const Eigen::Vector3d p = box.X_WBox * Eigen::Vector3d(sx * box.size_m.x() / 2, sy * box.size_m.y() / 2, 0.0);
    corners.push_back(XY(p));
  }
  return corners;
}

// The planned discrete flight from the release, a little past the goal's height.
std::vector<Eigen::Vector3d> PlannedFlight(const Scene& scene, const TossPlan& plan, bool analytic) {
  const ThrowPlan& t = plan.throw_plan;
  const Eigen::Vector3d p0 = t.X_WHeld_release.translation();
  const double h = plan.simulation.time_step_s;
  const int crossing_step = plan.predicted.crossing ? plan.predicted.crossing->step : static_cast<int>(1.0 / h);
  const int steps = std::min(crossing_step + static_cast<int>(0.05 / h), static_cast<int>(5.0 / h));
  std::vector<Eigen::Vector3d> path;
  for (int n = 0; n <= steps; ++n) {
    const Eigen::Vector3d p = analytic ? AnalyticFlightPosition(p0, t.v_release_W, scene.gravity_W, n * h)
                                       : DiscreteFlightPosition(p0, t.v_release_W, scene.gravity_W, h, n);
    if (scene.ground.enabled && p.z() < scene.ground.height_m) break;
    path.push_back(p);
  }
  return path;
}

}  // namespace

ThrowDirection SideViewDirection(const Scene& /*scene*/, const TossPlan& plan) {
  ThrowDirection dir;
  dir.origin_W = plan.throw_plan.X_WHeld_release.translation();
  Eigen::Vector3d along = plan.p_goal_W - dir.origin_W;
  along.z() = 0.0;
  if (along.norm() < 1e-9) {
    along = plan.throw_plan.v_release_W;
    along.z() = 0.0;
  }
  if (along.norm() > 1e-12) dir.along_W = along.normalized();
  return dir;
}

Figure ThrowCircleFigure(const Scene& scene, const RobotModel& robot, const TossPlan& plan) {
  const ThrowPlan& t = plan.throw_plan;
  const bool peg_game = scene.game == Game::kPegIntoRing;
  Figure figure;
  figure.title = std::string("Throw seen from above: ") + ThrowStrategyName(t.strategy) + " strategy, " +
                 GraspStyleName(t.grasp_style) + " grasp";
  figure.panel_width_px = 760;
  figure.panel_height_px = 640;
  Panel& panel = figure.AddPanel("release point, tangent and target (the study's Fig. 7)", "x (m)", "y (m)");
  panel.equal_aspect = true;
  panel.legend = LegendPlace::kOutsideRight;

  panel.circles.push_back({.centre = XY(scene.robot.X_WBase.translation()), .radius = 0.1, .stroke = "#616161",
                           .fill = kRobotColour, .label = "robot base (0.1 m)"});
  panel.polygons.push_back({.points = BoxFootprint(scene.platform), .stroke = "#8d6e63", .fill = kPlatformColour,
                            .label = "platform"});
  const Point p_release = XY(t.X_WHeld_release.translation());
  if (t.circle) {
    const ThrowCircle& c = *t.circle;
    panel.circles.push_back({.centre = XY(c.centre_W), .radius = c.radius_m, .stroke = "#7f7f7f", .width_px = 1.0,
                             .dash = Dash::kDashed,
                             .label = "throw circle, r " + FixedText(c.radius_m, 3) + " m"});
    panel.markers.push_back({.label = "", .colour = "#7f7f7f", .points = {XY(c.centre_W)}, .shape = MarkerShape::kCross,
                             .size_px = 6});
  }
  // Where the held object's centre went during the throw (FK of the plan).
  LineSeries path{.label = std::string(ThrownObjectName(scene.game)) + " centre during the throw",
                  .colour = kPlannedColour, .width_px = 2.5};
  for (const Eigen::Vector3d& p : HeldPath(scene, robot, plan, plan.throw_start_time_s, plan.release_time_s, 120)) {
    path.points.push_back(XY(p));
  }
  panel.lines.push_back(path);

  // The tangent line: from the release through the goal, a little beyond.
  Eigen::Vector3d to_goal = plan.p_goal_W - t.X_WHeld_release.translation();
  to_goal.z() = 0.0;
  const double goal_distance_m = to_goal.norm();
  if (goal_distance_m > 1e-9) {
    const Eigen::Vector3d beyond = plan.p_goal_W + 0.15 * to_goal / goal_distance_m;
    panel.segments.push_back({.from = p_release, .to = XY(beyond), .colour = "#000000", .width_px = 1.0,
                              .dash = Dash::kDashed, .label = "tangent line to the goal"});
  }
  Eigen::Vector3d v_h = t.v_release_W;
  v_h.z() = 0.0;
  const Eigen::Vector3d arrow_end = t.X_WHeld_release.translation() + 0.1 * v_h;
  panel.segments.push_back({.from = p_release, .to = XY(arrow_end), .colour = kReleaseColour, .width_px = 2.0,
                            .arrow = true,
                            .label = "release velocity x 0.1 s (" + FixedText(v_h.norm(), 3) + " m/s)"});

  if (peg_game) {
    AddRingTopDown(panel, XY(scene.ring.X_WRing.translation()), scene.ring, kPegColour, Dash::kSolid, "ring (target)");
  } else {
    AddPegTopDown(panel, scene.peg, "peg, r " + FixedText(scene.peg.radius_m, 3) + " m");
    AddRingTopDown(panel, p_release, scene.ring, kRingColour, Dash::kSolid, "ring at release (to scale)");
    AddRingTopDown(panel, XY(scene.ring.X_WRing.translation()), scene.ring, "#bdbdbd", Dash::kDotted, "ring at start");
  }
  panel.markers.push_back({.label = "release point", .colour = kReleaseColour, .points = {p_release},
                           .shape = MarkerShape::kCircle, .size_px = 8});
  if (plan.predicted.crossing) {
    const Point landing = XY(plan.predicted.crossing->p_W);
    if (!peg_game) {
      AddRingTopDown(panel, landing, scene.ring, kPlannedColour, Dash::kDashed, "ring at predicted landing");
    }
    panel.markers.push_back({.label = "predicted landing (error " + Mm(plan.predicted.landing_error_m) + ")",
                             .colour = kSimulatedColour, .points = {landing}, .shape = MarkerShape::kCross,
                             .size_px = 9});
  }
  panel.notes.push_back({.at = p_release, .text = "release", .colour = kReleaseColour, .dx_px = 8, .dy_px = 14});
  panel.notes.push_back({.at = XY(plan.p_goal_W), .text = peg_game ? "ring" : "peg", .dx_px = 10, .dy_px = -10});
  return figure;
}

Figure FlightFigure(const Scene& scene, const TossPlan& plan, const ExecutionReport* execution) {
  const ThrowPlan& t = plan.throw_plan;
  const bool peg_game = scene.game == Game::kPegIntoRing;
  const ThrowDirection dir = SideViewDirection(scene, plan);
  const std::vector<Eigen::Vector3d> discrete = PlannedFlight(scene, plan, false);
  const std::vector<Eigen::Vector3d> parabola = PlannedFlight(scene, plan, true);

  Figure figure;
  figure.title = std::string("Flight of the ") + ThrownObjectName(scene.game) + ": planned" +
                 (execution ? std::string(" and simulated (") + (execution->ideal_grasp ? "ideal" : "real") + " grasp)"
                            : std::string(""));
  figure.columns = 2;
  figure.panel_width_px = 600;
  figure.panel_height_px = 560;

  Panel& side = figure.AddPanel("side view along the throw", "distance along the throw from the release (m)",
                                "height (m)");
  side.equal_aspect = true;
  side.legend = LegendPlace::kOutsideRight;
  Panel top = Panel{};
  top.title = "seen from above, near the goal";
  top.x_label = "x (m)";
  top.y_label = "y (m)";
  top.equal_aspect = true;
  top.legend = LegendPlace::kNone;

  // Ground and the goal's height.
  if (scene.ground.enabled) {
    side.references.push_back({.axis = Axis::kY, .value = scene.ground.height_m, .label = "ground",
                               .colour = kGroundColour, .dash = Dash::kSolid, .width_px = 2});
  }
  side.references.push_back({.axis = Axis::kY, .value = plan.p_goal_W.z(),
                             .label = std::string(TargetObjectName(scene.game)) + "-top height",
                             .colour = "#9e9e9e", .dash = Dash::kDashed});
  // The target to scale.
  if (peg_game) {
    AddRingSideView(side, dir, scene.ring.X_WRing, scene.ring, kPegColour, Dash::kSolid, "ring (target)");
    AddRingTopDown(top, XY(scene.ring.X_WRing.translation()), scene.ring, kPegColour, Dash::kSolid, "ring");
  } else {
    const Eigen::Vector3d c = scene.peg.X_WCylinder.translation();
    const double s = dir.Along(c), half = scene.peg.length_m / 2;
    side.rects.push_back({.min = {s - scene.peg.radius_m, c.z() - half}, .max = {s + scene.peg.radius_m, c.z() + half},
                          .stroke = "#000000", .fill = kPegColour, .width_px = 0.8,
                          .label = "peg (to scale)"});
    AddPegTopDown(top, scene.peg, "peg");
  }

  // Planned flights.
  LineSeries planned{.label = "planned flight (discrete, h " + FixedText(1000 * plan.simulation.time_step_s, 1) + " ms)",
                     .colour = kPlannedColour, .width_px = 3.5};
  LineSeries planned_top = planned;
  for (const Eigen::Vector3d& p : discrete) {
    planned.points.push_back({dir.Along(p), p.z()});
    planned_top.points.push_back(XY(p));
  }
  LineSeries exact{.label = "exact parabola", .colour = "#000000", .width_px = 1.0, .dash = Dash::kDashed};
  for (const Eigen::Vector3d& p : parabola) exact.points.push_back({dir.Along(p), p.z()});
  side.lines.push_back(exact);
  side.lines.push_back(planned);
  top.lines.push_back(planned_top);

  if (!peg_game) {
    AddRingSideView(side, dir, t.X_WHeld_release, scene.ring, kRingColour, Dash::kSolid, "ring at release");
  }
  side.markers.push_back({.label = "release", .colour = kReleaseColour,
                          .points = {{0.0, t.X_WHeld_release.translation().z()}}, .size_px = 8});
  top.markers.push_back({.colour = kReleaseColour, .points = {XY(t.X_WHeld_release.translation())}, .size_px = 8});
  if (plan.predicted.crossing) {
    const HeightCrossing& x = *plan.predicted.crossing;
    Eigen::Isometry3d X_cross = t.X_WHeld_release;
    X_cross.translation() = x.p_W;
    if (!peg_game) {
      AddRingSideView(side, dir, X_cross, scene.ring, kPlannedColour, Dash::kDashed, "ring at planned crossing");
      AddRingTopDown(top, XY(x.p_W), scene.ring, kPlannedColour, Dash::kDashed, "");
    }
    side.markers.push_back({.label = "planned crossing (" + Mm(plan.predicted.landing_error_m) + " from the goal)",
                            .colour = kPlannedColour, .points = {{dir.Along(x.p_W), x.p_W.z()}},
                            .shape = MarkerShape::kDiamond, .size_px = 9});
    top.markers.push_back({.colour = kPlannedColour, .points = {XY(x.p_W)}, .shape = MarkerShape::kDiamond,
                           .size_px = 9});
  }

  if (execution) {
    LineSeries sim{.label = "simulated flight", .colour = kSimulatedColour, .width_px = 1.5};
    LineSeries sim_top = sim;
    for (const FlightSample& s : execution->flight) {
      const Eigen::Vector3d p = s.state.X_WB.translation();
      sim.points.push_back({dir.Along(p), p.z()});
      sim_top.points.push_back(XY(p));
    }
    side.lines.push_back(sim);
    top.lines.push_back(sim_top);
    if (execution->crossing) {
      const HeightCrossing& x = *execution->crossing;
      // The ring's orientation at the crossing: the flight sample nearest to it.
      Eigen::Isometry3d X_cross = t.X_WHeld_release;
      double best_dt = std::numeric_limits<double>::infinity();
      for (const FlightSample& s : execution->flight) {
        const double dt = std::abs(s.t_s - execution->start_time_s - x.t_s);
        if (dt < best_dt) {
          best_dt = dt;
          X_cross = s.state.X_WB;
        }
      }
      X_cross.translation() = x.p_W;
      if (!peg_game) {
        AddRingSideView(side, dir, X_cross, scene.ring, kSimulatedColour, Dash::kSolid, "ring at simulated crossing");
        AddRingTopDown(top, XY(x.p_W), scene.ring, kSimulatedColour, Dash::kSolid, "");
      }
      side.markers.push_back({.label = "simulated crossing (" + Mm(execution->landing_error_m) + " from the goal)",
                              .colour = kSimulatedColour, .points = {{dir.Along(x.p_W), x.p_W.z()}},
                              .shape = MarkerShape::kCross, .size_px = 9});
      top.markers.push_back({.colour = kSimulatedColour, .points = {XY(x.p_W)}, .shape = MarkerShape::kCross,
                             .size_px = 9});
    }
  }
  // Top-down: a square 0.6 m wide around the goal, so the ring and the peg are large.
  const Eigen::Vector3d g = plan.p_goal_W;
  top.x_range = Range{g.x() - 0.3, g.x() + 0.3};
  top.y_range = Range{g.y() - 0.3, g.y() + 0.3};
  figure.panels.push_back(std::move(top));

  // The millimetres the side view cannot show: the parabola against the discrete flight, and the
  // simulated flight against the plan, over the time since the planned release.
  Panel& dev = figure.AddPanel("differences from the planned discrete flight", "time since the planned release (s)",
                               "difference (mm)");
  dev.legend = LegendPlace::kOutsideRight;
  const double h = plan.simulation.time_step_s;
  const Eigen::Vector3d p0 = t.X_WHeld_release.translation();
  LineSeries lift{.label = "exact parabola above it (g h t / 2)", .colour = "#000000", .width_px = 1.5,
                  .dash = Dash::kDashed};
  for (std::size_t n = 0; n < discrete.size() && n < parabola.size(); ++n) {
    lift.points.push_back({static_cast<double>(n) * h, 1000.0 * (parabola[n].z() - discrete[n].z())});
  }
  dev.lines.push_back(lift);
  if (plan.predicted.crossing) {
    dev.references.push_back({.axis = Axis::kX, .value = plan.predicted.crossing->t_s, .label = "planned crossing",
                               .colour = kPlannedColour, .dash = Dash::kDotted, .width_px = 1.5});
  }
  if (execution) {
    LineSeries off{.label = "simulated flight from the plan (distance)", .colour = kSimulatedColour, .width_px = 1.5};
    // Up to the planned crossing: after it the thrown object meets its target, which the plan
    // does not model (a jump of centimetres would hide the millimetres before it).
    const double t_end_s = plan.predicted.crossing ? plan.predicted.crossing->t_s : 1.0;
    for (const FlightSample& s : execution->flight) {
      const double since_s = s.t_s - execution->start_time_s - plan.release_time_s;
      if (since_s < 0.0 || since_s > t_end_s) continue;
      const int n = static_cast<int>(std::lround(since_s / h));
      const Eigen::Vector3d planned_p = DiscreteFlightPosition(p0, t.v_release_W, scene.gravity_W, h, n);
      off.points.push_back({since_s, 1000.0 * (s.state.X_WB.translation() - planned_p).norm()});
    }
    dev.lines.push_back(off);
  }
  dev.references.push_back({.axis = Axis::kY, .value = 0.0, .label = "", .colour = "#9e9e9e", .dash = Dash::kSolid});
  return figure;
}

Figure JointsFigure(const RobotModel& robot, const TossPlan& plan) {
  const JointTrajectory trajectory = plan.Trajectory(robot);
  const int joints = trajectory.num_joints();
  // Left: the whole plan; right: the throw and the follow-through, where the limits are closest.
  const double zoom_start_s = std::max(trajectory.start_time_s(), plan.throw_start_time_s - 0.3);
  struct Window {
    double t0_s, t1_s;
    std::vector<double> times;
    std::vector<JointSample> states;
  };
  std::vector<Window> windows = {{trajectory.start_time_s(), trajectory.end_time_s(), {}, {}},
                                 {zoom_start_s, trajectory.end_time_s(), {}, {}}};
  for (Window& w : windows) {
    const int samples = 1200;
    for (int i = 0; i <= samples; ++i) {
      w.times.push_back(w.t0_s + (w.t1_s - w.t0_s) * i / samples);
      w.states.push_back(trajectory.Sample(w.times.back()));
    }
  }

  Figure figure;
  figure.title = "Arm joints over the plan (limits dashed, in each joint's colour)";
  figure.columns = 2;
  figure.panel_width_px = 640;
  figure.panel_height_px = 300;
  const char* titles[3] = {"position", "velocity", "acceleration"};
  const char* units[3] = {"q (rad)", "qd (rad/s)", "qdd (rad/s^2)"};
  for (int k = 0; k < 3; ++k) {
    for (std::size_t w = 0; w < windows.size(); ++w) {
      const Window& win = windows[w];
      Panel& panel = figure.AddPanel(std::string(titles[k]) + (w == 0 ? ", whole plan" : ", throw and follow-through"),
                                     "time (s)", units[k]);
      panel.legend = w == 0 ? LegendPlace::kNone : LegendPlace::kOutsideRight;
      panel.x_range = w == 0 ? std::optional<Range>{} : Range{win.t0_s, win.t1_s};
      panel.bands.push_back({.axis = Axis::kX, .from = plan.throw_start_time_s, .to = plan.release_time_s,
                             .label = "throw", .colour = "#ffe082", .opacity = 0.5});
      panel.references.push_back({.axis = Axis::kX, .value = plan.release_time_s, .label = "release",
                                  .colour = "#000000", .dash = Dash::kDotted, .width_px = 1.5});
      for (int j = 0; j < joints; ++j) {
        const std::string colour = kPalette[static_cast<std::size_t>(j) % kPalette.size()];
        const Joint& joint = robot.joints()[robot.GetJointIndex(trajectory.joint_names()[j])];
        LineSeries s{.label = joint.name, .colour = colour, .width_px = 1.3};
        for (std::size_t i = 0; i < win.times.size(); ++i) {
          const Eigen::VectorXd& v = k == 0 ? win.states[i].q : k == 1 ? win.states[i].qd : win.states[i].qdd;
          s.points.push_back({win.times[i], v(j)});
        }
        panel.lines.push_back(std::move(s));
        std::vector<double> limits;
        if (k == 0) {
          limits = {joint.limits.lower, joint.limits.upper};
        } else {
          const double l = k == 1 ? joint.limits.velocity : joint.limits.acceleration;
          limits = {-l, l};
        }
        for (double l : limits) {
          if (std::isfinite(l)) {
            panel.references.push_back(
                {.axis = Axis::kY, .value = l, .label = "", .colour = colour, .dash = Dash::kDashed});
          }
        }
      }
    }
  }
  return figure;
}

}  // namespace ringtoss::plot
