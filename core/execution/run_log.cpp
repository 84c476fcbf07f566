#include "core/execution/run_log.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/math/pose.h"
#include "core/text/file_write.h"
#include "core/text/json_write.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

constexpr int kDecimals = 9;

std::string Num(double v) { return FixedText(v, kDecimals); }

// What a contact pair is, from the thrown object's point of view.
enum class Pair { kRobotScene, kRobotThrown, kThrownScene, kOther };

Pair Classify(const RecordedContact& c, const SceneBody& thrown) {
  const bool robot = c.body_a == SceneBody::kRobot || c.body_b == SceneBody::kRobot;
  const bool touches_thrown = c.body_a == thrown || c.body_b == thrown;
  if (robot && touches_thrown) return Pair::kRobotThrown;
  if (robot) return c.body_a == SceneBody::kRobot && c.body_b == SceneBody::kRobot ? Pair::kOther : Pair::kRobotScene;
  if (touches_thrown) return Pair::kThrownScene;
  return Pair::kOther;
}

struct ContactSummary {
  int count = 0;
  double force_N = 0.0;            // sum of the normal forces
  std::vector<std::string> links;  // robot links touching, in first-touch order
};

ContactSummary Summarize(const RunStep& step, const RobotModel& robot, const SceneBody& thrown, Pair pair) {
  ContactSummary s;
  for (const RecordedContact& c : step.contacts) {
    if (Classify(c, thrown) != pair) continue;
    ++s.count;
    s.force_N += c.normal_force_N;
    for (const int link : {c.link_a, c.link_b}) {
      if (link < 0) continue;
      const std::string& name = robot.links()[link].name;
      if (std::find(s.links.begin(), s.links.end(), name) == s.links.end()) s.links.push_back(name);
    }
  }
  return s;
}

std::string JoinLinks(const std::vector<std::string>& links) {
  std::string text;
  for (const auto& l : links) text += (text.empty() ? "" : "|") + l;
  return text;
}

std::string JsonNumbers(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Num(v(i));
  return out + "]";
}

void CheckSceneName(const std::string& name) {
  if (name.find_first_of("\r\n") != std::string::npos) throw InputError("the scene name in a run log must be one line");
}

std::string SummaryLine(const RunLogInput& in) {
  const ExecutionReport& r = in.report;
  return std::string(r.ideal_grasp ? "ideal grasp" : "real grasp") + ", time step " +
         ShortestText(in.recording.time_step_s) + " s, planned release " + Num(in.plan.release_time_s) +
         " s, measured release " + Num(r.release_time_s) + " s";
}

}  // namespace

std::vector<std::size_t> SelectRunSteps(const RunRecording& recording, const TossPlan& plan,
                                        const ExecutionReport& report, double every_s) {
  if (!std::isfinite(every_s) || !(every_s > 0.0)) {
    throw InputError("--every must be a time > 0 s, got " + ShortestText(every_s));
  }
  std::vector<std::size_t> picked;
  const auto& steps = recording.steps;
  if (steps.empty()) return picked;
  const double h = recording.time_step_s;
  long long last_bin = -1;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    // Bins on the plan's clock; a tenth of a step absorbs roundoff in the step times.
    const long long bin = static_cast<long long>(std::floor((steps[i].t_s + 0.1 * h) / every_s));
    if (i == 0 || i + 1 == steps.size() || bin != last_bin) picked.push_back(i);
    last_bin = bin;
  }
  picked.push_back(NearestStep(recording, plan.release_time_s));
  if (report.released) picked.push_back(NearestStep(recording, report.release_time_s));
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  return picked;
}

std::string FormatRunLogCsv(const RunLogInput& in, double every_s) {
  CheckSceneName(in.scene_name);
  const std::vector<std::size_t> picked = SelectRunSteps(in.recording, in.plan, in.report, every_s);
  const SceneBody thrown = in.recording.thrown_body;
  const std::string T = thrown.name();
  std::string out = "# ringtoss executed run (format: docs/run-log.md)\n";
  if (!in.scene_name.empty()) out += "# scene: " + in.scene_name + "\n";
  out += "# " + SummaryLine(in) + "\n";
  out += "# rows: " + std::to_string(picked.size()) + " of " + std::to_string(in.recording.steps.size()) +
         " steps (every " + ShortestText(every_s) + " s, and both release instants)\n";
  out += "# units: s; *_pos rad or m, *_vel rad/s or m/s, *_effort N*m or N; m; N; " + T +
         " pose m and rad (roll pitch yaw about fixed x y z), m/s, rad/s; contact forces N (sum of normal forces)\n";
  out += "time_s,phase";
  for (const std::string& name : in.robot.position_names())
    out += "," + name + "_pos," + name + "_vel," + name + "_effort";
  out += ",gripper_width_m,gripper_force_N";
  for (const char* c : {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad", "vx_mps", "vy_mps", "vz_mps",
                        "wx_radps", "wy_radps", "wz_radps"}) {
    out += "," + T + "_" + c;
  }
  const std::string groups[] = {"robot_scene", "robot_" + T, T + "_scene"};
  for (const std::string& g : groups) out += "," + g + "_contacts," + g + "_force_N";
  out += ",robot_scene_links,robot_" + T + "_links\n";
  // Appends ",cell" (a helper: GCC 12 warns falsely on "," + std::string).
  auto cell = [&out](const std::string& text) {
    out += ',';
    out += text;
  };
  for (const std::size_t i : picked) {
    const RunStep& s = in.recording.steps[i];
    out += Num(s.t_s);
    cell(PlanPhaseAt(in.plan, s.t_s));
    for (Eigen::Index k = 0; k < s.q.size(); ++k) {
      cell(Num(s.q(k)));
      cell(Num(s.qd(k)));
      cell(Num(s.effort(k)));
    }
    cell(Num(s.gripper_width_m));
    cell(Num(s.gripper_force_N));
    const Eigen::Vector3d p = s.thrown.X_WB.translation();
    const Eigen::Vector3d rpy = RpyFromRotation(s.thrown.X_WB.linear());
    for (const Eigen::Vector3d& v : {p, rpy, s.thrown.v_WB, s.thrown.w_WB}) {
      for (int k = 0; k < 3; ++k) cell(Num(v(k)));
    }
    const ContactSummary robot_scene = Summarize(s, in.robot, thrown, Pair::kRobotScene);
    const ContactSummary robot_thrown = Summarize(s, in.robot, thrown, Pair::kRobotThrown);
    const ContactSummary thrown_scene = Summarize(s, in.robot, thrown, Pair::kThrownScene);
    for (const ContactSummary* c : {&robot_scene, &robot_thrown, &thrown_scene}) {
      cell(std::to_string(c->count));
      cell(Num(c->force_N));
    }
    cell(JoinLinks(robot_scene.links));
    cell(JoinLinks(robot_thrown.links));
    out += '\n';
  }
  return out;
}

std::string FormatRunLogJson(const RunLogInput& in, double every_s) {
  CheckSceneName(in.scene_name);
  const std::vector<std::size_t> picked = SelectRunSteps(in.recording, in.plan, in.report, every_s);
  const SceneBody thrown = in.recording.thrown_body;
  const std::string T = thrown.name();
  const ExecutionReport& r = in.report;
  std::string out = "{\n  \"format\": \"ringtoss run log (docs/run-log.md)\",\n";
  out += "  \"scene\": " + JsonQuote(in.scene_name) + ",\n";
  out += "  \"thrown\": " + JsonQuote(T) + ",\n";
  out += std::string("  \"ideal_grasp\": ") + (r.ideal_grasp ? "true" : "false") + ",\n";
  out += "  \"time_step_s\": " + ShortestText(in.recording.time_step_s) + ",\n";
  out += "  \"planned_release_time_s\": " + Num(in.plan.release_time_s) + ",\n";
  out += "  \"release_time_s\": " + (r.released ? Num(r.release_time_s) : std::string("null")) + ",\n";
  out += "  \"joint_names\": [";
  const auto names = in.robot.position_names();
  for (std::size_t j = 0; j < names.size(); ++j) out += (j ? ", " : "") + JsonQuote(names[j]);
  out += "],\n  \"steps\": [\n";
  for (std::size_t n = 0; n < picked.size(); ++n) {
    const RunStep& s = in.recording.steps[picked[n]];
    const Eigen::Vector3d p = s.thrown.X_WB.translation();
    const Eigen::Vector3d rpy = RpyFromRotation(s.thrown.X_WB.linear());
    out += "    {\"t_s\": " + Num(s.t_s) + ", \"phase\": " + JsonQuote(PlanPhaseAt(in.plan, s.t_s)) +
           ", \"q\": " + JsonNumbers(s.q) + ", \"qd\": " + JsonNumbers(s.qd) +
           ", \"effort\": " + JsonNumbers(s.effort) + ", \"gripper_width_m\": " + Num(s.gripper_width_m) +
           ", \"gripper_force_N\": " + Num(s.gripper_force_N) + ", " + JsonQuote(T) +
           ": {\"xyz_m\": " + JsonNumbers(p) + ", \"rpy_rad\": " + JsonNumbers(rpy) +
           ", \"v_mps\": " + JsonNumbers(s.thrown.v_WB) + ", \"w_radps\": " + JsonNumbers(s.thrown.w_WB) +
           "}, \"contacts\": {";
    const std::pair<std::string, Pair> groups[] = {
        {"robot_scene", Pair::kRobotScene}, {"robot_" + T, Pair::kRobotThrown}, {T + "_scene", Pair::kThrownScene}};
    for (std::size_t g = 0; g < 3; ++g) {
      const ContactSummary c = Summarize(s, in.robot, thrown, groups[g].second);
      out += (g ? ", " : "") + JsonQuote(groups[g].first) + ": {\"count\": " + std::to_string(c.count) +
             ", \"force_N\": " + Num(c.force_N) + ", \"links\": [";
      for (std::size_t k = 0; k < c.links.size(); ++k) out += (k ? ", " : "") + JsonQuote(c.links[k]);
      out += "]}";
    }
    out += "}}" + std::string(n + 1 < picked.size() ? ",\n" : "\n");
  }
  out += "  ]\n}\n";
  return out;
}

void WriteRunLog(const std::filesystem::path& path, const RunLogInput& input, double every_s) {
  const std::string ext = path.extension().string();
  std::string text;
  if (ext == ".csv") {
    text = FormatRunLogCsv(input, every_s);
  } else if (ext == ".json") {
    text = FormatRunLogJson(input, every_s);
  } else {
    throw InputError("FILE must end in .csv or .json, got '" + path.filename().string() + "'");
  }
  WriteFileAtomically(path, text, "run log");
}

std::size_t RunLogTable::Column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw InputError("the run log has no column " + std::string(name));
}

double RunLogTable::Number(std::size_t row, std::string_view column) const {
  const std::string& cell = rows.at(row).at(Column(column));
  double value = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(value)) {
    throw InputError("run log row " + std::to_string(row + 1) + ", column " + std::string(column) +
                     ": expected a number, got \"" + cell + "\"");
  }
  return value;
}

RunLogTable ParseRunLogCsv(std::string_view text, const std::string& source_name) {
  RunLogTable table;
  int line_number = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    std::vector<std::string> cells;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      cells.emplace_back(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    if (table.columns.empty()) {
      table.columns = std::move(cells);
    } else if (cells.size() != table.columns.size()) {
      throw InputError(source_name + ":" + std::to_string(line_number),
                       "expected " + std::to_string(table.columns.size()) + " cells as in the header, got " +
                           std::to_string(cells.size()));
    } else {
      table.rows.push_back(std::move(cells));
    }
  }
  if (table.columns.empty()) throw InputError(source_name, "the run log has no header line");
  return table;
}

RunLogTable ReadRunLogCsv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::string("cannot open run log: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return ParseRunLogCsv(text.str(), path.string());
}

}  // namespace ringtoss
