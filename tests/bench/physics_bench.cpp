// Simulated steps per second of PhysicsWorld (Bullet, double precision) in four scenarios of the
// default scene (scenes/ring_toss.yaml, 1 ms step), with computed-torque control (the default) and
// with joint motors, side by side with the same scene in MuJoCo (MJCF generated from our Scene and
// RobotModel by tests/bench/mjcf_scene.cpp, under the same computed-torque law):
//   hold:   the arm (joint 1 at −90°) holding the ring still in the closed gripper; the closing
//           (0.7 s, as in physics_world_test) is not timed;
//   flight: the ring in free flight 3 m up, thrown upwards so that it is back at 3 m after 1 s;
//   drop:   the ring dropped flat, centred, from 0.15 m above the peg top: the first 1 s;
//   follow: holding the ring, joint 1 swings 0.5 rad out and back over 2 s (a JointTrajectory).
// Rules of /work/shared/reference/bullet-notes.md: the engines are interleaved (7 rounds per
// scenario; each round a fixed number of steps per engine, the engine order rotating from round
// to round) and the result is the median of the per-round ratios Bullet ÷ MuJoCo steps/s (above 1:
// Bullet is faster). Steps/s per engine are the medians of its rounds; real-time factor = steps/s·h.
//
// Before the timed rounds an untimed, instrumented run of every engine checks that it does the
// same thing physically (ring slip in the hand, the parabola, the ring around the peg, tracking);
// in the follow it measures max |q − q_ref| over the arm joints, the number that decides between
// the two control modes. Results: benchmark counters, and a table on stdout after the benchmarks.
//
// Run: build/tests/bench/physics_bench (Release). Without MuJoCo at build time
// (RINGTOSS_BENCH_WITH_MUJOCO undefined) only the Bullet columns are measured.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/flight.h"
#include "core/physics/grasp_geometry.h"
#include "core/physics/physics_world.h"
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
constexpr int kCloseSteps = 700;     // closing the gripper on the ring (untimed)
constexpr int kHoldSteps = 1000;     // per round
constexpr int kFlightSteps = 1000;   // per round (1 s up and down)
constexpr int kDropSteps = 1000;     // per round: the first 1 s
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

// What the scenarios need of a simulator; Step(n) is the only call inside the timed blocks.
class Sim {
 public:
  virtual ~Sim() = default;
  virtual void Step(int steps) = 0;
  virtual void ResetRobot(const VectorXd& q) = 0;  // teleport at rest, hold there
  virtual VectorXd q() const = 0;
  virtual VectorXd arm_reference_q() const = 0;
  virtual RingState ring_state() const = 0;
  virtual void SetRingState(const RingState& state) = 0;
  virtual Isometry3d HandPose() const = 0;
  virtual void CloseGripper() = 0;
  virtual double gripper_force_N() const = 0;
  virtual void FollowTrajectory(const JointTrajectory& trajectory) = 0;
  virtual bool RingTouches(SceneBody body) const = 0;
};

class BulletSim : public Sim {
 public:
  BulletSim(const SceneState& state, const VectorXd& q, ControlMode mode) {
    PhysicsSettings settings;
    settings.time_step_s = state.scene().time_step_s;
    settings.control = mode;
    world_ = std::make_unique<PhysicsWorld>(state.scene(), state.robot(), q, settings);
    hand_ = state.robot().GetLinkIndex("wsg_body");
  }
  void Step(int steps) override { world_->Step(steps); }
  void ResetRobot(const VectorXd& q) override { world_->SetRobotPositions(q); }
  VectorXd q() const override { return world_->q(); }
  VectorXd arm_reference_q() const override { return world_->arm_reference_q(); }
  RingState ring_state() const override { return world_->ring_state(); }
  void SetRingState(const RingState& state) override { world_->SetRingState(state); }
  Isometry3d HandPose() const override { return world_->LinkPose(hand_); }
  void CloseGripper() override { world_->CloseGripper(); }
  double gripper_force_N() const override { return world_->gripper_force_N(); }
  void FollowTrajectory(const JointTrajectory& trajectory) override { world_->FollowTrajectory(trajectory); }
  bool RingTouches(SceneBody body) const override { return world_->RingTouches(body); }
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
    settings.time_step_s = state.scene().time_step_s;
    world_ = std::make_unique<bench::MujocoWorld>(state.scene(), state.robot(), q, settings, closed_gap_m);
  }
  void Step(int steps) override { world_->Step(steps); }
  void ResetRobot(const VectorXd& q) override {
    const RingState ring = world_->ring_state();
    world_->Reset(q);
    world_->SetRingState(ring);
  }
  VectorXd q() const override { return world_->q(); }
  VectorXd arm_reference_q() const override { return world_->arm_reference_q(); }
  RingState ring_state() const override { return world_->ring_state(); }
  void SetRingState(const RingState& state) override { world_->SetRingState(state); }
  Isometry3d HandPose() const override { return world_->LinkPose("wsg_body"); }
  void CloseGripper() override { world_->CloseGripper(); }
  double gripper_force_N() const override { return world_->gripper_force_N(); }
  void FollowTrajectory(const JointTrajectory& trajectory) override { world_->FollowTrajectory(trajectory); }
  bool RingTouches(SceneBody body) const override { return world_->RingTouches(body); }
  const bench::MujocoWorld& world() const { return *world_; }

 private:
  std::unique_ptr<bench::MujocoWorld> world_;
};
#endif

// --- The scene and the scenarios' shared pieces ---

struct Setup {
  SceneState state = SceneState::LoadFile(kScenePath);
  double h = state.scene().time_step_s;
  std::vector<bool> arm;  // per q index: an arm joint (not a finger)
  double closed_gap_m = 0.0;
  Setup() {
    for (const int j : state.robot().movable_joints()) arm.push_back(state.robot().joints()[j].type != JointType::kPrismatic);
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
  double ArmError(const VectorXd& q, const VectorXd& q_ref) const {
    double worst = 0.0;
    for (int k = 0; k < q.size(); ++k) {
      if (arm[k]) worst = std::max(worst, std::abs(q(k) - q_ref(k)));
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

// The ring's centre in the hand (wsg_body) frame.
Vector3d RingInHand(const Sim& sim) { return (sim.HandPose().inverse() * sim.ring_state().X_WRing).translation(); }

// The ring placed between the open pads, the gripper closed on it (untimed).
void Grasp(Sim& sim, const Setup& setup) {
  const VectorXd q = setup.GraspPose();
  RingState ring;
  ring.X_WRing = RingPoseBetweenPads(setup.state.robot(), q, setup.state.scene().robot.X_WBase, setup.state.scene().ring);
  sim.SetRingState(ring);
  sim.CloseGripper();
  sim.Step(kCloseSteps);
}

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// --- Results ---

struct EngineResult {
  bool present = false;
  std::vector<double> round_s;  // wall time of each timed round
  double steps_per_s = 0.0;     // median over rounds
  std::vector<std::string> checks;  // physical sanity lines
  bool sane = true;
  // Scenario-specific numbers (NaN when not measured).
  double slip_mm = NAN;          // hold/follow: largest ring displacement in the hand
  double tracking_rad = NAN;     // follow: max |q − q_ref| over the arm joints
  double flight_error_m = NAN;   // flight: |p − discrete solution| after 1 s
  Isometry3d X_end = Isometry3d::Identity();  // the ring after the sanity run
};

struct ScenarioResult {
  std::string name;
  int steps_per_round = 0;
  std::array<EngineResult, 3> engines;
  double ratio_torque = NAN, ratio_motors = NAN;  // median of per-round ratios vs MuJoCo
  double torque_over_motors = NAN;                // median of per-round ratios
  std::vector<std::string> cross_checks;          // engine against engine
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

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

void Check(EngineResult& r, bool ok, const std::string& text) {
  r.checks.push_back(std::string(ok ? "ok   " : "FAIL ") + text);
  if (!ok) r.sane = false;
}

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The interleaved timing: per round every engine (in rotating order) gets `prepare` (untimed) and
// then `steps` timed steps.
void TimeRounds(ScenarioResult& result, std::array<std::unique_ptr<Sim>, 3>& sims, int steps,
                const std::function<void(Engine, Sim&)>& prepare,
                const std::function<void(Engine, Sim&)>& after = nullptr) {
  result.steps_per_round = steps;
  for (int round = 0; round < kRounds; ++round) {
    for (int k = 0; k < 3; ++k) {
      const int e = (k + round) % 3;
      if (!sims[e]) continue;
      const Engine engine = kEngines[e];
      if (prepare) prepare(engine, *sims[e]);
      const auto t0 = std::chrono::steady_clock::now();
      sims[e]->Step(steps);
      const auto t1 = std::chrono::steady_clock::now();
      result.engines[e].round_s.push_back(Seconds(t1 - t0));
      if (after) after(engine, *sims[e]);
    }
  }
  std::vector<double> torque, motors, tm;
  for (EngineResult& r : result.engines) {
    if (!r.present) continue;
    std::vector<double> rates;
    for (const double s : r.round_s) rates.push_back(steps / s);
    r.steps_per_s = Median(rates);
  }
  const auto& ct = result.engines[0].round_s;
  const auto& jm = result.engines[1].round_s;
  const auto& mj = result.engines[2].round_s;
  for (int i = 0; i < kRounds; ++i) {
    tm.push_back(jm[i] / ct[i]);
    if (!mj.empty()) {
      torque.push_back(mj[i] / ct[i]);  // (steps/ct) / (steps/mj)
      motors.push_back(mj[i] / jm[i]);
    }
  }
  result.ratio_torque = Median(torque);
  result.ratio_motors = Median(motors);
  result.torque_over_motors = Median(tm);
}

std::array<std::unique_ptr<Sim>, 3> MakeSims(const Setup& setup, const VectorXd& q, ScenarioResult& result) {
  std::array<std::unique_ptr<Sim>, 3> sims;
  for (int e = 0; e < 3; ++e) {
    sims[e] = MakeSim(kEngines[e], setup, q);
    result.engines[e].present = sims[e] != nullptr;
  }
  return sims;
}

// --- Scenarios ---

ScenarioResult RunHold() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "hold";
  auto sims = MakeSims(setup, setup.GraspPose(), result);
  std::array<Vector3d, 3> before;
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    Grasp(*sims[e], setup);
    before[e] = RingInHand(*sims[e]);
    EngineResult& r = result.engines[e];
    r.slip_mm = 0.0;
    const double force = sims[e]->gripper_force_N();
    Check(r, std::abs(force - setup.state.scene().robot.gripper_force_limit_N) < 1e-6,
          Format("after closing the gripper squeezes with %.3f N (limit %.0f N)", force,
                 setup.state.scene().robot.gripper_force_limit_N));
  }
  TimeRounds(result, sims, kHoldSteps, nullptr, [&](Engine engine, Sim& sim) {
    const int e = static_cast<int>(engine);
    EngineResult& r = result.engines[e];
    r.slip_mm = std::max(r.slip_mm, 1e3 * (RingInHand(sim) - before[e]).norm());
    r.X_end = sim.ring_state().X_WRing;
  });
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    Check(r, r.slip_mm < 1.0,
          Format("ring slip in the hand over %.0f s of holding: %.4f mm (< 1 mm)", kRounds * kHoldSteps * setup.h,
                 r.slip_mm));
    Check(r, sims[e]->RingTouches(SceneBody::kRobot) && !sims[e]->RingTouches(SceneBody::kGround),
          "ring still touches the fingers, not the ground");
    const Vector3d p = RingInHand(*sims[e]);
    r.checks.push_back(Format("     ring centre in the hand frame (%.4f, %.4f, %.4f) m", p.x(), p.y(), p.z()));
  }
  if (sims[2]) {
    const double d = (result.engines[0].X_end.translation() - result.engines[2].X_end.translation()).norm();
    result.cross_checks.push_back(Format("ring position bullet/torque vs mujoco after the hold: %.3f mm apart", 1e3 * d));
  }
  return result;
}

ScenarioResult RunFlight() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "flight";
  const VectorXd q0 = setup.state.q();
  auto sims = MakeSims(setup, q0, result);
  RingState start;
  start.X_WRing = Isometry3d(Eigen::AngleAxisd(0.3, Vector3d(1, 1, 0).normalized()));
  start.X_WRing.translation() = Vector3d(0.5, -1.0, 3.0);  // clear of the robot
  const Vector3d g = setup.state.scene().gravity_W;
  start.v_WRing = Vector3d(0.5, 0.3, -g.z() * kFlightSteps * setup.h / 2);  // back at 3 m after 1 s
  start.w_WRing = Vector3d(0.5, 1.0, 2.0);
  auto reset = [&](Engine, Sim& sim) {
    sim.ResetRobot(q0);
    sim.SetRingState(start);
  };
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    reset(kEngines[e], *sims[e]);
    bool touched = false;
    double lowest = INFINITY;
    for (int i = 0; i < kFlightSteps; ++i) {
      sims[e]->Step(1);
      for (const SceneBody body : {SceneBody::kRobot, SceneBody::kPeg, SceneBody::kPlatform, SceneBody::kGround}) {
        touched = touched || sims[e]->RingTouches(body);
      }
      lowest = std::min(lowest, sims[e]->ring_state().X_WRing.translation().z());
    }
    const RingState end = sims[e]->ring_state();
    r.X_end = end.X_WRing;
    const Vector3d p_discrete =
        DiscreteFlightPosition(start.X_WRing.translation(), start.v_WRing, g, setup.h, kFlightSteps);
    r.flight_error_m = (end.X_WRing.translation() - p_discrete).norm();
    Check(r, !touched && lowest > 2.9, Format("no contact in flight (lowest centre height %.3f m)", lowest));
    Check(r, r.flight_error_m < 1e-6,
          Format("after 1 s the centre is %.3g m from the discrete (symplectic Euler) parabola", r.flight_error_m));
  }
  for (int e = 1; e < 3; ++e) {
    if (!sims[e]) continue;
    result.cross_checks.push_back(
        std::string("orientation after 1 s of tumbling, ") + EngineName(kEngines[e]) + " vs bullet/torque: " +
        Format("%.3g rad apart", AngleBetween(result.engines[0].X_end.linear(), result.engines[e].X_end.linear())));
  }
  TimeRounds(result, sims, kFlightSteps, reset);
  return result;
}

ScenarioResult RunDrop() {
  const Setup& setup = TheSetup();
  ScenarioResult result;
  result.name = "drop";
  const VectorXd q0 = setup.state.q();
  auto sims = MakeSims(setup, q0, result);
  const CylinderSpec& peg = setup.state.scene().peg;
  RingState start;
  start.X_WRing.translation() = PegTopCentre(peg) + Vector3d(0, 0, 0.15);
  auto reset = [&](Engine, Sim& sim) {
    sim.ResetRobot(q0);
    sim.SetRingState(start);
  };
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    reset(kEngines[e], *sims[e]);
    double landed_s = NAN;
    bool touched_peg = false;
    for (int i = 0; i < kDropSteps; ++i) {
      sims[e]->Step(1);
      if (std::isnan(landed_s) && sims[e]->RingTouches(SceneBody::kGround)) landed_s = (i + 1) * setup.h;
      touched_peg = touched_peg || sims[e]->RingTouches(SceneBody::kPeg);
    }
    const RingState end = sims[e]->ring_state();
    r.X_end = end.X_WRing;
    const PegEncirclement over = EvaluateRingOverPeg(end.X_WRing, setup.state.scene().ring, peg);
    Check(r, over.over_peg, "after 1 s the ring is around the peg: " + over.reason);
    Check(r, !std::isnan(landed_s), Format("lands on the ground at t = %.3f s; touched the peg: ", landed_s) +
                                        (touched_peg ? "yes" : "no"));
    Check(r, end.v_WRing.norm() < 0.01 && end.w_WRing.norm() < 0.1,
          Format("at 1 s nearly at rest: %.2g m/s, %.2g rad/s; centre height %.4f m", end.v_WRing.norm(),
                 end.w_WRing.norm(), end.X_WRing.translation().z()));
  }
  for (int e = 1; e < 3; ++e) {
    if (!sims[e]) continue;
    const Vector3d d = result.engines[e].X_end.translation() - result.engines[0].X_end.translation();
    result.cross_checks.push_back(std::string("ring after 1 s, ") + EngineName(kEngines[e]) + " vs bullet/torque: " +
                                  Format("%.2f mm apart, tilt %.3g rad", 1e3 * d.norm(),
                                         AngleBetween(result.engines[0].X_end.linear(), result.engines[e].X_end.linear())));
  }
  TimeRounds(result, sims, kDropSteps, reset);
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
  std::array<Vector3d, 3> before;
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    if (const auto violation = trajectory.CheckLimits(setup.state.robot())) {
      Check(r, false, "trajectory violates a limit: " + DescribeLimitViolation(*violation, setup.state.robot()));
    }
    Grasp(*sims[e], setup);
    before[e] = RingInHand(*sims[e]);
    // The instrumented follow: tracking and slip at every step.
    sims[e]->FollowTrajectory(trajectory);
    r.tracking_rad = 0.0;
    r.slip_mm = 0.0;
    bool held = true;
    for (int i = 0; i < follow_steps; ++i) {
      sims[e]->Step(1);
      r.tracking_rad = std::max(r.tracking_rad, setup.ArmError(sims[e]->q(), sims[e]->arm_reference_q()));
      r.slip_mm = std::max(r.slip_mm, 1e3 * (RingInHand(*sims[e]) - before[e]).norm());
      held = held && sims[e]->RingTouches(SceneBody::kRobot);
    }
    Check(r, held, "ring touches the fingers at every step of the follow");
    const double end_error = setup.ArmError(sims[e]->q(), setup.GraspPose());
    Check(r, end_error < 1e-3, Format("back at the start pose after the follow (max arm error %.2g rad)", end_error));
  }
  TimeRounds(
      result, sims, follow_steps, [&](Engine, Sim& sim) { sim.FollowTrajectory(trajectory); },
      [&](Engine engine, Sim& sim) {
        const int e = static_cast<int>(engine);
        result.engines[e].slip_mm = std::max(result.engines[e].slip_mm, 1e3 * (RingInHand(sim) - before[e]).norm());
      });
  for (int e = 0; e < 3; ++e) {
    if (!sims[e]) continue;
    EngineResult& r = result.engines[e];
    Check(r, r.slip_mm < 1.0,
          Format("ring slip in the hand over %.0f follows: %.4f mm (< 1 mm)", 1 + kRounds, r.slip_mm));
    Check(r, !sims[e]->RingTouches(SceneBody::kGround), "ring not on the ground at the end");
    r.checks.push_back(Format("     max |q - q_ref| over the arm joints during the first follow: %.3g rad (%.3g deg)",
                              r.tracking_rad, r.tracking_rad * 180 / M_PI));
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
    state.counters[std::string(keys[e]) + "_steps_per_s"] = r.steps_per_s;
    state.counters[std::string(keys[e]) + "_rtf"] = r.steps_per_s * h;
    if (!std::isnan(r.slip_mm)) state.counters[std::string(keys[e]) + "_slip_mm"] = r.slip_mm;
    if (!std::isnan(r.tracking_rad)) state.counters[std::string(keys[e]) + "_track_rad"] = r.tracking_rad;
  }
  if (!std::isnan(result.ratio_torque)) state.counters["ratio_torque_mujoco"] = result.ratio_torque;
  if (!std::isnan(result.ratio_motors)) state.counters["ratio_motors_mujoco"] = result.ratio_motors;
  state.counters["ratio_torque_motors"] = result.torque_over_motors;
  state.counters["sane"] = sane ? 1.0 : 0.0;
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
  std::printf("\nringtoss physics: steps/s at h = %.3g s (real-time factor = steps/s * h), %d interleaved rounds;\n"
              "ratio = median over rounds of (Bullet steps/s) / (MuJoCo steps/s), > 1: Bullet faster\n\n",
              TheSetup().h, kRounds);
  std::printf("%-8s %6s | %14s %14s %14s | %12s %12s %13s\n", "scenario", "steps", "bullet/torque", "bullet/motors",
              "mujoco", "torque/mujoco", "motors/mujoco", "torque/motors");
  for (const ScenarioResult& r : results) {
    auto rate = [&](int e) {
      return r.engines[e].present ? Format("%8.0f (%4.1fx)", r.engines[e].steps_per_s, r.engines[e].steps_per_s * TheSetup().h)
                                  : std::string("n/a");
    };
    auto ratio = [](double v) { return std::isnan(v) ? std::string("n/a") : Format("%.2f", v); };
    std::printf("%-8s %6d | %14s %14s %14s | %12s %12s %13s\n", r.name.c_str(), r.steps_per_round, rate(0).c_str(),
                rate(1).c_str(), rate(2).c_str(), ratio(r.ratio_torque).c_str(), ratio(r.ratio_motors).c_str(),
                ratio(r.torque_over_motors).c_str());
  }
  std::printf("(steps: per engine per round; in parentheses the real-time factor)\n");
  for (const ScenarioResult& r : results) {
    if (r.name != "follow") continue;
    std::printf("\nfollow tracking, max |q - q_ref| over the arm joints:");
    for (int e = 0; e < 3; ++e) {
      if (r.engines[e].present) std::printf("  %s %.3g rad", EngineName(kEngines[e]), r.engines[e].tracking_rad);
    }
    std::printf("\n");
  }
  std::printf("\nphysical sanity checks:\n");
  for (const ScenarioResult& r : results) {
    std::printf("[%s]\n", r.name.c_str());
    for (int e = 0; e < 3; ++e) {
      if (!r.engines[e].present) continue;
      for (const std::string& line : r.engines[e].checks) std::printf("  %-14s %s\n", EngineName(kEngines[e]), line.c_str());
    }
    for (const std::string& line : r.cross_checks) std::printf("  %s\n", line.c_str());
  }
  if (!HaveMujoco()) std::printf("\n(built without MuJoCo: no comparison)\n");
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
