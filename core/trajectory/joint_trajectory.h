#pragma once
// A time-stamped joint trajectory over some of a robot's movable joints, as a planner produces it
// and the joint controller follows it. Joints not in the trajectory are not commanded by it (the
// controller holds them). Units: s; rad, rad/s, rad/s² (revolute) or m, m/s, m/s² (prismatic).
//
// Interpolation between knots, chosen by what the knots carry (all knots carry the same):
//   q, qd, qdd: quintic Hermite per segment (matches position, velocity and acceleration at both
//               knots: C² across knots);
//   q, qd:      cubic Hermite per segment (C¹: acceleration may jump at knots, stays bounded);
//   q only:     clamped cubic spline with zero velocity at the first and last knot (C²). Chosen over
//               cubic Hermite with finite-difference velocities because it keeps the acceleration
//               continuous (smooth feed-forward torques) and its zero end velocities join the holds
//               before and after without a velocity step. Being global it may overshoot between
//               knots; CheckLimits samples between knots and catches that.
// Before the first knot: the first knot's position, zero velocity and acceleration; after the last:
// the last knot's position, zero velocity and acceleration. Velocity is therefore continuous
// everywhere iff the first and last knots have zero velocity (CheckLimits reports a step).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

struct JointSample {
  Eigen::VectorXd q;    // one entry per trajectory joint
  Eigen::VectorXd qd;
  Eigen::VectorXd qdd;
};

struct TrajectoryKnot {
  double t_s = 0.0;
  Eigen::VectorXd q;    // one entry per trajectory joint
  Eigen::VectorXd qd;   // empty, or one entry per joint
  Eigen::VectorXd qdd;  // empty, or one entry per joint (only together with qd)
  // Gripper opening to command at this knot (distance between the pads, m); NaN: no command.
  double gripper_width_m = std::numeric_limits<double>::quiet_NaN();
  // What the motion from here is for ("pregrasp", "grasp", "lift", ...): letters, digits, _ - .
  // Empty: no label.
  std::string phase;
};

enum class TrajectoryInterpolation { kClampedCubicSpline, kCubicHermite, kQuinticHermite };
const char* TrajectoryInterpolationName(TrajectoryInterpolation interpolation);

// Letters, digits, '_', '-' and '.' only (so a label needs no quoting in CSV or JSON); empty is valid.
bool IsValidPhaseLabel(const std::string& phase);

enum class LimitKind {
  kPosition,
  kVelocity,
  kAcceleration,
  kVelocityStep,  // nonzero velocity at the first or last knot: a step from/to the zero-velocity hold
};
const char* LimitKindName(LimitKind kind);

struct LimitViolation {
  LimitKind kind = LimitKind::kPosition;
  std::string joint_name;
  int joint_index = -1;  // index into JointTrajectory::joint_names()
  double t_s = 0.0;
  double value = 0.0;  // the offending position / velocity / acceleration (signed)
  // Position: the bound crossed (lower or upper). Velocity, acceleration: the limit's magnitude.
  // Velocity step: 0.
  double limit = 0.0;
};

// One line, e.g. "iiwa_joint_1 velocity 1.483942 rad/s exceeds its limit 1.483530 rad/s at t = 0.301000 s".
std::string DescribeLimitViolation(const LimitViolation& violation, const RobotModel& robot);

class JointTrajectory {
 public:
  // Knots must be non-empty with strictly increasing, finite t_s; every entry finite; every knot
  // carrying the same derivatives; joints distinct movable joints of `robot`; gripper widths NaN
  // or >= 0. Positions are not checked against limits here (CheckLimits does). Throws InputError.
  JointTrajectory(const RobotModel& robot, std::vector<std::string> joint_names, std::vector<TrajectoryKnot> knots);

  // State at time t_s (holds before and after, see above). Throws InputError for NaN.
  JointSample Sample(double t_s) const;

  double start_time_s() const { return knots_.front().t_s; }
  double end_time_s() const { return knots_.back().t_s; }
  double duration_s() const { return end_time_s() - start_time_s(); }

  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // Index into the robot's q of each trajectory joint.
  const std::vector<int>& q_indices() const { return q_indices_; }
  int num_joints() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<TrajectoryKnot>& knots() const { return knots_; }
  bool has_velocities() const { return knots_.front().qd.size() > 0; }
  bool has_accelerations() const { return knots_.front().qdd.size() > 0; }
  TrajectoryInterpolation interpolation() const;
  bool has_gripper_commands() const;
  bool has_phases() const;

  // The latest gripper command at or before t_s (NaN when none yet).
  double GripperWidthAt_m(double t_s) const;
  // The latest non-empty phase label at or before t_s (empty when none yet).
  std::string PhaseAt(double t_s) const;

  // Samples every segment at most `step_s` apart, both ends included, and returns the earliest
  // position, velocity or acceleration outside `robot`'s limits (tolerance 1e-9 in the joint's
  // units), or a velocity step at the first or last knot. Positions are checked against
  // [lower, upper], velocities and accelerations by magnitude. Throws InputError when a joint is
  // not a movable joint of `robot` or step_s is not > 0.
  std::optional<LimitViolation> CheckLimits(const RobotModel& robot, double step_s = 1e-3) const;

 private:
  // Index i of the segment [t_i, t_i+1] holding t (t within [start, end]).
  int SegmentAt(double t_s) const;
  // Index of the last knot at or before t_s, or -1 before the first.
  int LastKnotAtOrBefore(double t_s) const;
  // Position, velocity and acceleration of every joint at tau_s into segment i.
  void EvaluateSegment(int i, double tau_s, JointSample& out) const;

  std::vector<std::string> joint_names_;
  std::vector<int> q_indices_;
  std::vector<TrajectoryKnot> knots_;
  // Knot velocities used by the cubic segments: the knots' qd, or the spline's for q-only knots.
  std::vector<Eigen::VectorXd> knot_qd_;
  // Per knot: the gripper command and the index of the phase label in force there (-1: none), so
  // the controller's per-step look-ups are O(log n).
  std::vector<double> active_gripper_width_m_;
  std::vector<int> active_phase_knot_;
};

}  // namespace ringtoss
