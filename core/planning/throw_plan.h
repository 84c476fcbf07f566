#pragma once
// What a throw planner produces: the arm's joint trajectory from rest at the throw's start to the
// release instant, and the thrown object's planned state at release (the ring's, or the peg's in
// game peg_into_ring: "the ring" below stands for either). Shared by the circular strategy
// (circular_throw.h) and the sampled strategy (sampled_throw.h); the workflow (toss_plan.h) puts
// it between the pre-throw and the follow-through. World frame W, SI units.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/ik/pose_ik.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

enum class ThrowStrategy { kCircular, kSampled };
const char* ThrowStrategyName(ThrowStrategy strategy);
// "circular" | "sampled"; throws InputError otherwise.
ThrowStrategy ParseThrowStrategy(const std::string& name);

// Which way the gripper holds the ring along the throw (the study's Fig. 5): pushing (the gripper
// behind the ring, which flies away from the pads' tips) or slinging (the gripper ahead, the ring
// trailing; the study found it slides out sooner, and the hand is in the ring's way).
enum class GraspStyle { kPush, kSling };
const char* GraspStyleName(GraspStyle style);
GraspStyle ParseGraspStyle(const std::string& name);  // "push" | "sling"; InputError otherwise

// Everything a throw planner needs to know.
struct ThrowContext {
  const RobotModel* robot = nullptr;
  const Scene* scene = nullptr;
  // The held object's frame H fixed in the hand while grasped (the ring's: centre, z along its
  // axis; the peg's: centre of mass, z along its axis; +x towards the wrist): IK on this frame
  // places the object itself, not the gripper.
  IkFrame held_in_hand;
  // The robot's configuration when the throw planning starts (the lifted grasp; every joint,
  // fingers closed on the ring). Seeds IK; joints outside the arm keep their values.
  Eigen::VectorXd q_seed;
  // Movable joints the planner may move (the scene's robot.arm chain), as indices into q.
  std::vector<int> arm_q_indices;
  // Where H's origin should pass: ThrowGoal (the centre of the peg's top face; in peg_into_ring,
  // the ring's centre at its top's height).
  Eigen::Vector3d p_goal_W = Eigen::Vector3d::Zero();
  double time_step_s = 0.001;  // the simulator's step, for the discrete-flight correction
  GraspStyle grasp_style = GraspStyle::kPush;
  // Every candidate a planner would return is first offered here: an empty rejection accepts it,
  // otherwise the reason it is refused (the workflow assembles the whole toss and checks its
  // clearance) and the planner goes on to its next candidate. Unset: every candidate is accepted.
  std::function<PlanRejection(const struct ThrowPlan&)> candidate_filter;
};

// The kind of failure a limit violation is (a velocity step at an end knot counts as velocity).
constexpr PlanFailure LimitFailure(LimitKind kind) {
  switch (kind) {
    case LimitKind::kPosition: return PlanFailure::kPositionLimit;
    case LimitKind::kAcceleration: return PlanFailure::kAccelerationLimit;
    case LimitKind::kVelocity:
    case LimitKind::kVelocityStep: return PlanFailure::kVelocityLimit;
  }
  return PlanFailure::kOther;
}

// The circle the ring's centre travels in the circular strategy.
struct ThrowCircle {
  std::string joint_name;                                // the joint that turns
  Eigen::Vector3d axis_point_W = Eigen::Vector3d::Zero();  // a point on the joint's axis
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();       // unit; positive joint rate turns about +axis
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();      // the circle's centre (on the axis)
  double radius_m = 0.0;                                   // of the ring centre's path
  double travel_rad = 0.0;                                 // joint travel from throw start to release (> 0)
  double joint_rate_rad_s = 0.0;                           // signed joint velocity at release
  double joint_acceleration_rad_s2 = 0.0;                  // signed, constant over the throw
  double constant_velocity_duration_s = 0.0;               // T_cv = travel / |rate|
  double constant_acceleration_duration_s = 0.0;           // T_ca = 2 T_cv (the throw's duration)
  Eigen::Vector3d p_release_W = Eigen::Vector3d::Zero();   // ring centre at release (tangent point)
  Eigen::Vector3d tangent_W = Eigen::Vector3d::Zero();     // unit, the ring centre's direction of motion
  // Horizontal distance from the tangent line to the goal (0 up to roundoff: the tangent passes
  // through the goal) and along it from the release point to the goal.
  double tangent_miss_m = 0.0;
  double tangent_length_m = 0.0;
};

// The sampled strategy's bookkeeping (the study's Algorithm 1 reported 0 of 28).
struct SampledThrowStats {
  int samples = 0;            // release positions drawn
  int ik_failures = 0;        // release or pre-release pose unreachable
  int optimizations = 0;      // trajectory optimisations started ("tries")
  int successes = 0;          // optimisations that met every constraint
  double best_violation = 0;  // largest constraint violation of the best optimisation (0 on success)
  int air_unreachable = 0;    // samples the air kept from the goal (air on)
  std::string air_failure;    // the last one's reason
  std::string last_failure;   // why the last try failed, one line
  PlanFailure last_failure_kind = PlanFailure::kOther;
};

// How the throw was aimed through the scene's air (docs/air.md): the release solved by shooting
// (Newton on the crossing point) through the air flight at the simulator's step, and the vacuum's
// aim from the same start for comparison (its release flown through the same air).
struct AirAim {
  int iterations = 0;       // Newton steps
  double residual_m = 0.0;  // the solved miss components' norm at the end
  Eigen::Vector3d p_release_vacuum_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_release_vacuum_W = Eigen::Vector3d::Zero();
  double vacuum_landing_error_m = 0.0;  // the vacuum aim's crossing through air to the goal; NaN: never crosses
};

struct ThrowPlan {
  ThrowStrategy strategy = ThrowStrategy::kCircular;
  GraspStyle grasp_style = GraspStyle::kPush;
  // The arm joints the trajectory commands, and its knots: t = 0 at rest at the throw's start, the
  // last knot at the release instant (t = duration_s) with the release joint velocity. Every knot
  // carries q, qd and qdd (quintic Hermite between knots).
  std::vector<std::string> joint_names;
  std::vector<TrajectoryKnot> knots;
  double duration_s = 0.0;
  Eigen::VectorXd q_start;    // every movable joint, at the throw's start (at rest)
  Eigen::VectorXd q_release;  // every movable joint, at release
  Eigen::VectorXd qd_release; // every movable joint, at release (0 off the arm)
  // The ring's planned state at release: pose, velocity of its centre, angular velocity.
  Eigen::Isometry3d X_WHeld_release = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_release_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_release_W = Eigen::Vector3d::Zero();
  double flight_time_s = 0.0;  // planned, release to the goal's height
  std::optional<ThrowCircle> circle;         // circular strategy
  std::optional<SampledThrowStats> sampled;  // sampled strategy
  std::optional<AirAim> air;                 // with the scene's air on
};

// The held frame's spatial velocity at (q, qd): linear velocity of its origin and angular velocity.
struct FrameVelocity {
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();
};
FrameVelocity HeldVelocityInHand(const ThrowContext& context, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
// X_WHeld at q for the object held in the hand.
Eigen::Isometry3d HeldPoseInHand(const ThrowContext& context, const Eigen::VectorXd& q);

}  // namespace ringtoss
