#pragma once
// The ringtoss scene in MuJoCo, for physics_bench: the MJCF text generated from our Scene and
// RobotModel, and a world that steps it under the same controller PhysicsWorld uses.
//
// The MJCF (BuildMjcf):
//   - every URDF link is a body, nested as the joints connect them; a movable joint's child body
//     sits at the joint's <origin> (X_PJ) and carries a hinge / slide joint along its axis, limited
//     to the URDF limits; a fixed joint's child is welded to its parent. Root link at robot.base.
//   - inertials: the URDF's mass, CoM frame and full inertia (no inertia from geoms);
//   - geoms: the model's collision primitives (box, cylinder, sphere, capsule) in their link frames;
//     the robot does not collide with itself (PhysicsWorld turns self-collision off too);
//   - the two fingers' slide joints are tied by a joint equality q_left = q_right;
//   - the ring: a free body in the ring frame, with the same capsules BuildRingCollisionShape makes
//     (read back from the Bullet compound: same count, radius, chords) and the mass properties of
//     ComputeRingMassProperties; round profile only (the others are convex hulls);
//   - peg (cylinder), platform (box) and floor (plane) in the world body; frictions as in the scene
//     (MuJoCo takes the larger of two geoms' coefficients, Bullet their product: the same while all
//     are 1, as in scenes/ring_toss.yaml);
//   - options: the scene's time step and gravity, Euler (semi-implicit, as Bullet), MuJoCo's default
//     Newton solver, condim 3 (no torsional friction, as Bullet's contacts here). Contacts get
//     solref (2h, 1), the stiffest MuJoCo allows at this step, and solimp (0.95, 0.99, 1 mm):
//     measured on the 40 N pinch of the 1 g ring, MuJoCo's defaults (0.02 s; 0.9, 0.95) push the
//     pads through the ring (it drops), (2h, 1) with the default solimp lets them sink 2.7 mm each
//     into the tube (10 contact points), these 0.9 mm (4 points; Bullet 0.24 mm, 2 points). Friction
//     cones elliptic with impratio 10 (MuJoCo's advice for grasping): the ring slips 0.02 mm in 7 s
//     of holding, against 0.38 mm with pyramidal cones and 0.19 mm with elliptic alone (Bullet
//     0.05 mm), at the same MuJoCo speed. The finger equality gets solref (2h, 1) too.
//
// The controller (MujocoWorld::Step) is PhysicsWorld's kComputedTorque law, written with MuJoCo's
// own mass matrix and bias forces: τ = M(q)(q̈_ref + Kp e + Kd ė) + c(q, q̇) (mj_step1 computes M
// and c, mj_step2 finishes the step with τ in qfrc_applied), arm torques clamped to the effort
// limits; the fingers: a position loop on a reference rate-limited towards the commanded width,
// force clamped to the scene's gripper force limit (the same gains as PhysicsWorld).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss::bench {

// Throws InputError for a ring profile other than round.
std::string BuildMjcf(const Scene& scene, const RobotModel& robot, int ring_segments);

// The finger position loop of PhysicsWorld, so both engines close the gripper the same way.
inline const double kFingerStiffness_N_per_m = PhysicsSettings{}.finger_stiffness_N_per_m;
inline const double kFingerDamping_Ns_per_m = PhysicsSettings{}.finger_damping_Ns_per_m;

class MujocoWorld {
 public:
  // closed_gap_m: the pad gap at q = 0 of the fingers (PhysicsWorld::gripper_min_width_m()).
  // Throws InputError when MuJoCo rejects the model (its message included).
  MujocoWorld(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q, const PhysicsSettings& settings,
              double closed_gap_m);
  ~MujocoWorld();
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  // Fresh state (mj_resetData): the robot at q at rest and held there, the ring at the scene's pose
  // at rest, time 0, the gripper commanded to its current width.
  void Reset(const Eigen::VectorXd& q);
  void Step(int steps = 1);
  double time_s() const { return data_->time; }

  Eigen::VectorXd q() const;
  Eigen::VectorXd qd() const;
  Eigen::VectorXd arm_reference_q() const;
  void FollowTrajectory(JointTrajectory trajectory);
  // Pose of a URDF link (every link is a body of the same name).
  Eigen::Isometry3d LinkPose(const std::string& link) const;

  double gripper_width_m() const;
  double gripper_force_N() const { return gripper_force_N_; }
  void CommandGripperWidth(double width_m) { gripper_command_width_m_ = width_m; }
  void CloseGripper() { gripper_command_width_m_ = closed_gap_m_; }

  BodyState ring_state() const;
  void SetRingState(const BodyState& state);

  // Whether a contact of the current state, closer than 1e-4 m, joins the ring and `body`.
  bool RingTouches(SceneBody body) const;
  int num_contacts() const { return data_->ncon; }
  // Contacts of the ring closer than 1e-4 m.
  int ring_contacts() const;
  // MuJoCo's warnings since the last reset ("" when none), e.g. "contact overflow x3".
  std::string Warnings() const;

  // The robot's joint-space mass matrix and bias forces c(q, q̇) (gravity, Coriolis) as MuJoCo
  // computes them at (q, q̇), over the robot's q indices. Teleports the robot there (at q̇).
  struct RobotDynamics {
    Eigen::MatrixXd M;
    Eigen::VectorXd bias;
  };
  RobotDynamics ComputeRobotDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

  const std::string& xml() const { return xml_; }
  const mjModel& model() const { return *model_; }

 private:
  std::optional<SceneBody> BodyOfGeom(int geom) const;

  Scene scene_;
  const RobotModel& robot_;
  PhysicsSettings settings_;
  std::string xml_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<int> qpos_adr_, dof_adr_;  // per robot q index
  std::vector<bool> arm_joint_;          // per robot q index: false for the fingers
  int finger_left_ = -1, finger_right_ = -1;
  int ring_body_ = -1, ring_qpos_ = -1, ring_dof_ = -1;
  int peg_geom_ = -1, platform_geom_ = -1, floor_geom_ = -1;
  double closed_gap_m_ = 0.0;
  double max_width_m_ = 0.0;
  double gripper_command_width_m_ = 0.0;
  double finger_reference_q_ = 0.0;
  double gripper_force_N_ = 0.0;
  Eigen::VectorXd hold_q_;
  std::optional<JointTrajectory> trajectory_;
  double trajectory_start_s_ = 0.0;
  std::vector<int> trajectory_column_;  // per robot q index: its column in the trajectory, or -1
  // Work buffers (nv).
  Eigen::VectorXd qdd_cmd_, m_qdd_;
};

}  // namespace ringtoss::bench
