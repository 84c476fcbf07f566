#pragma once
// The throwing envelope: per azimuth about the robot base, an upper bound on how far from the base's
// vertical axis the thrown object's reference point (the held frame's origin: the ring's centre, or
// the peg's) can cross the goal's height, from the arm's joint speed limits alone.
//
// For a configuration q (within the position limits) with the point at p and its linear Jacobian J
// (arm columns), the largest velocity component along a unit direction d under |q̇_i| <= q̇max_i is
// the linear program max d·J q̇ over the box, whose optimum is at a vertex: s(d) = Σ |d·J_i| q̇max_i.
// Every velocity v the arm can give the point has |v| = v̂·v <= s(v̂), and a throw's range grows with
// its speed at a fixed direction, so the throw s(d)·d over every d dominates every feasible throw at
// q: landing(q) = max over d of (p_h + s(d) d_h T)·u, u the azimuth's horizontal unit vector, is an
// upper bound at q (looser than the exact velocity set, which is a zonotope inside s's support).
//
// What makes it a bound: the joint speed limits and the vacuum parabola only. It ignores the
// acceleration, jerk and torque limits, collisions, the ground, the grasp's friction, the release
// lag and the simulator's discrete flight (which falls short of the parabola). What it can miss: it
// is a maximum over sampled q (uniform in the position limits, seeded), refined by a local
// optimisation over (q, d) from the best samples (NLopt Subplex), so a global maximum that no
// sample comes near is missed; `sampled_m` and `bound_m` show how far the refinement moved it, and
// plan's check (TargetBeyondEnvelope) adds a relative margin on top.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace ringtoss {

// max of d·(J q̇) over |q̇_i| <= qd_max_i: Σ_i |d·J_i| qd_max_i. J_v is 3×n, qd_max n, d any vector.
double DirectionalSpeedLimit(const Eigen::Matrix3Xd& J_v, const Eigen::VectorXd& qd_max_rad_s, const Eigen::Vector3d& d);

// Horizontal distance a point launched at speed v and elevation θ (above the horizontal) covers on
// the vacuum parabola until it descends through a height drop_m below the launch (negative: above
// it), under gravity g_mps2 > 0. nullopt when it never gets there.
std::optional<double> BallisticRange(double speed_mps, double elevation_rad, double drop_m, double g_mps2);

struct ThrowEnvelopeOptions {
  int samples = 4000;  // configurations, uniform within the position limits
  std::uint64_t seed = 1;
  int refine_starts = 3;   // the best samples per azimuth the local optimisation starts from
  int direction_azimuth_steps = 36;  // the grid of directions d each sample is searched over
  int direction_elevation_steps = 19;  // -90 .. 90 deg
};
// Throws InputError for samples < 1 or > 10^6, refine_starts < 0 or > samples, direction steps < 4.
void ValidateThrowEnvelopeOptions(const ThrowEnvelopeOptions& options);

// The robot as the envelope sees it: the arm joints (q indices), the point thrown (fixed in a
// link), the base pose (its vertical axis is where distances are measured from, its +x where
// azimuths start), gravity and the goal's height.
struct EnvelopeProblem {
  std::vector<int> arm_q_indices;
  int link = -1;
  Eigen::Vector3d p_LPoint = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};
  double target_height_m = 0.0;  // world z
};

// The scene's: the arm (robot.arm), the held frame's origin (the ring's centre, or the peg's), the
// goal's height (ThrowGoal). Throws RoleError for roles that do not fit.
EnvelopeProblem SceneEnvelopeProblem(const Scene& scene, const RobotModel& robot);

struct EnvelopeBound {
  double azimuth_rad = 0.0;  // about the base's vertical axis from its +x
  double bound_m = 0.0;      // the refined maximum landing distance along the azimuth
  double sampled_m = 0.0;    // the best sample's, before refinement
  // The throw that attains bound_m: release speed s(d), the point's height (world z) and horizontal
  // distance from the base axis, elevation of d, and the arm configuration (arm_q_indices order).
  double release_speed_mps = 0.0;
  double release_height_m = 0.0;
  double release_distance_m = 0.0;
  double release_elevation_rad = 0.0;
  Eigen::VectorXd q_arm;
};

struct ThrowEnvelope {
  ThrowEnvelopeOptions options;
  double target_height_m = 0.0;
  std::vector<EnvelopeBound> bounds;  // one per azimuth asked, in that order
};

// The bound at each azimuth (rad, base frame). Throws InputError for a point not on a movable arm
// joint's link chain, an arm joint without a finite speed limit, zero gravity or gravity not along
// the world's -z, non-finite azimuths, bad options.
ThrowEnvelope ComputeThrowEnvelope(const RobotModel& robot, const EnvelopeProblem& problem,
                                   const std::vector<double>& azimuths_rad, const ThrowEnvelopeOptions& options = {});

// plan's check: the relative margin above the bound before a target counts as beyond it.
inline constexpr double kEnvelopeMargin = 0.05;

// Whether the goal p_goal_W lies beyond the bound at its azimuth by more than the margin, and then
// a message ("target 3.000 m from the base is beyond the throwing envelope's bound 2.551 m at
// azimuth 90.0 deg ..."). Stops at the first sample that reaches the goal within the margin, so a
// goal inside costs a few samples; one beyond costs the whole bound at its azimuth.
struct EnvelopeCheck {
  bool beyond = false;
  double distance_m = 0.0;
  double azimuth_rad = 0.0;
  double bound_m = 0.0;  // computed only when beyond
  std::string message;
};
EnvelopeCheck CheckThrowEnvelope(const RobotModel& robot, const EnvelopeProblem& problem,
                                 const Eigen::Vector3d& p_goal_W, const ThrowEnvelopeOptions& options = {});

}  // namespace ringtoss
