// The scene's extra objects (scene key `objects`): the loader's checks at their lines, the physics
// world's named bodies (a free box dropped on the ground comes to rest carrying m·g; state, pose
// and contacts by name), and the planner's collision model (a static object is an obstacle by name).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/errors.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;

const fs::path kScenesDir = fs::path(RINGTOSS_SOURCE_DIR) / "scenes";

std::string DefaultSceneText() {
  std::ifstream in(kScenesDir / "ring_toss.yaml", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int LineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// The default scene with `objects` appended; `first_line` is the line of the list's first item.
struct WithObjects {
  std::string yaml;
  int first_line = 0;
};
WithObjects DefaultSceneWith(const std::string& objects) {
  WithObjects out;
  out.yaml = DefaultSceneText() + "objects:\n";
  out.first_line = LineCount(out.yaml) + 1;
  out.yaml += objects;
  return out;
}

LoadedScene Parse(const std::string& yaml) { return ParseScene(yaml, "objects.yaml", kScenesDir); }

// `objects` (after the default scene) fails at line first_line + offset with every part in the message.
void ExpectError(const std::string& objects, int offset, const std::vector<std::string>& parts) {
  const WithObjects scene = DefaultSceneWith(objects);
  SCOPED_TRACE(objects);
  try {
    Parse(scene.yaml);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where(), "objects.yaml:" + std::to_string(scene.first_line + offset)) << e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(e.message().find(part), std::string::npos) << "missing \"" << part << "\" in: " << e.what();
    }
  }
}

const std::string kCrate =
    "  - name: crate\n"
    "    shape: box\n"
    "    size: [0.2, 0.3, 0.4]\n"
    "    mass: 2.5\n"
    "    friction: 0.6\n"
    "    pose: {xyz: [1.0, -0.5, 0.5]}\n";
const std::string kPillar =
    "  - {name: pillar, shape: cylinder, radius: 0.05, length: 1.0, pose: {xyz: [0.4, 0.4, 0.5]}}\n";
const std::string kBall = "  - {name: ball, shape: sphere, radius: 0.1, pose: {xyz: [-1, 0, 0.1]}}\n";

TEST(SceneObjectsTest, TheLoaderReadsEachShape) {
  const LoadedScene loaded = Parse(DefaultSceneWith(kCrate + kPillar + kBall).yaml);
  const std::vector<ObjectSpec>& objects = loaded.scene.objects;
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].name, "crate");
  EXPECT_EQ(objects[0].shape.type, ShapeType::kBox);
  EXPECT_EQ(objects[0].shape.box_size_m, Eigen::Vector3d(0.2, 0.3, 0.4));
  EXPECT_EQ(objects[0].mass_kg, 2.5);
  EXPECT_TRUE(objects[0].is_free());
  EXPECT_EQ(objects[0].friction, 0.6);
  EXPECT_EQ(objects[0].X_WObject.translation(), Eigen::Vector3d(1.0, -0.5, 0.5));
  EXPECT_EQ(objects[1].shape.type, ShapeType::kCylinder);
  EXPECT_EQ(objects[1].shape.radius_m, 0.05);
  EXPECT_EQ(objects[1].shape.length_m, 1.0);
  EXPECT_FALSE(objects[1].is_free());  // no mass: static
  EXPECT_EQ(objects[1].friction, 1.0);
  EXPECT_EQ(objects[2].shape.type, ShapeType::kSphere);
  EXPECT_EQ(objects[2].shape.radius_m, 0.1);
  EXPECT_TRUE(LoadSceneFile(kScenesDir / "ring_toss.yaml").scene.objects.empty());
}

TEST(SceneObjectsTest, BadObjectsFailAtTheirLine) {
  ExpectError("  - {name: a, shape: cone, radius: 0.1, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].shape must be one of box, cylinder, sphere, got \"cone\""});
  ExpectError(
      "  - name: a\n"
      "    shape: box\n"
      "    size: [0.1, -0.2, 0.1]\n"
      "    pose: {xyz: [0, 0, 0]}\n",
      2, {"objects[0].size[1] must be > 0, got -0.2"});
  ExpectError("  - {name: a, shape: sphere, radius: 0, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].radius must be > 0, got 0"});
  ExpectError("  - {name: a, shape: box, size: [1, 1, 1], mass: -1, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].mass must be >= 0, got -1"});
  ExpectError(kBall + kPillar + "  - {name: ball, shape: sphere, radius: 0.2, pose: {xyz: [0, 0, 0]}}\n", 2,
              {"objects[2].name ball is given twice (also on line"});
  for (const std::string reserved : {"ring", "peg", "platform", "ground", "robot"}) {
    ExpectError("  - {name: " + reserved + ", shape: sphere, radius: 0.1, pose: {xyz: [0, 0, 0]}}\n", 0,
                {"objects[0].name " + reserved + " is the name of the scene's own " + reserved});
  }
  ExpectError("  - {name: two words, shape: sphere, radius: 0.1, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].name must be one word"});
  ExpectError("  - {name: a, shape: sphere, radius: 0.1, length: 1, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].length is not a dimension of a sphere (it takes radius); remove it"});
  ExpectError("  - {name: a, shape: cylinder, radius: 0.1, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].length is required but missing from objects[0]"});
  ExpectError("  - {name: a, shape: sphere, radius: 0.1}\n", 0, {"objects[0].pose is required"});
  ExpectError("  - {name: a, shape: sphere, radius: 0.1, colour: red, pose: {xyz: [0, 0, 0]}}\n", 0,
              {"objects[0].colour is not a known key"});
  ExpectError("  - {name: a, shape: sphere, radius: 0.1, pose: {xyz: [0, 0, .nan]}}\n", 0,
              {"objects[0].pose.xyz[2] must be a finite number"});
  const WithObjects not_a_list{DefaultSceneText() + "objects: {name: a}\n", 0};
  EXPECT_THROW(Parse(not_a_list.yaml), SceneError);
}

// A 2.5 kg crate dropped from 0.5 m onto the ground comes to rest there, its contacts with the
// ground carrying its weight m·g, and the world reads and sets it by name like any body.
TEST(SceneObjectsTest, AFreeBoxDroppedOnTheGroundRestsCarryingItsWeight) {
  const LoadedScene loaded = Parse(DefaultSceneWith(kCrate + kPillar).yaml);
  const SceneState state(loaded);
  PhysicsWorld world(state.scene(), state.robot(), state.q(), PhysicsSettings{});
  const SceneBody crate = world.FindBody("crate");
  EXPECT_TRUE(world.is_free(crate));
  EXPECT_FALSE(world.is_free(world.FindBody("pillar")));
  EXPECT_EQ(world.bodies().size(), 6u);  // ring, peg, platform, ground, crate, pillar
  EXPECT_THROW(world.FindBody("table"), InputError);

  world.Step(1500);  // 1.5 s: the fall takes 0.25 s
  const BodyState rest = world.body_state(crate);
  EXPECT_NEAR(rest.X_WB.translation().z(), 0.2, 1e-3);  // half its 0.4 m height above the ground
  EXPECT_LT(rest.v_WB.norm(), 1e-3);
  EXPECT_LT(rest.w_WB.norm(), 1e-2);
  EXPECT_TRUE(world.Touches(crate, SceneBody::kGround));
  double normal_N = 0.0;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
  for (const ContactReport& c : world.Contacts(crate)) {
    EXPECT_EQ(c.body_a == "crate" ? c.body_b : c.body_a, "ground");
    normal_N += c.normal_force_N;
    force_W += c.normal_force_N * c.normal_W;
  }
  const double weight_N = 2.5 * 9.81;
  EXPECT_NEAR(normal_N, weight_N, 1e-3 * weight_N);
  EXPECT_NEAR(std::abs(force_W.z()), weight_N, 1e-3 * weight_N);

  // By name: a new pose and velocity, and a static object refuses a velocity.
  BodyState thrown;
  thrown.X_WB = Eigen::Isometry3d(Eigen::Translation3d(1.0, -0.5, 2.0));
  thrown.v_WB = Eigen::Vector3d(0.0, 0.0, 1.0);
  world.SetBodyState(crate, thrown);
  EXPECT_TRUE(world.body_state(crate).v_WB.isApprox(thrown.v_WB));
  world.Step(100);  // 0.1 s up against gravity
  EXPECT_NEAR(world.body_state(crate).v_WB.z(), 1.0 - 9.81 * 0.1, 1e-9);
  BodyState moving_pillar = world.body_state(world.FindBody("pillar"));
  moving_pillar.v_WB.x() = 1.0;
  EXPECT_THROW(world.SetBodyState(world.FindBody("pillar"), moving_pillar), InputError);
  EXPECT_THROW(world.body_state(SceneBody::kRobot), InputError);
}

TEST(SceneObjectsTest, ObjectsAreObstaclesOfThePlannersModelByName) {
  const LoadedScene loaded = Parse(DefaultSceneWith(kCrate + kPillar).yaml);
  const CollisionModel model(loaded.scene, loaded.robot);
  std::vector<std::string> statics;
  for (const int b : model.static_bodies()) statics.push_back(model.bodies()[b].name);
  EXPECT_EQ(statics, (std::vector<std::string>{"platform", "peg", "ground", "crate", "pillar"}));
  // The pillar's distance to a point-like probe: the ring at the pillar's axis, 0.3 m above its top.
  const int pillar = model.static_bodies()[4];
  Eigen::Isometry3d X_WRing = Eigen::Isometry3d::Identity();
  X_WRing.translation() = Eigen::Vector3d(0.4, 0.4, 1.0 + 0.3 + 0.03);  // ring flat: its tube's bottom at 1.3 m
  const BodyDistance d = model.Distance(model.thrown_body(), X_WRing, pillar, model.scene_pose(pillar));
  // The ring's tube (radius 0.03 about a 0.1 m circle) above the pillar's top disc (radius 0.05):
  // the nearest tube point is 0.1 m off the axis, beyond the disc's rim, so the gap is the
  // distance from the rim (0.05 off the axis, at 1.0 m) to the tube's circle minus its radius.
  const double gap_m = std::hypot(0.1 - 0.05, 0.33) - 0.03;
  // The ring is 16 capsules on chords of its circle: within their sagitta, 0.1 (1 - cos(pi/16)) = 1.9 mm.
  EXPECT_NEAR(d.distance_m, gap_m, 2e-3);
}

}  // namespace
}  // namespace ringtoss
