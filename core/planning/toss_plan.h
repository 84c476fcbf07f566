#pragma once
// The whole toss (of the ring, or of the peg in game peg_into_ring) as one time-stamped joint
// trajectory of the arm, with gripper commands and phase labels: pregrasp → grasp → close (squeeze
// with the force limit) → lift → pre-throw (a slow move to the throw's start) → settle → throw →
// release (the fingers open) → follow-through (the arm stops within its limits). Every move
// between two rests is a quintic from rest to rest (or through Cartesian waypoints for the
// straight approach and lift) timed to stay within a fraction of every joint's velocity and
// acceleration limit; the throw is the strategy's own trajectory.
// The whole trajectory is checked against the limits; a plan that breaks one is refused with the
// limit it breaks, unless ignore_limits (then the violation is kept in the plan).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/collision/motion_clearance.h"
#include "core/model/robot_model.h"
#include "core/planning/plan_phase.h"
#include "core/planning/circular_throw.h"
#include "core/planning/plan_phase.h"
#include "core/planning/grasp_plan.h"
#include "core/planning/plan_phase.h"
#include "core/planning/projectile.h"
#include "core/planning/plan_phase.h"
#include "core/planning/sampled_throw.h"
#include "core/planning/plan_phase.h"
#include "core/planning/throw_plan.h"
#include "core/planning/plan_phase.h"
#include "core/planning/transit_planner.h"
#include "core/scene/scene.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

struct TossPlanOptions {
  ThrowStrategy strategy = ThrowStrategy::kCircular;
  // Push or sling; nullopt: both are planned and the one whose hand stays further from the flying
  // ring is kept (the study's Fig. 5 choice, made so that the gripper does not block the flight).
  std::optional<GraspStyle> grasp_style;
  GraspOptions grasp;
  CircularThrowOptions circular;
  SampledThrowOptions sampled;
  bool ignore_limits = false;
  // Moves other than the throw use at most these fractions of the joints' limits.
  double move_velocity_fraction = 0.5;
  double move_acceleration_fraction = 0.5;
  double approach_speed_mps = 0.1;  // the pads' speed on the straight approach and lift
  // The smallest distance the robot may come to the scene, to itself, and (while held, but for
  // the fingers) to the thrown object; a plan closer than this is repaired or refused.
  double min_clearance_m = 0.01;
  TransitOptions transit;  // the OMPL search for a transit move that the straight one cannot make
  double close_settle_s = 0.3;
  double prethrow_settle_s = 1.0;  // the study: let the ring settle before the throw
  // The fingers are told to open this long before the release instant, so that they let go at it:
  // the world applies a command at the first step at or after its time, and an opening finger
  // stops squeezing in that step. < 0: one time step.
  double release_lag_s = -1.0;
  // After the release the hand falls with the ring and backs off along the throw for this long
  // (toss_plan.cpp: FollowThrough), then stops; 0: it just stops.
  double drop_away_s = 0.15;
  // Back-off accelerations tried (m/s²); the plan keeps the one whose hand stays furthest from the
  // predicted flight of the ring (TossPlan::follow_through_clearance_m).
  std::vector<double> drop_away_backoffs_mps2 = {0.0, 3.0, 6.0, 9.0, 12.0};
  // ... and downward accelerations, as fractions of g (1: the hand falls with the ring).
  std::vector<double> drop_away_fall_fractions = {1.0, 1.3, 1.6, 2.0, 2.5};
};

struct PlanSegment {
  PlanPhase phase = PlanPhase::kPregrasp;
  double start_time_s = 0.0;
  double end_time_s = 0.0;
};

// The time step and the finger speeds are the scene's (Scene::simulation), shared with the world.
struct TossPlan {
  TossPlanOptions options;
  SimulationSettings simulation;  // the scene's when planned: the world must step with the same
  GraspPlan grasp;
  ThrowPlan throw_plan;
  std::vector<std::string> joint_names;    // the arm joints the trajectory commands
  std::vector<int> arm_q_indices;
  std::vector<TrajectoryKnot> knots;       // the whole toss (q, qd, qdd, gripper, phase)
  std::vector<PlanSegment> segments;
  double throw_start_time_s = 0.0;
  double release_time_s = 0.0;             // the planned release instant (trajectory time)
  double release_command_time_s = 0.0;     // when the fingers are told to open
  double end_time_s = 0.0;
  Eigen::Vector3d p_goal_W = Eigen::Vector3d::Zero();  // ThrowGoal: the peg-top or the ring-top centre
  LandingPrediction predicted;             // the planned release state's discrete flight
  std::optional<LimitViolation> limit_violation;  // only with ignore_limits
  // The drop-away chosen, and the smallest distance between the hand or fingers and the ring's
  // predicted flight during the first 0.3 s after the release (negative: they would touch).
  double drop_away_backoff_mps2 = 0.0;
  double drop_away_fall_fraction = 0.0;
  double follow_through_clearance_m = 0.0;
  // The whole plan against the scene and itself (plan_clearance.h), per segment.
  ClearanceReport clearance;
  int transit_repairs = 0;  // transit moves planned around obstacles (OMPL)
  std::vector<double> transit_repair_durations_s;  // the planning time of each
  JointTrajectory Trajectory(const RobotModel& robot) const { return JointTrajectory(robot, joint_names, knots); }
};

// The context the throw planners work in, for the scene's thrown object (the ring, or the peg)
// held as `grasp` says, starting from its lift.
ThrowContext MakeThrowContext(const Scene& scene, const RobotModel& robot, const GraspPlan& grasp,
                              GraspStyle grasp_style);

// The arm's movable joints (the scene's robot.arm chain), as q indices.
std::vector<int> ArmQIndices(const RobotModel& robot, const Scene& scene);

ThrowPlan PlanThrow(const ThrowContext& context, const TossPlanOptions& options);

// What the assemblies of one grasp's throw candidates share: the collision model and the transit
// moves already planned (the move to the pregrasp is the same for every throw).
struct AssemblyCache {
  struct Transit {
    Eigen::VectorXd q_from, q_to;
    bool holding = false;
    std::vector<Eigen::VectorXd> waypoints_arm;
    bool repaired = false;
    double duration_s = 0.0;
  };
  std::vector<Transit> transits;
  // The straight moves of the hand (approach and lift) as IK waypoints.
  struct Straight {
    Eigen::VectorXd q_from, q_to;
    std::vector<Eigen::VectorXd> waypoints_arm;
  };
  std::vector<Straight> straights;
};

// Puts grasp and throw together into the whole toss from q_start. Throws PlanError for a limit
// the trajectory would break (unless options.ignore_limits).
TossPlan AssembleTossPlan(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                          const GraspPlan& grasp, const ThrowPlan& throw_plan, const TossPlanOptions& options,
                          AssemblyCache* cache = nullptr);

// The finger q the planner expects at each time step after the open command (entry 0: on the
// tube, when it is given): the world's finger loop (finger_loop.h) with the world's default gains,
// the fingers' mass, the scene's time step, open speed and force limit.
std::vector<double> PlannedFingerOpening(const RobotModel& robot, const Scene& scene, const GraspPlan& grasp, int steps);

// The smallest distance between the hand or fingers and the flying object's predicted flight in
// the first 0.3 s after the release at t_release_s (the fingers told to open at t_command_s, as
// PlannedFingerOpening; the pads left out while still on the tube), with the arm on `knots` (the
// whole plan's, absolute times). Negative: they overlap.
struct FlightClearance {
  double distance_m = std::numeric_limits<double>::infinity();
  double t_s = 0.0;  // after the release
  int link = -1;     // the robot link nearest the flying object
};
FlightClearance FollowThroughClearance(const RobotModel& robot, const Scene& scene, const GraspPlan& grasp,
                                       const ThrowPlan& throw_plan, const std::vector<std::string>& joint_names,
                                       const std::vector<int>& arm, const std::vector<TrajectoryKnot>& knots,
                                       double t_release_s, double t_command_s);

// PlanThrow and AssembleTossPlan for the grasp, for options.grasp_style or (nullopt) for both
// styles, keeping the larger follow-through clearance. Throws the first style's error when none
// works.
TossPlan PlanThrowAndAssemble(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                              const GraspPlan& grasp, const TossPlanOptions& options);

// PlanGrasp, then PlanThrowAndAssemble.
TossPlan PlanToss(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q_start,
                  const TossPlanOptions& options);

}  // namespace ringtoss
