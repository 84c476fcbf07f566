#include "core/physics/joint_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/text/number_text.h"

namespace ringtoss {
namespace {

// A trajectory's reference acceleration beyond this cannot be tracked by any joint (rad/s², m/s²).
constexpr double kMaxJointAcceleration = 1e5;
// A trajectory longer than this many steps is not followed (the world's checks sample every step).
constexpr long long kMaxTrajectorySteps = 10'000'000;

std::string Fmt(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

}  // namespace

const char* ControlModeName(ControlMode mode) {
  return mode == ControlMode::kComputedTorque ? "torque" : "motors";
}

JointController::JointController(const RobotModel& model, const Eigen::Isometry3d& X_WBase,
                                 const Eigen::Vector3d& gravity_W, const ControllerGains& gains,
                                 double gripper_force_limit_N, const Eigen::VectorXd& q)
    : model_(model),
      dynamics_(model),
      X_WBase_(X_WBase),
      gravity_W_(gravity_W),
      gains_(gains),
      gripper_(FindGripper(model)),
      gripper_force_limit_N_(gripper_force_limit_N) {
  const auto n = static_cast<Eigen::Index>(model.num_positions());
  arm_joint_.assign(static_cast<std::size_t>(n), true);
  if (gripper_) {
    arm_joint_[gripper_->left] = arm_joint_[gripper_->right] = false;
    // The world gears the fingers together: each loop moves their mean mass.
    finger_mass_kg_ = 0.5 * (FingerMass_kg(model, model.movable_joints()[gripper_->left]) +
                             FingerMass_kg(model, model.movable_joints()[gripper_->right]));
  }
  q_ref_.resize(n);
  qd_ref_.resize(n);
  qdd_ref_.resize(n);
  qdd_cmd_.resize(n);
  tau_ = Eigen::VectorXd::Zero(n);
  Reset(q);
}

void JointController::Reset(const Eigen::VectorXd& q) {
  trajectory_.reset();
  hold_q_ = q;
  if (gripper_) {
    gripper_command_width_m_ = gripper_->width_m(q);
    finger_reference_q_ = gripper_->mean_q(q);
  }
}

void JointController::Hold(const Eigen::VectorXd& q) {
  trajectory_.reset();
  hold_q_ = q;
}

void JointController::Follow(JointTrajectory trajectory, double time_s, double h) {
  for (const TrajectoryKnot& knot : trajectory.knots()) {
    if (std::isnan(knot.gripper_width_m)) continue;
    if (!gripper_) throw InputError("the trajectory commands a gripper the robot does not have");
    const double lo = gripper_->min_width_m(), hi = gripper_->max_width_m();
    if (knot.gripper_width_m < lo - 1e-12 || knot.gripper_width_m > hi + 1e-12) {
      throw InputError("trajectory gripper width " + Fmt(knot.gripper_width_m) + " m at t = " + Fmt(knot.t_s) +
                       " s is outside [" + Fmt(lo) + ", " + Fmt(hi) + "] m");
    }
  }
  // Every reference the controller will sample (at the world's steps from now, and at the knots)
  // must be one the simulation can follow: knots 1e-300 s apart or velocities of 1e300 would be
  // accepted and then fail every later step.
  const double steps = std::ceil(trajectory.duration_s() / h);
  if (!(steps <= static_cast<double>(kMaxTrajectorySteps))) {
    throw InputError("the trajectory lasts " + ShortestText(trajectory.duration_s()) + " s: more than " +
                     std::to_string(kMaxTrajectorySteps) + " steps of " + ShortestText(h) + " s");
  }
  auto check_reference = [&](double t_s) {
    const JointSample sample = trajectory.Sample(t_s);
    for (int j = 0; j < trajectory.num_joints(); ++j) {
      const double qd = sample.qd(j), qdd = sample.qdd(j);
      const std::string& name = trajectory.joint_names()[static_cast<std::size_t>(j)];
      if (!std::isfinite(sample.q(j)) || !std::isfinite(qd) || !std::isfinite(qdd)) {
        throw InputError("the trajectory's reference for " + name + " is not finite at t = " + ShortestText(t_s) + " s");
      }
      if (std::abs(qd) > kMaxJointSpeed) {
        throw InputError("the trajectory asks " + name + " for a speed of " + ShortestText(std::abs(qd)) +
                         " at t = " + ShortestText(t_s) + " s, beyond the simulation's " + ShortestText(kMaxJointSpeed));
      }
      if (std::abs(qdd) > kMaxJointAcceleration) {
        throw InputError("the trajectory asks " + name + " for an acceleration of " + ShortestText(std::abs(qdd)) +
                         " at t = " + ShortestText(t_s) + " s, beyond " + ShortestText(kMaxJointAcceleration));
      }
    }
  };
  for (const TrajectoryKnot& knot : trajectory.knots()) check_reference(knot.t_s);
  for (double k = 0; k <= steps; ++k) check_reference(trajectory.start_time_s() + k * h);
  // Trajectory time start_time_s() is time_s.
  trajectory_start_s_ = time_s - trajectory.start_time_s();
  trajectory_ = std::move(trajectory);
}

FingerLoop JointController::finger_loop(double h) const {
  return {gains_.finger_stiffness_N_per_m, gains_.finger_damping_Ns_per_m, finger_mass_kg_, h};
}

bool JointController::following(double time_s) const {
  return trajectory_ && time_s - trajectory_start_s_ < trajectory_->end_time_s();
}

Eigen::VectorXd JointController::arm_reference_q(double time_s) const {
  Eigen::VectorXd q_ref = hold_q_;
  if (trajectory_) {
    const JointSample sample = trajectory_->Sample(time_s - trajectory_start_s_);
    const auto& indices = trajectory_->q_indices();
    for (std::size_t j = 0; j < indices.size(); ++j) q_ref(indices[j]) = sample.q(static_cast<Eigen::Index>(j));
  }
  return q_ref;
}

void JointController::SetGripperForceLimit(double force_N) {
  if (!gripper_) throw InputError("the robot has no gripper (two prismatic finger joints)");
  if (!std::isfinite(force_N) || force_N <= 0 || force_N > gripper_->effort_limit_N) {
    throw InputError("gripper force must be > 0 and <= " + Fmt(gripper_->effort_limit_N) +
                     " N (the fingers' effort limit), got " + Fmt(force_N));
  }
  gripper_force_limit_N_ = force_N;
}

void JointController::CommandGripperWidth(double width_m) {
  if (!gripper_) throw InputError("the robot has no gripper (two prismatic finger joints)");
  const double lo = gripper_->min_width_m();
  const double hi = gripper_->max_width_m();
  if (!std::isfinite(width_m) || width_m < lo - 1e-12 || width_m > hi + 1e-12) {
    throw InputError("gripper width must be within [" + Fmt(lo) + ", " + Fmt(hi) + "] m, got " + Fmt(width_m));
  }
  gripper_command_width_m_ = std::clamp(width_m, lo, hi);
}

const Eigen::VectorXd& JointController::Efforts(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double time_s,
                                                double h) {
  const RobotModel& model = model_;
  const int n = model.num_positions();
  const double kp = gains_.frequency_rad_s * gains_.frequency_rad_s;
  const double kd = 2.0 * gains_.damping_ratio * gains_.frequency_rad_s;
  // The reference at the start of this step.
  q_ref_ = hold_q_;
  qd_ref_.setZero();
  qdd_ref_.setZero();
  if (trajectory_) {
    const double t_traj = time_s - trajectory_start_s_;
    const JointSample sample = trajectory_->Sample(t_traj);
    const auto& indices = trajectory_->q_indices();
    for (std::size_t j = 0; j < indices.size(); ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      q_ref_(indices[j]) = sample.q(jj);
      qd_ref_(indices[j]) = sample.qd(jj);
      qdd_ref_(indices[j]) = sample.qdd(jj);
    }
    if (gripper_ && trajectory_->has_gripper_commands()) {
      const double width_m = trajectory_->GripperWidthAt_m(t_traj);
      if (std::isfinite(width_m)) {
        gripper_command_width_m_ = std::clamp(width_m, gripper_->min_width_m(), gripper_->max_width_m());
      }
    }
    // Past its end the trajectory holds its last point for good.
    if (t_traj >= trajectory_->end_time_s()) {
      hold_q_ = q_ref_;
      trajectory_.reset();
    }
  }
  // A follower (<mimic>) tracks its leader's reference, whatever was given for it.
  model.ApplyMimic(q_ref_);
  model.ApplyMimicToRates(qd_ref_);
  model.ApplyMimicToRates(qdd_ref_);

  tau_.setZero();
  if (gains_.control == ControlMode::kComputedTorque) {
    for (int k = 0; k < n; ++k) {
      qdd_cmd_(k) = arm_joint_[k] ? qdd_ref_(k) + kp * (q_ref_(k) - q(k)) + kd * (qd_ref_(k) - qd(k)) : 0.0;
    }
    dynamics_.Compute(q, qd, qdd_cmd_, gravity_W_, X_WBase_, tau_);  // into tau_: no allocation
  } else {
    // The motors track the arm's reference; gravity and inertia of the fingers still need their
    // feed-forward below.
    dynamics_.Compute(q, qd, Eigen::VectorXd::Zero(n), gravity_W_, X_WBase_, tau_);
    for (int k = 0; k < n; ++k) {
      if (arm_joint_[k]) tau_(k) = 0.0;
    }
  }
  for (int k = 0; k < n; ++k) {
    if (!arm_joint_[k]) continue;
    const double effort = model.joints()[model.movable_joints()[k]].limits.effort;
    tau_(k) = std::clamp(tau_(k), -effort, effort);
  }
  if (gripper_) {
    // Each finger: a position loop on a reference that moves towards the command at the grasp
    // speed, saturating at the force limit. Blocked by the ring, the reference runs on to the
    // command and the finger squeezes with the full force limit.
    const double q_cmd = 0.5 * (gripper_command_width_m_ - gripper_->closed_gap_m);
    const double q_finger = gripper_->mean_q(q);
    if (q_cmd > finger_reference_q_ && finger_reference_q_ < q_finger) finger_reference_q_ = q_finger;
    const double max_close = gains_.gripper_speed_mps * h;
    const double max_open = gains_.gripper_open_speed_mps * h;
    finger_reference_q_ += std::clamp(q_cmd - finger_reference_q_, -max_close, max_open);
    // Opening, nothing pushes back: the loop implicit in the step (finger_loop.h), which a light
    // finger needs. Closing or squeezing, the explicit spring: blocked by the ring the finger
    // does not move, and the implicit form would squeeze with only k e / (1 + (c h + k h²) / m).
    const FingerLoop loop = finger_loop(h);
    const bool opening = q_cmd > q_finger;
    for (const int k : {gripper_->left, gripper_->right}) {
      const double loop_force = opening ? FingerLoopForce(loop, finger_reference_q_, q(k), qd(k))
                                        : gains_.finger_stiffness_N_per_m * (finger_reference_q_ - q(k)) -
                                              gains_.finger_damping_Ns_per_m * qd(k);
      const double force = tau_(k) + loop_force;
      tau_(k) = std::clamp(force, -gripper_force_limit_N_, gripper_force_limit_N_);
    }
  }
  return tau_;
}

}  // namespace ringtoss
