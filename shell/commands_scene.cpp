// load, set joints, set joint, set ring|peg|platform pose.

#include <ostream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/math/pose.h"
#include "core/scene/scene_loader.h"
#include "core/text/quote_text.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/session.h"
#include "shell/vector_args.h"

namespace ringtoss::shell {
namespace {

bool IsAngular(const Joint& joint) { return joint.type != JointType::kPrismatic; }

// A value as the user typed it, converted to SI: degrees only for angular joints, with `deg`.
double ToJointUnits(const Joint& joint, double value, bool degrees) {
  return degrees && IsAngular(joint) ? DegToRad(value) : value;
}

void Load(CommandContext& c) {
  const auto path = c.session.ResolvePath(c.args.word("SCENE"));
  // Build the new state completely before replacing the old one.
  LoadedScene file = LoadSceneFile(path);
  const std::vector<std::string> warnings = std::move(file.warnings);
  auto loaded = std::make_unique<SceneState>(std::move(file));
  if (c.session.time_step_override_s) {
    SimulationSettings simulation = loaded->scene().simulation;
    simulation.time_step_s = *c.session.time_step_override_s;
    loaded->SetSimulation(simulation);
  }
  c.session.scene = std::move(loaded);
  ++c.session.loads;  // the old scene's results are no longer current
  c.session.world.reset();  // rebuilt from the new scene on first use
  c.session.friction_overrides.clear();
  const SceneState& scene = *c.session.scene;
  c.session.out << "loaded " << path.string() << ": robot " << scene.robot().name() << " ("
                << scene.robot().num_positions() << " joint positions), ring "
                << RingProfileName(scene.scene().ring.profile) << "\n";
  // What loads but is doubtful (LoadedScene::warnings), after the load took effect.
  for (const std::string& warning : warnings) c.session.out << WithoutControlBytes(warning) << "\n";
}

void SetJoints(CommandContext& c) {
  SceneState& scene = c.session.RequireScene();
  const RobotModel& robot = scene.robot();
  const std::vector<double> values = c.args.numbers("Q");
  if (static_cast<int>(values.size()) != robot.num_positions()) {
    std::string names;
    for (const auto& name : robot.position_names()) names += " " + name;
    throw InputError("expected " + std::to_string(robot.num_positions()) + " values (" + names.substr(1) +
                     "), got " + std::to_string(values.size()));
  }
  const bool degrees = c.args.has("UNIT") && c.args.word("UNIT") == "deg";
  Eigen::VectorXd q(robot.num_positions());
  for (int i = 0; i < robot.num_positions(); ++i) {
    q(i) = ToJointUnits(robot.joints()[robot.movable_joints()[i]], values[i], degrees);
  }
  scene.SetPositions(q);
  if (c.session.world) c.session.world->SetRobotPositions(scene.q());
}

void SetJoint(CommandContext& c) {
  SceneState& scene = c.session.RequireScene();
  const Joint& joint = scene.SettableJoint(c.args.word("NAME"));
  const bool degrees = c.args.has("UNIT") && c.args.word("UNIT") == "deg";
  if (degrees && !IsAngular(joint)) throw InputError("joint " + joint.name + " is prismatic: its value is in m, not deg");
  scene.SetJointPosition(joint.name, ToJointUnits(joint, c.args.number("VALUE"), degrees));
  if (c.session.world) c.session.world->SetRobotPositions(scene.q());
}

}  // namespace

void RegisterSceneCommands(CommandTable& table) {
  table.Add({.name = "load",
             .args = {{.name = "SCENE", .kind = ArgKind::kPath}},
             .summary = "load a scene file (YAML) and the robot it names",
             .help = "Replaces the current scene, robot and joint positions with those of SCENE.\n"
                     "A relative SCENE resolves against the folder of the running script.\n"
                     "What loads but is doubtful is printed as FILE:LINE: warning: MESSAGE lines (a thrown\n"
                     "body lighter than the air it displaces).\n"
                     "On any error the current scene stays as it was. Format: docs/scene-format.md.",
             .handler = Load});
  table.Add({.name = "set joints",
             .args = {{.name = "Q", .kind = ArgKind::kNumber, .repeated = true},
                      {.name = "UNIT", .kind = ArgKind::kChoice, .optional = true, .choices = {"deg", "rad"}}},
             .summary = "set every joint position (rad, m for prismatic joints)",
             .help = "One value per movable joint, in the order of 'show joints'. With 'deg' the values of\n"
                     "revolute and continuous joints are in degrees; prismatic joints stay in metres.\n"
                     "A value outside its joint's limits is an error and nothing changes.",
             .handler = SetJoints});
  table.Add({.name = "set joint",
             .args = {{.name = "NAME", .kind = ArgKind::kJoint},
                      {.name = "VALUE", .kind = ArgKind::kNumber},
                      {.name = "UNIT", .kind = ArgKind::kChoice, .optional = true, .choices = {"deg", "rad"}}},
             .summary = "set one joint position (rad, or deg with 'deg'; m for prismatic)",
             .help = "A value outside the joint's limits is an error and nothing changes.",
             .handler = SetJoint});
  // Each sets the scene's pose and, when the physics world exists, teleports the body there too.
  struct Body {
    const char* name;
    void (SceneState::*set)(const Eigen::Isometry3d&);
    const SceneBody& live;
    const char* frame;
  };
  for (const Body body : {Body{"ring", &SceneState::SetRingPose, SceneBody::kRing,
                               "the ring's centre, z along its axis"},
                          Body{"peg", &SceneState::SetPegPose, SceneBody::kPeg,
                               "the peg cylinder's centre, z along its axis"},
                          Body{"platform", &SceneState::SetPlatformPose, SceneBody::kPlatform,
                               "the platform box's centre"}}) {
    table.Add({.name = std::string("set ") + body.name + " pose",
               .args = PoseArgSpecs(),
               .summary = std::string("place the ") + body.name + " (world frame; m, rad or deg)",
               .help = std::string("Sets the pose of ") + body.frame +
                       " in the world frame: X Y Z in m, then\n"
                       "optionally roll, pitch, yaw about the fixed x, y, z axes (rad, or deg with 'deg').\n"
                       "A running simulation moves the body there at once (the ring keeps its velocity).",
               .handler = [set = body.set, live = body.live](CommandContext& c) {
                 const Eigen::Isometry3d X_W = PoseFromArgs(c.args);
                 (c.session.RequireScene().*set)(X_W);
                 if (c.session.world) c.session.world->SetBodyPose(live, X_W);
               }});
  }
}

}  // namespace ringtoss::shell
