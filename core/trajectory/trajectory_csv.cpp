// Trajectory CSV (docs/trajectory-csv.md) and ROS-shaped JSON. The reader checks the header
// against the robot before any row, then every cell, so each error names its line and column.
// Numbers are parsed by std::from_chars after a strict grammar check and written by std::to_chars:
// both locale-independent.

#include "core/trajectory/trajectory_csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "core/errors.h"
#include "core/text/file_read.h"
#include "core/text/file_write.h"
#include "core/text/number_text.h"
#include "core/text/quote_text.h"

namespace ringtoss {

namespace {

namespace fs = std::filesystem;

// Positions this far outside a limit are accepted: 9 written decimals round by up to 5e-10.
constexpr double kLimitTolerance = 1e-9;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr int kDecimals = 9;
// Grid sample times this close to a knot give way to the knot (and bound the period from below).
constexpr double kMinSpacing_s = 1e-6;



std::string Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> SplitCells(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    cells.push_back(Trim(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin)));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return cells;
}

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Plain decimals only: [+-] digits [. digits] [e [+-] digits], or starting with ".digit".
bool IsDecimal(const std::string& text) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == text.size();
}

std::string MovableJointList(const RobotModel& robot) {
  std::string out;
  for (const std::string& name : robot.position_names()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

enum class ColumnKind { kTime, kPhase, kPosition, kVelocity, kAcceleration, kGripper };

struct Column {
  ColumnKind kind = ColumnKind::kTime;
  std::string name;
  int joint = -1;  // index into the trajectory's joints, for position/velocity/acceleration columns
};

struct JointColumns {
  std::string name;
  int joint_index = -1;  // into robot.joints()
  std::optional<int> pos, vel, acc;  // 0-based column indices
};

class CsvParser {
 public:
  CsvParser(std::string source, const RobotModel& robot) : source_(std::move(source)), robot_(robot) {}

  JointTrajectory Parse(std::string_view text) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark
    std::vector<TrajectoryKnot> knots;
    std::optional<int> header_line;
    int previous_line = 0;
    int line_number = 0;
    std::size_t begin = 0;
    while (begin < text.size()) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(begin, end - begin);
      begin = end + 1;
      ++line_number;
      if (line.ends_with('\r')) line.remove_suffix(1);
      const std::string trimmed = Trim(line);
      if (trimmed.empty() || trimmed.starts_with('#')) continue;
      line_ = line_number;
      if (!header_line) {
        ParseHeader(line);
        header_line = line_number;
        continue;
      }
      knots.push_back(ParseRow(line, *header_line, knots.empty() ? nullptr : &knots.back(), previous_line));
      previous_line = line_number;
    }
    if (!header_line) {
      throw InputError(source_, "the trajectory file is empty (no header line; only comments or blank lines)");
    }
    if (knots.empty()) {
      line_ = *header_line;
      Fail("the trajectory has a header but no data rows");
    }
    std::vector<std::string> names;
    for (const JointColumns& joint : joints_) names.push_back(joint.name);
    try {
      return JointTrajectory(robot_, std::move(names), std::move(knots));
    } catch (const InputError& e) {
      throw InputError(source_, e.message());  // every check above should have caught it first
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line_), WithoutControlBytes(message));
  }
  [[noreturn]] void FailAt(std::size_t column, const std::string& name, const std::string& message) const {
    Fail("column " + std::to_string(column + 1) + " (" + ShortWord(name) + "): " + message);
  }

  void ParseHeader(std::string_view line) {
    const std::vector<std::string> cells = SplitCells(line);
    if (cells[0].empty()) Fail("column 1 of the header is empty");
    if (cells[0] != "time_s") {
      const auto time = std::find(cells.begin(), cells.end(), "time_s");
      const std::string where = time == cells.end()
                                    ? std::string("the header has no time_s column")
                                    : "time_s is column " + std::to_string(time - cells.begin() + 1);
      FailAt(0, cells[0], "the first column must be time_s (" + where + ")");
    }
    // One pass in column order, so the first bad column fails at once (a header of 100k unknown
    // columns used to take 42 s in a quadratic duplicate check before the first was named).
    std::unordered_map<std::string_view, std::size_t> seen;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      if (cell.empty()) Fail("column " + std::to_string(c + 1) + " of the header is empty");
      if (const auto [at, fresh] = seen.emplace(cell, c); !fresh) {
        FailAt(c, cell, "duplicate column (also column " + std::to_string(at->second + 1) + ")");
      }
      Column column;
      column.name = cell;
      if (cell == "time_s") {
        column.kind = ColumnKind::kTime;
      } else if (cell == "phase") {
        column.kind = ColumnKind::kPhase;
      } else if (cell == "gripper_width_m") {
        column.kind = ColumnKind::kGripper;
      } else if (cell.size() > 4 && (cell.ends_with("_pos") || cell.ends_with("_vel") || cell.ends_with("_acc"))) {
        const std::string suffix = cell.substr(cell.size() - 4);
        const std::string joint_name = cell.substr(0, cell.size() - 4);
        const std::optional<int> index = robot_.FindJoint(joint_name);
        if (!index) {
          FailAt(c, cell, ShortWord(joint_name) + " is not a joint of " + robot_.name() + " (movable joints: " +
                              MovableJointList(robot_) + ")");
        }
        if (robot_.joints()[*index].q_index < 0) {
          FailAt(c, cell, ShortWord(joint_name) + " is a fixed joint (movable joints of " + robot_.name() + ": " +
                              MovableJointList(robot_) + ")");
        }
        auto joint = std::find_if(joints_.begin(), joints_.end(),
                                  [&](const JointColumns& j) { return j.name == joint_name; });
        if (joint == joints_.end()) {
          joints_.push_back(JointColumns{joint_name, *index, {}, {}, {}});
          joint = joints_.end() - 1;
        }
        column.joint = static_cast<int>(joint - joints_.begin());
        const int at = static_cast<int>(c);
        if (suffix == "_pos") {
          column.kind = ColumnKind::kPosition;
          joint->pos = at;
        } else if (suffix == "_vel") {
          column.kind = ColumnKind::kVelocity;
          joint->vel = at;
        } else {
          column.kind = ColumnKind::kAcceleration;
          joint->acc = at;
        }
      } else {
        FailAt(c, cell, "unknown column; expected time_s, phase, gripper_width_m or JOINT_pos, JOINT_vel, JOINT_acc "
                        "for a movable joint of " + robot_.name());
      }
      columns_.push_back(column);
    }
    if (joints_.empty()) Fail("the header names no joint (expected JOINT_pos columns after time_s)");
    auto describe = [](const JointColumns& j) {
      std::string text = j.pos ? "_pos" : "";
      if (j.vel) text += std::string(text.empty() ? "" : ", ") + "_vel";
      if (j.acc) text += std::string(text.empty() ? "" : ", ") + "_acc";
      return text;
    };
    for (const JointColumns& joint : joints_) {
      if (!joint.pos) {
        const std::size_t c = static_cast<std::size_t>(joint.vel ? *joint.vel : *joint.acc);
        FailAt(c, cells[c], "there is no " + joint.name + "_pos column (every joint needs a position)");
      }
      if (joint.acc && !joint.vel) {
        FailAt(static_cast<std::size_t>(*joint.acc), cells[*joint.acc],
               "there is no " + joint.name + "_vel column (accelerations are used only together with velocities)");
      }
      const JointColumns& first = joints_.front();
      if (joint.vel.has_value() != first.vel.has_value() || joint.acc.has_value() != first.acc.has_value()) {
        Fail("every joint must have the same columns: " + first.name + " has " + describe(first) + " but " +
             joint.name + " has " + describe(joint));
      }
    }
  }

  double Number(std::size_t c, const std::string& cell) const {
    const std::string& name = columns_[c].name;
    if (cell.empty()) FailAt(c, name, "expected a number, got an empty cell");
    std::string unsigned_text = Lower(cell);
    if (unsigned_text[0] == '+' || unsigned_text[0] == '-') unsigned_text.erase(0, 1);
    if (unsigned_text == "nan" || unsigned_text == "inf" || unsigned_text == "infinity" ||
        unsigned_text.starts_with("nan(")) {
      FailAt(c, name, "must be a finite number, got " + ShortWord(cell));
    }
    if (!IsDecimal(cell)) FailAt(c, name, "expected a number, got \"" + ShortWord(cell) + "\"");
    const char* begin = cell.data() + (cell[0] == '+' ? 1 : 0);
    double value = 0.0;
    const auto result = std::from_chars(begin, cell.data() + cell.size(), value);
    if (result.ec == std::errc::result_out_of_range) {
      FailAt(c, name, "must be a finite number within the range of a double, got " + ShortWord(cell));
    }
    if (result.ec != std::errc() || result.ptr != cell.data() + cell.size() || !std::isfinite(value)) {
      FailAt(c, name, "must be a finite number, got " + ShortWord(cell));
    }
    return value;
  }

  void CheckPosition(std::size_t c, const std::string& cell, double q, const JointColumns& joint) const {
    const Joint& model_joint = robot_.joints()[joint.joint_index];
    const JointLimits& limits = model_joint.limits;
    if (q >= limits.lower - kLimitTolerance && q <= limits.upper + kLimitTolerance) return;
    const auto fixed6 = [](double v) { return FixedText(v, 6); };
    if (model_joint.type == JointType::kPrismatic) {
      FailAt(c, columns_[c].name, ShortWord(cell) + " m is outside " + joint.name + "'s limits [" + fixed6(limits.lower) + ", " +
                                      fixed6(limits.upper) + "] m");
    }
    // Degrees beside radians: users often think in degrees.
    FailAt(c, columns_[c].name,
           ShortWord(cell) + " rad (" + FixedText(q * kDegPerRad, 2) + " deg) is outside " + joint.name + "'s limits [" +
               fixed6(limits.lower) + ", " + fixed6(limits.upper) + "] rad (" + FixedText(limits.lower * kDegPerRad, 2) +
               " to " + FixedText(limits.upper * kDegPerRad, 2) + " deg)");
  }

  TrajectoryKnot ParseRow(std::string_view line, int header_line, const TrajectoryKnot* previous,
                          int previous_line) const {
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != columns_.size()) {
      Fail("expected " + std::to_string(columns_.size()) + " columns as in the header (line " +
           std::to_string(header_line) + "), got " + std::to_string(cells.size()));
    }
    const int n = static_cast<int>(joints_.size());
    TrajectoryKnot knot;
    knot.q.resize(n);
    if (joints_.front().vel) knot.qd.resize(n);
    if (joints_.front().acc) knot.qdd.resize(n);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const Column& column = columns_[c];
      const std::string& cell = cells[c];
      switch (column.kind) {
        case ColumnKind::kTime:
          knot.t_s = Number(c, cell);
          if (previous && !(knot.t_s > previous->t_s)) {
            FailAt(c, column.name, ShortWord(cell) + " is not after the previous row's " + ShortestText(previous->t_s) + " (line " +
                                       std::to_string(previous_line) + "); times must strictly increase");
          }
          break;
        case ColumnKind::kPhase:
          if (!IsValidPhaseLabel(cell)) {
            FailAt(c, column.name, "\"" + ShortWord(cell) + "\" may hold only letters, digits, '_', '-' and '.'");
          }
          knot.phase = cell;
          break;
        case ColumnKind::kPosition:
          knot.q(column.joint) = Number(c, cell);
          CheckPosition(c, cell, knot.q(column.joint), joints_[column.joint]);
          break;
        case ColumnKind::kVelocity: knot.qd(column.joint) = Number(c, cell); break;
        case ColumnKind::kAcceleration: knot.qdd(column.joint) = Number(c, cell); break;
        case ColumnKind::kGripper:
          if (!cell.empty()) {
            knot.gripper_width_m = Number(c, cell);
            if (knot.gripper_width_m < 0.0) {
              FailAt(c, column.name, "must be >= 0 m (or empty: no command), got " + ShortWord(cell));
            }
          }
          break;
      }
    }
    return knot;
  }

  std::string source_;
  const RobotModel& robot_;
  int line_ = 0;
  std::vector<Column> columns_;
  std::vector<JointColumns> joints_;
};

// A sample time and, when it is one, the knot there.
struct SampleTime {
  double t_s = 0.0;
  const TrajectoryKnot* knot = nullptr;
};

std::vector<SampleTime> SampleTimes(const JointTrajectory& trajectory, double sample_period_s) {
  if (!std::isfinite(sample_period_s) || !(sample_period_s >= kMinSpacing_s)) {
    throw InputError("the sample period must be >= 1e-06 s, got " + ShortestText(sample_period_s));
  }
  const std::vector<TrajectoryKnot>& knots = trajectory.knots();
  const double t0 = trajectory.start_time_s();
  std::vector<SampleTime> times;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    times.push_back({knots[i].t_s, &knots[i]});
    if (i + 1 == knots.size()) break;
    // Grid times t0 + k·period strictly inside (t_i, t_i+1), each computed from k (no drift).
    long long k = static_cast<long long>(std::floor((knots[i].t_s - t0) / sample_period_s));
    for (;; ++k) {
      const double t = t0 + static_cast<double>(k) * sample_period_s;
      if (t >= knots[i + 1].t_s - kMinSpacing_s) break;
      if (t > knots[i].t_s + kMinSpacing_s) times.push_back({t, nullptr});
    }
  }
  // Knots closer than the written precision would read back as non-increasing times.
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (FixedText(times[i].t_s, kDecimals) == FixedText(times[i - 1].t_s, kDecimals)) {
      throw InputError("knots at t_s " + ShortestText(times[i - 1].t_s) + " and " + ShortestText(times[i].t_s) +
                       " are closer than the written precision (1e-9 s)");
    }
  }
  return times;
}

void WriteFile(const fs::path& path, const std::string& text, const char* what) {
  WriteFileAtomically(path, text, what);
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          static const char kHex[] = "0123456789abcdef";
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 0xF];
        } else {
          out += ch;  // UTF-8 bytes pass through
        }
    }
  }
  return out + "\"";
}

std::string JsonArray(const Eigen::VectorXd& values) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += FixedText(values(i), kDecimals);
  }
  return out + "]";
}

}  // namespace

JointTrajectory ParseTrajectoryCsv(std::string_view csv_text, const std::string& source_name,
                                   const RobotModel& robot) {
  return CsvParser(source_name, robot).Parse(csv_text);
}

JointTrajectory ReadTrajectoryCsv(const fs::path& csv_path, const RobotModel& robot) {
  const std::string text = ReadFileText(csv_path, kMaxTrajectoryFileBytes, "trajectory file");
  return ParseTrajectoryCsv(text, csv_path.string(), robot);
}

std::string FormatTrajectoryCsv(const JointTrajectory& trajectory, const std::string& scene_name,
                                double sample_period_s) {
  if (scene_name.find_first_of("\r\n") != std::string::npos) {
    throw InputError("the scene name written into a trajectory file must be one line");
  }
  const std::vector<SampleTime> times = SampleTimes(trajectory, sample_period_s);
  const bool with_phase = trajectory.has_phases();
  const bool with_gripper = trajectory.has_gripper_commands();

  std::string out;
  out += "# ringtoss joint trajectory (format: docs/trajectory-csv.md)\n";
  if (!scene_name.empty()) out += "# scene: " + scene_name + "\n";
  out += "# knots: " + std::to_string(trajectory.knots().size()) + ", " +
         TrajectoryInterpolationName(trajectory.interpolation()) + "; sampled every " + ShortestText(sample_period_s) +
         " s and at every knot\n";
  out += "# units: time_s s, *_pos rad or m, *_vel rad/s or m/s, *_acc rad/s^2 or m/s^2, gripper_width_m m\n";
  out += "time_s";
  if (with_phase) out += ",phase";
  for (const std::string& name : trajectory.joint_names()) out += "," + name + "_pos," + name + "_vel," + name + "_acc";
  if (with_gripper) out += ",gripper_width_m";
  out += "\n";

  for (const SampleTime& time : times) {
    const JointSample s = trajectory.Sample(time.t_s);
    out += FixedText(time.t_s, kDecimals);
    if (with_phase) {
      out += ',';
      if (time.knot) out += time.knot->phase;
    }
    for (int j = 0; j < trajectory.num_joints(); ++j) {
      for (const double value : {s.q(j), s.qd(j), s.qdd(j)}) {
        out += ',';
        out += FixedText(value, kDecimals);
      }
    }
    if (with_gripper) {
      out += ",";
      if (time.knot && !std::isnan(time.knot->gripper_width_m)) out += FixedText(time.knot->gripper_width_m, kDecimals);
    }
    out += "\n";
  }
  return out;
}

void WriteTrajectoryCsv(const fs::path& csv_path, const JointTrajectory& trajectory, const std::string& scene_name,
                        double sample_period_s) {
  WriteFile(csv_path, FormatTrajectoryCsv(trajectory, scene_name, sample_period_s), "trajectory file");
}

std::string FormatTrajectoryJson(const JointTrajectory& trajectory, double sample_period_s,
                                 std::optional<double> release_time_s) {
  const std::vector<SampleTime> times = SampleTimes(trajectory, sample_period_s);
  if (release_time_s && !std::isfinite(*release_time_s)) throw InputError("the release time must be finite");
  // builtin_interfaces/Duration from the first knot (never negative): sec, nanosec in [0, 1e9).
  auto duration = [&](double t_s) {
    const long long total_ns = std::llround(std::max(0.0, t_s - trajectory.start_time_s()) * 1e9);
    return "{\"sec\": " + std::to_string(total_ns / 1000000000LL) + ", \"nanosec\": " +
           std::to_string(total_ns % 1000000000LL) + "}";
  };
  std::string out = "{\n  \"joint_names\": [";
  for (std::size_t j = 0; j < trajectory.joint_names().size(); ++j) {
    if (j > 0) out += ", ";
    out += JsonString(trajectory.joint_names()[j]);
  }
  out += "],\n  \"points\": [\n";
  for (std::size_t i = 0; i < times.size(); ++i) {
    const JointSample s = trajectory.Sample(times[i].t_s);
    out += "    {\"positions\": " + JsonArray(s.q) + ", \"velocities\": " + JsonArray(s.qd) +
           ", \"accelerations\": " + JsonArray(s.qdd) + ", \"time_from_start\": " + duration(times[i].t_s) + "}" +
           (i + 1 < times.size() ? ",\n" : "\n");
  }
  out += "  ]";
  // Beside the JointTrajectory: the gripper commands and phase labels at their knots' times.
  std::vector<std::string> gripper, phases;
  for (const TrajectoryKnot& knot : trajectory.knots()) {
    if (!std::isnan(knot.gripper_width_m)) {
      gripper.push_back("{\"width_m\": " + FixedText(knot.gripper_width_m, kDecimals) +
                        ", \"time_from_start\": " + duration(knot.t_s) + "}");
    }
    if (!knot.phase.empty()) {
      phases.push_back("{\"phase\": " + JsonString(knot.phase) + ", \"time_from_start\": " + duration(knot.t_s) + "}");
    }
  }
  for (const auto& [key, items] : {std::pair{"gripper", &gripper}, std::pair{"phases", &phases}}) {
    if (items->empty()) continue;
    out += ",\n  \"" + std::string(key) + "\": [\n";
    for (std::size_t i = 0; i < items->size(); ++i) out += "    " + (*items)[i] + (i + 1 < items->size() ? ",\n" : "\n");
    out += "  ]";
  }
  if (release_time_s) out += ",\n  \"release_time\": " + duration(*release_time_s);
  out += "\n}\n";
  return out;
}

void WriteTrajectoryJson(const fs::path& json_path, const JointTrajectory& trajectory, double sample_period_s,
                         std::optional<double> release_time_s) {
  WriteFile(json_path, FormatTrajectoryJson(trajectory, sample_period_s, release_time_s), "trajectory JSON file");
}

}  // namespace ringtoss
