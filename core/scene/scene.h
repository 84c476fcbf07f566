#pragma once
// The scene description as read from a scene file (scenes/*.yaml): what is where at t = 0.
// Poses are in the world frame W (z up). SI units.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/air_settings.h"
#include "core/scene/scene_object.h"
#include "core/scene/simulation_settings.h"

namespace ringtoss {

enum class RingProfile { kRound, kFlat, kDented };

const char* RingProfileName(RingProfile profile);

// Which object the robot throws at which (scene key `game`): the ring over the static peg (the
// study's game), or the inverted game of its §V end, the peg into the ring lying on the floor (the
// ring static, the peg a free body standing on the platform).
enum class Game { kRingOverPeg, kPegIntoRing };
const char* GameName(Game game);           // "ring_over_peg" | "peg_into_ring"
const char* ThrownObjectName(Game game);   // "ring" | "peg"
const char* TargetObjectName(Game game);   // "peg" | "ring"

// The robot's roles (scene keys robot.arm, robot.gripper, robot.throw_joints, robot.elbow_joint):
// which links bound the arm, which joints are the gripper's fingers, which links carry the pads,
// which joints may throw. Names of the URDF; the loader checks them (core/scene/robot_roles.h) and
// fills in the ones a scene leaves out, so after loading every field is set (elbow_joint may stay
// empty: none).
struct RobotRoles {
  std::string arm_base_link, arm_tip_link;  // the arm: the movable joints on the chain between
  std::vector<std::string> finger_joints;   // two prismatic joints with a common parent link
  std::vector<std::string> pad_links;       // per finger: the link whose collision shape is its pad
  std::vector<std::string> throw_joints;    // revolute arm joints; the circular throw's, in order
  std::string elbow_joint;                  // an arm joint turned to seed other IK branches
};

struct RobotSpec {
  std::filesystem::path urdf_path;  // as resolved (relative to the scene file's folder)
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();  // pose of the URDF root link
  std::map<std::string, double> initial_positions;            // joint name -> rad or m; others 0
  std::map<std::string, double> acceleration_limits;          // joint name -> rad/s² or m/s²
  double gripper_force_limit_N = 40.0;
  // Default frame of fk/jacobian/ik (a link of the URDF); empty: the URDF's last link.
  std::string tool_frame;
  // Link pairs the planner never checks against each other (an SRDF's disable_collisions): pairs
  // the URDF's primitives make overlap where the real links cannot touch.
  std::vector<std::pair<std::string, std::string>> allowed_collisions;
  RobotRoles roles;
};

struct RingSpec {
  double major_radius_m = 0.10;  // centre of the tube to the ring's axis
  double minor_radius_m = 0.03;  // tube radius
  double mass_kg = 0.001;          // unused in peg_into_ring (the ring is static there)
  double friction = 1.0;           // sliding friction coefficient
  double spinning_friction_m = 0.0;  // torsional friction, a length (Bullet's convention)
  double rolling_friction_m = 0.0;
  RingProfile profile = RingProfile::kRound;
  Eigen::Isometry3d X_WRing = Eigen::Isometry3d::Identity();  // ring frame: origin at the centre, z along the axis
};

// A static box (the platform the ring starts on). Its frame is at the box's centre.
struct BoxSpec {
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // full extents
  double friction = 1.0;
  Eigen::Isometry3d X_WBox = Eigen::Isometry3d::Identity();
};

// The peg: a cylinder, static in ring_over_peg, a free body of mass_kg in peg_into_ring. Its frame
// is at the cylinder's centre (its centre of mass), z along its axis.
struct CylinderSpec {
  double radius_m = 0.0;
  double length_m = 0.0;
  double mass_kg = 0.0;  // > 0 in peg_into_ring; 0 (static) in ring_over_peg
  double friction = 1.0;
  Eigen::Isometry3d X_WCylinder = Eigen::Isometry3d::Identity();
};

struct GroundSpec {
  bool enabled = true;
  double height_m = 0.0;  // z of the ground plane
  double friction = 1.0;
};

struct Scene {
  std::filesystem::path source_path;  // the scene file, as given to the loader
  Game game = Game::kRingOverPeg;
  RobotSpec robot;
  RingSpec ring;
  BoxSpec platform;
  CylinderSpec peg;
  GroundSpec ground;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  // m/s²
  SimulationSettings simulation;  // time_step_s from the file (time_step), the rest defaults
  // Planning: the smallest distance the robot may come to the scene, itself or the held object (m).
  double min_clearance_m = 0.01;
  AirSettings air;  // off unless the scene has an `air:` section (core/scene/air_settings.h)
  std::vector<ObjectSpec> objects;  // extra static or free bodies (scene key `objects`), names unique
};

// The time step's bounds (s), the same for scene files, `set timestep`, the world and the
// planner. Below 10 µs a few seconds of simulation are millions of steps (a toss would run for
// hours, and step counts left int: 1e-12 s made `run 1` ask for -727379968 steps); 10 ms is the
// upper bound `set timestep` always had (the loader allowed 0.1 s, which no world accepted).
inline constexpr double kMinTimeStep_s = 1e-5;
inline constexpr double kMaxTimeStep_s = 0.01;
// Farther than this from the origin, a body is out of the simulated world (the world stops a step
// that takes the thrown body there as a blow-up; poses set from outside are refused).
inline constexpr double kMaxSceneDistance_m = 1000.0;
inline bool TimeStepInRange(double time_step_s) {
  return time_step_s >= kMinTimeStep_s && time_step_s <= kMaxTimeStep_s;  // false for NaN
}

}  // namespace ringtoss
