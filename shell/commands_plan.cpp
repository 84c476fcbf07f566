// plan grasp, plan throw, plan, show plan, execute, toss, report, export flight (export trajectory:
// commands_export.cpp).
// Each parses its arguments, calls core (core/planning, core/execution) and prints fixed-precision
// `key: value` lines.

#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>

#include "core/analysis/launch.h"
#include "core/execution/miss_reason.h"
#include "core/errors.h"
#include "core/text/json_write.h"
#include "core/text/quote_text.h"
#include "core/math/pose.h"
#include "core/planning/release_margin.h"
#include "core/planning/robust_release.h"
#include "shell/commands.h"
#include "shell/current_plan.h"
#include "shell/format.h"
#include "shell/plan_options.h"
#include "shell/recorded_execution.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string Deg(double rad) { return Fixed(rad / kRadPerDeg, 3); }

// "peg-top" or "ring-top": the height the thrown object's landing is measured at.
std::string GoalName(Game game) { return std::string(TargetObjectName(game)) + "-top"; }

void PrintGrasp(std::ostream& out, const GraspPlan& g, Game game) {
  out << "grasp.azimuth_deg: " << Deg(g.azimuth_rad) << "\n"
      << "grasp.flipped: " << (g.flipped ? "yes" : "no") << "\n"
      << "grasp.pinch_frame: " << PoseText(g.X_WHeld_grasp) << "\n"
      << "grasp.pregrasp_frame: " << PoseText(g.X_WHeld_pregrasp) << "\n"
      << "grasp.lift_frame: " << PoseText(g.X_WHeld_lift) << "\n"
      << "grasp.open_width_m: " << Fixed(g.open_width_m) << "\n"
      << "grasp." << ThrownObjectName(game) << "_width_m: " << Fixed(g.held_width_m) << "\n"
      << "grasp.candidates_tried: " << g.candidates_tried << "\n";
}

// "0.023456 between iiwa_link_4 and platform at t_s 22.681000".
std::string ClearanceText(const ClearanceEvent& e) {
  if (!e.found()) return "none (no pair checked)";
  return Fixed(e.distance_m) + " between " + e.name_a + " and " + e.name_b + " at t_s " + Fixed(e.t_s);
}

// The throw's aim through air and the air's forces along the predicted flight.
void PrintAirAim(std::ostream& out, const AirAim& aim, const std::optional<AirFlightTerms>& terms) {
  out << "air.aim: shooting through the air flight, " << aim.iterations << " Newton steps, residual "
      << Fixed(aim.residual_m, 12) << " m\n"
      << "air.vacuum_release_position_m: " << FixedList(aim.p_release_vacuum_W) << "\n"
      << "air.vacuum_release_velocity_mps: " << FixedList(aim.v_release_vacuum_W) << "\n"
      << "air.vacuum_aim_landing_error_m: " << FixedOrNone(aim.vacuum_landing_error_m)
      << " (the vacuum's aim flown through the air)\n";
  if (!terms) return;
  out << "air.buoyancy_N: " << Fixed(terms->buoyancy_N) << "\n"
      << "air.drag_N: " << Fixed(terms->drag_at_release_N) << " at release, peak " << Fixed(terms->peak_drag_N) << "\n"
      << "air.lift_N: " << Fixed(terms->lift_at_release_N) << " at release, peak " << Fixed(terms->peak_lift_N) << "\n"
      << "air.torque_Nm: " << Fixed(terms->torque_at_release_Nm) << " at release, peak " << Fixed(terms->peak_torque_Nm)
      << "\n";
}

void PrintPlan(std::ostream& out, const TossPlan& p, const RobotModel& robot, Game game) {
  const ThrowPlan& t = p.throw_plan;
  out << "strategy: " << ThrowStrategyName(t.strategy) << "\n"
      << "grasp_style: " << GraspStyleName(t.grasp_style) << "\n";
  for (const PlanSegment& s : p.segments) {
    out << "segment: " << PlanPhaseName(s.phase) << " " << Fixed(s.start_time_s) << " " << Fixed(s.end_time_s) << "\n";
  }
  out << "clearance.required_m: " << Fixed(p.options.min_clearance_m) << "\n";
  for (const SegmentClearance& s : p.clearance.segments) {
    out << "clearance_m: " << s.segment.phase << " " << ClearanceText(s.min) << "\n";
  }
  out << "clearance.minimum_m: " << ClearanceText(p.clearance.min) << "\n";
  out << "clearance.gripper_to_" << ThrownObjectName(game) << "_m: " << ClearanceText(p.clearance.gripper_min)
      << " (from the approach; it must only not touch)\n";
  if (t.circle) {
    const ThrowCircle& c = *t.circle;
    out << "circle.joint: " << c.joint_name << "\n"
        << "circle.centre_m: " << FixedList(c.centre_W) << "\n"
        << "circle.radius_m: " << Fixed(c.radius_m) << "\n"
        << "circle.travel_deg: " << Deg(c.travel_rad) << "\n"
        << "circle.joint_rate_radps: " << Fixed(c.joint_rate_rad_s) << "\n"
        << "circle.joint_acceleration_radps2: " << Fixed(c.joint_acceleration_rad_s2) << "\n"
        << "circle.T_cv_s: " << Fixed(c.constant_velocity_duration_s) << "\n"
        << "circle.T_ca_s: " << Fixed(c.constant_acceleration_duration_s) << "\n"
        << "circle.tangent_length_m: " << Fixed(c.tangent_length_m) << "\n"
        << "circle.tangent_miss_m: " << Fixed(c.tangent_miss_m) << "\n";
  }
  if (t.sampled) {
    const SampledThrowStats& s = *t.sampled;
    out << "sampled.samples: " << s.samples << "\n"
        << "sampled.ik_failures: " << s.ik_failures << "\n"
        << "sampled.tries: " << s.optimizations << "\n"
        << "sampled.successes: " << s.successes << "\n";
  }
  out << "follow_through.fall_fraction_of_g: " << Fixed(p.drop_away_fall_fraction) << "\n"
      << "follow_through.backoff_mps2: " << Fixed(p.drop_away_backoff_mps2) << "\n"
      << "follow_through.clearance_m: " << Fixed(p.follow_through_clearance_m) << "\n";
  out << "release_time_s: " << Fixed(p.release_time_s) << "\n"
      << "release_command_time_s: " << Fixed(p.release_command_time_s) << "\n"
      << "release_position_m: " << FixedList(Eigen::Vector3d(t.X_WHeld_release.translation())) << "\n"
      << "release_velocity_mps: " << FixedList(t.v_release_W) << "\n"
      << "release_angular_velocity_radps: " << FixedList(t.w_release_W) << "\n"
      << "flight_time_s: " << Fixed(t.flight_time_s) << "\n"
      << TargetObjectName(game) << "_top_m: " << FixedList(p.p_goal_W) << "\n";
  if (p.predicted.crossing) {
    out << "predicted_landing_m: " << FixedList(p.predicted.crossing->p_W) << "\n";
  } else {
    out << "predicted_landing_m: none (never descends through the " << GoalName(game) << " height)\n";
  }
  out << "planned_landing_error_m: " << FixedOrNone(p.predicted.landing_error_m) << "\n";
  if (t.air) PrintAirAim(out, *t.air, p.predicted.air);
  out << "end_time_s: " << Fixed(p.end_time_s) << "\n"
      << "limits: "
      << (p.limit_violation ? "broken: " + DescribeLimitViolation(*p.limit_violation, robot) : std::string("within"))
      << "\n";
}

// The release margin (release_margin.h) in ms, mm and mm/s.
void PrintReleaseMargin(std::ostream& out, const ReleaseMargin& m) {
  auto ms = [](double s) { return std::isfinite(s) ? Fixed(1e3 * s, 3) : std::string("unbounded"); };
  out << "release_margin.tolerance_mm: " << Fixed(1e3 * m.tolerance_m, 3) << " (hole radius - peg radius "
      << Fixed(1e3 * m.hole_clearance_m, 3) << " mm, narrowed by the tilt " << Deg(m.tilt_rad) << " deg at the crossing)\n"
      << "release_margin.landing_mm: " << Fixed(1e3 * m.landing_margin_m, 3) << " (tolerance - planned error "
      << Fixed(1e3 * m.planned_error_m, 3) << " mm)\n"
      << "release_margin.timing_sensitivity_mm_per_ms: " << Fixed(m.timing_sensitivity_m_per_s, 3) << "\n"
      << "release_margin.velocity_sensitivity_mm_per_mmps: " << Fixed(m.velocity_sensitivity_s, 4) << "\n"
      << "release_margin: " << ms(m.timing_margin_s) << " ms of release timing, " << Fixed(1e3 * m.landing_margin_m, 3)
      << " mm of landing, " << ms(m.velocity_margin_mps) << " mm/s of release velocity\n";
}

struct ReportEntry {
  std::string key;
  std::string text;        // as printed
  std::string json_value;  // a JSON value
};

std::string JsonList(const Eigen::Vector3d& v) {
  std::ostringstream out;  // (a stream: GCC 12 warns falsely on "[" + std::string)
  out << "[" << Fixed(v.x()) << ", " << Fixed(v.y()) << ", " << Fixed(v.z()) << "]";
  return out.str();
}

std::string JsonFixed(double v) { return std::isfinite(v) ? Fixed(v) : "null"; }

// {"xyz_m": [x, y, z], "rpy_rad": [r, p, y]}: the pose PoseText prints, as arrays.
std::string JsonPose(const Eigen::Isometry3d& X) {
  return "{\"xyz_m\": " + JsonList(Eigen::Vector3d(X.translation())) + ", \"rpy_rad\": " +
         JsonList(PrintableRpy(X.rotation())) + "}";
}

std::vector<ReportEntry> ReportEntries(const TossPlan& p, const ExecutionReport& r) {
  const ThrowPlan& t = p.throw_plan;
  const Eigen::Vector3d p_release = r.release_state.X_WB.translation();
  const bool peg_game = r.game == Game::kPegIntoRing;
  const Miss miss = ClassifyMiss(p, r);
  std::vector<ReportEntry> e;
  auto num = [&](const std::string& k, double v) { e.push_back({k, FixedOrNone(v), JsonFixed(v)}); };
  auto vec = [&](const std::string& k, const Eigen::Vector3d& v) { e.push_back({k, FixedList(v), JsonList(v)}); };
  auto yes = [&](const std::string& k, bool b) { e.push_back({k, b ? "yes" : "no", b ? "true" : "false"}); };
  auto str = [&](const std::string& k, const std::string& s) { e.push_back({k, s, JsonQuote(s)}); };
  // The ring game's report is the study's (no game key); the inverted one says which it is.
  if (peg_game) str("game", GameName(r.game));
  str("strategy", ThrowStrategyName(t.strategy));
  str("grasp_style", GraspStyleName(t.grasp_style));
  yes("ideal_grasp", r.ideal_grasp);
  num("planned_release_time_s", p.release_time_s);
  num("release_time_s", r.release_time_s);
  vec("planned_release_position_m", Eigen::Vector3d(t.X_WHeld_release.translation()));
  vec("release_position_m", p_release);
  vec("planned_release_velocity_mps", t.v_release_W);
  vec("release_velocity_mps", r.release_state.v_WB);
  num("planned_landing_error_m", p.predicted.landing_error_m);
  if (r.crossing) {
    vec("landing_point_m", r.crossing->p_W);
  } else {
    e.push_back({"landing_point_m", "none", "null"});
  }
  num("landing_error_m", r.landing_error_m);
  yes(peg_game ? "in_ring" : "over_peg", r.on_target());
  num("max_slip_m", r.max_slip_m);
  num("max_slip_rotation_rad", r.max_slip_rotation_rad);
  yes("robot_touched_after_release", r.robot_touched_after_release);
  if (r.robot_touched_after_release) {
    str("robot_touch", r.robot_touch_link + " at t = " + Fixed(r.robot_touch_time_s) + " s");
  }
  const RobotContactSummary& rc = r.robot_contacts;
  yes("robot_scene_contact", rc.scene_contact);
  num("max_robot_scene_force_n", rc.max_scene_force_N);
  if (rc.scene_contact) {
    str("robot_scene_first_contact", rc.first_scene_link + " on " + rc.first_scene_body + " at t = " +
                                         Fixed(rc.first_scene_time_s) + " s");
  }
  yes("robot_self_contact", rc.self_contact);
  if (rc.self_contact) {
    str("robot_self_first_contact", rc.first_self_a + " on " + rc.first_self_b + " at t = " +
                                        Fixed(rc.first_self_time_s) + " s");
  }
  yes("rested", r.rested);
  e.push_back({"final_pose", PoseText(r.final_state.X_WB), JsonPose(r.final_state.X_WB)});
  str(peg_game ? "in_ring_reason" : "over_peg_reason", r.target_reason());
  yes("success", r.success());
  str("miss_code", MissCodeName(miss.code));
  str("miss_reason", miss.text.empty() ? "none" : miss.text);
  return e;
}

void PrintReport(std::ostream& out, const TossPlan& p, const ExecutionReport& r, bool json) {
  const std::vector<ReportEntry> entries = ReportEntries(p, r);
  if (!json) {
    for (const ReportEntry& e : entries) out << e.key << ": " << e.text << "\n";
    return;
  }
  out << "{";
  for (size_t i = 0; i < entries.size(); ++i) {
    out << (i ? ", " : "") << JsonQuote(entries[i].key) << ": " << entries[i].json_value;
  }
  out << "}\n";
}

void StorePlan(Session& session, TossPlan plan) {
  ++session.plans;
  session.grasp = session.Stamp(plan.grasp);
  session.plan = session.Stamp(std::move(plan));
}

void PlanGraspCommand(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  GraspPlan grasp = PlanGrasp(state.scene(), state.robot(), state.q());
  PrintGrasp(c.session.out, grasp, state.scene().game);
  ++c.session.plans;
  c.session.grasp = c.session.Stamp(std::move(grasp));
}

void PlanThrowCommand(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const TossPlanOptions options = OptionsFromArgs(c.session, c.args);
  const GraspPlan* known = c.session.OfThisScene(c.session.grasp);
  const GraspPlan grasp = known ? *known : PlanGrasp(state.scene(), state.robot(), state.q());
  TossPlan plan = PlanThrowAndAssemble(state.scene(), state.robot(), state.q(), grasp, options);
  PrintPlan(c.session.out, plan, state.robot(), state.scene().game);
  StorePlan(c.session, std::move(plan));
}

void PlanCommand(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const TossPlanOptions options = OptionsFromArgs(c.session, c.args);
  if (c.args.flag("--robust")) {
    RobustPlanStats stats;
    TossPlan plan = PlanRobustToss(state.scene(), state.robot(), state.q(), options, &stats);
    PrintGrasp(c.session.out, plan.grasp, state.scene().game);
    PrintPlan(c.session.out, plan, state.robot(), state.scene().game);
    c.session.out << "robust.candidates: " << stats.candidates << "\n"
                  << "robust.planned: " << stats.planned << " (the default plan first)\n"
                  << "robust.chosen: " << (stats.chosen < 0 ? std::string("the default plan") : "candidate " + std::to_string(stats.chosen + 1)) << "\n";
    PrintReleaseMargin(c.session.out, stats.margin);
    StorePlan(c.session, std::move(plan));
    return;
  }
  TossPlan plan = PlanToss(state.scene(), state.robot(), state.q(), options);
  PrintGrasp(c.session.out, plan.grasp, state.scene().game);
  PrintPlan(c.session.out, plan, state.robot(), state.scene().game);
  StorePlan(c.session, std::move(plan));
}

void ShowPlanCommand(CommandContext& c) {
  const TossPlan& plan = RequireCurrentPlan(c.session);
  const SceneState& state = *c.session.scene;
  const Game game = state.scene().game;
  PrintGrasp(c.session.out, plan.grasp, game);
  PrintPlan(c.session.out, plan, state.robot(), game);
  try {
    PrintReleaseMargin(c.session.out, PlanReleaseMargin(state.scene(), state.robot(), plan));
  } catch (const PlanError& e) {
    c.session.out << "release_margin: none (" << e.what() << ")\n";
  }
}

void Execute(Session& session, bool ideal_grasp) {
  const TossPlan& plan = RequireCurrentPlan(session);
  ExecutionOptions options;
  options.ideal_grasp = ideal_grasp;
  ExecuteAndRecord(session, plan, options);
}

void ExecuteCommand(CommandContext& c) {
  Execute(c.session, c.args.flag("--ideal-grasp"));
  PrintReport(c.session.out, c.session.plan->value, c.session.execution->value, false);
}

void TossCommand(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  TossPlan plan = PlanToss(state.scene(), state.robot(), state.q(), OptionsFromArgs(c.session, c.args));
  StorePlan(c.session, std::move(plan));
  Execute(c.session, c.args.flag("--ideal-grasp"));
  PrintReport(c.session.out, c.session.plan->value, c.session.execution->value, c.args.flag("--json"));
}

void ReportCommand(CommandContext& c) {
  const TossPlan& plan = RequireCurrentPlan(c.session);
  const ExecutionReport* report = c.session.OfLastPlan(c.session.execution);
  if (!report) throw InputError("nothing executed yet: run 'execute' or 'toss' first");
  PrintReport(c.session.out, plan, *report, c.args.flag("--json"));
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void ExportFlightCommand(CommandContext& c) {
  RequireCurrentPlan(c.session);
  const ExecutionReport* report = c.session.OfLastPlan(c.session.execution);
  if (!report) throw InputError("nothing executed yet: run 'execute' or 'toss' first");
  const std::string& file = c.args.word("FILE");
  if (!EndsWith(file, ".csv")) throw InputError("FILE must end in .csv, got " + QuotedWord(file));
  const ExecutionReport& r = *report;
  std::ostringstream text;
  const bool peg_game = r.game == Game::kPegIntoRing;
  text << "# ringtoss " << ThrownObjectName(r.game) << " flight, scene "
       << c.session.scene->scene().source_path.filename().string() << (r.ideal_grasp ? ", ideal grasp" : ", real grasp")
       << "\n"
       << "# units: s; m (" << (peg_game ? "peg centre of mass" : "ring centre")
       << ", world); rad (roll pitch yaw about fixed x y z); m/s; rad/s\n"
       << "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_radps\n";
  for (const FlightSample& s : r.flight) {
    const Eigen::Vector3d p = s.state.X_WB.translation();
    const Eigen::Vector3d rpy = RpyFromRotation(s.state.X_WB.linear());
    text << Fixed(s.t_s) << "," << Fixed(p.x(), 9) << "," << Fixed(p.y(), 9) << "," << Fixed(p.z(), 9) << ","
         << Fixed(rpy.x(), 9) << "," << Fixed(rpy.y(), 9) << "," << Fixed(rpy.z(), 9) << ","
         << Fixed(s.state.v_WB.x(), 9) << "," << Fixed(s.state.v_WB.y(), 9) << "," << Fixed(s.state.v_WB.z(), 9)
         << "," << Fixed(s.state.w_WB.x(), 9) << "," << Fixed(s.state.w_WB.y(), 9) << ","
         << Fixed(s.state.w_WB.z(), 9) << "\n";
  }
  c.session.WriteOutputFile(file, text.str(), "the flight samples");
  c.session.out << "exported " << r.flight.size() << " flight samples to " << file << "\n";
}

void LaunchPlannedCommand(CommandContext& c) {
  const TossPlan& plan = RequireCurrentPlan(c.session);
  c.session.ResetWorld();
  BodyState start;
  start.X_WB = plan.throw_plan.X_WHeld_release;
  start.v_WB = plan.throw_plan.v_release_W;
  start.w_WB = plan.throw_plan.w_release_W;
  const Scene& scene = c.session.scene->scene();
  const double timeout_s = c.args.has("--timeout") ? c.args.number("--timeout") : 10.0;
  const LaunchReport r = LaunchRing(*c.session.world, scene, start, timeout_s);
  std::ostream& out = c.session.out;
  auto crossing = [](const std::optional<HeightCrossing>& x) {
    return x ? "t_s " + Fixed(x->t_s) + " p_m " + FixedList(x->p_W) : std::string("none");
  };
  out << "launch.pose: " << PoseText(start.X_WB) << "\n"
      << "launch.v0_mps: " << FixedList(start.v_WB) << "\n"
      << "launch.w0_radps: " << FixedList(start.w_WB) << "\n"
      << "predicted_crossing: " << crossing(r.predicted_crossing) << "\n"
      << "crossing: " << crossing(r.crossing) << "\n"
      << "planned_landing_error_m: " << FixedOrNone(plan.predicted.landing_error_m) << "\n"
      << "predicted_landing_error_m: " << FixedOrNone(r.predicted_landing_error_m) << "\n"
      << "landing_error_m: " << FixedOrNone(r.landing_error_m) << "\n"
      << "rest: " << (r.rested ? "yes" : "no (timeout)") << "\n"
      << "final.pose: " << PoseText(r.final_state.X_WB) << "\n"
      << "over_peg: " << (r.over_peg.over_peg ? "yes" : "no") << " (" << r.over_peg.reason << ")\n";
}

}  // namespace

void RegisterPlanCommands(CommandTable& table) {
  table.Add({.name = "plan grasp",
             .summary = "choose the grasp of the ring: pinch point, pregrasp, grasp and lift poses",
             .help = "An antipodal grasp across the ring's tube: the pads press on the tube's flat faces, the\n"
                     "ring's centre beyond the pads along the fingers. Tries pinch points on the tube where the\n"
                     "lower pad can pass beside the platform, nearest the robot first, and both finger sides;\n"
                     "the first that IK reaches (pregrasp, grasp and lift) wins. Frames are the held ring's.\n"
                     "In game peg_into_ring the pads pinch the peg's side at its centre, its axis along the\n"
                     "gripper's third axis (squeeze and fingers horizontal for a standing peg); directions\n"
                     "about the peg are tried nearest the robot first. Frames are then the held peg's.",
             .handler = PlanGraspCommand});
  table.Add({.name = "plan throw",
             .options = PlanOptionSpecs(),
             .summary = "plan the throw for the grasp (planned first if needed) and the whole toss",
             .help = std::string("Plans the throw and puts the whole toss together: pregrasp, grasp, close, lift,\n"
                                 "pre-throw, settle, throw, release, follow-through.\n") +
                     kPlanOptionsHelp,
             .handler = PlanThrowCommand});
  table.Add({.name = "plan",
             .options = [] {
               std::vector<OptionSpec> o = PlanOptionSpecs();
               o.push_back({.name = "--robust", .takes_value = false});
               return o;
             }(),
             .summary = "plan everything: grasp, throw, release and follow-through",
             .help = std::string("'plan grasp' then 'plan throw'.\n"
                                 "--robust: plan every candidate release the strategy would try (the circular\n"
                                 "throw's release heights x circle radii, the sampled throw's search from 4 seeds)\n"
                                 "as a whole toss, and keep the one with the largest release margin in ms of\n"
                                 "timing (as 'show plan' prints it); prints the candidates and the margin too.\n") +
                     kPlanOptionsHelp,
             .handler = PlanCommand});
  table.Add({.name = "show plan",
             .summary = "the plan's segments, release state, predicted landing and release margin",
             .help = "Prints the grasp, the segments (phase, start and end time in s), the throw (circle or\n"
                     "sampling statistics), the planned release state, and the landing the simulator's\n"
                     "discrete flight predicts from it (point and error at the peg-top height). Then the\n"
                     "release margin: the landing tolerance (hole radius - peg radius, narrowed by the\n"
                     "thrown object's tilt at the crossing) less the planned error, against the landing\n"
                     "point's shift per ms of release timing (the state along the plan's trajectory 1 ms\n"
                     "early and late, the worse) and per mm/s of release velocity (the worst direction):\n"
                     "'release_margin: X ms of release timing, Y mm of landing, Z mm/s of release velocity'.\n"
                     "With the scene's air on the release is aimed through the air (shooting: Newton on the\n"
                     "crossing point of the flight through air at the simulator's step) and air.* lines\n"
                     "follow: the Newton steps and residual, the vacuum's aim from the same start and how far\n"
                     "it would land off through the air, the buoyancy, and the drag (along the velocity,\n"
                     "against it), lift (across it) and torque at release and their peak over the flight\n"
                     "(N, N m).",
             .handler = ShowPlanCommand});
  table.Add({.name = "execute",
             .options = {{.name = "--ideal-grasp", .takes_value = false}},
             .summary = "run the plan in the physics world from the scene's start and report",
             .help = "Rebuilds the world from the scene and follows the plan. --ideal-grasp welds the ring to\n"
                     "the hand once the fingers have closed and lets go exactly at the planned release (the\n"
                     "planner's own accuracy); without it only contact and friction hold the ring. Prints\n"
                     "what 'report' prints.",
             .handler = ExecuteCommand});
  table.Add({.name = "toss",
             .options = [] {
               std::vector<OptionSpec> o = PlanOptionSpecs();
               o.push_back({.name = "--ideal-grasp", .takes_value = false});
               o.push_back({.name = "--json", .takes_value = false});
               return o;
             }(),
             .summary = "plan, execute and report in one",
             .help = std::string("'plan', then 'execute', then 'report'.\n") + kPlanOptionsHelp,
             .handler = TossCommand});
  table.Add({.name = "report",
             .options = {{.name = "--json", .takes_value = false}},
             .summary = "the last execution: release, landing, over the peg, slip, and why it missed",
             .help = std::string(
                         "key: value lines (or one JSON object with --json): strategy, grasp_style, ideal_grasp,\n"
                         "the planned and measured release time, position and velocity (the measured release is\n"
                         "the last step the ring touched the fingers), planned_landing_error_m, landing_point_m\n"
                         "and landing_error_m (where the centre descended through the peg-top height, and its\n"
                         "distance to the peg-top centre), over_peg, max_slip_m and max_slip_rotation_rad (the\n"
                         "ring against the hand from the end of the close to the release command), whether the\n"
                         "robot touched the ring after the release, the final pose (--json: xyz_m and rpy_rad\n"
                         "arrays), success, miss_code (none, robot_hit_scene, robot_hit_itself, never_released,\n"
                         "dropped_early, touched_after_release, slid_in_grasp, never_came_down, off_target: a\n"
                         "stable name for programs) and miss_reason (the same in words). Over the peg means:\n") +
                     kOverPegDefinition +
                     "\n\nIn the inverted game (scene key game: peg_into_ring) the robot throws the peg into the\n"
                     "ring lying on the floor: the report starts with game: peg_into_ring, \"the ring\" above\n"
                     "is the peg (its centre of mass), the landing is where that centre descended through\n"
                     "the ring-top height (the ring's centre raised by its tube radius) and its distance to\n"
                     "the ring-top centre, and in_ring and in_ring_reason replace over_peg and\n"
                     "over_peg_reason. In the ring means:\n" +
                     kPegInRingDefinition,
             .handler = ReportCommand});
  table.Add({.name = "launch planned",
             .options = {{.name = "--timeout", .kind = ArgKind::kNumber, .value_name = "S"}},
             .summary = "free-flight check of the plan: launch the ring from its planned release state",
             .help = "Rebuilds the world from the scene, puts the ring, free of the gripper, in the plan's\n"
                     "release pose with its release velocity and angular velocity, and simulates until it\n"
                     "rests (or --timeout S, default 10 s), like 'launch ring'. The landing error is then the\n"
                     "flight's alone: no grasp, no release.",
             .handler = LaunchPlannedCommand});
  table.Add({.name = "export flight",
             .args = {{.name = "FILE", .kind = ArgKind::kPath}},
             .summary = "write the ring's state during the last execution's flight (.csv)",
             .help = "One row per time step from the release until the ring rested: time_s, the centre's\n"
                     "position, roll-pitch-yaw, linear and angular velocity (SI units, world frame).",
             .handler = ExportFlightCommand});
}

}  // namespace ringtoss::shell
