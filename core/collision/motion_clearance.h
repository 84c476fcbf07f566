#pragma once
// The clearance of a robot motion against the scene and itself: the minimum signed distance of
// every checked pair of CollisionModel bodies along the motion, per segment, with the pair and the
// time of each minimum.
//
// It cannot miss a contact between two samples: each pair is checked again only after the time
// its distance d allows at the segment's speed bound V (conservative advancement, in continuous
// time, finer than the simulation's step where the pair is near): until then no point of either
// body can have closed more than min(d − threshold, 0.2·d), so the pair stays above the threshold
// (to within 0.1 mm) and above 80 % of d. Once below the threshold it is followed at the step. V
// bounds the relative speed of any two points of the pair from the segment's largest joint
// speeds (sampled at the step) times the lever of every joint between the two bodies.
//
// What is checked when: robot links against the static scene and (pairs not allowed) each other,
// the whole motion; the thrown object against the robot until the release (the finger links only
// until the close starts: from then they grasp it) and against the static scene until the release,
// except what it rests on at the start (the platform), until it has been lifted. After the release
// the flight check of the planner covers the object (toss_plan.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/robot_model.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

// When the thrown object is where, along the motion (times on the motion's clock).
struct HeldObjectSchedule {
  int hand_link = -1;
  Eigen::Isometry3d X_LH = Eigen::Isometry3d::Identity();  // the object's frame in the hand while held
  double grasp_start_s = 0.0;  // the fingers close on it: from here they may touch it
  double attached_s = 0.0;     // it moves with the hand from here
  double lifted_s = 0.0;       // until here it may touch what it rests on
  double release_s = 0.0;      // it flies from here: no longer checked
};

struct MotionSegment {
  std::string phase;
  double start_time_s = 0.0;
  double end_time_s = 0.0;
};

struct MotionToCheck {
  const JointTrajectory* arm = nullptr;  // the commanded joints
  Eigen::VectorXd q_other;               // every q entry; those the trajectory does not command stay here
  // The finger joints (q indices) follow this piecewise-linear path of (t, q); empty: q_other's.
  std::vector<int> finger_q_indices;
  std::vector<std::pair<double, double>> finger_q_path;
  std::optional<HeldObjectSchedule> held;  // nullopt: the thrown object stays at its scene pose
  bool skip_thrown = false;                // or is not checked at all (in flight)
  std::vector<MotionSegment> segments;     // in order, covering the motion
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();
  double time_step_s = 0.001;  // the simulation's step: the sampling near the threshold
  double threshold_m = 0.01;   // the clearance required
};

struct ClearanceEvent {
  double distance_m = std::numeric_limits<double>::infinity();
  double t_s = 0.0;
  int body_a = -1, body_b = -1;
  std::string name_a, name_b;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // midway between the witness points
  bool found() const { return body_a >= 0; }
};

struct SegmentClearance {
  MotionSegment segment;
  ClearanceEvent min;  // not found(): no pair was checked in the segment
};

struct ClearanceReport {
  std::vector<SegmentClearance> segments;
  ClearanceEvent min;  // over the whole motion
  // The first time the motion comes closer than the threshold (not found(): never).
  ClearanceEvent first_violation;
  long long distance_queries = 0;  // GJK / ground queries
  long long bound_queries = 0;     // bounding-sphere look-ups that needed no query
  long long pairs = 0;             // pairs checked somewhere in the motion
};

// Throws InputError for a motion that does not fit the model (no trajectory, sizes, a bad step).
ClearanceReport CheckMotionClearance(const CollisionModel& model, const RobotModel& robot, const MotionToCheck& motion);

// What ConfigurationClearance checks.
struct ConfigurationQuery {
  bool self = true;   // robot pairs not allowed
  bool scene = true;  // robot against the static scene
  // The thrown object: skipped, at its scene pose (nullopt X_WThrown), or at X_WThrown; with
  // thrown_touches_fingers the fingers may touch it (held).
  bool thrown = true;
  std::optional<Eigen::Isometry3d> X_WThrown;
  bool thrown_touches_fingers = false;
  // Held in this link: the links rigidly attached to it keep their distance to the object, so
  // a motion's checks skip them (checked once where the motion starts); -1: not held.
  int hand_link = -1;
  // Stop at the first pair closer than this (a validity check needs no more).
  double stop_below_m = -std::numeric_limits<double>::infinity();
};

// The closest pair of one configuration (t_s 0). Used by planners as a validity check and by the
// execution to watch the robot against itself.
ClearanceEvent ConfigurationClearance(const CollisionModel& model, const RobotModel& robot, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const ConfigurationQuery& query = {});

// Per q entry: a bound on how fast any point of a moving body (every robot link, and the held
// object in hand_link at X_LH when hand_link >= 0) moves per unit speed of that joint: the
// farthest such a point can be from the joint's origin (m per rad/s; 1 for a prismatic joint).
// Twice Σ |q̇_j|·lever_j bounds the closing speed of any pair.
Eigen::VectorXd JointLeverBounds(const CollisionModel& model, const RobotModel& robot, int hand_link = -1,
                                 const Eigen::Isometry3d& X_LH = Eigen::Isometry3d::Identity());

}  // namespace ringtoss
