#pragma once
// The physical scene in Bullet (double precision): the robot as a btMultiBody driven by a
// controller, and named bodies built from the scene: the ring (a rigid torus of capsule
// segments), the peg (a cylinder), the platform (a box), the ground (a plane) and the scene's
// objects (boxes, cylinders, spheres; scene key `objects`), each static or free. The task's roles
// (TossRoles, from the scene's game) say which body is thrown, a free body, and which is its
// static target. A RobotController supplies the robot's joint efforts each step (by default the
// JointController the world builds from its settings). One internal step of the scene's fixed time
// step (Scene::simulation) per Step(); the same settings and commands give the same numbers every
// run (deterministic overlapping pairs, everything rebuilt on construction). The world keeps its
// own copy of the robot model.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/model/robot_model.h"
#include "core/physics/joint_controller.h"
#include "core/physics/robot_controller.h"
#include "core/physics/scene_body.h"
#include "core/physics/toss_roles.h"
#include "core/scene/scene.h"
#include "core/trajectory/joint_trajectory.h"

namespace ringtoss {

// The simulation produced NaN or absurd values; stepping stopped and the last good state is kept.
class SimulationError : public Error {
 public:
  using Error::Error;
};

// How the world solves and controls; the time step and the finger speeds are the scene's
// (Scene::simulation), shared with the planner.
struct PhysicsSettings {
  // 40 N squeezing a 1 g ring needs ~200 iterations to converge (at 50 the grasp jitters and the
  // ring slips 3 mm in 2 s; at 200, 0.09 mm). The early exit keeps easy steps cheap.
  int solver_iterations = 200;
  // The solver stops early once the residual is below this (Bullet's default 0 runs every iteration).
  double residual_threshold = 1e-7;
  int ring_segments = 16;
  // Solve islands where the robot touches something with a direct (pivoting) solver
  // (DirectContactSolver), and give the finger pads the torsional friction of their contact line
  // (physics_world.cpp, PadSpinningFriction_m), without which the held ring pivots freely about
  // the pinch (4.3 deg in the bench's follow). Exact for the squeezed ring (no pad sinking, ~3x
  // faster holding, follow turn 0.06 deg). Gauss-Seidel still solves the other islands, any
  // island while a weld holds the thrown body (ideal grasp), and any step whose direct solution
  // fails its check. Off: Gauss-Seidel everywhere (set solver direct off).
  bool direct_contact_solver = true;
  ControlMode control = ControlMode::kComputedTorque;
  // Computed torque: natural frequency and damping ratio of the joint error dynamics.
  double control_frequency_rad_s = 60.0;
  double control_damping_ratio = 1.0;
  // Each finger's position loop on that reference (before the force limit).
  double finger_stiffness_N_per_m = 2000.0;
  double finger_damping_Ns_per_m = 40.0;
};

// A body's state: the pose of its frame B, the velocity of B's origin, its angular velocity (a
// static body's are 0). The ring's B is its frame (centre, z along the axis); every other body's
// is its centre (its centre of mass), the ground's a point of its plane.
struct BodyState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  // rad/s
};

// One body's friction coefficients as its collider carries them (Bullet combines two bodies'
// values per contact: friction f_a·f_b, spinning s_a·f_b + s_b·f_a, each clamped to 10).
struct ContactCoefficients {
  double friction = 0.0;
  double spinning_m = 0.0;  // torsional friction, a length
};

struct ContactReport {
  std::string body_a, link_a;  // link: a robot link name, or empty for a single-body object
  std::string body_b, link_b;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();         // midway between the two witness points
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();    // unit, from B towards A
  double distance_m = 0.0;                               // negative when penetrating
  double normal_force_N = 0.0;                           // applied impulse / time step
  Eigen::Vector3d friction_force_W = Eigen::Vector3d::Zero();  // on A, lateral impulses / time step
  double friction_coefficient = 0.0;                          // the pair's combined sliding friction
};

class PhysicsWorld {
 public:
  // Builds the world from the scene as posed now, with the robot at q (at rest). The world copies
  // the scene and the robot model: neither needs to outlive it.
  // Throws InputError for settings out of range.
  PhysicsWorld(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q, const PhysicsSettings& settings);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Advances `steps` time steps. Throws SimulationError (naming the body) if the state becomes
  // non-finite or absurd; the state is then the one before the failing step.
  void Step(int steps = 1);
  double time_s() const { return time_s_; }
  long long step_count() const { return step_count_; }
  const PhysicsSettings& settings() const { return settings_; }
  // The scene's time step and finger speeds as this world uses them.
  const SimulationSettings& simulation() const;
  double time_step_s() const { return simulation().time_step_s; }
  void SetTimeStep(double time_step_s);  // throws InputError out of range
  // Test aid (direct solver only): build every contact row both ways, ours (DirectContactSolver's
  // own rows) and Bullet's, and keep the largest relative difference. No-op without the direct solver.
  struct ContactRowCheck {
    long long rows = 0;
    double max_difference = 0.0;
  };
  void SetCheckContactRows(bool check);
  ContactRowCheck contact_row_check() const;
  void SetSolverIterations(int iterations);
  void SetResidualThreshold(double threshold);

  // --- Robot ---
  Eigen::VectorXd q() const;
  Eigen::VectorXd qd() const;
  // Joint efforts applied during the last step (N·m or N): controller output, after clamping.
  const Eigen::VectorXd& applied_efforts() const { return applied_efforts_; }
  // The controller supplying the efforts. SetController puts another in; the world's joint motors
  // (control motors) are then removed, and the commands below that need the joint controller
  // (hold, follow, the gripper's) throw InputError.
  const RobotController& controller() const;
  void SetController(std::unique_ptr<RobotController> controller);
  // Teleports the robot to q at rest and holds it there.
  void SetRobotPositions(const Eigen::VectorXd& q);
  // Holds the arm joints at q (the fingers keep their own command).
  void HoldArm(const Eigen::VectorXd& q);
  // Follows a trajectory from now (its start_time_s() = now); afterwards holds its last point.
  // Throws InputError for a gripper command the fingers cannot reach.
  void FollowTrajectory(JointTrajectory trajectory);
  bool following() const;
  // The arm's current reference (what the controller tracks).
  Eigen::VectorXd arm_reference_q() const;
  Eigen::Isometry3d LinkPose(int link) const;

  // --- Gripper (the robot's two prismatic finger joints, kept symmetric) ---
  bool has_gripper() const;
  double gripper_width_m() const;       // distance between the pads' inner faces
  double gripper_max_width_m() const;
  double gripper_min_width_m() const;
  double gripper_force_limit_N() const;
  // Squeeze force each finger applied during the last step (N, positive when closing).
  double gripper_force_N() const;
  void SetGripperForceLimit(double force_N);  // throws InputError unless 0 < force <= effort limit
  void CommandGripperWidth(double width_m);    // throws InputError outside [min, max]
  void OpenGripper() { CommandGripperWidth(gripper_max_width_m()); }
  void CloseGripper() { CommandGripperWidth(gripper_min_width_m()); }
  double gripper_command_width_m() const;

  // --- Bodies: the ring, peg, platform, ground (unless disabled) and the scene's objects ---
  // In the order built (the robot is not among them).
  const std::vector<SceneBody>& bodies() const;
  // The body of that name; throws InputError naming the world's bodies (the robot too) otherwise.
  SceneBody FindBody(const std::string& name) const;
  bool is_free(const SceneBody& body) const;  // throws InputError for the robot or an unknown body
  // The thrown body (a free body) and its target, by the scene's game.
  const TossRoles& roles() const;
  // Throws InputError for the robot or an unknown body.
  BodyState body_state(const SceneBody& body) const;
  // Throws InputError when not finite or out of the world, or for a velocity on a static body.
  void SetBodyState(const SceneBody& body, const BodyState& state);
  // Moves the body's frame B there; a free body keeps its velocity (of B's origin, and ω).
  void SetBodyPose(const SceneBody& body, const Eigen::Isometry3d& X_WB);

  // --- Ideal grasp: the thrown object welded to a robot link (a rigid constraint) until released ---
  // Welds it where it is now to URDF link `link`. Throws InputError for a bad link or when
  // already welded.
  void WeldThrownToLink(int link);
  void ReleaseThrownWeld();  // no-op when not welded
  bool thrown_welded() const;
  // X_LB: the thrown object's pose in URDF link `link`'s frame, from the simulated state.
  Eigen::Isometry3d ThrownPoseInLink(int link) const;

  // --- Contact and friction ---
  // Sliding friction coefficient, spinning and rolling friction (lengths, m; Bullet's convention).
  // Bullet multiplies the two bodies' coefficients. Throws InputError for negative values.
  void SetFriction(const SceneBody& body, double friction, std::optional<double> spinning_m, std::optional<double> rolling_m);
  // Contact points of the last step, optionally only those touching `body`, in the dispatcher's order.
  std::vector<ContactReport> Contacts(const std::optional<SceneBody>& body = std::nullopt) const;
  // Whether two bodies touched during the last step; a shorthand for the thrown object.
  bool ThrownTouches(const SceneBody& body) const { return Touches(roles().thrown, body); }
  bool Touches(const SceneBody& a, const SceneBody& b) const;
  // What the contacts use now: a finger pad's coefficients (both pads have the same; InputError
  // without a gripper) and a body's (InputError for the robot or an unknown body).
  ContactCoefficients pad_coefficients() const;
  ContactCoefficients coefficients(const SceneBody& body) const;
  // The pad face's width across the finger (the length of the pad's contact line with the ring's
  // tube, from which the pads' default torsional friction is set). 0 without a gripper.
  double gripper_pad_width_m() const;

  struct Impl;  // the Bullet objects (physics_world.cpp)

 private:
  std::unique_ptr<Impl> impl_;
  PhysicsSettings settings_;
  double time_s_ = 0.0;
  long long step_count_ = 0;
  Eigen::VectorXd applied_efforts_;
};

}  // namespace ringtoss
