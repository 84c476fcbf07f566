#pragma once
// How much release error a plan tolerates: the landing tolerance (the hole's radius less the
// peg's, narrowed by the thrown object's tilt at the crossing) less the planned landing error,
// against the sensitivity of the landing point (the planner's own prediction, thrown_flight.h: the
// discrete flight, through the scene's air when it is on)
// to the release instant and to the release velocity, both by finite differences:
//   timing: the release state taken along the plan's own trajectory δ = ±1 ms from the planned
//     instant (late: the hand is already in its follow-through), the worse one-sided slope;
//   velocity: ±1 mm/s on each axis, the Jacobian's largest singular value (the worst direction).
// A level ballistic release at constant velocity v lands |v| δ further for a release δ later, so
// its timing margin is (tolerance − error) / |v_h| (release_margin_test).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

#include "core/model/robot_model.h"
#include "core/planning/toss_plan.h"
#include "core/scene/scene.h"

namespace ringtoss {

// The thrown object's state if it were released at the planned instant + δ.
struct ReleaseSample {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_W = Eigen::Matrix3d::Identity();
};

struct ReleaseMargin {
  double hole_clearance_m = 0.0;  // hole radius − peg radius (level)
  double tilt_rad = 0.0;          // the thrown object's axis from vertical at the crossing
  double tolerance_m = 0.0;       // the clearance narrowed by the tilt (>= 0)
  double planned_error_m = 0.0;   // the planned release's predicted landing error
  double landing_margin_m = 0.0;  // tolerance − planned error (may be < 0)
  double timing_sensitivity_m_per_s = 0.0;  // landing shift per second of release timing
  double velocity_sensitivity_s = 0.0;      // landing shift (m) per m/s of release velocity
  double timing_margin_s = 0.0;     // landing margin / timing sensitivity
  double velocity_margin_mps = 0.0;  // landing margin / velocity sensitivity
};

inline constexpr double kMarginTimeStep_s = 1e-3;
inline constexpr double kMarginVelocityStep_mps = 1e-3;

// The tolerance a level hole of clearance c leaves to a tilted thrown object: the ring's hole
// seen from above narrows to (R − r) cos θ − r sin θ; less the peg's radius; at least 0.
double TiltedTolerance(const Scene& scene, double tilt_rad);

// The margin of any release (state_at(δ) for δ in ±kMarginTimeStep_s) at the scene's gravity and
// time step, aiming at p_goal_W. Throws PlanError when the planned release never comes down
// through the goal's height.
ReleaseMargin ComputeReleaseMargin(const Scene& scene, const std::function<ReleaseSample(double)>& state_at,
                                   const Eigen::Vector3d& p_goal_W);

// The plan's: its trajectory (the throw, then the follow-through) around release_time_s.
ReleaseMargin PlanReleaseMargin(const Scene& scene, const RobotModel& robot, const TossPlan& plan);

}  // namespace ringtoss
