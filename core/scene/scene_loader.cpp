// Scene files (YAML, see docs/scene-format.md). The whole file is checked against a fixed
// schema; every error is one line "FILE:LINE: KEYPATH message", thrown as SceneError (ModelError
// for the URDF the scene names). Numbers are parsed by std::from_chars (locale-independent) after
// a strict grammar check, so "0x10", "1_000", ".inf" or a quoted "0.5" are not taken as numbers.

#include "core/scene/scene_loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "core/errors.h"
#include "core/text/file_read.h"
#include "core/math/pose.h"
#include "core/scene/robot_roles.h"

namespace ringtoss {

const char* RingProfileName(RingProfile profile) {
  switch (profile) {
    case RingProfile::kRound: return "round";
    case RingProfile::kFlat: return "flat";
    case RingProfile::kDented: return "dented";
  }
  return "unknown";
}

const char* GameName(Game game) {
  switch (game) {
    case Game::kRingOverPeg: return "ring_over_peg";
    case Game::kPegIntoRing: return "peg_into_ring";
  }
  return "unknown";
}

const char* ThrownObjectName(Game game) { return game == Game::kPegIntoRing ? "peg" : "ring"; }
const char* TargetObjectName(Game game) { return game == Game::kPegIntoRing ? "ring" : "peg"; }

namespace {

namespace fs = std::filesystem;

// Initial positions this close outside a limit are clamped onto it: "120 deg" converts to a
// value a few 1e-12 rad above the URDF's 2.09439510239.
constexpr double kLimitTolerance = 1e-9;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// Known keys of each map, in the order the docs list them.
const std::vector<std::string> kTopKeys = {"robot",  "ring",    "platform", "peg",
                                           "ground", "gravity", "time_step", "game", "planning", "air", "objects"};
const std::vector<std::string> kRobotKeys = {"urdf",          "base", "initial_positions", "initial_positions_deg",
                                             "acceleration_limits", "gripper_force_limit", "tool_frame",
                                             "allowed_collisions", "arm", "gripper", "throw_joints", "elbow_joint"};
const std::vector<std::string> kArmKeys = {"base_link", "tip_link"};
const std::vector<std::string> kGripperKeys = {"finger_joints", "pad_links"};
const std::vector<std::string> kRingKeys = {"major_radius",     "minor_radius", "mass", "friction", "spinning_friction",
                                            "rolling_friction", "profile",      "pose"};
const std::vector<std::string> kPlatformKeys = {"size", "friction", "pose"};
const std::vector<std::string> kPegKeys = {"radius", "length", "mass", "friction", "pose"};
const std::vector<std::string> kGroundKeys = {"enabled", "height", "friction"};
const std::vector<std::string> kPlanningKeys = {"min_clearance"};
const std::vector<std::string> kPoseKeys = {"xyz", "rpy", "rpy_deg"};
const std::vector<std::string> kObjectKeys = {"name", "shape", "size", "radius", "length", "mass", "friction", "pose"};
const std::vector<std::string> kAirKeys = {"enabled", "density", "viscosity", "model", "coefficients"};
const std::vector<std::string> kAirCoefficientKeys = {"blunt_drag", "slender_drag", "angular_drag", "kutta_lift",
                                                      "magnus_lift"};

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

// Text of a computed value (values the user gave are echoed as written): shortest round trip,
// or `digits` decimals (fixed), or `digits` significant digits (general).
enum class NumFormat { kShortest, kFixed, kGeneral };
std::string Num(double value, NumFormat format = NumFormat::kShortest, int digits = 6) {
  char buffer[64];
  char* const end = buffer + sizeof buffer;
  const std::to_chars_result result =
      format == NumFormat::kShortest ? std::to_chars(buffer, end, value)
      : format == NumFormat::kFixed  ? std::to_chars(buffer, end, value, std::chars_format::fixed, digits)
                                     : std::to_chars(buffer, end, value, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// A single line: messages from other libraries could carry newlines.
std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

// How a node looks, for "must be X, got Y".
std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: {
      std::string quoted = "\"";  // appended, not "\"" + ...: GCC 12 warns falsely (-Wrestrict)
      quoted += OneLine(node.Scalar());
      quoted += '"';
      return quoted;
    }
    default: return "nothing";
  }
}

// Plain decimal: [+-] digits [. digits] [e [+-] digits], with digits on at least one side of '.'.
bool IsDecimal(const std::string& s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

bool LooksNonFinite(std::string s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s == "inf" || s == "nan" || s == "infinity";
}

// One key of a map, with where it is.
struct Entry {
  std::string path;  // "ring.pose.xyz"
  int line = 1;      // of the key, 1-based
  YAML::Node value;
};

class SceneParser {
 public:
  SceneParser(std::string source, fs::path base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  LoadedScene Parse(std::string_view text);

 private:
  // A checked map: unknown and duplicate keys are rejected up front.
  class Map {
   public:
    Map(const SceneParser& parser, const Entry& self, const std::vector<std::string>& known) : parser_(parser), self_(self) {
      if (!self.value.IsMap()) parser.Fail(self.line, self.path + " must be a map, got " + Describe(self.value));
      for (auto it = self.value.begin(); it != self.value.end(); ++it) {
        const int line = LineOf(it->first, self.line);
        if (!it->first.IsScalar()) parser.Fail(line, (self.path.empty() ? std::string("top-level") : self.path) +
                                                         " keys must be plain names, got " + Describe(it->first));
        const std::string key = it->first.Scalar();
        const std::string path = Prefix() + key;
        if (const auto seen = index_.find(key); seen != index_.end()) {
          parser.Fail(line, path + " is given twice (also on line " + std::to_string(entries_[seen->second].line) + ")");
        }
        if (!known.empty() && std::find(known.begin(), known.end(), key) == known.end()) {
          parser.Fail(line, UnknownKeyMessage(key, known));
        }
        index_.emplace(key, entries_.size());
        entries_.push_back({path, line, it->second});
      }
    }

    std::optional<Entry> Find(const std::string& key) const {
      const auto it = index_.find(key);
      if (it == index_.end()) return std::nullopt;
      return entries_[it->second];
    }
    Entry Require(const std::string& key) const {
      if (auto entry = Find(key)) return *entry;
      parser_.Fail(self_.line, Prefix() + key + " is required but missing" +
                                   (self_.path.empty() ? "" : " from " + self_.path));
    }
    const std::vector<Entry>& entries() const { return entries_; }

   private:
    std::string Prefix() const { return self_.path.empty() ? "" : self_.path + "."; }

    std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& known) const {
      std::string best;
      std::size_t best_distance = std::string::npos;
      for (const std::string& candidate : known) {
        const std::size_t distance = EditDistance(key, candidate);
        if (distance < best_distance) {
          best = candidate;
          best_distance = distance;
        }
      }
      std::string message = Prefix() + key + " is not a known key";
      // A near miss ("masss") or a known key with something tacked on ("base_pose").
      bool close = best_distance <= std::max<std::size_t>(2, key.size() / 3);
      for (const std::string& candidate : known) {
        if (!close && candidate.size() >= 3 && key.size() > candidate.size() &&
            (key.starts_with(candidate) || key.ends_with(candidate))) {
          best = candidate;
          close = true;
        }
      }
      if (close) message += "; did you mean " + Prefix() + best + "?";
      message += " (" + (self_.path.empty() ? std::string("top-level") : self_.path) + " keys: " + Join(known) + ")";
      return message;
    }

    const SceneParser& parser_;
    Entry self_;
    std::vector<Entry> entries_;                        // in file order
    std::unordered_map<std::string, std::size_t> index_;  // key -> entries_ index
  };

  static int LineOf(const YAML::Node& node, int fallback) {
    const YAML::Mark mark = node.Mark();
    return mark.is_null() || mark.line < 0 ? fallback : mark.line + 1;
  }

  [[noreturn]] void Fail(int line, const std::string& message) const {
    throw SceneError(source_ + ":" + std::to_string(line), OneLine(message));
  }

  // --- Scalars ---------------------------------------------------------------------------------
  double Number(const std::string& path, int line, const YAML::Node& node) const {
    if (!node.IsScalar()) Fail(line, path + " must be a number, got " + Describe(node));
    const std::string& text = node.Scalar();
    if (node.Tag() != "?") Fail(line, path + " must be a number, got " + Describe(node) + " (a quoted or tagged string)");
    if (LooksNonFinite(text)) Fail(line, path + " must be a finite number, got " + text);
    if (!IsDecimal(text)) Fail(line, path + " must be a number, got " + Describe(node));
    const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
    double value = 0.0;
    const auto result = std::from_chars(begin, text.data() + text.size(), value);
    if (result.ec == std::errc::result_out_of_range) {
      Fail(line, path + " must be a finite number within the range of a double, got " + text);
    }
    if (result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value)) {
      Fail(line, path + " must be a finite number, got " + text);
    }
    return value;
  }
  double Number(const Entry& entry) const { return Number(entry.path, entry.line, entry.value); }

  double Positive(const Entry& entry) const {
    const double value = Number(entry);
    if (!(value > 0.0)) Fail(entry.line, entry.path + " must be > 0, got " + entry.value.Scalar());
    return value;
  }
  double NonNegative(const Entry& entry) const {
    const double value = Number(entry);
    if (value < 0.0) Fail(entry.line, entry.path + " must be >= 0, got " + entry.value.Scalar());
    return value;
  }

  bool Bool(const Entry& entry) const {
    if (entry.value.IsScalar() && entry.value.Tag() == "?") {
      if (entry.value.Scalar() == "true") return true;
      if (entry.value.Scalar() == "false") return false;
    }
    Fail(entry.line, entry.path + " must be true or false, got " + Describe(entry.value));
  }

  std::string String(const Entry& entry) const {
    if (!entry.value.IsScalar() || entry.value.Scalar().empty()) {
      Fail(entry.line, entry.path + " must be a non-empty string, got " + Describe(entry.value));
    }
    return entry.value.Scalar();
  }

  // [x, y, z]; each element is reported at its own line.
  Eigen::Vector3d Vector3(const Entry& entry, const char* what = "numbers") const {
    if (!entry.value.IsSequence() || entry.value.size() != 3) {
      const std::string got = entry.value.IsSequence() ? std::to_string(entry.value.size()) + " items"
                                                        : Describe(entry.value);
      Fail(entry.line, entry.path + " must be a list of 3 " + what + " [x, y, z], got " + got);
    }
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) {
      const YAML::Node element = entry.value[i];
      v[static_cast<Eigen::Index>(i)] =
          Number(entry.path + "[" + std::to_string(i) + "]", LineOf(element, entry.line), element);
    }
    return v;
  }

  Eigen::Isometry3d Pose(const Entry& entry) const {
    const Map map(*this, entry, kPoseKeys);
    const Eigen::Vector3d xyz = Vector3(map.Require("xyz"));
    const auto rpy = map.Find("rpy");
    const auto rpy_deg = map.Find("rpy_deg");
    Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
    if (rpy && rpy_deg) {
      const Entry& later = rpy->line >= rpy_deg->line ? *rpy : *rpy_deg;
      const Entry& earlier = rpy->line >= rpy_deg->line ? *rpy_deg : *rpy;
      Fail(later.line, entry.path + " has both rpy and rpy_deg (the other on line " + std::to_string(earlier.line) +
                           "); give one of them");
    }
    if (rpy) rpy_rad = Vector3(*rpy);
    if (rpy_deg) rpy_rad = Vector3(*rpy_deg) * kDegToRad;
    return MakePose(xyz, rpy_rad);
  }

  // --- Sections --------------------------------------------------------------------------------
  struct JointValue {
    std::string name;
    double value = 0.0;
    std::string text;  // as written
    Entry entry;
  };
  struct RobotInput {
    Entry urdf;
    std::optional<Entry> positions;  // initial_positions or initial_positions_deg
    bool positions_in_degrees = false;
    std::vector<JointValue> initial_positions;
    std::vector<JointValue> acceleration_limits;
    std::optional<Entry> tool_frame;
    std::optional<Entry> allowed_collisions;
    // The role keys as given (robot_roles.h), by their key under robot: "arm.base_link", ...
    std::map<std::string, Entry> roles;
  };

  // A list of names, each item at its own line.
  std::vector<std::string> NameList(const Entry& entry) const {
    if (!entry.value.IsSequence()) Fail(entry.line, entry.path + " must be a list of names, got " + Describe(entry.value));
    if (entry.value.size() == 0) Fail(entry.line, entry.path + " must list at least one name");
    std::vector<std::string> names;
    for (std::size_t i = 0; i < entry.value.size(); ++i) {
      const YAML::Node item = entry.value[i];
      names.push_back(String(Entry{entry.path + "[" + std::to_string(i) + "]", LineOf(item, entry.line), item}));
    }
    return names;
  }

  void ParseRoles(const Map& robot, RobotInput& input, RobotRoles& roles) const {
    auto keep = [&](const Entry& e) { input.roles.emplace(e.path.substr(std::string("robot.").size()), e); };
    if (auto arm = robot.Find("arm")) {
      keep(*arm);
      const Map m(*this, *arm, kArmKeys);
      const Entry base = m.Require("base_link");
      const Entry tip = m.Require("tip_link");
      roles.arm_base_link = String(base);
      roles.arm_tip_link = String(tip);
      keep(base);
      keep(tip);
    }
    if (auto gripper = robot.Find("gripper")) {
      keep(*gripper);
      const Map m(*this, *gripper, kGripperKeys);
      const Entry fingers = m.Require("finger_joints");
      roles.finger_joints = NameList(fingers);
      keep(fingers);
      if (auto pads = m.Find("pad_links")) {
        roles.pad_links = NameList(*pads);
        keep(*pads);
      }
    }
    if (auto throws = robot.Find("throw_joints")) {
      roles.throw_joints = NameList(*throws);
      keep(*throws);
    }
    if (auto elbow = robot.Find("elbow_joint")) {
      roles.elbow_joint = String(*elbow);
      keep(*elbow);
    }
  }

  std::vector<JointValue> JointMap(const Entry& entry) const {
    const Map map(*this, entry, {});
    std::vector<JointValue> values;
    for (const Entry& joint : map.entries()) {
      values.push_back({joint.path.substr(entry.path.size() + 1), Number(joint), joint.value.Scalar(), joint});
    }
    return values;
  }

  RobotInput ParseRobot(const Map& map, Scene& scene) const {
    RobotInput input;
    const Map robot(*this, map.Require("robot"), kRobotKeys);
    input.urdf = robot.Require("urdf");
    const fs::path given = String(input.urdf);
    scene.robot.urdf_path = (given.is_absolute() || base_dir_.empty() ? given : base_dir_ / given).lexically_normal();
    if (auto base = robot.Find("base")) scene.robot.X_WBase = Pose(*base);

    const auto rad = robot.Find("initial_positions");
    const auto deg = robot.Find("initial_positions_deg");
    if (rad && deg) {
      const Entry& later = rad->line >= deg->line ? *rad : *deg;
      const Entry& earlier = rad->line >= deg->line ? *deg : *rad;
      Fail(later.line, later.path + " and " + earlier.path + " (line " + std::to_string(earlier.line) +
                           ") exclude each other; give one of them");
    }
    input.positions = rad ? rad : deg;
    input.positions_in_degrees = deg.has_value();
    if (input.positions) input.initial_positions = JointMap(*input.positions);
    if (auto limits = robot.Find("acceleration_limits")) input.acceleration_limits = JointMap(*limits);
    if (auto force = robot.Find("gripper_force_limit")) scene.robot.gripper_force_limit_N = Positive(*force);
    if (auto tool = robot.Find("tool_frame")) {
      scene.robot.tool_frame = String(*tool);
      input.tool_frame = tool;
    }
    if (auto allowed = robot.Find("allowed_collisions")) {
      input.allowed_collisions = allowed;
      const YAML::Node& list = allowed->value;
      if (!list.IsSequence()) {
        Fail(allowed->line, allowed->path + " must be a list of link pairs [[a, b], ...], got " + Describe(list));
      }
      for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node pair = list[i];
        const int line = LineOf(pair, allowed->line);
        const std::string path = allowed->path + "[" + std::to_string(i) + "]";
        if (!pair.IsSequence() || pair.size() != 2 || !pair[0].IsScalar() || !pair[1].IsScalar()) {
          Fail(line, path + " must be a pair of link names [a, b], got " + Describe(pair));
        }
        scene.robot.allowed_collisions.push_back({pair[0].Scalar(), pair[1].Scalar()});
      }
    }
    ParseRoles(robot, input, scene.robot.roles);
    return input;
  }

  Game ParseGame(const Map& map) const {
    const auto e = map.Find("game");
    if (!e) return Game::kRingOverPeg;
    const std::string name = e->value.IsScalar() ? e->value.Scalar() : "";
    for (const Game game : {Game::kRingOverPeg, Game::kPegIntoRing}) {
      if (name == GameName(game)) return game;
    }
    Fail(e->line, e->path + " must be one of ring_over_peg, peg_into_ring, got " + Describe(e->value));
  }

  void ParseRing(const Map& map, Game game, RingSpec& ring) const {
    const Map m(*this, map.Require("ring"), kRingKeys);
    const Entry major = m.Require("major_radius");
    const Entry minor = m.Require("minor_radius");
    ring.major_radius_m = Positive(major);
    ring.minor_radius_m = Positive(minor);
    if (!(ring.minor_radius_m < ring.major_radius_m)) {
      Fail(minor.line, minor.path + " must be < " + major.path + " (" + minor.value.Scalar() +
                           " >= " + major.value.Scalar() + ")");
    }
    // The ring is static in peg_into_ring: a mass there would claim otherwise.
    if (game == Game::kRingOverPeg) {
      ring.mass_kg = Positive(m.Require("mass"));
    } else if (auto e = m.Find("mass")) {
      Fail(e->line, e->path + " is not used in game peg_into_ring (the ring lies static); remove it");
    }
    if (auto e = m.Find("friction")) ring.friction = NonNegative(*e);
    if (auto e = m.Find("spinning_friction")) ring.spinning_friction_m = NonNegative(*e);
    if (auto e = m.Find("rolling_friction")) ring.rolling_friction_m = NonNegative(*e);
    if (auto e = m.Find("profile")) {
      const std::string name = e->value.IsScalar() ? e->value.Scalar() : "";
      if (name == "round") {
        ring.profile = RingProfile::kRound;
      } else if (name == "flat") {
        ring.profile = RingProfile::kFlat;
      } else if (name == "dented") {
        ring.profile = RingProfile::kDented;
      } else {
        Fail(e->line, e->path + " must be one of round, flat, dented, got " + Describe(e->value));
      }
    }
    ring.X_WRing = Pose(m.Require("pose"));
  }

  void ParsePlatform(const Map& map, BoxSpec& box) const {
    const Map m(*this, map.Require("platform"), kPlatformKeys);
    const Entry size = m.Require("size");
    box.size_m = Vector3(size, "sizes");
    for (int i = 0; i < 3; ++i) {
      if (!(box.size_m[i] > 0.0)) {
        const YAML::Node element = size.value[static_cast<std::size_t>(i)];
        Fail(LineOf(element, size.line),
             size.path + "[" + std::to_string(i) + "] must be > 0, got " + element.Scalar());
      }
    }
    if (auto e = m.Find("friction")) box.friction = NonNegative(*e);
    box.X_WBox = Pose(m.Require("pose"));
  }

  void ParsePeg(const Map& map, Game game, CylinderSpec& peg) const {
    const Entry self = map.Require("peg");
    const Map m(*this, self, kPegKeys);
    peg.radius_m = Positive(m.Require("radius"));
    peg.length_m = Positive(m.Require("length"));
    // The peg is thrown (a free body) in peg_into_ring only.
    const auto mass = m.Find("mass");
    if (game == Game::kPegIntoRing) {
      if (!mass) Fail(self.line, "peg.mass is required but missing from peg (game peg_into_ring throws the peg)");
      peg.mass_kg = Positive(*mass);
    } else if (mass) {
      Fail(mass->line, mass->path + " is only for game peg_into_ring (in ring_over_peg the peg is static)");
    }
    if (auto e = m.Find("friction")) peg.friction = NonNegative(*e);
    peg.X_WCylinder = Pose(m.Require("pose"));
  }

  void ParseGround(const Map& map, GroundSpec& ground) const {
    const auto entry = map.Find("ground");
    if (!entry) return;
    const Map m(*this, *entry, kGroundKeys);
    if (auto e = m.Find("enabled")) ground.enabled = Bool(*e);
    if (auto e = m.Find("height")) ground.height_m = Number(*e);
    if (auto e = m.Find("friction")) ground.friction = NonNegative(*e);
  }

  void ParsePlanning(const Map& map, Scene& scene) const {
    const auto entry = map.Find("planning");
    if (!entry) return;
    const Map m(*this, *entry, kPlanningKeys);
    if (auto e = m.Find("min_clearance")) {
      scene.min_clearance_m = Number(*e);
      if (!(scene.min_clearance_m >= 0.0 && scene.min_clearance_m <= 1.0)) {
        Fail(e->line, e->path + " must be >= 0 and <= 1 m, got " + e->value.Scalar());
      }
    }
  }

  // `objects:` a list of extra bodies, each a map (kObjectKeys). The dimensions a shape takes are
  // required, the others refused; names are single words, unique, and not the scene's own bodies'.
  void ParseObjects(const Map& map, std::vector<ObjectSpec>& objects) const {
    const auto entry = map.Find("objects");
    if (!entry) return;
    if (!entry->value.IsSequence()) {
      Fail(entry->line, entry->path + " must be a list of objects (maps with name, shape, pose, ...), got " +
                            Describe(entry->value));
    }
    std::unordered_map<std::string, int> name_lines;
    for (std::size_t i = 0; i < entry->value.size(); ++i) {
      const YAML::Node item = entry->value[i];
      const Entry self{entry->path + "[" + std::to_string(i) + "]", LineOf(item, entry->line), item};
      const Map m(*this, self, kObjectKeys);
      ObjectSpec object;
      const Entry name = m.Require("name");
      object.name = String(name);
      const bool word = std::all_of(object.name.begin(), object.name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-';
      });
      if (!word) {
        Fail(name.line, name.path + " must be one word of letters, digits, '_' or '-', got " + Describe(name.value));
      }
      for (const char* reserved : kReservedBodyNames) {
        if (object.name == reserved) {
          Fail(name.line, name.path + " " + object.name + " is the name of the scene's own " + reserved +
                              "; give the object another name");
        }
      }
      if (const auto seen = name_lines.find(object.name); seen != name_lines.end()) {
        Fail(name.line, name.path + " " + object.name + " is given twice (also on line " +
                            std::to_string(seen->second) + ")");
      }
      name_lines.emplace(object.name, name.line);
      const Entry shape = m.Require("shape");
      const std::string shape_name = shape.value.IsScalar() ? shape.value.Scalar() : "";
      std::vector<std::string> dimensions;
      if (shape_name == "box") {
        object.shape.type = ShapeType::kBox;
        dimensions = {"size"};
      } else if (shape_name == "cylinder") {
        object.shape.type = ShapeType::kCylinder;
        dimensions = {"radius", "length"};
      } else if (shape_name == "sphere") {
        object.shape.type = ShapeType::kSphere;
        dimensions = {"radius"};
      } else {
        Fail(shape.line, shape.path + " must be one of box, cylinder, sphere, got " + Describe(shape.value));
      }
      for (const char* key : {"size", "radius", "length"}) {
        const auto given = m.Find(key);
        const bool used = std::find(dimensions.begin(), dimensions.end(), key) != dimensions.end();
        if (given && !used) {
          Fail(given->line, given->path + " is not a dimension of a " + shape_name + " (it takes " + Join(dimensions) +
                                "); remove it");
        }
        if (!used) continue;
        const Entry e = m.Require(key);
        if (std::string(key) == "size") {
          object.shape.box_size_m = Vector3(e, "sizes");
          for (int k = 0; k < 3; ++k) {
            if (!(object.shape.box_size_m[k] > 0.0)) {
              const YAML::Node element = e.value[static_cast<std::size_t>(k)];
              Fail(LineOf(element, e.line), e.path + "[" + std::to_string(k) + "] must be > 0, got " + element.Scalar());
            }
          }
        } else {
          (std::string(key) == "radius" ? object.shape.radius_m : object.shape.length_m) = Positive(e);
        }
      }
      if (auto e = m.Find("mass")) object.mass_kg = NonNegative(*e);
      if (auto e = m.Find("friction")) object.friction = NonNegative(*e);
      object.X_WObject = Pose(m.Require("pose"));
      objects.push_back(std::move(object));
    }
  }

  // An `air:` section turns the air on (unless enabled: false); the checks are AirSettings' own,
  // reported at the offending key's line. Returns the section's line (0 without one).
  int ParseAir(const Map& map, AirSettings& air) const {
    const auto entry = map.Find("air");
    if (!entry) return 0;
    const Map m(*this, *entry, kAirKeys);
    std::unordered_map<std::string, int> lines;
    const auto read = [&](const Entry& e, double& value) {
      value = Number(e);
      lines[e.path] = e.line;
    };
    air.enabled = true;
    if (auto e = m.Find("enabled")) air.enabled = Bool(*e);
    if (auto e = m.Find("density")) read(*e, air.density_kg_m3);
    if (auto e = m.Find("viscosity")) read(*e, air.viscosity_Pa_s);
    if (auto e = m.Find("model")) {
      if (!e->value.IsScalar() || e->value.Scalar() != AirModelName(AirModel::kEllipsoid)) {
        Fail(e->line, e->path + " must be ellipsoid, got " + Describe(e->value));
      }
      air.model = AirModel::kEllipsoid;
    }
    if (auto e = m.Find("coefficients")) {
      const Map k(*this, *e, kAirCoefficientKeys);
      EllipsoidFluidCoefficients& c = air.coefficients;
      if (auto f = k.Find("blunt_drag")) read(*f, c.blunt_drag);
      if (auto f = k.Find("slender_drag")) read(*f, c.slender_drag);
      if (auto f = k.Find("angular_drag")) read(*f, c.angular_drag);
      if (auto f = k.Find("kutta_lift")) read(*f, c.kutta_lift);
      if (auto f = k.Find("magnus_lift")) read(*f, c.magnus_lift);
    }
    if (auto issue = FindAirSettingsIssue(air)) {
      const auto line = lines.find(issue->key);
      Fail(line == lines.end() ? entry->line : line->second, issue->message);
    }
    return entry->line;
  }

  // --- Robot -----------------------------------------------------------------------------------
  // Joints the scene gives no start position start at 0, and followers at their leader's image:
  // each must lie inside its limits, or the start pose is missing a joint.
  void CheckStartPose(const RobotInput& input, const Scene& scene, const RobotModel& robot) const {
    const std::string key = input.positions ? input.positions->path : "robot.initial_positions";
    const auto given = [&](const std::string& name) -> const JointValue* {
      for (const JointValue& jv : input.initial_positions) {
        if (jv.name == name) return &jv;
      }
      return nullptr;
    };
    const auto unit_of = [&](const Joint& joint) -> std::string {
      return joint.type == JointType::kPrismatic ? "m" : "rad";
    };
    const auto limits_text = [&](const Joint& joint) {
      std::string text = "[";  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict)
      text += Num(joint.limits.lower, NumFormat::kFixed) + ", " + Num(joint.limits.upper, NumFormat::kFixed) + "] ";
      text += unit_of(joint);
      return text;
    };
    const auto outside = [](const Joint& joint, double q) {
      return q < joint.limits.lower - kLimitTolerance || q > joint.limits.upper + kLimitTolerance;
    };
    for (const int j : robot.movable_joints()) {
      const Joint& joint = robot.joints()[j];
      if (joint.mimic) continue;
      if (scene.robot.initial_positions.count(joint.name) || !outside(joint, 0.0)) continue;
      if (input.positions) {
        Fail(input.positions->line, key + " has no start position for joint " + joint.name + " of " + robot.name() +
                                        ", and its default 0 " + unit_of(joint) + " is outside its limits " +
                                        limits_text(joint) + "; add " + key + "." + joint.name);
      }
      Fail(input.urdf.line, key + " is missing: joint " + joint.name + " of " + robot.name() +
                                " cannot start at its default 0 " + unit_of(joint) + ", outside its limits " +
                                limits_text(joint) + "; give the start pose in " + key);
    }
    for (const int j : robot.movable_joints()) {
      const Joint& joint = robot.joints()[j];
      if (!joint.mimic) continue;
      const Joint& leader = robot.joints()[joint.mimic->leader_joint];
      const auto at = scene.robot.initial_positions.find(leader.name);
      const double q_leader = at == scene.robot.initial_positions.end() ? 0.0 : at->second;
      const double q = joint.mimic->multiplier * q_leader + joint.mimic->offset;
      if (!outside(joint, q)) continue;
      const JointValue* jv = given(leader.name);
      const std::string start = jv ? jv->entry.path + " = " + jv->text : "the default 0 " + unit_of(leader) + " of " + leader.name;
      Fail(jv ? jv->entry.line : input.positions ? input.positions->line : input.urdf.line,
           start + " puts joint " + joint.name + " (<mimic>: " + Num(joint.mimic->multiplier) + " * " + leader.name +
               " + " + Num(joint.mimic->offset) + ") at " + Num(q, NumFormat::kFixed) + " " + unit_of(joint) +
               ", outside its limits " + limits_text(joint));
    }
  }

  // The role keys given are checked, and the missing ones inferred (robot_roles.h). A scene with
  // none of them may name a robot without a gripper (for fk and ik): its roles then stay unset,
  // and planning says what is missing.
  void CheckRoles(const RobotInput& input, Scene& scene, const RobotModel& robot) const {
    try {
      ResolveRobotRoles(robot, scene.robot.roles);
      scene.robot.roles = CompleteRobotRoles(robot, scene.robot.roles);
    } catch (const RoleError& e) {
      if (input.roles.empty()) return;
      const auto given = input.roles.find(e.key());
      if (given == input.roles.end()) {
        // An inferred role that does not fit: reported at robot's urdf line.
        Fail(input.urdf.line, e.message());
      }
      const Entry& entry = given->second;
      const int line = e.item() >= 0 && entry.value.IsSequence() && e.item() < static_cast<int>(entry.value.size())
                           ? LineOf(entry.value[static_cast<std::size_t>(e.item())], entry.line)
                           : entry.line;
      Fail(line, e.message());
    }
  }

  RobotModel LoadRobot(const RobotInput& input, Scene& scene) const {
    const fs::path& path = scene.robot.urdf_path;
    const std::string given = input.urdf.value.Scalar();
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) {
      Fail(input.urdf.line, input.urdf.path + " names a file that does not exist: " + path.string() +
                                (given == path.string() ? "" : " (given as \"" + given + "\")"));
    }
    if (!fs::is_regular_file(status)) {
      Fail(input.urdf.line, input.urdf.path + " must name a file, but " + path.string() + " is not a regular file");
    }
    RobotModel robot = [&] {
      try {
        return RobotModel::FromUrdfFile(path);
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::exception& e) {
        std::string message = OneLine(e.what());
        if (message.find(path.string()) == std::string::npos) message = path.string() + ": " + message;
        throw ModelError(source_ + ":" + std::to_string(input.urdf.line), input.urdf.path + ": " + message);
      }
    }();

    std::vector<std::string> movable = robot.position_names();
    const std::string valid = " (movable joints of " + robot.name() + ": " + Join(movable) + ")";
    const auto movable_joint = [&](const JointValue& jv) -> const Joint& {
      const auto index = robot.FindJoint(jv.name);
      if (!index) Fail(jv.entry.line, jv.entry.path + " is not a joint of " + robot.name() + valid);
      const Joint& joint = robot.joints()[*index];
      if (joint.q_index < 0) Fail(jv.entry.line, jv.entry.path + " is a fixed joint" + valid);
      return joint;
    };

    for (const JointValue& jv : input.acceleration_limits) {
      movable_joint(jv);
      if (!(jv.value > 0.0)) Fail(jv.entry.line, jv.entry.path + " must be > 0, got " + jv.text);
      try {
        robot.SetAccelerationLimit(jv.name, jv.value);
      } catch (const Error& e) {
        Fail(jv.entry.line, jv.entry.path + ": " + e.what());
      }
      scene.robot.acceleration_limits[jv.name] = jv.value;
    }

    for (const JointValue& jv : input.initial_positions) {
      const Joint& joint = movable_joint(jv);
      if (joint.mimic) {
        const std::string& leader = robot.joints()[joint.mimic->leader_joint].name;
        Fail(jv.entry.line, jv.entry.path + " sets joint " + joint.name + ", which follows " + leader +
                                " (<mimic>); give the position of " + leader + " instead");
      }
      // Degrees apply to revolute/continuous joints; prismatic positions are in metres either way.
      const bool degrees = input.positions_in_degrees && joint.type != JointType::kPrismatic;
      double q = degrees ? jv.value * kDegToRad : jv.value;
      const JointLimits& limits = joint.limits;
      if (q < limits.lower - kLimitTolerance || q > limits.upper + kLimitTolerance) {
        const char* unit = degrees ? "deg" : (joint.type == JointType::kPrismatic ? "m" : "rad");
        const double scale = degrees ? 1.0 / kDegToRad : 1.0;
        // Radians and metres as CheckPositionLimits prints them; degrees rounded (120, not 120.0000000002).
        const NumFormat format = degrees ? NumFormat::kGeneral : NumFormat::kFixed;
        Fail(jv.entry.line, jv.entry.path + " = " + jv.text + " " + unit + " is outside its limits [" +
                                Num(limits.lower * scale, format) + ", " + Num(limits.upper * scale, format) + "] " +
                                unit);
      }
      q = std::clamp(q, limits.lower, limits.upper);
      scene.robot.initial_positions[jv.name] = q;
    }
    CheckStartPose(input, scene, robot);

    for (std::size_t i = 0; i < scene.robot.allowed_collisions.size(); ++i) {
      const auto& [a, b] = scene.robot.allowed_collisions[i];
      for (const std::string& name : {a, b}) {
        const std::optional<int> link = robot.FindLink(name);
        if (!link || robot.links()[*link].collisions.empty()) {
          std::vector<std::string> links;
          for (const Link& l : robot.links()) {
            if (!l.collisions.empty()) links.push_back(l.name);
          }
          Fail(LineOf(input.allowed_collisions->value[i], input.allowed_collisions->line),
               input.allowed_collisions->path + "[" + std::to_string(i) + "] names '" + name + "', not a link of " +
                   robot.name() + " with collision shapes (links: " + Join(links) + ")");
        }
      }
      if (a == b) {
        Fail(LineOf(input.allowed_collisions->value[i], input.allowed_collisions->line),
             input.allowed_collisions->path + "[" + std::to_string(i) + "] pairs '" + a + "' with itself");
      }
    }
    CheckRoles(input, scene, robot);
    if (input.tool_frame && !robot.FindLink(scene.robot.tool_frame)) {
      std::vector<std::string> links;
      for (const Link& link : robot.links()) links.push_back(link.name);
      Fail(input.tool_frame->line, input.tool_frame->path + " is not a link of " + robot.name() + " (links: " +
                                       Join(links) + ")");
    }
    return robot;
  }

  std::string source_;
  fs::path base_dir_;
};

// Counts the documents in the text without building nodes. yaml-cpp 0.7's LoadAll never returns
// on some malformed input (a lone ',' at the top level: the parser reports the same empty
// document again and again without consuming it), so the loader counts documents itself and
// treats a document that consumed nothing as a syntax error.
class DocumentCounter : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
  }
  void OnMapEnd() override {}
};

LoadedScene SceneParser::Parse(std::string_view text) {
  const std::string yaml(text);
  YAML::Node document;
  try {
    std::istringstream stream(yaml);
    YAML::Parser parser(stream);
    DocumentCounter counter;
    // Two documents are enough to know the file is wrong; a third detects a stalled parser.
    for (int i = 0; i < 3 && parser.HandleNextDocument(counter); ++i) {
      const auto& starts = counter.starts;
      if (starts.size() >= 2 && starts[starts.size() - 1].pos == starts[starts.size() - 2].pos) {
        const YAML::Mark& at = starts.back();
        Fail(at.line < 0 ? 1 : at.line + 1, "YAML syntax error: unexpected text at column " +
                                                 std::to_string(at.column + 1) + " (not a key, value or list item)");
      }
    }
    if (counter.starts.size() > 1) {
      const YAML::Mark& second = counter.starts[1];
      Fail(second.line < 0 ? 1 : second.line + 1, "the scene file must hold one YAML document, found " +
                                                      std::string(counter.starts.size() > 2 ? "3 or more" : "2"));
    }
    document = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own message for it is "bad file"
    Fail(e.mark.is_null() || e.mark.line < 0 ? 1 : e.mark.line + 1, "YAML syntax error: nesting too deep");
  } catch (const YAML::ParserException& e) {
    Fail(e.mark.is_null() || e.mark.line < 0 ? 1 : e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  if (!document.IsDefined() || document.IsNull()) {
    Fail(1, "the scene file is empty; it must be a map with keys " + Join(kTopKeys));
  }
  const YAML::Node& root = document;
  if (!root.IsMap()) {
    Fail(LineOf(root, 1), "the scene must be a map with keys " + Join(kTopKeys) + ", got " + Describe(root));
  }

  Scene scene;
  scene.source_path = source_;
  const Map top(*this, Entry{"", LineOf(root, 1), root}, kTopKeys);
  scene.game = ParseGame(top);
  const RobotInput robot_input = ParseRobot(top, scene);
  ParseRing(top, scene.game, scene.ring);
  ParsePlatform(top, scene.platform);
  ParsePeg(top, scene.game, scene.peg);
  ParseGround(top, scene.ground);
  ParsePlanning(top, scene);
  if (auto e = top.Find("gravity")) scene.gravity_W = Vector3(*e);
  if (auto e = top.Find("time_step")) {
    scene.simulation.time_step_s = Number(*e);
    if (!TimeStepInRange(scene.simulation.time_step_s)) {
      Fail(e->line, e->path + " must be >= " + Num(kMinTimeStep_s) + " and <= " + Num(kMaxTimeStep_s) + " s, got " +
                        e->value.Scalar());
    }
  }
  const int air_line = ParseAir(top, scene.air);
  ParseObjects(top, scene.objects);
  RobotModel robot = LoadRobot(robot_input, scene);
  LoadedScene loaded{std::move(scene), std::move(robot), {}};
  if (auto warning = BuoyancyWarning(loaded.scene)) {
    loaded.warnings.push_back(source_ + ":" + std::to_string(air_line) + ": warning: " + *warning);
  }
  return loaded;
}

}  // namespace

std::optional<std::string> BuoyancyWarning(const Scene& scene) {
  if (!scene.air.enabled) return std::nullopt;
  const double pi = std::numbers::pi;
  const bool peg = scene.game == Game::kPegIntoRing;
  const double volume_m3 = peg ? pi * scene.peg.radius_m * scene.peg.radius_m * scene.peg.length_m
                               : 2.0 * pi * pi * scene.ring.major_radius_m * scene.ring.minor_radius_m *
                                     scene.ring.minor_radius_m;
  const double mass_kg = peg ? scene.peg.mass_kg : scene.ring.mass_kg;
  const double air_kg = scene.air.density_kg_m3 * volume_m3;
  if (!(mass_kg < air_kg)) return std::nullopt;
  return std::string("air is on and the thrown ") + (peg ? "peg" : "ring") + " (" + Num(mass_kg) +
         " kg) is lighter than the air it displaces (" + Num(air_kg, NumFormat::kGeneral, 3) + " kg in " +
         Num(volume_m3, NumFormat::kGeneral, 3) + " m^3" + (peg ? "" : ", the round torus's volume") +
         "): it would float; give it a realistic mass (scenes/ring_toss_air.yaml)";
}

LoadedScene ParseScene(std::string_view yaml_text, const std::string& source_name, const fs::path& base_dir) {
  try {
    return SceneParser(source_name, base_dir).Parse(yaml_text);
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const YAML::Exception& e) {  // not expected: the parser reads scalars itself
    throw SceneError(e.mark.is_null() || e.mark.line < 0 ? source_name : source_name + ":" + std::to_string(e.mark.line + 1),
                     OneLine("YAML error: " + e.msg));
  } catch (const std::exception& e) {
    throw SceneError(source_name, OneLine(std::string("cannot load scene: ") + e.what()));
  }
}

LoadedScene LoadSceneFile(const fs::path& scene_path) {
  std::string text;
  try {
    text = ReadFileText(scene_path, kMaxSceneFileBytes, "scene file");
  } catch (const InputError& e) {
    throw SceneError(e.where(), e.message());
  }
  return ParseScene(text, scene_path.string(), scene_path.parent_path());
}

}  // namespace ringtoss
