#pragma once
// The circular strategy (the study's best, §III-C and §V-C): one revolute joint with a vertical
// axis turns, every other joint holds a throw posture, so the ring's centre travels a horizontal
// circle about that axis. The ring is released where the circle's tangent passes through the goal
// (seen from above), level (zero vertical velocity), so T = √(2 Δz / g) (discrete-flight
// corrected), speed = tangent length / T and joint rate = speed / radius. The posture comes from
// IK on the ring's own frame at the release point, so the circle is the ring centre's, not the
// gripper's. The joint accelerates uniformly from rest over the angular travel θ:
//   constant velocity (cv): q(t) = q_r − θ + ω t,      0 ≤ t ≤ T_cv = θ / ω;
//   constant acceleration (ca, §III-C): q(t) = q_cv(0) + t/(2 T_cv) (q_cv(t/2) − q_cv(0)),
//   i.e. q_cv(0) + ½ a t² with a = ω / (2 T_cv), over T_ca = 2 T_cv, ending at q_r with rate ω.
// The default travel is as much of the joint's range as is left before the release, up to half a
// turn (the acceleration, and so the grasp's load, low: see circular_throw.cpp).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/planning/throw_plan.h"

namespace ringtoss {

struct CircularThrowOptions {
  // The joint that turns; empty: the scene's robot.throw_joints, each in turn until one works.
  std::string joint_name;
  std::optional<double> travel_rad;  // angular travel of the joint; default: see the file comment
  // Radii of the ring centre's circle and heights of its release tried (m): every pair, the one
  // needing the slowest joint rate first; the first that IK reaches within the limits wins.
  std::vector<double> radii_m = {0.75, 0.70, 0.65, 0.60, 0.55, 0.50, 0.45};
  std::vector<double> release_heights_m = {1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6};
  // Keep this far (rad) inside the joint's position limits at the throw's start and at the end of
  // the follow-through.
  double limit_margin_rad = 0.05;
  // The follow-through stops the joint at this fraction of its acceleration limit.
  double follow_through_acceleration_fraction = 0.8;
  // Keep a throw that breaks the joint's velocity, acceleration or position limits (the plan then
  // reports the violation instead of refusing).
  bool ignore_limits = false;
  // When the whole toss around a release is refused (candidate_filter), the same release is tried
  // with IK seeded with this joint turned by each of these (the elbow elsewhere on its circle).
  // Before that, with these shorter travels (the default travel only; a larger acceleration).
  std::vector<double> shorter_travels_rad = {2.0944, 1.5708, 1.0472};  // 120, 90, 60 deg
  // That joint (empty: the scene's robot.elbow_joint; none there: no elbow alternatives).
  std::string elbow_joint_name;
  std::vector<double> elbow_turns_rad = {0.6, -0.6, 1.2, -1.2};
  double ik_timeout_ms = 1000.0;  // per IK solve, a backstop: each solve makes at most 40 attempts
  std::uint64_t rng_seed = 0;
};

// Throws PlanError (why, with the numbers) when no radius and direction gives a reachable release
// within the limits; InputError for bad options or an unknown / non-revolute joint.
ThrowPlan PlanCircularThrow(const ThrowContext& context, const CircularThrowOptions& options);

// §III-C: the constant-acceleration trajectory derived from a constant-velocity one of duration
// T_cv: Traj_ca(t) = Traj_cv(0) + t/(2 T_cv) (Traj_cv(t/2) − Traj_cv(0)), 0 ≤ t ≤ 2 T_cv.
Eigen::VectorXd ConstantAccelerationFromConstantVelocity(const std::function<Eigen::VectorXd(double)>& traj_cv,
                                                         double constant_velocity_duration_s, double t_s);

}  // namespace ringtoss
