// show [scene|robot|joints|limits|ring|peg|platform|frames].

#include <ostream>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/text/number_text.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

const char* PositionUnit(const Joint& joint) { return joint.type == JointType::kPrismatic ? "m" : "rad"; }

std::size_t NameWidth(const RobotModel& robot) {
  std::size_t width = 4;
  for (const Link& link : robot.links()) width = std::max(width, link.name.size());
  for (const Joint& joint : robot.joints()) width = std::max(width, joint.name.size());
  return width;
}

void ShowRing(const Scene& scene, std::ostream& out) {
  const RingSpec& ring = scene.ring;
  out << "ring: profile " << RingProfileName(ring.profile) << " major_radius_m " << Fixed(ring.major_radius_m)
      << " minor_radius_m " << Fixed(ring.minor_radius_m) << " mass_kg " << Fixed(ring.mass_kg) << "\n"
      << "ring.friction: sliding " << Fixed(ring.friction) << " spinning_m " << Fixed(ring.spinning_friction_m)
      << " rolling_m " << Fixed(ring.rolling_friction_m) << "\n"
      << "ring.pose: " << PoseText(ring.X_WRing) << "\n";
}

void ShowPlatform(const Scene& scene, std::ostream& out) {
  out << "platform: size_m " << FixedList(scene.platform.size_m) << " friction " << Fixed(scene.platform.friction)
      << "\n"
      << "platform.pose: " << PoseText(scene.platform.X_WBox) << "\n";
}

void ShowPeg(const Scene& scene, std::ostream& out) {
  const CylinderSpec& peg = scene.peg;
  out << "peg: radius_m " << Fixed(peg.radius_m) << " length_m " << Fixed(peg.length_m) << " friction "
      << Fixed(peg.friction) << "\n"
      << "peg.pose: " << PoseText(peg.X_WCylinder) << "\n";
  const Eigen::Vector3d p_WPegTop = peg.X_WCylinder * Eigen::Vector3d(0, 0, peg.length_m / 2);
  out << "peg.top_m: " << FixedList(p_WPegTop) << "\n";
}

void ShowScene(const SceneState& state, std::ostream& out) {
  const Scene& scene = state.scene();
  const RobotModel& robot = state.robot();
  out << "scene: " << scene.source_path.string() << "\n"
      << "robot: " << robot.name() << " urdf " << scene.robot.urdf_path.string() << " ("
      << robot.num_positions() << " joint positions, " << robot.links().size() << " links)\n"
      << "robot.base: " << PoseText(scene.robot.X_WBase) << "\n"
      << "robot.gripper_force_limit_N: " << Fixed(scene.robot.gripper_force_limit_N) << "\n";
  ShowRing(scene, out);
  ShowPlatform(scene, out);
  ShowPeg(scene, out);
  if (scene.ground.enabled) {
    out << "ground: height_m " << Fixed(scene.ground.height_m) << " friction " << Fixed(scene.ground.friction) << "\n";
  } else {
    out << "ground: none\n";
  }
  for (const ObjectSpec& object : scene.objects) {
    const CollisionShape& shape = object.shape;
    out << "object " << object.name << ": " << ShapeTypeName(shape.type);
    if (shape.type == ShapeType::kBox) out << " size_m " << FixedList(shape.box_size_m);
    if (shape.type != ShapeType::kBox) out << " radius_m " << Fixed(shape.radius_m);
    if (shape.type == ShapeType::kCylinder) out << " length_m " << Fixed(shape.length_m);
    out << " " << (object.is_free() ? "free mass_kg " + Fixed(object.mass_kg) : std::string("static")) << " friction "
        << Fixed(object.friction) << "\n"
        << object.name << ".pose: " << PoseText(object.X_WObject) << "\n";
  }
  out << "gravity_mps2: " << FixedList(scene.gravity_W) << "\n"
      << "time_step_s: " << Fixed(scene.simulation.time_step_s) << "\n";
}

void ShowRobot(const SceneState& state, std::ostream& out) {
  const RobotModel& robot = state.robot();
  const std::size_t width = NameWidth(robot);
  out << "robot: " << robot.name() << " (" << robot.links().size() << " links, " << robot.joints().size()
      << " joints, " << robot.num_positions() << " joint positions)\n"
      << "root link: " << robot.links()[robot.root_link()].name << "\n";
  out << Pad("joint", width) << "  " << Pad("type", 10) << "  " << Pad("parent", width) << "  "
      << Pad("child", width) << "  axis\n";
  for (const Joint& joint : robot.joints()) {
    out << Pad(joint.name, width) << "  " << Pad(JointTypeName(joint.type), 10) << "  "
        << Pad(robot.links()[joint.parent_link].name, width) << "  " << Pad(robot.links()[joint.child_link].name, width)
        << "  " << (joint.type == JointType::kFixed ? "-" : FixedList(joint.axis_J, 3)) << "\n";
  }
  for (const Joint& joint : robot.joints()) {
    if (!joint.mimic) continue;
    out << "mimic: " << joint.name << " = " << ShortestText(joint.mimic->multiplier) << " * "
        << robot.joints()[joint.mimic->leader_joint].name << " + " << ShortestText(joint.mimic->offset)
        << " (follows it; not set on its own)\n";
  }
  for (const std::string& note : robot.notes()) out << "note: " << note << "\n";
}

void ShowJoints(const SceneState& state, std::ostream& out) {
  const RobotModel& robot = state.robot();
  const std::size_t width = NameWidth(robot);
  out << Pad("joint", width) << "  " << Pad("type", 10) << "  " << Pad("position", 11, false) << "  unit  "
      << Pad("degrees", 11, false) << "\n";
  for (int i = 0; i < robot.num_positions(); ++i) {
    const Joint& joint = robot.joints()[robot.movable_joints()[i]];
    const double value = state.q()(i);
    out << Pad(joint.name, width) << "  " << Pad(JointTypeName(joint.type), 10) << "  "
        << Pad(Fixed(value), 11, false) << "  " << Pad(PositionUnit(joint), 4) << "  "
        << (joint.type == JointType::kPrismatic ? Pad("-", 11, false) : Pad(Fixed(RadToDeg(value), 4), 11, false))
        << "\n";
  }
}

void ShowLimits(const SceneState& state, std::ostream& out) {
  const RobotModel& robot = state.robot();
  const std::size_t width = NameWidth(robot);
  out << Pad("joint", width) << "  unit  " << Pad("lower", 10, false) << "  " << Pad("upper", 10, false) << "  "
      << Pad("velocity/s", 10, false) << "  " << Pad("accel/s^2", 10, false) << "  " << Pad("effort", 10, false)
      << "\n";
  for (int i = 0; i < robot.num_positions(); ++i) {
    const Joint& joint = robot.joints()[robot.movable_joints()[i]];
    const JointLimits& limits = joint.limits;
    out << Pad(joint.name, width) << "  " << Pad(PositionUnit(joint), 4) << "  " << Pad(Fixed(limits.lower), 10, false)
        << "  " << Pad(Fixed(limits.upper), 10, false) << "  " << Pad(Fixed(limits.velocity), 10, false) << "  "
        << Pad(Fixed(limits.acceleration), 10, false) << "  " << Pad(Fixed(limits.effort), 10, false) << "\n";
  }
  out << "(effort in N·m for revolute joints, N for prismatic ones)\n";
}

void ShowFrames(const SceneState& state, std::ostream& out) {
  const RobotModel& robot = state.robot();
  const std::size_t width = NameWidth(robot);
  const auto X_WL = ComputeLinkPoses(robot, state.q(), state.scene().robot.X_WBase);
  out << Pad("frame", width) << "  " << Pad("parent", width) << "  " << Pad("via", 10) << "  world pose\n";
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const Link& link = robot.links()[i];
    std::string parent = "-";
    std::string via = "root";
    if (link.parent_joint >= 0) {
      const Joint& joint = robot.joints()[link.parent_joint];
      parent = robot.links()[joint.parent_link].name;
      via = JointTypeName(joint.type);
    }
    out << Pad(link.name, width) << "  " << Pad(parent, width) << "  " << Pad(via, 10) << "  " << PoseText(X_WL[i])
        << "\n";
  }
}

void Show(CommandContext& c) {
  const std::string what = c.args.has("WHAT") ? c.args.word("WHAT") : "scene";
  const SceneState& state = c.session.RequireScene();
  std::ostream& out = c.session.out;
  if (what == "scene") ShowScene(state, out);
  if (what == "robot") ShowRobot(state, out);
  if (what == "joints") ShowJoints(state, out);
  if (what == "limits") ShowLimits(state, out);
  if (what == "ring") ShowRing(state.scene(), out);
  if (what == "peg") ShowPeg(state.scene(), out);
  if (what == "platform") ShowPlatform(state.scene(), out);
  if (what == "frames") ShowFrames(state, out);
}

}  // namespace

void RegisterShowCommands(CommandTable& table) {
  table.Add({.name = "show",
             .args = {{.name = "WHAT",
                       .kind = ArgKind::kChoice,
                       .optional = true,
                       .choices = {"scene", "robot", "joints", "limits", "ring", "peg", "platform", "frames"}}},
             .summary = "print the scene, robot, joint positions, limits, bodies or frames",
             .help = "show / show scene  the whole scene: robot, ring, platform, peg, ground, the scene's\n"
                     "                   objects, gravity, step\n"
                     "show robot         the kinematic tree: joints with types, parent and child links, axes\n"
                     "show joints        current joint positions (rad or m; degrees beside)\n"
                     "show limits        position, velocity, acceleration and effort limits\n"
                     "show ring|peg|platform  one body's parameters and world pose\n"
                     "show frames        every link frame with its parent and world pose\n"
                     "Poses print as xyz_m X Y Z rpy_rad ROLL PITCH YAW (fixed-axis x-y-z, URDF convention).",
             .handler = Show});
}

}  // namespace ringtoss::shell
