#include "core/plot/replay_html.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string_view>

#include "core/flight/flight.h"
#include "core/errors.h"
#include "core/execution/miss_reason.h"
#include "core/kinematics/kinematics.h"
#include "core/plot/replay_page.h"
#include "core/text/file_write.h"
#include "core/text/number_text.h"

namespace ringtoss::plot {
namespace {

// Decimals in the page's data: 10 µm, 10 µrad, 1e-6 in a quaternion: below a pixel.
constexpr int kLengthDecimals = 5;
constexpr int kQuatDecimals = 6;

std::string Num(double v, int decimals = kLengthDecimals) { return std::isfinite(v) ? FixedText(v, decimals) : "null"; }

// Concatenation without "literal" + std::string (GCC 12 warns falsely on that).
std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view part : parts) out += part;
  return out;
}

// A JSON string that is also safe inside <script>: '<' is escaped, so no "</script>".
std::string Str(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '<') {
      out += "\\u003c";
    } else if (c < 0x20) {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string Vec(const Eigen::Vector3d& v, int decimals = kLengthDecimals) {
  return Cat({"[", Num(v.x(), decimals), ",", Num(v.y(), decimals), ",", Num(v.z(), decimals), "]"});
}

void AppendPose(std::string& out, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  out += Cat({Num(p.x()), ",", Num(p.y()), ",", Num(p.z()), ",", Num(q.x(), kQuatDecimals), ",",
              Num(q.y(), kQuatDecimals), ",", Num(q.z(), kQuatDecimals), ",", Num(q.w(), kQuatDecimals)});
}

std::string Pose(const Eigen::Isometry3d& X) {
  std::string out = "[";
  AppendPose(out, X);
  return out + "]";
}

std::string Shape(const CollisionShape& s, const Eigen::Vector4d& rgba) {
  std::string out =
      Cat({"{\"type\":", Str(ShapeTypeName(s.type)), ",\"size\":", Vec(s.box_size_m), ",\"radius\":", Num(s.radius_m),
           ",\"length\":", Num(s.length_m), ",\"pose\":", Pose(s.X_LS), ",\"color\":["});
  for (int i = 0; i < 4; ++i) out += Cat({i ? "," : "", Num(rgba(i), 3)});
  return out + "]}";
}

// The robot: links with what to draw, joints for the page's forward kinematics.
std::string RobotJson(const RobotModel& robot, const Eigen::Isometry3d& X_WBase, std::vector<std::string>& notes) {
  const Eigen::Vector4d collision_grey(0.62, 0.64, 0.68, 1.0);
  std::vector<std::string> bare;  // links drawn from their collisions for want of visuals
  std::string out = Cat({"{\"base\":", Pose(X_WBase), ",\"links\":["});
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const Link& link = robot.links()[i];
    const bool meshes = !link.mesh_visuals.empty();
    const bool use_visuals = !meshes && !link.visuals.empty();
    std::string shapes;
    if (use_visuals) {
      for (const VisualShape& v : link.visuals) shapes += Cat({shapes.empty() ? "" : ",", Shape(v.shape, v.rgba)});
    } else {
      for (const CollisionShape& c : link.collisions)
        shapes += Cat({shapes.empty() ? "" : ",", Shape(c, collision_grey)});
    }
    for (const std::string& mesh : link.mesh_visuals) {
      notes.push_back(Cat({"link ", link.name, ": visual mesh ", mesh, " is not read; drawn as its collision shapes",
                           link.collisions.empty() ? " (it has none: not drawn)" : ""}));
    }
    if (!meshes && link.visuals.empty() && !link.collisions.empty()) bare.push_back(link.name);
    out += Cat({i ? "," : "", "{\"name\":", Str(link.name), ",\"parent_joint\":", std::to_string(link.parent_joint),
                ",\"shapes\":[", shapes, "]}"});
  }
  if (!bare.empty()) {
    std::string names;
    for (const auto& n : bare) names += Cat({names.empty() ? "" : ", ", n});
    notes.push_back(
        Cat({"no <visual> on ", std::to_string(bare.size()), " link(s), drawn as their collision shapes: ", names}));
  }
  out += "],\"joints\":[";
  for (std::size_t j = 0; j < robot.joints().size(); ++j) {
    const Joint& joint = robot.joints()[j];
    const char* type = joint.type == JointType::kPrismatic ? "prismatic"
                       : joint.type == JointType::kFixed   ? "fixed"
                                                           : "revolute";
    out += Cat({j ? "," : "", "{\"parent\":", std::to_string(joint.parent_link),
                ",\"child\":", std::to_string(joint.child_link), ",\"origin\":", Pose(joint.X_PJ),
                ",\"axis\":", Vec(joint.axis_J, kQuatDecimals), ",\"type\":\"", type,
                "\",\"qi\":", std::to_string(joint.q_index), "}"});
  }
  return out + "]}";
}

std::string SceneJson(const Scene& scene) {
  const RingSpec& ring = scene.ring;
  return Cat({"{\"ring\":{\"R\":",
              Num(ring.major_radius_m),
              ",\"r\":",
              Num(ring.minor_radius_m),
              ",\"pose\":",
              Pose(ring.X_WRing),
              "},\"peg\":{\"radius\":",
              Num(scene.peg.radius_m),
              ",\"length\":",
              Num(scene.peg.length_m),
              ",\"pose\":",
              Pose(scene.peg.X_WCylinder),
              "},\"platform\":{\"size\":",
              Vec(scene.platform.size_m),
              ",\"pose\":",
              Pose(scene.platform.X_WBox),
              "},\"ground\":{\"enabled\":",
              scene.ground.enabled ? "true" : "false",
              ",\"z\":",
              Num(scene.ground.height_m),
              "}}"});
}

// One frame of the page: time, every joint's q, the thrown object's pose, the contacts.
struct Frame {
  double t_s = 0.0;
  Eigen::VectorXd q;
  Eigen::Isometry3d X_WThrown = Eigen::Isometry3d::Identity();
  const std::vector<RecordedContact>* contacts = nullptr;
};

// Indices of the steps to show: the first step in every period, the last, and the release steps.
std::vector<std::size_t> PickSteps(const RunRecording& rec, double period_s, const std::vector<double>& keep_s) {
  std::vector<std::size_t> picked;
  long long last_bin = -1;
  const double h = rec.time_step_s;
  for (std::size_t i = 0; i < rec.steps.size(); ++i) {
    const long long bin = static_cast<long long>(std::floor((rec.steps[i].t_s + 0.1 * h) / period_s));
    if (i == 0 || i + 1 == rec.steps.size() || bin != last_bin) picked.push_back(i);
    last_bin = bin;
  }
  for (const double t : keep_s) picked.push_back(NearestStep(rec, t));
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

Eigen::Matrix3d RotationOf(const Eigen::Vector3d& w_W, double t_s) {
  const double angle = w_W.norm() * t_s;
  if (!(angle > 0.0)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w_W.normalized()).toRotationMatrix();
}

// The plan alone, as the page shows it: the arm on its trajectory, the fingers moving to each
// gripper command at the gripper's speed (stopped by the held object while it is held), the
// object at rest until the close, then carried by the hand, then on its discrete flight until
// it crosses the goal's height.
std::vector<Frame> PlanFrames(const ReplayInput& in, double& release_s) {
  const TossPlan& plan = in.plan;
  const RobotModel& robot = in.robot;
  const JointTrajectory trajectory = plan.Trajectory(robot);
  const ThrowPlan& t = plan.throw_plan;
  const double h = plan.simulation.time_step_s;
  release_s = plan.release_time_s;
  const double flight_s = std::max(0.0, t.flight_time_s);
  const double end_s = std::max(plan.end_time_s, release_s + flight_s + 0.5);
  const std::vector<int>& fingers = plan.grasp.finger_q_indices;  // the scene's robot.gripper
  double close_start_s = 0.0, close_end_s = 0.0;
  for (const PlanSegment& s : plan.segments) {
    if (s.phase == PlanPhase::kClose) {
      close_start_s = s.start_time_s;
      close_end_s = s.end_time_s;
    }
  }
  const Eigen::Isometry3d X_WStart =
      in.scene.game == Game::kPegIntoRing ? in.scene.peg.X_WCylinder : in.scene.ring.X_WRing;
  const Eigen::Isometry3d X_WBase = in.scene.robot.X_WBase;
  const IkFrame& held = plan.grasp.held_in_hand;

  std::vector<double> times;
  for (long long k = 0;; ++k) {
    const double time = static_cast<double>(k) * in.frame_period_s;
    if (time > end_s) break;
    times.push_back(time);
  }
  times.push_back(release_s);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              times.end());

  double width_m =
      fingers.size() == 2 ? in.gripper_closed_gap_m + in.q_start(fingers[0]) + in.q_start(fingers[1]) : 0.0;
  double previous_s = 0.0;
  std::vector<Frame> frames;
  for (const double time : times) {
    Frame f;
    f.t_s = time;
    f.q = in.q_start;
    const JointSample s = trajectory.Sample(time);
    for (std::size_t j = 0; j < plan.arm_q_indices.size(); ++j)
      f.q(plan.arm_q_indices[j]) = s.q(static_cast<Eigen::Index>(j));
    if (fingers.size() == 2) {
      const double command = trajectory.GripperWidthAt_m(time);
      double target = std::isnan(command) ? width_m : command;
      if (time >= close_start_s && time < plan.release_command_time_s)
        target = std::max(target, plan.grasp.held_width_m);
      const double speed = target > width_m ? in.gripper_open_speed_mps : in.gripper_close_speed_mps;
      const double step = speed * (time - previous_s);
      width_m = target > width_m ? std::min(target, width_m + step) : std::max(target, width_m - step);
      for (const int k : fingers) f.q(k) = std::max(0.0, 0.5 * (width_m - in.gripper_closed_gap_m));
    }
    previous_s = time;
    if (time < close_end_s) {
      f.X_WThrown = X_WStart;
    } else if (time < release_s) {
      f.X_WThrown = ComputeLinkPose(robot, f.q, held.link, X_WBase) * held.X_LF;
    } else {
      const double tau = std::min(time - release_s, flight_s);
      f.X_WThrown.linear() = RotationOf(t.w_release_W, tau) * t.X_WHeld_release.linear();
      // The simulator's discrete flight: the parabola with g·h/2 added to the release velocity.
      f.X_WThrown.translation() = t.X_WHeld_release.translation() +
                                  (t.v_release_W + 0.5 * h * in.scene.gravity_W) * tau +
                                  0.5 * in.scene.gravity_W * tau * tau;
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<Frame> RunFrames(const ReplayInput& in, double& release_s) {
  const RunRecording& rec = *in.recording;
  const ExecutionReport& r = *in.report;
  release_s = r.released ? r.release_time_s : in.plan.release_time_s;
  std::vector<Frame> frames;
  for (const std::size_t i : PickSteps(rec, in.frame_period_s, {release_s, in.plan.release_time_s})) {
    const RunStep& s = rec.steps[i];
    frames.push_back({s.t_s, s.q, s.thrown.X_WB, &s.contacts});
  }
  return frames;
}

std::string Mm(double m) { return std::isfinite(m) ? FixedText(m * 1000.0, 2) + " mm" : "none"; }

std::vector<std::pair<std::string, std::string>> Figures(const ReplayInput& in) {
  const TossPlan& p = in.plan;
  const ThrowPlan& t = p.throw_plan;
  const bool peg_game = in.scene.game == Game::kPegIntoRing;
  std::vector<std::pair<std::string, std::string>> f;
  f.push_back({"game", peg_game ? "peg into ring" : "ring over peg"});
  f.push_back({"strategy", std::string(ThrowStrategyName(t.strategy)) + ", " + GraspStyleName(t.grasp_style)});
  if (!in.report) {
    f.push_back({"shown", "the plan alone (not executed)"});
    f.push_back({"release", FixedText(p.release_time_s, 3) + " s, " + FixedText(t.v_release_W.norm(), 3) + " m/s"});
    f.push_back({"flight time", FixedText(t.flight_time_s, 3) + " s"});
    f.push_back({"planned landing error", Mm(p.predicted.landing_error_m)});
    f.push_back({"follow-through clearance", Mm(p.follow_through_clearance_m)});
    const ClearanceEvent& c = p.clearance.min;
    f.push_back({"least clearance", c.found() ? Mm(c.distance_m) + ", " + c.name_a + " to " + c.name_b + " at " +
                                                    FixedText(c.t_s, 3) + " s"
                                              : std::string("none checked")});
    return f;
  }
  const ExecutionReport& r = *in.report;
  f.push_back({"grasp", r.ideal_grasp ? "ideal (welded)" : "real (contact and friction)"});
  f.push_back({"release", (r.released ? FixedText(r.release_time_s, 3) + " s" : std::string("never")) + " (planned " +
                              FixedText(p.release_time_s, 3) + " s)"});
  f.push_back({"release speed", FixedText(r.release_state.v_WB.norm(), 3) + " m/s (planned " +
                                    FixedText(t.v_release_W.norm(), 3) + ")"});
  f.push_back({"landing error", Mm(r.landing_error_m) + " (planned " + Mm(p.predicted.landing_error_m) + ")"});
  f.push_back({peg_game ? "in the ring" : "over the peg", r.on_target() ? "yes" : "no"});
  f.push_back({"max slip in the grasp",
               Mm(r.max_slip_m) + ", " + FixedText(r.max_slip_rotation_rad * 180.0 / std::numbers::pi, 2) + " deg"});
  f.push_back(
      {"robot touched after release",
       r.robot_touched_after_release ? r.robot_touch_link + " at " + FixedText(r.robot_touch_time_s, 3) + " s" : "no"});
  const RobotContactSummary& rc = r.robot_contacts;
  f.push_back({"robot touched the scene", rc.scene_contact ? rc.first_scene_link + " on " + rc.first_scene_body +
                                                                 " at " + FixedText(rc.first_scene_time_s, 3) + " s"
                                                           : std::string("no")});
  f.push_back({"success", r.success() ? "yes" : "no"});
  const std::string miss = MissReason(p, r);
  f.push_back({"miss reason", miss.empty() ? "none" : miss});
  return f;
}

}  // namespace

ReplayPage BuildReplayPage(const ReplayInput& in) {
  if ((in.report == nullptr) != (in.recording == nullptr)) {
    throw InputError("the replay of an executed run needs both its report and its recording");
  }
  if (in.recording && in.recording->steps.empty()) throw InputError("the run's recording is empty");
  if (!(in.frame_period_s >= 0.001 && in.frame_period_s <= 0.1)) {
    throw InputError("the replay's frame period must be 0.001 .. 0.1 s, got " + ShortestText(in.frame_period_s));
  }
  if (in.three_js.find("THREE") == std::string::npos) throw InputError("the three.js text does not define THREE");
  if (in.q_start.size() != in.robot.num_positions()) throw InputError("q_start has the wrong size");
  ReplayPage page;
  double release_s = 0.0;
  const std::vector<Frame> frames = in.report ? RunFrames(in, release_s) : PlanFrames(in, release_s);
  page.frames = frames.size();
  page.duration_s = frames.back().t_s;
  page.release_time_s = release_s;
  const Eigen::Isometry3d& X_WBase = in.scene.robot.X_WBase;
  const TossPlan& plan = in.plan;
  const ThrowPlan& throw_plan = plan.throw_plan;

  std::string d = Cat({"{\"game\":", Str(GameName(in.scene.game)), ",\"thrown\":", Str(ThrownObjectName(in.scene.game)),
                       ",\"mode\":", Str(in.report ? "executed" : "plan"), ",\"title\":", Str(in.title)});
  d += ",\"figures\":[";
  const auto figures = Figures(in);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    d += Cat({i ? "," : "", "[", Str(figures[i].first), ",", Str(figures[i].second), "]"});
  }
  d += Cat({"],\"scene\":", SceneJson(in.scene)});
  d += Cat({",\"robot\":", RobotJson(in.robot, X_WBase, page.notes)});
  if (in.scene.ring.profile != RingProfile::kRound) {
    page.notes.push_back(std::string("the ring's ") + RingProfileName(in.scene.ring.profile) +
                         " profile is drawn as a round torus");
  }
  d += ",\"notes\":[";
  for (std::size_t i = 0; i < page.notes.size(); ++i) d += Cat({i ? "," : "", Str(page.notes[i])});
  d += "],\"timeline\":{\"segments\":[";
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const PlanSegment& s = plan.segments[i];
    d += Cat({i ? "," : "", "[", Str(PlanPhaseName(s.phase)), ",", Num(s.start_time_s, 6), ",", Num(s.end_time_s, 6), "]"});
  }
  d += Cat({"],\"planned_release\":", Num(plan.release_time_s, 6), ",\"release\":", Num(release_s, 6),
            ",\"end\":", Num(page.duration_s, 6), "}"});

  // Frames as flat arrays: times, q (n per frame), thrown pose (7 per frame), contacts.
  std::string t_json, q_json, pose_json, cs_json, cp_json, cf_json;
  std::size_t contact_count = 0, release_frame = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    if (std::abs(f.t_s - release_s) < std::abs(frames[release_frame].t_s - release_s)) release_frame = i;
    const char* sep = i ? "," : "";
    t_json += Cat({sep, Num(f.t_s, 6)});
    for (Eigen::Index k = 0; k < f.q.size(); ++k) q_json += Cat({i || k ? "," : "", Num(f.q(k))});
    pose_json += sep;
    AppendPose(pose_json, f.X_WThrown);
    cs_json += Cat({sep, std::to_string(contact_count)});
    if (f.contacts) {
      for (const RecordedContact& c : *f.contacts) {
        const char* csep = contact_count ? "," : "";
        // 1 mm and 1 mN: the markers' own size (contacts are most of the page's data).
        cp_json += Cat({csep, Num(c.p_W.x(), 3), ",", Num(c.p_W.y(), 3), ",", Num(c.p_W.z(), 3)});
        const Eigen::Vector3d F = c.force_W();
        cf_json += Cat({csep, Num(F.x(), 3), ",", Num(F.y(), 3), ",", Num(F.z(), 3)});
        ++contact_count;
      }
    }
  }
  cs_json += Cat({",", std::to_string(contact_count)});
  d += Cat({",\"frames\":{\"count\":", std::to_string(frames.size()), ",\"nq\":",
            std::to_string(in.robot.num_positions()), ",\"t\":[", t_json, "],\"q\":[", q_json, "],\"pose\":[",
            pose_json, "],\"contacts\":{\"start\":[", cs_json, "],\"p\":[", cp_json, "],\"f\":[", cf_json, "]}}"});

  // The planned discrete flight, and the simulated one.
  const double h = plan.simulation.time_step_s;
  std::string planned;
  const double flight_s = std::max(0.0, throw_plan.flight_time_s) * 1.15;
  for (double tau = 0.0;; tau += in.frame_period_s) {
    const double tt = std::min(tau, flight_s);
    const Eigen::Vector3d p = throw_plan.X_WHeld_release.translation() +
                              (throw_plan.v_release_W + 0.5 * h * in.scene.gravity_W) * tt +
                              0.5 * in.scene.gravity_W * tt * tt;
    planned += Cat({planned.empty() ? "" : ",", Num(p.x()), ",", Num(p.y()), ",", Num(p.z())});
    if (tt >= flight_s) break;
  }
  std::string simulated;
  if (in.report) {
    double next_s = -std::numeric_limits<double>::infinity();
    const auto& flight = in.report->flight;
    for (std::size_t i = 0; i < flight.size(); ++i) {
      if (flight[i].t_s < next_s && i + 1 != flight.size()) continue;
      next_s = flight[i].t_s + in.frame_period_s;
      const Eigen::Vector3d p = flight[i].state.X_WB.translation();
      simulated += Cat({simulated.empty() ? "" : ",", Num(p.x()), ",", Num(p.y()), ",", Num(p.z())});
    }
  }
  d += Cat({",\"lines\":{\"planned\":[", planned, "],\"simulated\":[", simulated, "]}"});

  // What the test checks the page against: C++'s own numbers at the release frame.
  const Frame& rf = frames[release_frame];
  const int hand = plan.grasp.hand_link;
  d += Cat({",\"check\":{\"release_frame\":", std::to_string(release_frame), ",\"t\":", Num(rf.t_s, 6),
            ",\"thrown\":", Vec(rf.X_WThrown.translation()), ",\"hand_link\":", Str(in.robot.links()[hand].name),
            ",\"hand\":", Vec(ComputeLinkPose(in.robot, rf.q, hand, X_WBase).translation()), "}"});

  // The default view: across the throw from the side away from the robot, so that the arm does
  // not hide the flight.
  const Eigen::Vector3d p_release = throw_plan.X_WHeld_release.translation();
  const Eigen::Vector3d p_goal = plan.p_goal_W;
  Eigen::Vector3d along = p_goal - p_release;
  along.z() = 0.0;
  if (along.norm() < 1e-6) along = Eigen::Vector3d::UnitX();
  along.normalize();
  Eigen::Vector3d side(-along.y(), along.x(), 0.0);
  const Eigen::Vector3d middle = 0.5 * (p_release + p_goal);
  if ((middle - X_WBase.translation()).dot(side) < 0.0) side = -side;
  // A quarter of the way to the robot, so that the figures' corner does not hide the arm.
  const Eigen::Vector3d towards_base = 0.25 * (X_WBase.translation() - middle);
  const Eigen::Vector3d target(middle.x() + towards_base.x(), middle.y() + towards_base.y(),
                               0.5 * (p_release.z() + p_goal.z()) + 0.1);
  const Eigen::Vector3d eye = target + 1.6 * side - 0.45 * along + Eigen::Vector3d(0.0, 0.0, 0.7);
  d += Cat({",\"camera\":{\"target\":", Vec(target), ",\"position\":", Vec(eye), "}"});
  d += "}";

  page.html = ReplayPageHtml(in.title, in.three_js, d);
  return page;
}

void WriteReplayPage(const std::filesystem::path& path, const ReplayPage& page) {
  WriteFileAtomically(path, page.html, "the replay page");
}

}  // namespace ringtoss::plot
