#pragma once
// A parameter sweep: the same toss run once per value of one parameter, each in its own world,
// in parallel (ParallelFor); the results per value do not depend on the thread count.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/parallel/parallel_work.h"
#include "core/experiments/toss_trial.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace ringtoss {

enum class SweepParameter {
  kFriction,         // the fingers' sliding friction (set friction robot MU); x the ring's 1: the ring-pad contact's
  kGripForce,        // the fingers' force limit, N
  kTravelDeg,        // the circular throw's joint travel, deg (less travel: a larger acceleration)
  kProfile,          // the ring's cross-section: round | flat | dented
  kTimeStep,         // the physics (and plan) time step, s
  kPegDistance,      // the peg's horizontal distance from the robot base, m, along its current direction
  kPegAzimuthDeg,    // the peg's azimuth about the base (deg from the base's x axis), distance kept
  kRingDistance,     // peg_into_ring: the ring's distance from the base, m
  kRingAzimuthDeg,   // peg_into_ring: the ring's azimuth about the base, deg
  // The world's errors after planning (perturbation.h), each alone at the value given:
  kReleaseDelayMs,   // the open command late by this, ms (negative: early)
  kPegMm,            // the target moved away from the base by this, mm (negative: towards it)
  kMassPct,          // the thrown object's mass x (1 + pct/100)
  kFrictionPct,      // its sliding friction x (1 + pct/100)
  kGripPct,          // the fingers' force limit x (1 + pct/100)
  kJointOffsetMrad,  // every arm joint's reference biased by this, mrad
};

struct SweepParameterInfo {
  SweepParameter parameter;
  const char* name;         // what the user types
  const char* unit;         // "" for profile names
  const char* description;  // one line, for help
};
const std::vector<SweepParameterInfo>& SweepParameters();
const SweepParameterInfo& Info(SweepParameter parameter);
// Throws InputError naming the known parameters.
SweepParameter ParseSweepParameter(const std::string& name);

// One value of the swept parameter: a number, or a profile name (number unused).
struct SweepValue {
  double number = 0.0;
  std::optional<RingProfile> profile{};
};
std::string SweepValueText(SweepParameter parameter, const SweepValue& value);

// Values from words: V1 V2 ... Throws InputError for a word that is not a value of the parameter
// (not a number, NaN, out of range, an unknown profile), naming it and its position.
std::vector<SweepValue> ParseSweepValues(SweepParameter parameter, const std::vector<std::string>& words);
// FROM, TO and `steps` evenly spaced values (both ends included). Throws InputError for a
// non-numeric parameter, steps < 2 or > kMaxSweepValues, or an end out of range.
std::vector<SweepValue> SweepRange(SweepParameter parameter, double from, double to, long long steps);
inline constexpr long long kMaxSweepValues = 1000;
// SweepRange from the words FROM TO: throws InputError for a profile, for other than two words,
// or for words that are not values of the parameter.
std::vector<SweepValue> ParseSweepRange(SweepParameter parameter, const std::vector<std::string>& words, long long steps);

// Checks a value against the parameter's range for this scene and robot (grip force up to the
// fingers' effort limit; the peg and ring parameters only in the game where that body is the
// target). Throws InputError.
void CheckSweepValue(SweepParameter parameter, const SweepValue& value, const Scene& scene, const RobotModel& robot);

// The scene and setup with the value applied (the time step in both the physics and the plan).
void ApplySweepValue(SweepParameter parameter, const SweepValue& value, Scene& scene, TossTrialSetup& setup);

struct SweepPoint {
  SweepValue value;
  bool done = false;  // false: not run (interrupted)
  TossTrialResult result;
};

struct SweepResult {
  SweepParameter parameter = SweepParameter::kFriction;
  bool ideal_grasp = false;
  std::vector<SweepPoint> points;  // in the order the values were given
  bool cancelled = false;
  std::size_t completed() const;
};

// Runs every value (CheckSweepValue first, for all of them). A task's InputError is rethrown
// after the others finished; a cancel leaves the unstarted points not done.
SweepResult RunSweep(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                     const TossTrialSetup& setup, SweepParameter parameter, const std::vector<SweepValue>& values,
                     const WorkControl& control = {});

// The horizontal offset of a point from the robot base (perpendicular to gravity) as distance
// and azimuth about the base's vertical, and back. Shared by sweeps and trials.
struct BaseOffset {
  double distance_m = 0.0;
  double azimuth_rad = 0.0;
};
BaseOffset OffsetFromBase(const Scene& scene, const Eigen::Vector3d& p_W);
Eigen::Vector3d PointAtOffset(const Scene& scene, const Eigen::Vector3d& p_W, const BaseOffset& offset);
// The target body (the peg, or in peg_into_ring the ring) moved to an offset, its height kept.
void MoveTarget(Scene& scene, const BaseOffset& offset);
Eigen::Vector3d TargetPosition(const Scene& scene);

}  // namespace ringtoss
