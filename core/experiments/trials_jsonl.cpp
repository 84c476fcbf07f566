#include "core/experiments/trials_jsonl.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/math/pose.h"
#include "core/text/file_read.h"
#include "core/text/json.h"
#include "core/text/json_write.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// 100k trials of ~2.2 KB each.
constexpr std::size_t kMaxTrialsFileBytes = 256u << 20;

std::string Num(double v) { return JsonNumber(v); }
std::string Vec(const Eigen::Vector3d& v) { return JsonArray(v); }
std::string Bool(bool b) { return b ? "true" : "false"; }

void Mix(std::uint64_t& hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  hash ^= 0xff;  // a separator, so that ("ab", "c") and ("a", "bc") differ
  hash *= 0x100000001b3ULL;
}

std::string PoseWords(const Eigen::Isometry3d& X) {
  std::string text;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) text += ShortestText(X.matrix()(r, c)) + " ";
  }
  return text;
}

// A field of a trial line, with "PATH:LINE: KEY: ..." errors.
class LineReader {
 public:
  LineReader(const JsonValue& object, std::string where) : object_(object), where_(std::move(where)) {
    if (object.type() != JsonValue::Type::kObject) Fail("", "expected a JSON object");
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw InputError(where_, key.empty() ? message : "'" + key + "': " + message);
  }
  const JsonValue& Get(const std::string& key) const {
    const JsonValue* v = object_.Find(key);
    if (v == nullptr) Fail(key, "missing");
    return *v;
  }
  const JsonValue& Typed(const std::string& key, JsonValue::Type type) const {
    const JsonValue& v = Get(key);
    if (v.type() != type) {
      Fail(key, std::string("expected ") + JsonValue::TypeName(type) + ", got " + JsonValue::TypeName(v.type()));
    }
    return v;
  }
  // A number, or NaN for null (what JsonNumber writes for no value).
  double Number(const std::string& key) const {
    const JsonValue& v = Get(key);
    if (v.is_null()) return std::nan("");
    return Typed(key, JsonValue::Type::kNumber).AsNumber();
  }
  double Finite(const std::string& key) const {
    const double v = Number(key);
    if (!std::isfinite(v)) Fail(key, "expected a number, got null");
    return v;
  }
  std::size_t Count(const std::string& key) const {
    const double v = Finite(key);
    if (v < 0 || v != std::floor(v) || v > static_cast<double>(kMaxTrialSeed)) {
      Fail(key, "expected a whole number 0.." + std::to_string(kMaxTrialSeed) + ", got " + ShortestText(v));
    }
    return static_cast<std::size_t>(v);
  }
  bool Bool(const std::string& key) const { return Typed(key, JsonValue::Type::kBool).AsBool(); }
  std::string String(const std::string& key) const { return Typed(key, JsonValue::Type::kString).AsString(); }
  Eigen::Vector3d Vector(const std::string& key) const { return VectorOf(key, Typed(key, JsonValue::Type::kArray)); }
  Eigen::Vector3d VectorOf(const std::string& key, const JsonValue& array) const {
    const std::vector<JsonValue>& items = array.AsArray();
    if (items.size() != 3) Fail(key, "expected 3 numbers, got " + std::to_string(items.size()));
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      if (items[static_cast<std::size_t>(i)].type() != JsonValue::Type::kNumber) Fail(key, "expected 3 numbers");
      v(i) = items[static_cast<std::size_t>(i)].AsNumber();
    }
    return v;
  }
  Eigen::VectorXd Numbers(const std::string& key) const {
    const std::vector<JsonValue>& items = Typed(key, JsonValue::Type::kArray).AsArray();
    Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].type() != JsonValue::Type::kNumber) Fail(key, "expected numbers");
      v(static_cast<Eigen::Index>(i)) = items[i].AsNumber();
    }
    return v;
  }
  bool Has(const std::string& key) const { return object_.Find(key) != nullptr; }
  LineReader Object(const std::string& key) const {
    return LineReader(Typed(key, JsonValue::Type::kObject), where_ + ": '" + key + "'");
  }

 private:
  const JsonValue& object_;
  std::string where_;
};

TrialsRun ReadRun(const LineReader& r) {
  if (r.String("type") != "trials_run") r.Fail("type", "the first line must be the run (\"trials_run\")");
  const std::size_t format = r.Count("format");
  if (format != static_cast<std::size_t>(kTrialsFileFormat)) {
    r.Fail("format", "this ringtoss reads format " + std::to_string(kTrialsFileFormat) + ", got " +
                         std::to_string(format));
  }
  TrialsRun run;
  run.count = r.Count("trials");
  if (run.count < 1 || run.count > static_cast<std::size_t>(kMaxTrials)) {
    r.Fail("trials", "expected 1.." + std::to_string(kMaxTrials) + ", got " + std::to_string(run.count));
  }
  run.seed = r.Count("seed");
  const LineReader band = r.Object("band");
  run.band = {.min_distance_m = band.Finite("min_distance_m"),
              .max_distance_m = band.Finite("max_distance_m"),
              .min_azimuth_rad = band.Finite("min_azimuth_rad"),
              .max_azimuth_rad = band.Finite("max_azimuth_rad")};
  const std::string grasp = r.String("grasp");
  if (grasp != "ideal" && grasp != "real") r.Fail("grasp", "expected \"ideal\" or \"real\", got \"" + grasp + "\"");
  run.ideal_grasp = grasp == "ideal";
  run.game = r.String("game");
  run.scene = r.String("scene");
  run.setup_fingerprint = r.String("setup_fingerprint");
  if (r.Has("perturb")) {
    const LineReader perturb = r.Object("perturb");
    for (const PerturbKeyInfo& info : PerturbKeys()) {
      if (!perturb.Has(info.name)) continue;
      const double sigma = perturb.Finite(info.name);
      if (sigma < 0.0 || sigma > info.max_sigma) {
        perturb.Fail(info.name, "expected a sigma 0 .. " + ShortestText(info.max_sigma) + ", got " + ShortestText(sigma));
      }
      run.perturb.sigma[info.key] = sigma;
    }
  }
  return run;
}

TrialStatus ParseStatus(const LineReader& r) {
  const std::string name = r.String("status");
  for (TrialStatus s : {TrialStatus::kRan, TrialStatus::kPlanFailed, TrialStatus::kSimulationFailed}) {
    if (name == TrialStatusName(s)) return s;
  }
  r.Fail("status", "unknown status \"" + name + "\"");
}

MissCode ParseMissCode(const LineReader& r) {
  const std::string name = r.String("miss_code");
  for (MissCode c : AllMissCodes()) {
    if (name == MissCodeName(c)) return c;
  }
  r.Fail("miss_code", "unknown code \"" + name + "\"");
}

std::pair<std::size_t, TrialRecord> ReadTrial(const LineReader& r, const TrialsRun& run) {
  if (r.String("type") != "trial") r.Fail("type", "expected \"trial\"");
  const std::size_t number = r.Count("trial");
  if (number < 1 || number > run.count) {
    r.Fail("trial", "expected 1.." + std::to_string(run.count) + " (the run's trials), got " + std::to_string(number));
  }
  TrialRecord t;
  t.done = true;
  const LineReader target = r.Object("target");
  t.offset = {target.Finite("distance_m"), target.Finite("azimuth_rad")};
  if (r.Has("perturbation")) {
    const LineReader p = r.Object("perturbation");
    t.perturbation.release_delay_s = p.Finite("release_delay_s");
    const Eigen::VectorXd offset = p.Numbers("target_offset_m");
    if (offset.size() != 2) p.Fail("target_offset_m", "expected 2 numbers");
    t.perturbation.target_offset_m = offset;
    t.perturbation.mass_factor = p.Finite("mass_factor");
    t.perturbation.friction_factor = p.Finite("friction_factor");
    t.perturbation.grip_force_factor = p.Finite("grip_force_factor");
    t.perturbation.joint_offset_rad = p.Numbers("joint_offset_rad");
  }
  TossTrialResult& x = t.result;
  x.status = ParseStatus(r);
  const JsonValue& error = r.Get("error");
  x.error = error.is_null() ? "" : r.String("error");
  x.strategy = r.String("strategy");
  x.grasp_style = r.String("grasp_style");
  x.planned_landing_error_m = r.Number("planned_landing_error_m");
  x.planned_release_time_s = r.Finite("planned_release_time_s");
  x.planned_release_position_m = r.Vector("planned_release_position_m");
  x.planned_release_velocity_mps = r.Vector("planned_release_velocity_mps");
  x.throw_joint_acceleration_rad_s2 = r.Finite("throw_joint_acceleration_rad_s2");
  x.throw_travel_rad = r.Finite("throw_travel_rad");
  x.min_clearance_m = r.Number("clearance_m");
  x.released = r.Bool("released");
  x.release_time_s = r.Finite("release_time_s");
  x.release_position_m = r.Vector("release_position_m");
  x.release_velocity_mps = r.Vector("release_velocity_mps");
  if (const JsonValue& p = r.Get("landing_point_m"); !p.is_null()) x.landing_point_m = r.Vector("landing_point_m");
  x.landing_error_m = r.Number("landing_error_m");
  x.on_target = r.Bool("on_target");
  x.success = r.Bool("success");
  x.robot_scene_contact = r.Bool("robot_scene_contact");
  x.robot_self_contact = r.Bool("robot_self_contact");
  x.max_robot_scene_force_N = r.Finite("max_robot_scene_force_N");
  x.max_slip_m = r.Finite("max_slip_m");
  x.max_slip_rotation_rad = r.Finite("max_slip_rotation_rad");
  x.robot_touched_after_release = r.Bool("robot_touched_after_release");
  x.dropped_early = r.Bool("dropped_early");
  x.rested = r.Bool("rested");
  const LineReader pose = r.Object("final_pose");
  x.final_position_m = pose.Vector("xyz_m");
  x.final_rpy_rad = pose.Vector("rpy_rad");
  x.target_reason = r.String("target_reason");
  x.miss_code = ParseMissCode(r);
  x.miss_reason = r.String("miss_reason");
  return {number - 1, std::move(t)};
}

// ", \"perturb\": {\"KEY\": SIGMA, ...}", or nothing for no perturbation.
std::string PerturbSpecJson(const PerturbSpec& spec) {
  if (spec.empty()) return "";
  std::string text = ", \"perturb\": {";
  for (const auto& [key, sigma] : spec.sigma) {
    if (text.back() != '{') text += ", ";
    text += JsonQuote(Info(key).name) + ": " + Num(sigma);
  }
  return text + "}";
}

bool SameResult(const TrialRecord& a, const TrialRecord& b) {
  return TrialJson(0, a, Eigen::Vector3d::Zero()) == TrialJson(0, b, Eigen::Vector3d::Zero());
}

std::string RunDifference(const TrialsRun& a, const TrialsRun& b) {
  if (a.count != b.count) return "trials " + std::to_string(a.count) + " and " + std::to_string(b.count);
  if (a.seed != b.seed) return "seed " + std::to_string(a.seed) + " and " + std::to_string(b.seed);
  if (a.game != b.game) return "game " + a.game + " and " + b.game;
  if (a.ideal_grasp != b.ideal_grasp) return "grasp";
  if (PerturbSpecText(a.perturb) != PerturbSpecText(b.perturb)) {
    return "perturb '" + PerturbSpecText(a.perturb) + "' and '" + PerturbSpecText(b.perturb) + "'";
  }
  if (a.setup_fingerprint == b.setup_fingerprint) return "band";
  return "scene or setup (" + a.scene + " fingerprint " + a.setup_fingerprint + " and " + b.scene + " fingerprint " +
         b.setup_fingerprint + ")";
}

}  // namespace

bool operator==(const TrialsRun& a, const TrialsRun& b) {
  // Not the scene's path: shards on other machines may keep the project elsewhere (the file's
  // bytes are in the fingerprint).
  TrialsRun b_here = b;
  b_here.scene = a.scene;
  return TrialsRunJson(a) == TrialsRunJson(b_here);
}

std::string TrialsSetupFingerprint(const Scene& scene, const TossTrialSetup& setup) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  std::error_code ec;
  if (!scene.source_path.empty() && std::filesystem::is_regular_file(scene.source_path, ec)) {
    Mix(hash, ReadFileText(scene.source_path, kMaxSceneFileBytes, "the scene file"));
  }
  Mix(hash, GameName(scene.game));
  Mix(hash, PoseWords(scene.ring.X_WRing) + PoseWords(scene.peg.X_WCylinder) + PoseWords(scene.platform.X_WBox) +
                PoseWords(scene.robot.X_WBase));
  Mix(hash, ShortestText(scene.gravity_W.x()) + ShortestText(scene.gravity_W.y()) + ShortestText(scene.gravity_W.z()));
  const PhysicsSettings& p = setup.world.physics;
  std::ostringstream physics;
  const SimulationSettings& simulation = scene.simulation;
  physics << ShortestText(simulation.time_step_s) << ' ' << p.solver_iterations << ' ' << ShortestText(p.residual_threshold)
          << ' ' << p.ring_segments << ' ' << p.direct_contact_solver << ' ' << ControlModeName(p.control) << ' '
          << ShortestText(p.control_frequency_rad_s) << ' ' << ShortestText(p.control_damping_ratio) << ' '
          << ShortestText(simulation.gripper_speed_mps) << ' ' << ShortestText(simulation.gripper_open_speed_mps) << ' '
          << ShortestText(p.finger_stiffness_N_per_m) << ' ' << ShortestText(p.finger_damping_Ns_per_m);
  Mix(hash, physics.str());
  for (const auto& [body, f] : setup.world.friction_overrides) {
    Mix(hash, body.name() + " " + ShortestText(f.friction) + " " +
                  (f.spinning_m ? ShortestText(*f.spinning_m) : "-") + " " +
                  (f.rolling_m ? ShortestText(*f.rolling_m) : "-"));
  }
  Mix(hash, setup.gripper_force_N ? ShortestText(*setup.gripper_force_N) : "scene");
  const TossPlanOptions& o = setup.plan;
  std::ostringstream plan;
  plan << ThrowStrategyName(o.strategy) << ' ' << (o.grasp_style ? GraspStyleName(*o.grasp_style) : "auto") << ' '
       << o.circular.joint_name << ' ' << (o.circular.travel_rad ? ShortestText(*o.circular.travel_rad) : "default")
       << ' ' << o.ignore_limits << ' ' << ShortestText(o.min_clearance_m) << ' ' << ShortestText(simulation.time_step_s)
       << ' ' << ShortestText(simulation.gripper_speed_mps) << ' ' << ShortestText(simulation.gripper_open_speed_mps) << ' '
       << setup.execution.ideal_grasp;
  Mix(hash, plan.str());
  if (setup.robust) Mix(hash, "robust");  // only then: the fingerprints of runs before it are kept
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string TrialsRunJson(const TrialsRun& run) {
  return "{\"type\": \"trials_run\", \"format\": " + std::to_string(kTrialsFileFormat) +
         ", \"trials\": " + std::to_string(run.count) + ", \"seed\": " + std::to_string(run.seed) +
         ", \"band\": {\"min_distance_m\": " + Num(run.band.min_distance_m) +
         ", \"max_distance_m\": " + Num(run.band.max_distance_m) + ", \"min_azimuth_rad\": " +
         Num(run.band.min_azimuth_rad) + ", \"max_azimuth_rad\": " + Num(run.band.max_azimuth_rad) +
         "}, \"grasp\": " + (run.ideal_grasp ? "\"ideal\"" : "\"real\"") + ", \"game\": " + JsonQuote(run.game) +
         ", \"scene\": " + JsonQuote(run.scene) + ", \"setup_fingerprint\": " + JsonQuote(run.setup_fingerprint) +
         PerturbSpecJson(run.perturb) + "}";
}

std::string TrialJson(std::size_t index, const TrialRecord& t, const Eigen::Vector3d& p_WTarget,
                      const std::string& members) {
  const TossTrialResult& x = t.result;
  std::string s = "{\"type\": \"trial\", \"trial\": " + std::to_string(index + 1) + members;
  s += ", \"target\": {\"distance_m\": " + Num(t.offset.distance_m) + ", \"azimuth_rad\": " + Num(t.offset.azimuth_rad) +
       ", \"position_m\": " + Vec(p_WTarget) + "}";
  if (!t.perturbation.identity()) {
    const Perturbation& p = t.perturbation;
    s += ", \"perturbation\": {\"release_delay_s\": " + Num(p.release_delay_s) +
         ", \"target_offset_m\": " + JsonArray(p.target_offset_m) + ", \"mass_factor\": " + Num(p.mass_factor) +
         ", \"friction_factor\": " + Num(p.friction_factor) + ", \"grip_force_factor\": " +
         Num(p.grip_force_factor) + ", \"joint_offset_rad\": " + JsonArray(p.joint_offset_rad) + "}";
  }
  s += ", \"status\": " + JsonQuote(TrialStatusName(x.status));
  s += ", \"error\": " + (x.error.empty() ? std::string("null") : JsonQuote(x.error));
  s += ", \"strategy\": " + JsonQuote(x.strategy) + ", \"grasp_style\": " + JsonQuote(x.grasp_style);
  s += ", \"planned_landing_error_m\": " + Num(x.planned_landing_error_m);
  s += ", \"planned_release_time_s\": " + Num(x.planned_release_time_s);
  s += ", \"planned_release_position_m\": " + Vec(x.planned_release_position_m);
  s += ", \"planned_release_velocity_mps\": " + Vec(x.planned_release_velocity_mps);
  s += ", \"throw_joint_acceleration_rad_s2\": " + Num(x.throw_joint_acceleration_rad_s2);
  s += ", \"throw_travel_rad\": " + Num(x.throw_travel_rad);
  s += ", \"clearance_m\": " + Num(x.min_clearance_m);
  s += ", \"released\": " + Bool(x.released);
  s += ", \"release_time_s\": " + Num(x.release_time_s);
  s += ", \"release_position_m\": " + Vec(x.release_position_m);
  s += ", \"release_velocity_mps\": " + Vec(x.release_velocity_mps);
  s += ", \"landing_point_m\": " + (x.landing_point_m ? Vec(*x.landing_point_m) : std::string("null"));
  s += ", \"landing_error_m\": " + Num(x.landing_error_m);
  s += ", \"on_target\": " + Bool(x.on_target);
  s += ", \"success\": " + Bool(x.success);
  s += ", \"robot_scene_contact\": " + Bool(x.robot_scene_contact);
  s += ", \"robot_self_contact\": " + Bool(x.robot_self_contact);
  s += ", \"max_robot_scene_force_N\": " + Num(x.max_robot_scene_force_N);
  s += ", \"max_slip_m\": " + Num(x.max_slip_m);
  s += ", \"max_slip_rotation_rad\": " + Num(x.max_slip_rotation_rad);
  s += ", \"robot_touched_after_release\": " + Bool(x.robot_touched_after_release);
  s += ", \"dropped_early\": " + Bool(x.dropped_early);
  s += ", \"rested\": " + Bool(x.rested);
  s += ", \"final_pose\": {\"xyz_m\": " + Vec(x.final_position_m) + ", \"rpy_rad\": " + Vec(x.final_rpy_rad) + "}";
  s += ", \"target_reason\": " + JsonQuote(x.target_reason);
  s += ", \"miss_code\": " + JsonQuote(MissCodeName(x.miss_code));
  s += ", \"miss_reason\": " + JsonQuote(x.miss_reason);
  return s + "}";
}

TrialsFile ReadTrialsFile(const std::filesystem::path& path) {
  const std::string text = ReadFileText(path, kMaxTrialsFileBytes, "the trials file");
  TrialsFile file;
  file.path = path;
  std::size_t begin = 0;
  int line_number = 0;
  bool have_run = false;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      file.torn_tail = true;  // the line a kill cut short
      break;
    }
    ++line_number;
    const std::string where = path.string() + ":" + std::to_string(line_number);
    const std::string_view line(text.data() + begin, end - begin);
    JsonValue value;
    try {
      value = ParseJson(line, path.string());
    } catch (const InputError& e) {
      throw InputError(where, e.message());
    }
    const LineReader reader(value, where);
    if (!have_run) {
      file.run = ReadRun(reader);
      have_run = true;
    } else {
      auto [index, record] = ReadTrial(reader, file.run);
      if (file.trials.contains(index)) {
        throw InputError(where, "trial " + std::to_string(index + 1) + " is in the file twice");
      }
      file.trials.emplace(index, std::move(record));
    }
    begin = end + 1;
    file.complete_bytes = begin;
  }
  if (!have_run) throw InputError(path.string(), "no run line: not a trials file, or empty");
  return file;
}

TrialsResult MergeTrialsFiles(const std::vector<TrialsFile>& files) {
  if (files.empty()) throw InputError("merge needs at least one trials file");
  const TrialsRun& run = files.front().run;
  TrialsResult result;
  result.seed = run.seed;
  result.band = run.band;
  result.ideal_grasp = run.ideal_grasp;
  result.perturb = run.perturb;
  result.trials.resize(run.count);
  std::vector<const TrialsFile*> from(run.count, nullptr);
  for (std::size_t i = 0; i < run.count; ++i) result.trials[i].offset = DrawTrialOffset(run.band, run.seed, i);
  for (const TrialsFile& file : files) {
    if (!(file.run == run)) {
      throw InputError(file.path.string(), "not the same run as " + files.front().path.string() + ": " +
                                               RunDifference(run, file.run) + " differ");
    }
    for (const auto& [index, record] : file.trials) {
      if (from[index] != nullptr) {
        if (!SameResult(result.trials[index], record)) {
          throw InputError(file.path.string(), "trial " + std::to_string(index + 1) + " differs from the one in " +
                                                   from[index]->path.string());
        }
        continue;
      }
      if (record.offset.distance_m != result.trials[index].offset.distance_m ||
          record.offset.azimuth_rad != result.trials[index].offset.azimuth_rad) {
        throw InputError(file.path.string(), "trial " + std::to_string(index + 1) +
                                                 "'s target is not the one the run's seed draws");
      }
      result.trials[index] = record;
      from[index] = &file;
    }
  }
  result.cancelled = false;
  for (const TrialRecord& t : result.trials) result.cancelled = result.cancelled || !t.done;
  return result;
}

TrialsFileAppender::TrialsFileAppender(const std::filesystem::path& path, const TrialsRun& run,
                                       const TrialsFile* resume_from)
    : path_(path) {
  if (resume_from != nullptr && !(resume_from->run == run)) {
    throw InputError(path.string(), "holds another run: " + RunDifference(resume_from->run, run) + " differ");
  }
  fd_ = ::open(path.c_str(), resume_from ? O_WRONLY : (O_WRONLY | O_CREAT | O_TRUNC), 0644);
  if (fd_ < 0) throw InputError(path.string(), std::string("cannot write the trials file: ") + std::strerror(errno));
  if (resume_from != nullptr) {
    // Cut a torn last line off, then append after the whole ones.
    if (::ftruncate(fd_, static_cast<off_t>(resume_from->complete_bytes)) != 0 ||
        ::lseek(fd_, 0, SEEK_END) < 0) {
      const std::string reason = std::strerror(errno);
      ::close(fd_);
      throw InputError(path.string(), "cannot resume the trials file: " + reason);
    }
  } else {
    try {
      Append(TrialsRunJson(run));
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
}

TrialsFileAppender::~TrialsFileAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialsFileAppender::Append(const std::string& line) {
  const std::string text = line + "\n";
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(path_.string(), std::string("cannot write the trials file: ") + std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0 && errno != EINVAL) {  // EINVAL: a pipe or /dev/null, which cannot sync
    throw InputError(path_.string(), std::string("cannot write the trials file: ") + std::strerror(errno));
  }
}

}  // namespace ringtoss
