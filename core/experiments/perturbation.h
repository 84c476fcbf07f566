#pragma once
// Perturbed tosses: the world's errors after planning. The planner plans on the nominal scene; the
// execution then runs with the gripper's open command late (or early), the target moved, the
// thrown object's mass, friction and the grip force scaled, and the arm's controller reference
// biased by a constant per joint. A trial draws each key's values from its own stream, seeded by
// the run's seed, the trial's index and the key: a trial's draws depend neither on sharding nor on
// which other keys are given. Each value is sigma times a standard normal cut at ±kPerturbCut_sigma
// (so that a factor 1 + 3 sigma stays positive).

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/physics/world_setup.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

enum class PerturbKey {
  kReleaseDelayMs,   // the fingers' open command late by this (negative: early), ms
  kPegMm,            // the target (peg; ring in peg_into_ring) moved in world x and y, mm each
  kMassPct,          // the thrown object's mass x (1 + pct/100)
  kFrictionPct,      // the thrown object's sliding friction x (1 + pct/100): every contact of it
  kGripPct,          // the fingers' force limit x (1 + pct/100), capped at their effort limit
  kJointOffsetMrad,  // a constant bias on the controller's reference, per arm joint, mrad
};

struct PerturbKeyInfo {
  PerturbKey key;
  const char* name;   // what the user types
  double max_sigma;   // the largest sigma accepted
  const char* description;
};
const std::vector<PerturbKeyInfo>& PerturbKeys();
const PerturbKeyInfo& Info(PerturbKey key);

inline constexpr double kPerturbCut_sigma = 3.0;

// Sigma per key, in the key's unit.
struct PerturbSpec {
  std::map<PerturbKey, double> sigma;
  bool empty() const { return sigma.empty(); }
};
// "KEY=SIGMA,KEY=SIGMA": throws InputError naming the part for an unknown key, a key twice, a
// sigma that is not a number, negative or above the key's maximum.
PerturbSpec ParsePerturbSpec(const std::string& text);
std::string PerturbSpecText(const PerturbSpec& spec);  // canonical: PerturbKeys' order, shortest numbers

// One toss's errors; the default changes nothing.
struct Perturbation {
  double release_delay_s = 0.0;
  Eigen::Vector2d target_offset_m = Eigen::Vector2d::Zero();  // world x, y
  double mass_factor = 1.0;
  double friction_factor = 1.0;
  double grip_force_factor = 1.0;
  // Empty: none; one value: every arm joint; else one per arm joint (the plan's joint order).
  Eigen::VectorXd joint_offset_rad;
  bool identity() const;
};

// Trial `index`'s draws for the spec's keys (the others left at identity); n_arm_joints values
// for the joint offset.
Perturbation DrawPerturbation(const PerturbSpec& spec, std::uint64_t seed, std::size_t index,
                              std::size_t n_arm_joints);

// A key's drawn size in sigmas: the root mean square of its standard normal draws (0 for sigma 0).
double PerturbationSize(PerturbKey key, const Perturbation& p, const PerturbSpec& spec);
// The key's value(s) in its unit: one for most keys, x and y for the target, one per joint.
std::vector<double> PerturbationValues(PerturbKey key, const Perturbation& p);

// The smaller of the two finger roles' effort limits (robot_roles.h).
double FingerEffortLimit_N(const RobotModel& robot, const Scene& scene);

// The scene and setup a perturbed toss executes in (after planning on the nominal ones): the target
// moved, the thrown object's mass and friction scaled (its friction override, if any, else the
// scene's), the grip force scaled from the setup's (else the scene's) and capped at the fingers'
// effort limit.
void PerturbWorld(const Perturbation& p, const RobotModel& robot, Scene& scene, WorldSetup& world,
                  std::optional<double>& gripper_force_N);

// The plan as a perturbed world follows it: the fingers' open command moved by the delay (a knot
// sampled from the plan's own trajectory carries it; the quintic Hermite through a sampled knot is
// the same curve), the planned release instant with it (what the ideal grasp lets go at), and
// every knot's arm positions biased. Throws InputError when the moved command falls outside the
// plan or the joint offset's size does not fit.
TossPlan PerturbPlan(const TossPlan& plan, const RobotModel& robot, const Perturbation& p);

}  // namespace ringtoss
