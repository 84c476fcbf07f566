#pragma once
// The robot's joint controller: the arm joints follow a reference (a held position or a
// trajectory) by computed torque or through the world's joint motors, and the fingers run a
// position loop on a rate-limited width command, saturating at the grip force limit. Each step
// the world asks it for the joint efforts (Efforts) and applies them; the controller holds no
// simulation objects, so it can be checked on its own.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/dynamics/inverse_dynamics.h"
#include "core/model/robot_model.h"
#include "core/physics/finger_loop.h"
#include "core/physics/gripper_joints.h"
#include "core/physics/robot_controller.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

// How the arm joints follow their reference.
enum class ControlMode {
  kComputedTorque,  // τ = ID(q, q̇, q̈_ref + Kp e + Kd ė), clamped to the effort limits
  kJointMotors,     // Bullet velocity/position motors, impulse bounded by effort · h
};
const char* ControlModeName(ControlMode mode);

// A joint faster than this (rad/s or m/s) means the simulation blew up; no reference may ask for it.
inline constexpr double kMaxJointSpeed = 50.0;  // Bullet clamps at 100

struct ControllerGains {
  ControlMode control = ControlMode::kComputedTorque;
  double frequency_rad_s = 60.0;  // computed torque: the error dynamics' natural frequency
  double damping_ratio = 1.0;     // ... and damping ratio
  double finger_stiffness_N_per_m = 2000.0;
  double finger_damping_Ns_per_m = 40.0;
  double gripper_speed_mps = 0.05;       // the finger reference's closing speed
  double gripper_open_speed_mps = 0.42;  // ... and opening speed
};

class JointController : public RobotController {
 public:
  // `model` must outlive the controller (the world owns both). The robot starts held at q.
  JointController(const RobotModel& model, const Eigen::Isometry3d& X_WBase, const Eigen::Vector3d& gravity_W,
                  const ControllerGains& gains, double gripper_force_limit_N, const Eigen::VectorXd& q);

  // The efforts for the step from time_s with the robot at (q, qd): controller output after the
  // effort and force limits. In motor mode the arm joints' entries are 0 (the motors act) and
  // q_reference()/qd_reference() are the motors' targets.
  const Eigen::VectorXd& Efforts(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double time_s,
                                 double h) override;
  const Eigen::VectorXd& q_reference() const { return q_ref_; }
  const Eigen::VectorXd& qd_reference() const { return qd_ref_; }

  const ControllerGains& gains() const { return gains_; }
  // The q indices the arm reference drives (all but the fingers).
  const std::vector<bool>& arm_joints() const { return arm_joint_; }

  // The robot teleported to q: hold it there, the fingers included.
  void Reset(const Eigen::VectorXd& q) override;
  // Hold the arm joints at q (the fingers keep their own command).
  void Hold(const Eigen::VectorXd& q);
  // Follow a trajectory whose start_time_s() is time_s, sampled every h from then. Throws
  // InputError for a gripper command the fingers cannot reach or a reference no joint can follow.
  void Follow(JointTrajectory trajectory, double time_s, double h);
  bool following(double time_s) const;
  Eigen::VectorXd arm_reference_q(double time_s) const;

  const std::optional<GripperJoints>& gripper() const { return gripper_; }
  double gripper_force_limit_N() const { return gripper_force_limit_N_; }
  // Each finger's position loop at time step h (finger_loop.h).
  FingerLoop finger_loop(double h) const;
  double gripper_command_width_m() const { return gripper_command_width_m_; }
  void SetGripperForceLimit(double force_N);  // throws InputError unless 0 < force <= effort limit
  void CommandGripperWidth(double width_m);    // throws InputError outside [min, max]

 private:
  const RobotModel& model_;
  InverseDynamics dynamics_;
  Eigen::Isometry3d X_WBase_;
  Eigen::Vector3d gravity_W_;
  ControllerGains gains_;
  std::optional<GripperJoints> gripper_;
  std::vector<bool> arm_joint_;
  // Arm reference: a held position, or a trajectory started at trajectory_start_s_.
  Eigen::VectorXd hold_q_;
  std::optional<JointTrajectory> trajectory_;
  double trajectory_start_s_ = 0.0;
  double gripper_force_limit_N_ = 40.0;
  double gripper_command_width_m_ = 0.0;
  double finger_reference_q_ = 0.0;  // per finger, rate-limited towards the command
  double finger_mass_kg_ = 0.0;
  Eigen::VectorXd q_ref_, qd_ref_, qdd_ref_, qdd_cmd_, tau_;
};

}  // namespace ringtoss
