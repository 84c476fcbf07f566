#include "core/trajectory/trajectory_json.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/text/json.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// Positions this far outside a limit are accepted: 9 written decimals round by up to 5e-10.
constexpr double kLimitTolerance = 1e-9;

class JsonTrajectoryReader {
 public:
  JsonTrajectoryReader(const std::string& source, const RobotModel& robot) : source_(source), robot_(robot) {}

  TrajectoryJson Read(const JsonValue& root) {
    try {
      return ReadRoot(root);
    } catch (const InputError& e) {
      if (!e.where().empty()) throw;
      // JsonValue's type errors say "line N: ..."; name the file.
      throw InputError(source_, e.message());
    }
  }

 private:
  [[noreturn]] void Fail(const JsonValue& at, const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(at.line()), message);
  }

  // A builtin_interfaces/Duration as nanoseconds.
  long long Nanoseconds(const JsonValue& d, const std::string& what) const {
    const double sec = d.At("sec").AsNumber();
    const double nanosec = d.At("nanosec").AsNumber();
    if (sec != std::floor(sec) || nanosec != std::floor(nanosec) || sec < 0 || nanosec < 0 || nanosec >= 1e9 ||
        sec > 1e9) {
      Fail(d, what + ": sec must be a whole number >= 0 and nanosec a whole number in [0, 1e9)");
    }
    return static_cast<long long>(sec) * 1000000000LL + static_cast<long long>(nanosec);
  }

  Eigen::VectorXd Numbers(const JsonValue& array, std::size_t expected, const std::string& what) const {
    const auto& items = array.AsArray();
    if (items.size() != expected) {
      Fail(array, what + " has " + std::to_string(items.size()) + " entries, expected " + std::to_string(expected) +
                      " (one per joint name)");
    }
    Eigen::VectorXd v(static_cast<Eigen::Index>(expected));
    for (std::size_t i = 0; i < expected; ++i) v(static_cast<Eigen::Index>(i)) = items[i].AsNumber();
    return v;
  }

  TrajectoryJson ReadRoot(const JsonValue& root) {
    std::vector<std::string> names;
    std::vector<int> joints;
    for (const JsonValue& name : root.At("joint_names").AsArray()) {
      const std::string& n = name.AsString();
      const auto joint = robot_.FindJoint(n);
      if (!joint) Fail(name, n + " is not a joint of " + robot_.name());
      if (robot_.joints()[*joint].q_index < 0) Fail(name, n + " is a fixed joint of " + robot_.name());
      names.push_back(n);
      joints.push_back(*joint);
    }
    if (names.empty()) Fail(root.At("joint_names"), "joint_names is empty");
    const std::size_t n = names.size();

    std::vector<TrajectoryKnot> knots;
    std::map<long long, std::size_t> knot_at_ns;
    const auto& points = root.At("points").AsArray();
    if (points.empty()) Fail(root.At("points"), "the trajectory has no points");
    for (std::size_t i = 0; i < points.size(); ++i) {
      const JsonValue& p = points[i];
      const std::string what = "points[" + std::to_string(i) + "]";
      TrajectoryKnot knot;
      const long long ns = Nanoseconds(p.At("time_from_start"), what + ".time_from_start");
      if (!knots.empty() && ns <= knot_at_ns.rbegin()->first) {
        Fail(p, what + ": time_from_start must increase from point to point");
      }
      knot.t_s = static_cast<double>(ns) * 1e-9;
      knot.q = Numbers(p.At("positions"), n, what + ".positions");
      for (std::size_t j = 0; j < n; ++j) {
        const JointLimits& limits = robot_.joints()[joints[j]].limits;
        const double q = knot.q(static_cast<Eigen::Index>(j));
        if (q < limits.lower - kLimitTolerance || q > limits.upper + kLimitTolerance) {
          Fail(p, what + ": " + names[j] + " position " + ShortestText(q) + " is outside its limits [" +
                      FixedText(limits.lower) + ", " + FixedText(limits.upper) + "]");
        }
      }
      // ROS allows empty velocities/accelerations; the knots must all carry the same.
      const JsonValue* v = p.Find("velocities");
      const JsonValue* a = p.Find("accelerations");
      if (v && !v->AsArray().empty()) knot.qd = Numbers(*v, n, what + ".velocities");
      if (a && !a->AsArray().empty()) knot.qdd = Numbers(*a, n, what + ".accelerations");
      if (!knots.empty() &&
          (knot.qd.size() != knots.front().qd.size() || knot.qdd.size() != knots.front().qdd.size())) {
        Fail(p, what + ": every point must carry the same fields (velocities, accelerations) as the first");
      }
      if (knot.qdd.size() > 0 && knot.qd.size() == 0) Fail(p, what + ": accelerations need velocities");
      knot_at_ns[ns] = knots.size();
      knots.push_back(std::move(knot));
    }
    auto knot_for = [&](const JsonValue& entry, const std::string& what) -> TrajectoryKnot& {
      const long long ns = Nanoseconds(entry.At("time_from_start"), what + ".time_from_start");
      const auto it = knot_at_ns.find(ns);
      if (it == knot_at_ns.end()) Fail(entry, what + ": no point has this time_from_start");
      return knots[it->second];
    };
    if (const JsonValue* gripper = root.Find("gripper")) {
      const auto& items = gripper->AsArray();
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string what = "gripper[" + std::to_string(i) + "]";
        const double width = items[i].At("width_m").AsNumber();
        if (!(width >= 0.0)) Fail(items[i], what + ": width_m must be >= 0 m");
        knot_for(items[i], what).gripper_width_m = width;
      }
    }
    if (const JsonValue* phases = root.Find("phases")) {
      const auto& items = phases->AsArray();
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string what = "phases[" + std::to_string(i) + "]";
        const std::string& phase = items[i].At("phase").AsString();
        if (!IsValidPhaseLabel(phase))
          Fail(items[i], what + ": \"" + phase + "\" may hold only letters, digits, '_', '-' and '.'");
        knot_for(items[i], what).phase = phase;
      }
    }
    std::optional<double> release;
    if (const JsonValue* r = root.Find("release_time"))
      release = static_cast<double>(Nanoseconds(*r, "release_time")) * 1e-9;
    return {JointTrajectory(robot_, names, std::move(knots)), release};
  }

  const std::string& source_;
  const RobotModel& robot_;
};

}  // namespace

TrajectoryJson ParseTrajectoryJson(std::string_view json_text, const std::string& source_name,
                                   const RobotModel& robot) {
  const JsonValue root = ParseJson(json_text, source_name);
  return JsonTrajectoryReader(source_name, robot).Read(root);
}

TrajectoryJson ReadTrajectoryJson(const std::filesystem::path& json_path, const RobotModel& robot) {
  std::ifstream in(json_path, std::ios::binary);
  if (!in) throw InputError(json_path.string(), std::string("cannot open trajectory file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(json_path.string(), "cannot read trajectory file");
  return ParseTrajectoryJson(text.str(), json_path.string(), robot);
}

}  // namespace ringtoss
