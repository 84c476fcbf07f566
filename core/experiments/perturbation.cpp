#include "core/experiments/perturbation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/experiments/trial_random.h"
#include "core/physics/toss_roles.h"
#include "core/scene/robot_roles.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// How many standard normals a key draws.
std::size_t DrawCount(PerturbKey key, std::size_t n_arm_joints) {
  switch (key) {
    case PerturbKey::kPegMm:
      return 2;
    case PerturbKey::kJointOffsetMrad:
      return n_arm_joints;
    default:
      return 1;
  }
}

// Key `key`'s own stream for the trial: apart from the trial's target draws (TrialGenerator) and
// from every other key's.
std::mt19937_64 KeyGenerator(std::uint64_t seed, std::size_t index, PerturbKey key) {
  constexpr std::uint64_t kPerturbStream = 0x7065727475726221ULL;  // "perturb!"
  const std::uint64_t key_seed = SplitMix64(seed ^ (kPerturbStream + static_cast<std::uint64_t>(key)));
  return std::mt19937_64(SplitMix64(key_seed ^ static_cast<std::uint64_t>(index)));
}

}  // namespace

double FingerEffortLimit_N(const RobotModel& robot, const Scene& scene) {
  double limit = std::numeric_limits<double>::infinity();
  for (const FingerRole& finger : ResolveRobotRoles(robot, scene.robot.roles).fingers) {
    limit = std::min(limit, robot.joints()[finger.joint].limits.effort);
  }
  return limit;
}

const std::vector<PerturbKeyInfo>& PerturbKeys() {
  // Fractions at most 33 %: 1 - 3 sigma stays positive.
  static const std::vector<PerturbKeyInfo> kKeys = {
      {PerturbKey::kReleaseDelayMs, "release_delay_ms", 50.0,
       "the fingers' open command late by this (negative: early), ms"},
      {PerturbKey::kPegMm, "peg_mm", 100.0,
       "the target (peg; ring in peg_into_ring) moved after planning, in world x and y, mm each"},
      {PerturbKey::kMassPct, "mass_pct", 33.0, "the thrown object's mass x (1 + pct/100)"},
      {PerturbKey::kFrictionPct, "friction_pct", 33.0,
       "the thrown object's sliding friction x (1 + pct/100), so every contact of it"},
      {PerturbKey::kGripPct, "grip_pct", 33.0,
       "the fingers' force limit x (1 + pct/100), capped at their effort limit"},
      {PerturbKey::kJointOffsetMrad, "joint_offset_mrad", 50.0,
       "a constant bias on the controller's reference, each arm joint its own, mrad"},
  };
  return kKeys;
}

const PerturbKeyInfo& Info(PerturbKey key) {
  for (const PerturbKeyInfo& info : PerturbKeys()) {
    if (info.key == key) return info;
  }
  return PerturbKeys().front();
}

PerturbSpec ParsePerturbSpec(const std::string& text) {
  std::string known;
  for (const PerturbKeyInfo& info : PerturbKeys()) {
    if (!known.empty()) known += ", ";
    known += info.name;
  }
  if (text.empty()) throw InputError("--perturb: expected KEY=SIGMA,... (keys: " + known + ")");
  PerturbSpec spec;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string part = text.substr(begin, comma - begin);
    begin = comma + 1;
    const std::size_t equals = part.find('=');
    if (equals == std::string::npos) {
      throw InputError("--perturb: '" + part + "' is not KEY=SIGMA (keys: " + known + ")");
    }
    const std::string name = part.substr(0, equals);
    const std::string number = part.substr(equals + 1);
    const PerturbKeyInfo* info = nullptr;
    for (const PerturbKeyInfo& i : PerturbKeys()) {
      if (name == i.name) info = &i;
    }
    if (info == nullptr) throw InputError("--perturb: unknown key '" + name + "' (keys: " + known + ")");
    if (spec.sigma.contains(info->key)) throw InputError("--perturb: " + name + " given twice");
    double sigma = 0.0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), sigma);
    if (number.empty() || ec != std::errc() || ptr != number.data() + number.size() || !std::isfinite(sigma)) {
      throw InputError("--perturb: " + name + "'s sigma must be a number, got '" + number + "'");
    }
    if (sigma < 0.0 || sigma > info->max_sigma) {
      throw InputError("--perturb: " + name + "'s sigma must be 0 .. " + ShortestText(info->max_sigma) + ", got " +
                       ShortestText(sigma));
    }
    spec.sigma[info->key] = sigma;
    if (comma == text.size()) break;
  }
  return spec;
}

std::string PerturbSpecText(const PerturbSpec& spec) {
  std::string text;
  for (const auto& [key, sigma] : spec.sigma) {
    if (!text.empty()) text += ",";
    text += Info(key).name;
    text += '=';
    text += ShortestText(sigma);
  }
  return text;
}

bool Perturbation::identity() const {
  return release_delay_s == 0.0 && target_offset_m.isZero(0.0) && mass_factor == 1.0 && friction_factor == 1.0 &&
         grip_force_factor == 1.0 && (joint_offset_rad.size() == 0 || joint_offset_rad.isZero(0.0));
}

Perturbation DrawPerturbation(const PerturbSpec& spec, std::uint64_t seed, std::size_t index,
                              std::size_t n_arm_joints) {
  Perturbation p;
  for (const auto& [key, sigma] : spec.sigma) {
    std::mt19937_64 generator = KeyGenerator(seed, index, key);
    Eigen::VectorXd z(static_cast<Eigen::Index>(DrawCount(key, n_arm_joints)));
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      z(i) = std::clamp(NormalDraw(generator), -kPerturbCut_sigma, kPerturbCut_sigma);
    }
    const Eigen::VectorXd x = sigma * z;
    switch (key) {
      case PerturbKey::kReleaseDelayMs:
        p.release_delay_s = 1e-3 * x(0);
        break;
      case PerturbKey::kPegMm:
        p.target_offset_m = 1e-3 * x.head<2>();
        break;
      case PerturbKey::kMassPct:
        p.mass_factor = 1.0 + 0.01 * x(0);
        break;
      case PerturbKey::kFrictionPct:
        p.friction_factor = 1.0 + 0.01 * x(0);
        break;
      case PerturbKey::kGripPct:
        p.grip_force_factor = 1.0 + 0.01 * x(0);
        break;
      case PerturbKey::kJointOffsetMrad:
        p.joint_offset_rad = 1e-3 * x;
        break;
    }
  }
  return p;
}

std::vector<double> PerturbationValues(PerturbKey key, const Perturbation& p) {
  switch (key) {
    case PerturbKey::kReleaseDelayMs:
      return {1e3 * p.release_delay_s};
    case PerturbKey::kPegMm:
      return {1e3 * p.target_offset_m.x(), 1e3 * p.target_offset_m.y()};
    case PerturbKey::kMassPct:
      return {100.0 * (p.mass_factor - 1.0)};
    case PerturbKey::kFrictionPct:
      return {100.0 * (p.friction_factor - 1.0)};
    case PerturbKey::kGripPct:
      return {100.0 * (p.grip_force_factor - 1.0)};
    case PerturbKey::kJointOffsetMrad: {
      std::vector<double> values;
      for (Eigen::Index i = 0; i < p.joint_offset_rad.size(); ++i) values.push_back(1e3 * p.joint_offset_rad(i));
      return values;
    }
  }
  return {};
}

double PerturbationSize(PerturbKey key, const Perturbation& p, const PerturbSpec& spec) {
  const auto found = spec.sigma.find(key);
  if (found == spec.sigma.end() || !(found->second > 0.0)) return 0.0;
  const std::vector<double> values = PerturbationValues(key, p);
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += (v / found->second) * (v / found->second);
  return std::sqrt(sum / static_cast<double>(values.size()));
}

void PerturbWorld(const Perturbation& p, const RobotModel& robot, Scene& scene, WorldSetup& world,
                  std::optional<double>& gripper_force_N) {
  const bool peg_game = scene.game == Game::kPegIntoRing;
  Eigen::Isometry3d& X_WTarget = peg_game ? scene.ring.X_WRing : scene.peg.X_WCylinder;
  X_WTarget.translation().x() += p.target_offset_m.x();
  X_WTarget.translation().y() += p.target_offset_m.y();
  (peg_game ? scene.peg.mass_kg : scene.ring.mass_kg) *= p.mass_factor;
  const SceneBody thrown = RolesOf(scene.game).thrown;
  if (auto override = world.friction_overrides.find(thrown); override != world.friction_overrides.end()) {
    override->second.friction *= p.friction_factor;
  } else {
    (peg_game ? scene.peg.friction : scene.ring.friction) *= p.friction_factor;
  }
  if (p.grip_force_factor != 1.0) {
    const double base_N = gripper_force_N.value_or(scene.robot.gripper_force_limit_N);
    gripper_force_N = std::min(base_N * p.grip_force_factor, FingerEffortLimit_N(robot, scene));
  }
}

TossPlan PerturbPlan(const TossPlan& plan, const RobotModel& robot, const Perturbation& p) {
  TossPlan out = plan;
  const Eigen::Index n = static_cast<Eigen::Index>(plan.joint_names.size());
  if (p.joint_offset_rad.size() != 0) {
    if (p.joint_offset_rad.size() != 1 && p.joint_offset_rad.size() != n) {
      throw InputError("a joint offset needs 1 or " + std::to_string(n) + " values (the plan's arm joints), got " +
                       std::to_string(p.joint_offset_rad.size()));
    }
    const Eigen::VectorXd offset =
        p.joint_offset_rad.size() == 1 ? Eigen::VectorXd::Constant(n, p.joint_offset_rad(0)) : p.joint_offset_rad;
    for (TrajectoryKnot& k : out.knots) k.q += offset;
  }
  if (p.release_delay_s != 0.0) {
    const double t_command_s = plan.release_command_time_s + p.release_delay_s;
    if (!(t_command_s > 0.0) || !(t_command_s < plan.end_time_s)) {
      throw InputError("a release delay of " + ShortestText(1e3 * p.release_delay_s) +
                       " ms moves the open command outside the plan");
    }
    // The command's knot keeps its motion, without the command.
    bool found = false;
    for (TrajectoryKnot& k : out.knots) {
      if (!found && std::abs(k.t_s - plan.release_command_time_s) < 1e-12 && std::isfinite(k.gripper_width_m)) {
        k.gripper_width_m = std::numeric_limits<double>::quiet_NaN();
        found = true;
      }
    }
    if (!found) throw InputError("the plan has no open command at its release_command_time_s");
    const auto at = std::lower_bound(out.knots.begin(), out.knots.end(), t_command_s - 1e-12,
                                     [](const TrajectoryKnot& k, double t) { return k.t_s < t; });
    if (at != out.knots.end() && std::abs(at->t_s - t_command_s) < 1e-12) {
      at->gripper_width_m = plan.grasp.open_width_m;
    } else {
      const JointSample s = JointTrajectory(robot, out.joint_names, out.knots).Sample(t_command_s);
      TrajectoryKnot k;
      k.t_s = t_command_s;
      k.q = s.q;
      k.qd = s.qd;
      k.qdd = s.qdd;
      k.gripper_width_m = plan.grasp.open_width_m;
      out.knots.insert(at, std::move(k));
    }
    out.release_command_time_s = t_command_s;
    out.release_time_s = plan.release_time_s + p.release_delay_s;
  }
  return out;
}

}  // namespace ringtoss
