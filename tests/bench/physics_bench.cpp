// Simulated steps per second of PhysicsWorld (Bullet, double precision) in four scenarios of the
// default scene (scenes/ring_toss.yaml, 1 ms step), with computed-torque control (the default) and
// with joint motors, side by side with the same scene in MuJoCo (MJCF generated from our Scene and
// RobotModel by tests/bench/mjcf_scene.cpp, under the same computed-torque law):
//   hold:   the arm (joint 1 at −90°) holding the ring still in the closed gripper; the closing
//           (0.7 s, as in physics_world_test) is not timed; the rounds continue the same hold;
//   flight: the ring in free flight 3 m up, thrown upwards so that it is back at 3 m after 1 s
//           (every round starts the throw afresh);
//   drop:   the ring dropped flat, centred, from 0.15 m above the peg top: every round the first 1 s;
//   follow: holding the ring, joint 1 swings 0.5 rad out and back over 2 s (a JointTrajectory);
//           every round one whole follow, which ends where it started.
// Rules of /work/shared/reference/bullet-notes.md: the engines are interleaved (7 rounds per
// scenario; each round a fixed number of steps per engine, the engine order rotating from round
// to round) and the result is the median of the per-round ratios Bullet ÷ MuJoCo steps/s (above 1:
// Bullet is faster). Steps/s per engine are the medians of its rounds; real-time factor = steps/s·h.
// Only Step() is inside the timed blocks; resets, trajectory starts and checks are outside.
//
// Before the timed rounds an untimed, instrumented run of every engine checks that it does the
// same thing physically: the grip force and the ring's slip in the hand (its centre, the pinched
// point of the tube, its turn), the parabola and the torque-free tumbling in flight, the ring
// around the peg and at rest after the drop, and the generated MJCF against our RobotModel (link
// poses, M(q), c(q, q̇)). In the follow it measures max |q − q_ref| over the arm joints, the number
// that decides between the two control modes. Results: benchmark counters (state.counters; "sane"
// is 0 when a check failed), and a table with every check on stdout after the benchmarks.
//
// Run: build/tests/bench/physics_bench (Release), ~20 s. Without MuJoCo at build time
// (RINGTOSS_BENCH_WITH_MUJOCO undefined) only the Bullet columns are measured.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/flight/flight.h"
#include "core/dynamics/inverse_dynamics.h"
#include "core/kinematics/kinematics.h"
#include "core/grasp/grasp_geometry.h"
#include "core/physics/physics_world.h"
#include "core/physics/ring_shape.h"
#include "core/scene/scene_state.h"
#include "core/trajectory/joint_trajectory.h"

#ifdef RINGTOSS_BENCH_WITH_MUJOCO
#include "mjcf_scene.h"
#endif

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

const std::string kScenePath = std::string(RINGTOSS_SOURCE_DIR) + "/scenes/ring_toss.yaml";

constexpr int kRounds = 7;
constexpr int kCloseSteps = 700;    // closing the gripper on the ring (untimed)
constexpr int kHoldSteps = 1000;    // per round
constexpr int kFlightSteps = 1000;  // per round (1 s up and down)
constexpr int kDropSteps = 1000;    // per round: the first 1 s
constexpr double kSwingRad = 0.5;
constexpr double kSwingDuration_s = 2.0;  // out and back; one full follow per round

enum class Engine { kBulletTorque, kBulletMotors, kMujoco };
constexpr std::array<Engine, 3> kEngines = {Engine::kBulletTorque, Engine::kBulletMotors, Engine::kMujoco};
const char* EngineName(Engine engine) {
  switch (engine) {
    case Engine::kBulletTorque: return "bullet/torque";
    case Engine::kBulletMotors: return "bullet/motors";
    case Engine::kMujoco: return "mujoco";
  }
  return "?";
}

bool HaveMujoco() {
#ifdef RINGTOSS_BENCH_WITH_MUJOCO
  return true;
#else
  return false;
#endif
}

enum class Level { kOk, kNote, kFail };
struct Finding {
  Level level = Level::kOk;
  std::string text;
};

// What the scenarios need of a simulator; Step(n) is the only call inside the timed blocks.
class Sim {
 public:
  virtual ~Sim() = default;
  virtual void Step(int steps) = 0;
  virtual void ResetRobot(const VectorXd& q) = 0;  // teleport at rest, hold there
  virtual VectorXd q() const = 0;
  virtual VectorXd arm_reference_q() const = 0;
  virtual BodyState ring_state() const = 0;
  virtual void SetRingState(const BodyState& state) = 0;
  virtual Isometry3d HandPose() const = 0;
  virtual void CloseGripper() = 0;
  virtual double gripper_force_N() const = 0;
  virtual double gripper_width_m() const = 0;
  virtual void FollowTrajectory(const JointTrajectory& trajectory) = 0;
  virtual bool RingTouches(SceneBody body) const = 0;
  // Contact points on the ring (closer than 1e-4 m).
  virtual int RingContacts() const = 0;
  // Engine-specific diagnostics of the current state.
  virtual std::vector<Finding> Diagnostics() const = 0;
};

class BulletSim : public Sim {
 public:
  BulletSim(const SceneState& state, const VectorXd& q, ControlMode mode) {
    PhysicsSettings settings;
    settings.control = mode;
    world_ = std::make_unique<PhysicsWorld>(state.scene(), state.robot(), q, settings);
    hand_ = state.robot().GetLinkIndex("wsg_body");
  }
  void Step(int steps) override { world_->Step(steps); }
  void ResetRobot(const VectorXd& q) override { world_->SetRobotPositions(q); }
  VectorXd q() const override { return world_->q(); }
  VectorXd arm_reference_q() const override { return world_->arm_reference_q(); }
  BodyState ring_state() const override { return world_->body_state(SceneBody::kRing); }
  void SetRingState(const BodyState& state) override { world_->SetBodyState(SceneBody::kRing, state); }
  Isometry3d HandPose() const override { return world_->LinkPose(hand_); }
  void CloseGripper() override { world_->CloseGripper(); }
  double gripper_force_N() const override { return world_->gripper_force_N(); }
  double gripper_width_m() const override { return world_->gripper_width_m(); }
  void FollowTrajectory(const JointTrajectory& trajectory) override { world_->FollowTrajectory(trajectory); }
  bool RingTouches(SceneBody body) const override { return world_->Touches(SceneBody::kRing, body); }
  int RingContacts() const override {
    int count = 0;
    for (const ContactReport& c : world_->Contacts(SceneBody::kRing)) count += c.distance_m <= 1e-4;
    return count;
  }
  // Contact points that do not involve the ring (in these scenes: the fixed base's cylinder, which
  // reaches 15 mm below the flange, in the ground; two immovable bodies, yet the pair goes to the
  // solver, which then never meets its residual threshold and runs all its iterations every step).
  std::vector<Finding> Diagnostics() const override {
    std::vector<Finding> out;
    for (const ContactReport& c : world_->Contacts()) {
      if (c.body_a == "ring" || c.body_b == "ring") continue;
      auto name = [](const std::string& body, const std::string& link) {
        return link.empty() ? body : body + "/" + link;
      };
      char line[256];
      std::snprintf(line, sizeof line, "contact without the ring: %s - %s, distance %.1f mm, force %.3g N",
                    name(c.body_a, c.link_a).c_str(), name(c.body_b, c.link_b).c_str(), 1e3 * c.distance_m,
                    c.normal_force_N);
      out.push_back({Level::kNote, line});
    }
    return out;
  }
  const PhysicsWorld& world() const { return *world_; }

 private:
  std::unique_ptr<PhysicsWorld> world_;
  int hand_ = -1;
};

#ifdef RINGTOSS_BENCH_WITH_MUJOCO
class MujocoSim : public Sim {
 public:
  MujocoSim(const SceneState& state, const VectorXd& q, double closed_gap_m) {
    PhysicsSettings settings;
    world_ = std::make_unique<bench::MujocoWorld>(state.scene(), state.robot(), q, settings, closed_gap_m);
  }
  void Step(int steps) override { world_->Step(steps); }
  void ResetRobot(const VectorXd& q) override {
    const BodyState ring = world_->ring_state();
    world_->Reset(q);
    world_->SetRingState(ring);
  }
  VectorXd q() const override { return world_->q(); }
  VectorXd arm_reference_q() const override { return world_->arm_reference_q(); }
  BodyState ring_state() const override { return world_->ring_state(); }
  void SetRingState(const BodyState& state) override { world_->SetRingState(state); }
  Isometry3d HandPose() const override { return world_->LinkPose("wsg_body"); }
  void CloseGripper() override { world_->CloseGripper(); }
  double gripper_force_N() const override { return world_->gripper_force_N(); }
  double gripper_width_m() const override { return world_->gripper_width_m(); }
  void FollowTrajectory(const JointTrajectory& trajectory) override { world_->FollowTrajectory(trajectory); }
  bool RingTouches(SceneBody body) const override { return world_->RingTouches(body); }
  int RingContacts() const override { return world_->ring_contacts(); }
  std::vector<Finding> Diagnostics() const override {
    const std::string warnings = world_->Warnings();
    return {{warnings.empty() ? Level::kOk : Level::kFail,
             "MuJoCo warnings: " + (warnings.empty() ? std::string("none") : warnings)}};
  }
  const bench::MujocoWorld& world() const { return *world_; }

 private:
  std::unique_ptr<bench::MujocoWorld> world_;
};
#endif

// --- The scene and the scenarios' shared pieces ---

struct Setup {
  SceneState state = SceneState::LoadFile(kScenePath);
  double h = state.scene().simulation.time_step_s;
  std::vector<bool> arm;  // per q index: an arm joint (not a finger)
  double closed_gap_m = 0.0;
  Setup() {
    for (const int j : state.robot().movable_joints())
      arm.push_back(state.robot().joints()[j].type != JointType::kPrismatic);
    BulletSim probe(state, state.q(), ControlMode::kComputedTorque);
    closed_gap_m = probe.world().gripper_min_width_m();
  }
  // As in physics_world_test: joint 1 at −90°, the fingers just open around the 60 mm tube.
  VectorXd GraspPose() const {
    VectorXd q = state.q();
    q(0) = -M_PI / 2;
    q(7) = q(8) = 0.0255;
    return q;
  }
  // max |q − q_ref| over the arm joints, and which q index.
  std::pair<double, int> ArmError(const VectorXd& q, const VectorXd& q_ref) const {
    std::pair<double, int> worst{0.0, 0};
    for (int k = 0; k < q.size(); ++k) {
      if (arm[k] && std::abs(q(k) - q_ref(k)) > worst.first) worst = {std::abs(q(k) - q_ref(k)), k};
    }
    return worst;
  }
};

Setup& TheSetup() {
  static Setup setup;
  return setup;
}

std::unique_ptr<Sim> MakeSim(Engine engine, const Setup& setup, const VectorXd& q) {
  switch (engine) {
    case Engine::kBulletTorque: return std::make_unique<BulletSim>(setup.state, q, ControlMode::kComputedTorque);
    case Engine::kBulletMotors: return std::make_unique<BulletSim>(setup.state, q, ControlMode::kJointMotors);
    case Engine::kMujoco:
#ifdef RINGTOSS_BENCH_WITH_MUJOCO
      return std::make_unique<MujocoSim>(setup.state, q, setup.closed_gap_m);
#else
      break;
#endif
  }
  return nullptr;
}

// printf-style with up to four doubles (no %s: append strings with +).
std::string Format(const char* format, double a = 0.0, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
  return buffer;
}

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// The ring in the hand (wsg_body) frame.
Isometry3d RingInHand(const Sim& sim) { return sim.HandPose().inverse() * sim.ring_state().X_WB; }

// How far the ring has moved in the hand (largest values seen): its centre (mm), the pinched
// point of its tube (the tube centre between the pads, (R, 0, 0) in the ring frame; mm) and its
// orientation (deg), with how well that rotation's axis lines up with the ring's axis, which is the
// squeeze direction (1: the ring turns about the pinch like a pendulum, nothing slides).
struct Slip {
  double mm = 0.0;
  double pinch_mm = 0.0;
  double deg = 0.0;
  double axis_alignment = NAN;  // |axis · z_ring| at the largest rotation
  void Update(const Isometry3d& before, const Isometry3d& now, double major_radius_m) {
    const Vector3d p_pinch(major_radius_m, 0, 0);
    mm = std::max(mm, 1e3 * (now.translation() - before.translation()).norm());
    pinch_mm = std::max(pinch_mm, 1e3 * (now * p_pinch - before * p_pinch).norm());
    const Eigen::AngleAxisd turn(before.linear().transpose() * now.linear());
    if (turn.angle() * 180.0 / M_PI > deg) {
      deg = turn.angle() * 180.0 / M_PI;
      axis_alignment = std::abs(turn.axis().z());
    }
  }
  std::string Describe() const {
    return Format("centre %.4f mm, pinched point %.4f mm, turn %.3f deg", mm, pinch_mm, deg) +
           (std::isnan(axis_alignment) || deg < 1e-3 ? std::string()
                                                     : Format(" (about an axis %.0f deg from the squeeze axis)",
                                                              std::acos(std::min(1.0, axis_alignment)) * 180 / M_PI));
  }
};

// The ring placed between the open pads, the gripper closed on it (untimed).
void Grasp(Sim& sim, const Setup& setup) {
  const VectorXd q = setup.GraspPose();
  BodyState ring;
  ring.X_WB =
      RingPoseBetweenPads(setup.state.robot(), q, setup.state.scene().robot.X_WBase, setup.state.scene().ring);
  sim.SetRingState(ring);
  sim.CloseGripper();
  sim.Step(kCloseSteps);
}

// Torque-free rotation of the ring (principal inertia I in the ring frame) from R0 with world
// angular velocity w0 for t_s: Euler's equations and dR/dt = R [ω]× by RK4 at 10 µs.
Eigen::Matrix3d ReferenceRotation(const Eigen::Matrix3d& R0, const Vector3d& w0_W, const Vector3d& I, double t_s) {
  using State = Eigen::Matrix<double, 12, 1>;  // R (column-major) and ω in the body frame
  auto derivative = [&](const State& x) {
    const Eigen::Map<const Eigen::Matrix3d> R(x.data());
    const Vector3d w = x.tail<3>();
    Eigen::Matrix3d W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    State dx;
    Eigen::Map<Eigen::Matrix3d>(dx.data()) = R * W;
    dx.tail<3>() = (I.cwiseProduct(w)).cross(w).cwiseQuotient(I);
    return dx;
  };
  State x;
  Eigen::Map<Eigen::Matrix3d>(x.data()) = R0;
  x.tail<3>() = R0.transpose() * w0_W;
  const int n = static_cast<int>(std::lround(t_s / 1e-5));
  const double dt = t_s / n;
  for (int i = 0; i < n; ++i) {
    const State k1 = derivative(x);
    const State k2 = derivative(x + 0.5 * dt * k1);
    const State k3 = derivative(x + 0.5 * dt * k2);
    const State k4 = derivative(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix3d>(x.data());
  return Eigen::Quaterniond(R).normalized().toRotationMatrix();
}

// --- Results ---

struct EngineResult {
  bool present = false;
  std::vector<double> round_s;  // wall time of each timed round
  double steps_per_s = 0.0;     // median over rounds
  std::vector<Finding> checks;  // physical sanity lines
  bool sane = true;
  // Scenario-specific numbers (NaN when not measured).
  Slip slip;                                  // hold: over all rounds; follow: during the first follow
  Slip slip_total;                            // follow: after all follows
  double tracking_rad = NAN;                  // follow: max |q − q_ref| over the arm joints
  int tracking_joint = -1;                    // q index where it occurred
  double tracking_joint1_rad = NAN;           // the swinging joint's own error
  Isometry3d X_end = Isometry3d::Identity();  // the ring after the sanity run
};

struct ScenarioResult {
  std::string name;
  int steps_per_round = 0;
  std::array<EngineResult, 3> engines;
  double ratio_torque = NAN, ratio_motors = NAN;           // median of per-round ratios vs MuJoCo
  double torque_over_motors = NAN;                         // median of per-round ratios
  std::array<std::pair<double, double>, 3> ratio_range{};  // min, max of the per-round ratios (same order)
  std::vector<std::string> cross_checks;                   // engine against engine
};

std::vector<ScenarioResult>& Results() {
  static std::vector<ScenarioResult> results;
  return results;
}

double Median(std::vector<double> values) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void Check(EngineResult& r, bool ok, const std::string& text) {
  r.checks.push_back({ok ? Level::kOk : Level::kFail, text});
  if (!ok) r.sane = false;
}
void Note(EngineResult& r, const std::string& text) { r.checks.push_back({Level::kNote, text}); }
void Diagnose(EngineResult& r, const Sim& sim) {
  for (const Finding& finding : sim.Diagnostics()) {
    r.checks.push_back(finding);
    if (finding.level == Level::kFail) r.sane = false;
  }
}

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The interleaved timing: per round every engine (in rotating order) gets `prepare` (untimed), then
// `steps` timed steps, then `after` (untimed).
void TimeRounds(ScenarioResult& result, std::array<std::unique_ptr<Sim>, 3>& sims, int steps,
                const std::function<void(int, Sim&)>& prepare, const std::function<void(int, Sim&)>& after) {
  result.steps_per_round = steps;
  for (int round = 0; round < kRounds; ++round) {
    for (int k = 0; k < 3; ++k) {
      const int e = (k + round) % 3;
      if (!sims[e]) continue;
      if (prepare) prepare(e, *sims[e]);
      const auto t0 = std::chrono::steady_clock::now();
      sims[e]->Step(steps);
      const auto t1 = std::chrono::steady_clock::now();
      result.engines[e].round_s.push_back(Seconds(t1 - t0));
      if (after) after(e, *sims[e]);
    }
  }
  for (EngineResult& r : result.engines) {
    if (!r.present) continue;
    std::vector<double> rates;
    for (const double s : r.round_s) rates.push_back(steps / s);
    r.steps_per_s = Median(rates);
  }
  const auto& ct = result.engines[0].round_s;
  const auto& jm = result.engines[1].round_s;
  const auto& mj = result.engines[2].round_s;
  std::vector<double> torque, motors, tm;
  for (int i = 0; i < kRounds && !ct.empty() && !jm.empty(); ++i) {
    tm.push_back(jm[i] / ct[i]);  // (steps/ct) / (steps/jm)
    if (!mj.empty()) {
      torque.push_back(mj[i] / ct[i]);
      motors.push_back(mj[i] / jm[i]);
    }
  }
  result.ratio_torque = Median(torque);
  result.ratio_motors = Median(motors);
  result.torque_over_motors = Median(tm);
  auto range = [](const std::vector<double>& v) {
    if (v.empty()) return std::pair<double, double>{NAN, NAN};
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return std::pair<double, double>{*lo, *hi};
  };
  result.ratio_range = {range(torque), range(motors), range(tm)};
}

std::array<std::unique_ptr<Sim>, 3> MakeSims(const Setup& setup, const VectorXd& q, ScenarioResult& result) {
  std::array<std::unique_ptr<Sim>, 3> sims;
  // A profiling aid: RINGTOSS_BENCH_ONLY=torque|motors|mujoco builds that engine alone (no ratios).
  const char* only = std::getenv("RINGTOSS_BENCH_ONLY");
  for (int e = 0; e < 3; ++e) {
    if (only != nullptr && std::string(only) != EngineName(kEngines[e])) continue;
    sims[e] = MakeSim(kEngines[e], setup, q);
    result.engines[e].present = sims[e] != nullptr;
  }
  return sims;
}

// The generated MJCF against our RobotModel: link poses (ComputeLinkPoses), M(q) (CRBA) and the
// bias forces c(q, q̇) (RNEA with q̈ = 0) at a few random states within the limits.
void CheckMjcfModel(EngineResult& r, const Setup& setup) {
#ifdef RINGTOSS_BENCH_WITH_MUJOCO
  const RobotModel& robot = setup.state.robot();
  const Isometry3d& X_WBase = setup.state.scene().robot.X_WBase;
  PhysicsSettings settings;
  bench::MujocoWorld world(setup.state.scene(), robot, setup.state.q(), settings, setup.closed_gap_m);
  InverseDynamics dynamics(robot);
  std::mt19937 rng(7);
  double pose_error_m = 0.0, rotation_error = 0.0, mass_error = 0.0, bias_error = 0.0;
  for (int sample = 0; sample < 5; ++sample) {
    VectorXd q(robot.num_positions()), qd(robot.num_positions());
    for (int k = 0; k < q.size(); ++k) {
      const double lo = robot.lower_limits()(k), hi = robot.upper_limits()(k);
      q(k) = std::uniform_real_distribution<double>(lo, hi)(rng);
      qd(k) = std::uniform_real_distribution<double>(-1.0, 1.0)(rng) * std::min(1.0, robot.velocity_limits()(k));
    }
    const bench::MujocoWorld::RobotDynamics mj = world.ComputeRobotDynamics(q, qd);
    const Eigen::MatrixXd M = dynamics.MassMatrix(q);
    const VectorXd bias = dynamics.Compute(q, qd, VectorXd::Zero(q.size()), setup.state.scene().gravity_W, X_WBase);
    mass_error = std::max(mass_error, (mj.M - M).norm() / M.norm());
    bias_error = std::max(bias_error, (mj.bias - bias).norm() / bias.norm());
    const auto X_WL = ComputeLinkPoses(robot, q, X_WBase);
    for (std::size_t l = 0; l < X_WL.size(); ++l) {
      const Isometry3d X = world.LinkPose(robot.links()[l].name);
      pose_error_m = std::max(pose_error_m, (X.translation() - X_WL[l].translation()).norm());
      rotation_error = std::max(rotation_error, AngleBetween(X.linear(), X_WL[l].linear()));
    }
  }
  Check(
      r, pose_error_m < 1e-9 && rotation_error < 1e-9 && mass_error < 1e-9 && bias_error < 1e-9,
      Format("MJCF vs RobotModel at 5 random states: link poses %.1g m / %.1g rad, M(q) %.1g, c(q, qd) %.1g (relative)",
             pose_error_m, rotation_error, mass_error, bias_error));
#else
  (void)r;
  (void)setup;
#endif
}

// --- Scenarios ---

ScenarioResult RunHold() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "hold";
  auto sims = MakeSims(setup, setup.GraspPose(), result);
  std::array<Isometry3d, 3> before;
  const double R = setup.state.scene().ring.major_radius_m;
  const double limit_N = setup.state.scene().robot.gripper_force_limit_N;
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    Grasp(*sims[e], setup);
    before[e] = RingInHand(*sims[e]);
    const double force = sims[e]->gripper_force_N();
    Check(result.engines[e], std::abs(force - limit_N) < 1e-6,
          Format("after closing, each finger squeezes with %.3f N (limit %.0f N)", force, limit_N));
    // The pads on the tube: its diameter less what the contacts let them sink in.
    const double tube_m = 2 * setup.state.scene().ring.minor_radius_m;
    const double width_m = sims[e]->gripper_width_m();
    Check(result.engines[e], std::abs(width_m - tube_m) < 2e-3,
          Format("gripper width on the %.0f mm tube: %.2f mm (within 2 mm)", 1e3 * tube_m, 1e3 * width_m));
  }
  TimeRounds(result, sims, kHoldSteps, nullptr, [&](int e, Sim& sim) {
    result.engines[e].slip.Update(before[e], RingInHand(sim), R);
    result.engines[e].X_end = sim.ring_state().X_WB;
  });
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    Check(r, r.slip.mm < 1.0 && r.slip.pinch_mm < 1.0,
          Format("ring slip in the hand over %.0f s of holding (< 1 mm): ", kRounds * kHoldSteps * setup.h) +
              r.slip.Describe());
    Check(r, sims[e]->RingTouches(SceneBody::kRobot) && !sims[e]->RingTouches(SceneBody::kGround),
          Format("ring still pinched (%.0f contact points), not on the ground", sims[e]->RingContacts()));
    const Vector3d p = RingInHand(*sims[e]).translation();
    Note(r, Format("ring centre in the hand frame: (%.2f, %.2f, %.2f) mm", 1e3 * p.x(), 1e3 * p.y(), 1e3 * p.z()));
    Diagnose(r, *sims[e]);
  }
  if (sims[2]) {
    const double d = (result.engines[0].X_end.translation() - result.engines[2].X_end.translation()).norm();
    result.cross_checks.push_back(
        Format("ring position, bullet/torque vs mujoco after the hold: %.3f mm apart", 1e3 * d));
    CheckMjcfModel(result.engines[2], setup);
  }
  return result;
}

ScenarioResult RunFlight() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "flight";
  const VectorXd q0 = setup.state.q();
  auto sims = MakeSims(setup, q0, result);
  BodyState start;
  start.X_WB = Isometry3d(Eigen::AngleAxisd(0.3, Vector3d(1, 1, 0).normalized()));
  start.X_WB.translation() = Vector3d(0.5, -1.0, 3.0);  // clear of the robot
  const Vector3d g = setup.state.scene().gravity_W;
  start.v_WB = Vector3d(0.5, 0.3, -g.z() * kFlightSteps * setup.h / 2);  // back at 3 m after 1 s
  start.w_WB = Vector3d(0.5, 1.0, 2.0);
  const double t_s = kFlightSteps * setup.h;
  const RingMassProperties mass = ComputeRingMassProperties(setup.state.scene().ring, RingShapeOptions{});
  const Eigen::Matrix3d R_ref = ReferenceRotation(start.X_WB.linear(), start.w_WB, mass.I_principal_kgm2, t_s);
  const double tumbled_deg = AngleBetween(start.X_WB.linear(), R_ref) * 180 / M_PI;
  auto reset = [&](int, Sim& sim) {
    sim.ResetRobot(q0);
    sim.SetRingState(start);
  };
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    reset(e, *sims[e]);
    bool touched = false;
    double lowest = INFINITY;
    for (int i = 0; i < kFlightSteps; ++i) {
      sims[e]->Step(1);
      for (const SceneBody& body : {SceneBody::kRobot, SceneBody::kPeg, SceneBody::kPlatform, SceneBody::kGround}) {
        touched = touched || sims[e]->RingTouches(body);
      }
      lowest = std::min(lowest, sims[e]->ring_state().X_WB.translation().z());
    }
    const BodyState end = sims[e]->ring_state();
    r.X_end = end.X_WB;
    const Vector3d p_discrete =
        DiscreteFlightPosition(start.X_WB.translation(), start.v_WB, g, setup.h, kFlightSteps);
    const double error_m = (end.X_WB.translation() - p_discrete).norm();
    Check(r, !touched && lowest > 2.9, Format("no contact in flight (lowest centre height %.3f m)", lowest));
    Check(
        r, error_m < 1e-6,
        Format(
            "after 1 s the centre is %.2g m from the discrete (symplectic Euler) parabola, %.2f mm from the exact one",
            error_m,
            1e3 *
                (end.X_WB.translation() - AnalyticFlightPosition(start.X_WB.translation(), start.v_WB, g, t_s))
                    .norm()));
    const double rotation_error_deg = AngleBetween(R_ref, end.X_WB.linear()) * 180 / M_PI;
    Check(r, rotation_error_deg < 1.0,
          Format("tumbling: %.3f deg from the exact torque-free rotation after 1 s (which turns the ring %.1f deg)",
                 rotation_error_deg, tumbled_deg));
    Diagnose(r, *sims[e]);
  }
  TimeRounds(result, sims, kFlightSteps, reset, nullptr);
  return result;
}

ScenarioResult RunDrop() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "drop";
  const VectorXd q0 = setup.state.q();
  auto sims = MakeSims(setup, q0, result);
  const CylinderSpec& peg = setup.state.scene().peg;
  BodyState start;
  start.X_WB.translation() = PegTopCentre(peg) + Vector3d(0, 0, 0.15);
  auto reset = [&](int, Sim& sim) {
    sim.ResetRobot(q0);
    sim.SetRingState(start);
  };
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    reset(e, *sims[e]);
    double landed_s = NAN;
    bool touched_peg = false;
    int most_contacts = 0;
    for (int i = 0; i < kDropSteps; ++i) {
      sims[e]->Step(1);
      if (std::isnan(landed_s) && sims[e]->RingTouches(SceneBody::kGround)) landed_s = (i + 1) * setup.h;
      touched_peg = touched_peg || sims[e]->RingTouches(SceneBody::kPeg);
      most_contacts = std::max(most_contacts, sims[e]->RingContacts());
    }
    const BodyState end = sims[e]->ring_state();
    r.X_end = end.X_WB;
    const PegEncirclement over = EvaluateRingOverPeg(end.X_WB, setup.state.scene().ring, peg);
    Check(r, over.over_peg, "after 1 s the ring is around the peg: " + over.reason);
    Check(r, !std::isnan(landed_s) && !touched_peg,
          Format("lands on the ground at t = %.3f s without touching the peg; then %.0f contact points on the ring",
                 landed_s, sims[e]->RingContacts()) +
              (touched_peg ? " (it DID touch the peg)" : ""));
    Check(r, end.v_WB.norm() < 0.01 && end.w_WB.norm() < 0.1,
          Format("at rest at 1 s: %.1g m/s, %.1g rad/s, centre %.2f mm above the ground, tilt %.3f deg",
                 end.v_WB.norm(), end.w_WB.norm(),
                 1e3 * (end.X_WB.translation().z() - setup.state.scene().ground.height_m),
                 std::acos(std::min(1.0, std::abs(end.X_WB.linear()(2, 2)))) * 180 / M_PI));
    const Vector3d drift = end.X_WB.translation() - start.X_WB.translation();
    Note(r, Format("horizontal drift after landing flat: %.2f mm", 1e3 * drift.head<2>().norm()));
    Diagnose(r, *sims[e]);
  }
  TimeRounds(result, sims, kDropSteps, reset, nullptr);
  return result;
}

JointTrajectory SwingTrajectory(const Setup& setup) {
  const double q1 = setup.GraspPose()(0);
  std::vector<TrajectoryKnot> knots(3);
  const double t[3] = {0.0, kSwingDuration_s / 2, kSwingDuration_s};
  const double q[3] = {q1, q1 + kSwingRad, q1};
  const char* phase[3] = {"out", "back", ""};
  for (int i = 0; i < 3; ++i) {
    knots[i].t_s = t[i];
    knots[i].q = Eigen::VectorXd::Constant(1, q[i]);
    knots[i].phase = phase[i];
  }
  return JointTrajectory(setup.state.robot(), {"iiwa_joint_1"}, std::move(knots));
}

ScenarioResult RunFollow() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "follow";
  const JointTrajectory trajectory = SwingTrajectory(setup);
  const int follow_steps = static_cast<int>(std::lround(kSwingDuration_s / setup.h));
  auto sims = MakeSims(setup, setup.GraspPose(), result);
  const auto violation = trajectory.CheckLimits(setup.state.robot());
  std::array<Isometry3d, 3> before;
  const double R = setup.state.scene().ring.major_radius_m;
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    Check(r, !violation,
          violation ? "trajectory: " + DescribeLimitViolation(*violation, setup.state.robot())
                    : Format("trajectory within the limits: joint 1 by %.2f rad out and back over %.1f s", kSwingRad,
                             kSwingDuration_s));
    Grasp(*sims[e], setup);
    before[e] = RingInHand(*sims[e]);
    // The instrumented follow: tracking and slip at every step.
    sims[e]->FollowTrajectory(trajectory);
    r.tracking_rad = 0.0;
    r.tracking_joint1_rad = 0.0;
    bool held = true;
    for (int i = 0; i < follow_steps; ++i) {
      sims[e]->Step(1);
      const VectorXd q = sims[e]->q();
      const VectorXd q_ref = sims[e]->arm_reference_q();
      const auto [error, joint] = setup.ArmError(q, q_ref);
      if (error > r.tracking_rad) {
        r.tracking_rad = error;
        r.tracking_joint = joint;
      }
      r.tracking_joint1_rad = std::max(r.tracking_joint1_rad, std::abs(q(0) - q_ref(0)));
      r.slip.Update(before[e], RingInHand(*sims[e]), R);
      held = held && sims[e]->RingTouches(SceneBody::kRobot);
    }
    Check(r, held, "ring pinched at every step of the follow");
    // The pads must not slide on the tube; the ring may turn a little about the pinch (no torsional
    // friction is modelled: Bullet has one contact point per pad).
    Check(r, r.slip.pinch_mm < 1.0 && r.slip.deg < 2.0,
          "ring in the hand during the follow (pinched point < 1 mm, turn < 2 deg): " + r.slip.Describe());
    const double end_error = setup.ArmError(sims[e]->q(), setup.GraspPose()).first;
    Check(r, end_error < 1e-3, Format("back at the start pose after the follow (max arm error %.2g rad)", end_error));
  }
  TimeRounds(
      result, sims, follow_steps, [&](int, Sim& sim) { sim.FollowTrajectory(trajectory); },
      [&](int e, Sim& sim) { result.engines[e].slip_total.Update(before[e], RingInHand(sim), R); });
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    Check(r, sims[e]->RingTouches(SceneBody::kRobot) && !sims[e]->RingTouches(SceneBody::kGround),
          "ring still pinched after all follows");
    Note(r, Format("ring in the hand after %.0f follows (largest at a round's end): ", 1 + kRounds) +
                r.slip_total.Describe());
    Note(r, Format("tracking in the first follow: max |q - q_ref| %.3g rad at joint %.0f; joint 1 (the swing) %.3g rad",
                   r.tracking_rad, r.tracking_joint + 1, r.tracking_joint1_rad));
    Diagnose(r, *sims[e]);
  }
  return result;
}

// --- Benchmarks ---

void Report(benchmark::State& state, const ScenarioResult& result) {
  double total_s = 0.0;
  bool sane = true;
  for (const EngineResult& r : result.engines) {
    for (const double s : r.round_s) total_s += s;
    if (r.present) sane = sane && r.sane;
  }
  state.SetIterationTime(total_s);
  const double h = TheSetup().h;
  const char* keys[3] = {"torque", "motors", "mujoco"};
  for (int e = 0; e < 3; ++e) {
    const EngineResult& r = result.engines[e];
    if (!r.present) continue;
    const std::string key = keys[e];
    state.counters[key + "_steps_per_s"] = r.steps_per_s;
    state.counters[key + "_rtf"] = r.steps_per_s * h;
    if (result.name == "hold" || result.name == "follow") state.counters[key + "_slip_mm"] = r.slip.mm;
    if (!std::isnan(r.tracking_rad)) {
      state.counters[key + "_track_rad"] = r.tracking_rad;
      state.counters[key + "_track_j1_rad"] = r.tracking_joint1_rad;
    }
  }
  if (!std::isnan(result.ratio_torque)) state.counters["ratio_torque_mujoco"] = result.ratio_torque;
  if (!std::isnan(result.ratio_motors)) state.counters["ratio_motors_mujoco"] = result.ratio_motors;
  state.counters["ratio_torque_motors"] = result.torque_over_motors;
  state.counters["sane"] = sane ? 1.0 : 0.0;
  if (!sane) state.SetLabel("a physical sanity check failed (see the table)");
}

void BM_Scenario(benchmark::State& state, ScenarioResult (*run)()) {
  for (auto _ : state) {
    ScenarioResult result = run();
    Report(state, result);
    Results().push_back(std::move(result));
  }
}

BENCHMARK_CAPTURE(BM_Scenario, hold, &RunHold)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, flight, &RunFlight)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, drop, &RunDrop)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, follow, &RunFollow)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

void PrintTable() {
  const auto& results = Results();
  if (results.empty()) return;
  const double h = TheSetup().h;
  std::printf(
      "\nringtoss physics: steps/s at h = %.3g s (real-time factor = steps/s * h in parentheses), %d interleaved\n"
      "rounds; ratio = median over rounds of (Bullet steps/s) / (MuJoCo steps/s), > 1: Bullet faster\n\n",
      h, kRounds);
  std::printf("%-8s %6s | %16s %16s %16s | %13s %13s %13s\n", "scenario", "steps", "bullet/torque", "bullet/motors",
              "mujoco", "torque/mujoco", "motors/mujoco", "torque/motors");
  for (const ScenarioResult& r : results) {
    auto rate = [&](int e) {
      return r.engines[e].present ? Format("%7.0f (%5.1fx)", r.engines[e].steps_per_s, r.engines[e].steps_per_s * h)
                                  : std::string("n/a");
    };
    auto ratio = [](double v) { return std::isnan(v) ? std::string("n/a") : Format("%.2f", v); };
    std::printf("%-8s %6d | %16s %16s %16s | %13s %13s %13s\n", r.name.c_str(), r.steps_per_round, rate(0).c_str(),
                rate(1).c_str(), rate(2).c_str(), ratio(r.ratio_torque).c_str(), ratio(r.ratio_motors).c_str(),
                ratio(r.torque_over_motors).c_str());
  }
  std::printf("(steps: per engine per round)\n\nper-round ratios, min - max:\n");
  for (const ScenarioResult& r : results) {
    std::printf("  %-8s", r.name.c_str());
    const char* names[3] = {"torque/mujoco", "motors/mujoco", "torque/motors"};
    for (int i = 0; i < 3; ++i) {
      if (!std::isnan(r.ratio_range[i].first)) {
        std::printf("  %s %.2f - %.2f", names[i], r.ratio_range[i].first, r.ratio_range[i].second);
      }
    }
    std::printf("\n");
  }
  for (const ScenarioResult& r : results) {
    if (r.name != "follow") continue;
    std::printf("\nfollow tracking (first follow, ring held): max |q - q_ref| over the arm joints / of joint 1\n");
    for (int e = 0; e < 3; ++e) {
      const EngineResult& x = r.engines[e];
      if (!x.present) continue;
      std::printf("  %-14s %.3g rad (joint %d) / %.3g rad\n", EngineName(kEngines[e]), x.tracking_rad,
                  x.tracking_joint + 1, x.tracking_joint1_rad);
    }
  }
  std::printf("\nphysical sanity checks:\n");
  int failures = 0;
  for (const ScenarioResult& r : results) {
    std::printf("[%s]\n", r.name.c_str());
    for (int e = 0; e < 3; ++e) {
      if (!r.engines[e].present) continue;
      for (const Finding& f : r.engines[e].checks) {
        const char* tag = f.level == Level::kOk ? "ok  " : f.level == Level::kNote ? "note" : "FAIL";
        failures += f.level == Level::kFail;
        std::printf("  %-14s %s %s\n", EngineName(kEngines[e]), tag, f.text.c_str());
      }
    }
    for (const std::string& line : r.cross_checks) std::printf("  %s\n", line.c_str());
  }
  std::printf("\n%d sanity check(s) failed\n", failures);
  if (!HaveMujoco()) std::printf("(built without MuJoCo: Bullet only)\n");
}

}  // namespace
}  // namespace ringtoss

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  ringtoss::PrintTable();
  return 0;
}
