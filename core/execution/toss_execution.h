#pragma once
// Runs a toss plan in the physics world and measures what happened to the thrown object (the ring,
// or the peg in game peg_into_ring; "the ring" below stands for either): the grasp (how far it
// moved relative to the fingers before release), the release (when it actually left the pads, and
// its state then), the flight (every step until it rests), and the landing (where its frame's
// origin crossed the goal's height — ThrowGoal: the peg top, or the ring top —, the landing error
// there, and at rest kOverPegDefinition, or kPegInRingDefinition in peg_into_ring).
//
// Ideal grasp: the ring is welded to the hand when the fingers have closed and let go exactly at
// the planned release instant — the planner's own accuracy, free of grasp mechanics. Real grasp:
// contact and friction only (the study's problem).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/flight/flight.h"
#include "core/execution/robot_contact_watch.h"
#include "core/physics/physics_world.h"
#include "core/planning/toss_plan.h"

namespace ringtoss {

struct ExecutionOptions {
  bool ideal_grasp = false;
  double landing_timeout_s = 5.0;  // after the release: stop when the ring rests, or after this
  // Called once before the first step and after every step (e.g. RunRecorder, run_recording.h).
  std::function<void(const PhysicsWorld&)> after_step;
};

// The thrown object's state at one step of its flight (after the release).
struct FlightSample {
  double t_s = 0.0;  // world time
  BodyState state;
};

// The thrown object against the hand at one step while held: how far its frame's origin has moved
// and how far it has turned since the end of the close.
struct GraspSlipSample {
  double t_s = 0.0;  // plan time
  double slip_m = 0.0;
  double slip_rotation_rad = 0.0;
};

struct ExecutionReport {
  Game game = Game::kRingOverPeg;
  bool ideal_grasp = false;
  double start_time_s = 0.0;  // world time at which the plan's t = 0 ran
  // The largest displacement of the ring's centre relative to the hand, from the end of the
  // close until the release command, m; and its largest turn relative to the hand, rad.
  double max_slip_m = 0.0;
  double max_slip_rotation_rad = 0.0;
  // The same at every step over that span (the maxima are theirs).
  std::vector<GraspSlipSample> grasp_slip;
  // When the ring last touched the fingers (world time, relative to start_time_s like the plan's).
  double release_time_s = 0.0;
  BodyState release_state;     // the ring just after it left the pads
  bool released = false;       // the ring left the fingers at all
  bool dropped_early = false;  // the ring lost the grasp before the release command
  // Did the robot touch the ring again after the release?
  bool robot_touched_after_release = false;
  double robot_touch_time_s = 0.0;
  std::string robot_touch_link;  // the robot link it touched first
  // The robot against the scene and itself over the whole run (robot_contact_watch.h; times are
  // plan times like the others).
  RobotContactSummary robot_contacts;
  std::vector<FlightSample> flight;       // from the release until rest / timeout
  std::optional<HeightCrossing> crossing;  // the frame's origin crossing the goal's height (plan time)
  double landing_error_m = 0.0;            // NaN without a crossing
  bool rested = false;
  BodyState final_state;
  PegEncirclement over_peg;  // ring_over_peg only
  PegInRing in_ring;         // peg_into_ring only
  // Landed on target by the game's test (over_peg or in_ring), and that test's reason.
  bool on_target() const { return game == Game::kPegIntoRing ? in_ring.in_ring : over_peg.over_peg; }
  // What a robot owner calls a success: on target, the robot touched neither the scene nor
  // itself, nor the thrown object after the release (a blow-up throws instead of reporting).
  bool success() const {
    return on_target() && !robot_contacts.scene_contact && !robot_contacts.self_contact && !robot_touched_after_release;
  }
  const std::string& target_reason() const { return game == Game::kPegIntoRing ? in_ring.reason : over_peg.reason; }
  double end_time_s = 0.0;  // plan time at the end of the run
};

// Follows plan from the world's current state (it should be the scene's start: a fresh world).
// Throws SimulationError from the world, InputError when the plan does not fit the world's robot.
ExecutionReport ExecuteTossPlan(PhysicsWorld& world, const Scene& scene, const RobotModel& robot, const TossPlan& plan,
                                const ExecutionOptions& options = {});

}  // namespace ringtoss
