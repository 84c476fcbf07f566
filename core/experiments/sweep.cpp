#include "core/experiments/sweep.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "core/scene/robot_roles.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

bool IsTargetParameter(SweepParameter p, Game game) {
  switch (p) {
    case SweepParameter::kPegDistance:
    case SweepParameter::kPegAzimuthDeg:
      return game == Game::kRingOverPeg;
    case SweepParameter::kRingDistance:
    case SweepParameter::kRingAzimuthDeg:
      return game == Game::kPegIntoRing;
    default:
      return true;
  }
}

std::optional<double> ParseFinite(const std::string& word) {
  double value = 0.0;
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<RingProfile> ParseProfile(const std::string& word) {
  for (RingProfile p : {RingProfile::kRound, RingProfile::kFlat, RingProfile::kDented}) {
    if (word == RingProfileName(p)) return p;
  }
  return std::nullopt;
}

// The range every scene shares: [lo, hi], lo excluded when open_lo.
struct Range {
  double lo, hi;
  bool open_lo;
};

Range RangeOf(SweepParameter p) {
  switch (p) {
    case SweepParameter::kFriction:
      return {0.0, 100.0, false};
    case SweepParameter::kGripForce:
      return {0.0, 1e6, true};  // the fingers' effort limit is checked with the robot
    case SweepParameter::kTravelDeg:
      return {0.0, 720.0, true};
    case SweepParameter::kTimeStep:
      return {0.0, 0.01, true};
    case SweepParameter::kPegDistance:
    case SweepParameter::kRingDistance:
      return {0.0, 5.0, true};
    case SweepParameter::kPegAzimuthDeg:
    case SweepParameter::kRingAzimuthDeg:
      return {-360.0, 360.0, false};
    case SweepParameter::kReleaseDelayMs:
    case SweepParameter::kJointOffsetMrad:
      return {-150.0, 150.0, false};
    case SweepParameter::kPegMm:
      return {-300.0, 300.0, false};
    case SweepParameter::kMassPct:
    case SweepParameter::kFrictionPct:
    case SweepParameter::kGripPct:
      return {-100.0, 100.0, true};  // the factor stays > 0
    case SweepParameter::kProfile:
      break;
  }
  return {0.0, 0.0, false};
}

void CheckRange(SweepParameter p, double value, const std::string& where) {
  const Range r = RangeOf(p);
  if (!std::isfinite(value) || (r.open_lo ? !(value > r.lo) : !(value >= r.lo)) || !(value <= r.hi)) {
    std::ostringstream m;
    m << where << Info(p).name << " must be " << (r.open_lo ? "> " : ">= ") << ShortestText(r.lo) << " and <= "
      << ShortestText(r.hi) << (*Info(p).unit ? std::string(" ") + Info(p).unit : std::string()) << ", got "
      << ShortestText(value);
    throw InputError(m.str());
  }
}

}  // namespace

const std::vector<SweepParameterInfo>& SweepParameters() {
  static const std::vector<SweepParameterInfo> kParameters = {
      {SweepParameter::kFriction, "friction", "",
       "the fingers' sliding friction (as 'set friction robot MU'); times the ring's (1): the ring-pad contact's"},
      {SweepParameter::kGripForce, "grip_force", "N", "the fingers' force limit (as 'set gripper force N')"},
      {SweepParameter::kTravelDeg, "travel_deg", "deg",
       "the circular throw's joint travel (as 'plan --travel DEG'); less travel, larger acceleration"},
      {SweepParameter::kProfile, "profile", "", "the ring's cross-section: round, flat or dented"},
      {SweepParameter::kTimeStep, "time_step", "s", "the physics and plan time step (as 'set timestep S')"},
      {SweepParameter::kPegDistance, "peg_distance", "m",
       "the peg's horizontal distance from the robot base, along its current direction"},
      {SweepParameter::kPegAzimuthDeg, "peg_azimuth_deg", "deg",
       "the peg's azimuth about the robot base (from world x towards y), its distance kept"},
      {SweepParameter::kRingDistance, "ring_distance", "m",
       "game peg_into_ring: the ring's horizontal distance from the base, along its current direction"},
      {SweepParameter::kRingAzimuthDeg, "ring_azimuth_deg", "deg",
       "game peg_into_ring: the ring's azimuth about the base, its distance kept"},
      {SweepParameter::kReleaseDelayMs, "release_delay_ms", "ms",
       "after planning: the fingers' open command late by this (negative: early)"},
      {SweepParameter::kPegMm, "peg_mm", "mm",
       "after planning: the target moved away from the robot base by this (negative: towards it)"},
      {SweepParameter::kMassPct, "mass_pct", "%", "after planning: the thrown object's mass x (1 + pct/100)"},
      {SweepParameter::kFrictionPct, "friction_pct", "%",
       "after planning: the thrown object's sliding friction x (1 + pct/100)"},
      {SweepParameter::kGripPct, "grip_pct", "%",
       "after planning: the fingers' force limit x (1 + pct/100), capped at their effort limit"},
      {SweepParameter::kJointOffsetMrad, "joint_offset_mrad", "mrad",
       "after planning: every arm joint's controller reference biased by this"},
  };
  return kParameters;
}

const SweepParameterInfo& Info(SweepParameter parameter) {
  for (const SweepParameterInfo& info : SweepParameters()) {
    if (info.parameter == parameter) return info;
  }
  return SweepParameters().front();
}

SweepParameter ParseSweepParameter(const std::string& name) {
  std::string known;
  for (const SweepParameterInfo& info : SweepParameters()) {
    if (name == info.name) return info.parameter;
    known += known.empty() ? "" : ", ";
    known += info.name;
  }
  throw InputError("unknown sweep parameter '" + name + "' (known: " + known + ")");
}

std::string SweepValueText(SweepParameter parameter, const SweepValue& value) {
  if (parameter == SweepParameter::kProfile) return value.profile ? RingProfileName(*value.profile) : "?";
  char buffer[400];  // the shortest fixed text that reads back as the value: 0.0005, not 5e-04
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value.number, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

std::vector<SweepValue> ParseSweepValues(SweepParameter parameter, const std::vector<std::string>& words) {
  if (words.empty()) throw InputError(std::string(Info(parameter).name) + ": no values given");
  if (words.size() > static_cast<std::size_t>(kMaxSweepValues)) {
    throw InputError("at most " + std::to_string(kMaxSweepValues) + " sweep values, got " + std::to_string(words.size()));
  }
  std::vector<SweepValue> values;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string where = "value " + std::to_string(i + 1) + " ('" + words[i] + "'): ";
    SweepValue value;
    if (parameter == SweepParameter::kProfile) {
      value.profile = ParseProfile(words[i]);
      if (!value.profile) throw InputError(where + "profile must be round, flat or dented");
    } else {
      const std::optional<double> number = ParseFinite(words[i]);
      if (!number) throw InputError(where + "expected a finite number for " + Info(parameter).name);
      CheckRange(parameter, *number, where);
      value.number = *number;
    }
    values.push_back(value);
  }
  return values;
}

std::vector<SweepValue> SweepRange(SweepParameter parameter, double from, double to, long long steps) {
  if (parameter == SweepParameter::kProfile) {
    throw InputError("profile takes names (round flat dented), not FROM TO --steps N");
  }
  if (steps < 2 || steps > kMaxSweepValues) {
    throw InputError("--steps must be 2.." + std::to_string(kMaxSweepValues) + " (FROM and TO both included), got " +
                     std::to_string(steps));
  }
  CheckRange(parameter, from, "FROM: ");
  CheckRange(parameter, to, "TO: ");
  std::vector<SweepValue> values;
  for (long long k = 0; k < steps; ++k) {
    SweepValue value;
    // The ends exactly as typed; between them from + k (to - from) / (steps - 1), rounded to 12
    // significant digits so that 0.1 .. 0.5 gives 0.3, not 0.30000000000000004.
    const double x = from + static_cast<double>(k) * (to - from) / static_cast<double>(steps - 1);
    char text[64];
    const auto written = std::to_chars(text, text + sizeof text, x, std::chars_format::general, 12);
    std::from_chars(text, written.ptr, value.number);
    if (k == 0) value.number = from;
    if (k == steps - 1) value.number = to;
    values.push_back(value);
  }
  return values;
}

std::vector<SweepValue> ParseSweepRange(SweepParameter parameter, const std::vector<std::string>& words,
                                        long long steps) {
  if (parameter == SweepParameter::kProfile) {
    throw InputError("profile takes names (round flat dented), not FROM TO --steps N");
  }
  if (words.size() != 2) {
    throw InputError("with --steps give FROM and TO (two values), got " + std::to_string(words.size()));
  }
  const std::vector<SweepValue> ends = ParseSweepValues(parameter, words);
  return SweepRange(parameter, ends[0].number, ends[1].number, steps);
}

void CheckSweepValue(SweepParameter parameter, const SweepValue& value, const Scene& scene, const RobotModel& robot) {
  if (!IsTargetParameter(parameter, scene.game)) {
    throw InputError(std::string(Info(parameter).name) + " moves the " +
                     (scene.game == Game::kPegIntoRing ? "peg" : "ring") + ", the thrown object in game " +
                     GameName(scene.game) + ": sweep " +
                     (scene.game == Game::kPegIntoRing ? "ring_distance or ring_azimuth_deg"
                                                       : "peg_distance or peg_azimuth_deg") +
                     " (the target) instead");
  }
  if (parameter == SweepParameter::kProfile) {
    if (!value.profile) throw InputError("profile: no profile given");
    return;
  }
  CheckRange(parameter, value.number, "");
  if (parameter == SweepParameter::kGripForce) {
    const double limit_N = FingerEffortLimit_N(robot, scene);
    if (value.number > limit_N) {
      throw InputError("grip_force must be <= " + ShortestText(limit_N) + " N (the fingers' effort limit), got " +
                       ShortestText(value.number));
    }
  }
  if (parameter == SweepParameter::kPegDistance || parameter == SweepParameter::kRingDistance ||
      parameter == SweepParameter::kPegAzimuthDeg || parameter == SweepParameter::kRingAzimuthDeg ||
      parameter == SweepParameter::kPegMm) {
    if (OffsetFromBase(scene, TargetPosition(scene)).distance_m < 1e-9) {
      throw InputError(std::string(Info(parameter).name) + ": the " + TargetObjectName(scene.game) +
                       " stands on the robot base's axis, so it has no direction to move along");
    }
  }
}

void ApplySweepValue(SweepParameter parameter, const SweepValue& value, Scene& scene, TossTrialSetup& setup) {
  switch (parameter) {
    case SweepParameter::kFriction: {
      FrictionOverride& robot = setup.world.friction_overrides[SceneBody::kRobot];
      robot.friction = value.number;  // spinning and rolling keep an earlier override
      break;
    }
    case SweepParameter::kGripForce:
      setup.gripper_force_N = value.number;
      break;
    case SweepParameter::kTravelDeg:
      setup.plan.circular.travel_rad = value.number * kRadPerDeg;
      break;
    case SweepParameter::kProfile:
      scene.ring.profile = *value.profile;
      break;
    case SweepParameter::kTimeStep:
      scene.simulation.time_step_s = value.number;
      break;
    case SweepParameter::kPegDistance:
    case SweepParameter::kRingDistance: {
      BaseOffset offset = OffsetFromBase(scene, TargetPosition(scene));
      offset.distance_m = value.number;
      MoveTarget(scene, offset);
      break;
    }
    case SweepParameter::kPegAzimuthDeg:
    case SweepParameter::kRingAzimuthDeg: {
      BaseOffset offset = OffsetFromBase(scene, TargetPosition(scene));
      offset.azimuth_rad = value.number * kRadPerDeg;
      MoveTarget(scene, offset);
      break;
    }
    case SweepParameter::kReleaseDelayMs:
      setup.perturbation.release_delay_s = 1e-3 * value.number;
      break;
    case SweepParameter::kPegMm: {
      const double azimuth_rad = OffsetFromBase(scene, TargetPosition(scene)).azimuth_rad;
      setup.perturbation.target_offset_m = 1e-3 * value.number * Eigen::Vector2d(std::cos(azimuth_rad), std::sin(azimuth_rad));
      break;
    }
    case SweepParameter::kMassPct:
      setup.perturbation.mass_factor = 1.0 + 0.01 * value.number;
      break;
    case SweepParameter::kFrictionPct:
      setup.perturbation.friction_factor = 1.0 + 0.01 * value.number;
      break;
    case SweepParameter::kGripPct:
      setup.perturbation.grip_force_factor = 1.0 + 0.01 * value.number;
      break;
    case SweepParameter::kJointOffsetMrad:
      setup.perturbation.joint_offset_rad = Eigen::VectorXd::Constant(1, 1e-3 * value.number);
      break;
  }
}

std::size_t SweepResult::completed() const {
  std::size_t n = 0;
  for (const SweepPoint& p : points) n += p.done ? 1 : 0;
  return n;
}

SweepResult RunSweep(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                     const TossTrialSetup& setup, SweepParameter parameter, const std::vector<SweepValue>& values,
                     const WorkControl& control) {
  for (const SweepValue& value : values) CheckSweepValue(parameter, value, scene, robot);
  SweepResult result;
  result.parameter = parameter;
  result.ideal_grasp = setup.execution.ideal_grasp;
  result.points.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) result.points[i].value = values[i];
  const ParallelOutcome outcome = ParallelFor(
      values.size(),
      [&](std::size_t i) {
        Scene point_scene = scene;
        TossTrialSetup point_setup = setup;
        ApplySweepValue(parameter, values[i], point_scene, point_setup);
        result.points[i].result = RunTossTrial(point_scene, robot, q_start, point_setup);
      },
      control);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (outcome.errors[i]) std::rethrow_exception(outcome.errors[i]);
    result.points[i].done = outcome.done[i] != 0;
  }
  result.cancelled = outcome.cancelled;
  return result;
}

BaseOffset OffsetFromBase(const Scene& scene, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d d = p_W - scene.robot.X_WBase.translation();
  return {std::hypot(d.x(), d.y()), std::atan2(d.y(), d.x())};
}

Eigen::Vector3d PointAtOffset(const Scene& scene, const Eigen::Vector3d& p_W, const BaseOffset& offset) {
  const Eigen::Vector3d base = scene.robot.X_WBase.translation();
  // cos(pi/2) is 6e-17, not 0: snap such roundoff so that a target put back at its own azimuth
  // (e.g. 90 deg) lands exactly where it was (a toss is that sensitive: README, Experiments).
  auto snap = [](double v) { return std::abs(v) < 1e-15 ? 0.0 : v; };
  return {base.x() + offset.distance_m * snap(std::cos(offset.azimuth_rad)),
          base.y() + offset.distance_m * snap(std::sin(offset.azimuth_rad)), p_W.z()};
}

Eigen::Vector3d TargetPosition(const Scene& scene) {
  return scene.game == Game::kPegIntoRing ? Eigen::Vector3d(scene.ring.X_WRing.translation())
                                          : Eigen::Vector3d(scene.peg.X_WCylinder.translation());
}

void MoveTarget(Scene& scene, const BaseOffset& offset) {
  Eigen::Isometry3d& X = scene.game == Game::kPegIntoRing ? scene.ring.X_WRing : scene.peg.X_WCylinder;
  X.translation() = PointAtOffset(scene, X.translation(), offset);
}

}  // namespace ringtoss
