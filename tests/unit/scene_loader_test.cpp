// Scene loader: the default scenes, one inline case per error class (exact line and key), the
// malformed scenes in tests/golden/bad_scenes/, and that only ringtoss::Error escapes.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = RINGTOSS_SOURCE_DIR;
const fs::path kScenesDir = kSourceDir / "scenes";
constexpr double kPi = std::numbers::pi;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A minimal valid scene; line numbers are referred to by the cases below.
const std::string kMinimal =
    "robot:\n"                                // 1
    "  urdf: models/iiwa14_wsg50.urdf\n"      // 2
    "ring:\n"                                 // 3
    "  major_radius: 0.1\n"                   // 4
    "  minor_radius: 0.03\n"                  // 5
    "  mass: 0.001\n"                         // 6
    "  pose:\n"                               // 7
    "    xyz: [0.6, 0, 0.43]\n"               // 8
    "platform:\n"                             // 9
    "  size: [0.3, 0.08, 0.4]\n"              // 10
    "  pose:\n"                               // 11
    "    xyz: [0.6, 0, 0.2]\n"                // 12
    "peg:\n"                                  // 13
    "  radius: 0.02\n"                        // 14
    "  length: 0.25\n"                        // 15
    "  pose:\n"                               // 16
    "    xyz: [0, 0.76, 0.125]\n";            // 17

// kMinimal with line `line` (1-based) replaced by `text` (which may hold several lines, or none).
std::string WithLine(int line, const std::string& text) {
  std::istringstream in(kMinimal);
  std::string out, current;
  for (int i = 1; std::getline(in, current); ++i) {
    if (i == line) {
      if (!text.empty()) out += text + "\n";
    } else {
      out += current + "\n";
    }
  }
  return out;
}

LoadedScene Parse(const std::string& yaml) { return ParseScene(yaml, "test.yaml", kScenesDir); }

// Parses `yaml`, expecting an InputError of type E located at test.yaml:line whose message holds
// every one of `parts`.
template <typename E = SceneError>
void ExpectError(const std::string& yaml, int line, const std::vector<std::string>& parts) {
  SCOPED_TRACE(yaml);
  try {
    Parse(yaml);
    ADD_FAILURE() << "no error; expected one at line " << line;
  } catch (const E& e) {
    EXPECT_EQ(e.where(), "test.yaml:" + std::to_string(line)) << e.what();
    EXPECT_EQ(std::string(e.what()), e.where() + ": " + e.message());
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(e.message().find(part), std::string::npos) << "missing \"" << part << "\" in: " << e.what();
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

// --- The shipped scenes ------------------------------------------------------------------------

TEST(SceneLoaderTest, DefaultSceneLoadsWithItsNumbers) {
  const LoadedScene loaded = LoadSceneFile(kScenesDir / "ring_toss.yaml");
  const Scene& scene = loaded.scene;
  const RobotModel& robot = loaded.robot;

  EXPECT_EQ(scene.source_path, kScenesDir / "ring_toss.yaml");
  EXPECT_EQ(scene.robot.urdf_path, kScenesDir / "models" / "iiwa14_wsg50.urdf");
  EXPECT_TRUE(scene.robot.X_WBase.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(scene.robot.tool_frame, "wsg_grasp_frame");
  EXPECT_DOUBLE_EQ(scene.robot.gripper_force_limit_N, 40.0);

  EXPECT_EQ(robot.name(), "iiwa14_wsg50");
  const std::vector<std::string> names = {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3",
                                          "iiwa_joint_4", "iiwa_joint_5", "iiwa_joint_6",
                                          "iiwa_joint_7", "wsg_finger_left_joint", "wsg_finger_right_joint"};
  EXPECT_EQ(robot.position_names(), names);

  Eigen::VectorXd acceleration(9);
  acceleration << 8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72, 5.0, 5.0;
  EXPECT_EQ(robot.acceleration_limits(), acceleration);
  ASSERT_EQ(scene.robot.acceleration_limits.size(), 9u);
  EXPECT_DOUBLE_EQ(scene.robot.acceleration_limits.at("iiwa_joint_4"), 11.36);

  ASSERT_EQ(scene.robot.initial_positions.size(), 9u);
  EXPECT_DOUBLE_EQ(scene.robot.initial_positions.at("iiwa_joint_4"), -kPi / 2);
  EXPECT_DOUBLE_EQ(scene.robot.initial_positions.at("iiwa_joint_6"), kPi / 2);
  EXPECT_DOUBLE_EQ(scene.robot.initial_positions.at("iiwa_joint_1"), 0.0);
  EXPECT_DOUBLE_EQ(scene.robot.initial_positions.at("wsg_finger_left_joint"), 0.055);  // m, not deg
  EXPECT_DOUBLE_EQ(scene.robot.initial_positions.at("wsg_finger_right_joint"), 0.055);

  EXPECT_DOUBLE_EQ(scene.ring.major_radius_m, 0.10);
  EXPECT_DOUBLE_EQ(scene.ring.minor_radius_m, 0.03);
  EXPECT_DOUBLE_EQ(scene.ring.mass_kg, 0.001);
  EXPECT_DOUBLE_EQ(scene.ring.friction, 1.0);
  EXPECT_DOUBLE_EQ(scene.ring.spinning_friction_m, 0.0);
  EXPECT_DOUBLE_EQ(scene.ring.rolling_friction_m, 0.0);
  EXPECT_EQ(scene.ring.profile, RingProfile::kRound);
  EXPECT_TRUE(scene.ring.X_WRing.translation().isApprox(Eigen::Vector3d(0.6, 0, 0.43)));
  EXPECT_TRUE(scene.ring.X_WRing.linear().isApprox(Eigen::Matrix3d::Identity()));

  EXPECT_EQ(scene.platform.size_m, Eigen::Vector3d(0.3, 0.08, 0.4));
  EXPECT_TRUE(scene.platform.X_WBox.translation().isApprox(Eigen::Vector3d(0.6, 0, 0.2)));
  EXPECT_DOUBLE_EQ(scene.peg.radius_m, 0.02);
  EXPECT_DOUBLE_EQ(scene.peg.length_m, 0.25);
  EXPECT_TRUE(scene.peg.X_WCylinder.translation().isApprox(Eigen::Vector3d(0, 0.70, 0.125)));
  EXPECT_TRUE(scene.ground.enabled);
  EXPECT_DOUBLE_EQ(scene.ground.height_m, 0.0);
  EXPECT_DOUBLE_EQ(scene.ground.friction, 1.0);
  EXPECT_EQ(scene.gravity_W, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(scene.simulation.time_step_s, 0.001);
}

TEST(SceneLoaderTest, DefaultScenePlacementIsConsistent) {
  const Scene scene = LoadSceneFile(kScenesDir / "ring_toss.yaml").scene;
  const double platform_top = scene.platform.X_WBox.translation().z() + scene.platform.size_m.z() / 2;
  // The ring lies flat on the platform; the platform and the peg stand on the ground.
  EXPECT_NEAR(scene.ring.X_WRing.translation().z(), platform_top + scene.ring.minor_radius_m, 1e-12);
  EXPECT_NEAR(scene.platform.X_WBox.translation().z() - scene.platform.size_m.z() / 2, scene.ground.height_m, 1e-12);
  EXPECT_NEAR(scene.peg.X_WCylinder.translation().z() - scene.peg.length_m / 2, scene.ground.height_m, 1e-12);
  // The peg fits through the ring's hole with room to spare.
  EXPECT_LT(scene.peg.radius_m, 0.5 * (scene.ring.major_radius_m - scene.ring.minor_radius_m));
  // The ring's centre is over the platform, and its sides clear the beam (a finger fits under).
  const Eigen::Vector3d offset = scene.ring.X_WRing.translation() - scene.platform.X_WBox.translation();
  EXPECT_LE(std::abs(offset.x()), scene.platform.size_m.x() / 2);
  EXPECT_LE(std::abs(offset.y()), scene.platform.size_m.y() / 2);
  EXPECT_GT(scene.ring.major_radius_m - scene.ring.minor_radius_m, scene.platform.size_m.y() / 2 + 0.02);
}

TEST(SceneLoaderTest, ProfileVariantsDifferOnlyInProfile) {
  const Scene round = LoadSceneFile(kScenesDir / "ring_toss.yaml").scene;
  for (const auto& [file, profile] : {std::pair{"ring_toss_flat.yaml", RingProfile::kFlat},
                                      std::pair{"ring_toss_dented.yaml", RingProfile::kDented}}) {
    SCOPED_TRACE(file);
    const Scene scene = LoadSceneFile(kScenesDir / file).scene;
    EXPECT_EQ(scene.ring.profile, profile);
    EXPECT_EQ(scene.ring.mass_kg, round.ring.mass_kg);
    // Same place; the dented ring is turned a quarter turn about its axis, its notch beside the beam.
    const double yaw_rad = profile == RingProfile::kDented ? std::numbers::pi / 2 : 0.0;
    EXPECT_TRUE(scene.ring.X_WRing.isApprox(round.ring.X_WRing * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())));
    EXPECT_TRUE(scene.peg.X_WCylinder.isApprox(round.peg.X_WCylinder));
    EXPECT_EQ(scene.platform.size_m, round.platform.size_m);
    EXPECT_EQ(scene.robot.initial_positions, round.robot.initial_positions);
    EXPECT_EQ(scene.robot.acceleration_limits, round.robot.acceleration_limits);
  }
}

TEST(SceneLoaderTest, RingProfileNames) {
  EXPECT_STREQ(RingProfileName(RingProfile::kRound), "round");
  EXPECT_STREQ(RingProfileName(RingProfile::kFlat), "flat");
  EXPECT_STREQ(RingProfileName(RingProfile::kDented), "dented");
}

// The URDF the default scene names: the numbers its comments promise.
TEST(SceneLoaderTest, RobotModelMatchesItsDocumentation) {
  const RobotModel robot = LoadSceneFile(kScenesDir / "ring_toss.yaml").robot;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_positions());
  EXPECT_NEAR(ComputeLinkPose(robot, zero, robot.GetLinkIndex("iiwa_link_7")).translation().z(), 1.261, 1e-12);
  EXPECT_NEAR(ComputeLinkPose(robot, zero, robot.GetLinkIndex("iiwa_link_ee")).translation().z(), 1.306, 1e-12);
  EXPECT_NEAR(ComputeLinkPose(robot, zero, robot.GetLinkIndex("wsg_grasp_frame")).translation().z(), 1.475, 1e-12);

  const Joint& left = robot.joints()[robot.GetJointIndex("wsg_finger_left_joint")];
  EXPECT_EQ(left.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(left.limits.lower, 0.0);
  EXPECT_DOUBLE_EQ(left.limits.upper, 0.055);
  EXPECT_DOUBLE_EQ(left.limits.effort, 80.0);

  // Pad gap, inner face to inner face along wsg_body's x: 0.011 m closed, 0.121 m fully open.
  const int body = robot.GetLinkIndex("wsg_body");
  const auto pad_gap = [&](double opening) {
    Eigen::VectorXd q = zero;
    q(7) = opening;
    q(8) = opening;
    const Eigen::Isometry3d X_WBody = ComputeLinkPose(robot, q, body);
    double inner[2];
    int i = 0;
    for (const char* name : {"wsg_finger_left", "wsg_finger_right"}) {
      const int link = robot.GetLinkIndex(name);
      const std::vector<CollisionShape>& shapes = robot.links()[link].collisions;
      EXPECT_EQ(shapes.size(), 1u);
      const Eigen::Isometry3d X_BodyPad = X_WBody.inverse() * ComputeLinkPose(robot, q, link) * shapes[0].X_LS;
      const double x = X_BodyPad.translation().x();
      inner[i++] = x - std::copysign(shapes[0].box_size_m.x() / 2, x);
    }
    EXPECT_LT(inner[0], 0.0);  // the left pad is on -x, facing +x
    return inner[1] - inner[0];
  };
  EXPECT_NEAR(pad_gap(0.0), 0.011, 1e-12);
  EXPECT_NEAR(pad_gap(0.055), 0.121, 1e-12);

  // Body inertia from the solid box 0.146 x 0.0725 x 0.05 m, 0.99 kg.
  const Inertial& inertial = *robot.links()[body].inertial;
  EXPECT_DOUBLE_EQ(inertial.mass_kg, 0.99);
  EXPECT_NEAR(inertial.I_Cm_kgm2(0, 0), 0.99 / 12 * (0.0725 * 0.0725 + 0.05 * 0.05), 1e-15);
  EXPECT_NEAR(inertial.I_Cm_kgm2(1, 1), 0.99 / 12 * (0.146 * 0.146 + 0.05 * 0.05), 1e-15);
  EXPECT_NEAR(inertial.I_Cm_kgm2(2, 2), 0.99 / 12 * (0.146 * 0.146 + 0.0725 * 0.0725), 1e-15);

  // Primitive collision geometry on every arm link.
  for (int i = 0; i <= 7; ++i) {
    const Link& link = robot.links()[robot.GetLinkIndex("iiwa_link_" + std::to_string(i))];
    EXPECT_EQ(link.collisions.size(), 1u) << link.name;
  }
}

TEST(SceneLoaderTest, MinimalSceneGetsDocumentedDefaults) {
  const LoadedScene loaded = Parse(kMinimal);
  const Scene& scene = loaded.scene;
  EXPECT_EQ(scene.source_path, fs::path("test.yaml"));
  EXPECT_TRUE(scene.robot.initial_positions.empty());
  EXPECT_TRUE(scene.robot.acceleration_limits.empty());
  EXPECT_TRUE(std::isinf(loaded.robot.acceleration_limits()(0)));
  EXPECT_TRUE(scene.robot.tool_frame.empty());
  EXPECT_DOUBLE_EQ(scene.robot.gripper_force_limit_N, 40.0);
  EXPECT_DOUBLE_EQ(scene.ring.friction, 1.0);
  EXPECT_EQ(scene.ring.profile, RingProfile::kRound);
  EXPECT_DOUBLE_EQ(scene.platform.friction, 1.0);
  EXPECT_DOUBLE_EQ(scene.peg.friction, 1.0);
  EXPECT_TRUE(scene.ground.enabled);
  EXPECT_DOUBLE_EQ(scene.ground.height_m, 0.0);
  EXPECT_EQ(scene.gravity_W, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(scene.simulation.time_step_s, 0.001);
}

TEST(SceneLoaderTest, PosesNumbersAndDegrees) {
  const Scene scene = Parse(WithLine(8, "    xyz: [+.5, -2.5e-1, 1E0]\n    rpy_deg: [90, 0, 0]") +
                            "ground: {enabled: false, height: -0.5}\n")
                          .scene;
  EXPECT_EQ(scene.ring.X_WRing.translation(), Eigen::Vector3d(0.5, -0.25, 1.0));
  EXPECT_TRUE(scene.ring.X_WRing.linear().isApprox(
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix()));
  EXPECT_FALSE(scene.ground.enabled);
  EXPECT_DOUBLE_EQ(scene.ground.height_m, -0.5);

  const Scene rad = Parse(WithLine(8, "    xyz: [0, 0, 0]\n    rpy: [0, 0, 1.5]")).scene;
  EXPECT_TRUE(rad.ring.X_WRing.linear().isApprox(Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

TEST(SceneLoaderTest, DegreesAtTheLimitAreClampedOntoIt) {
  // 120 deg is 2.0943951023931953 rad, a little above the URDF's 2.09439510239.
  const LoadedScene loaded =
      Parse(WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n  initial_positions_deg: {iiwa_joint_2: 120, iiwa_joint_7: -175}"));
  EXPECT_DOUBLE_EQ(loaded.scene.robot.initial_positions.at("iiwa_joint_2"), 2.09439510239);
  EXPECT_DOUBLE_EQ(loaded.scene.robot.initial_positions.at("iiwa_joint_7"), -3.05432619099);
}

TEST(SceneLoaderTest, UrdfPathResolvesAgainstTheSceneFolder) {
  const LoadedScene loaded = ParseScene(kMinimal, "somewhere/test.yaml", kScenesDir / "sub" / "..");
  EXPECT_EQ(loaded.scene.robot.urdf_path, kScenesDir / "models" / "iiwa14_wsg50.urdf");
}

TEST(SceneLoaderTest, MeshOnlyRobotIsNotAnError) {
  const LoadedScene loaded = Parse(WithLine(2, "  urdf: ../tests/golden/bad_scenes/urdf/mesh_only.urdf"));
  EXPECT_EQ(loaded.robot.name(), "mesh_only");
  EXPECT_EQ(loaded.robot.num_positions(), 1);
  for (const Link& link : loaded.robot.links()) EXPECT_TRUE(link.collisions.empty()) << link.name;
  EXPECT_FALSE(loaded.robot.notes().empty());
}

// --- One case per error class, with its exact line ---------------------------------------------

TEST(SceneLoaderErrorTest, Yaml) {
  ExpectError(WithLine(6, "  mass: [0.001"), 7, {"YAML syntax error"});
  ExpectError(WithLine(6, "\tmass: 0.001"), 6, {"YAML syntax error", "tab"});
  ExpectError(WithLine(6, "    mass: 0.001"), 6, {"YAML syntax error"});
  ExpectError(WithLine(6, "  mass: *nowhere"), 6, {"YAML syntax error", "anchor"});
  ExpectError("", 1, {"the scene file is empty"});
  ExpectError("# nothing but a comment\n", 1, {"the scene file is empty"});
  ExpectError("\n\n- robot\n- ring\n", 3, {"the scene must be a map", "got a list"});
  ExpectError("just words\n", 1, {"the scene must be a map", "got \"just words\""});
  // The second document is reported at its "---" marker.
  ExpectError(kMinimal + "---\ntime_step: 0.01\n", 18, {"one YAML document, found 2"});
  // yaml-cpp 0.7's LoadAll never returns on a lone ',': the loader must not hang.
  ExpectError(",\n", 1, {"YAML syntax error: unexpected text"});
  ExpectError(kMinimal + ",\n", 18, {"YAML syntax error"});  // yaml-cpp marks the end of the map
  ExpectError("ring: " + std::string(5000, '[') + "\n", 2, {"YAML syntax error: nesting too deep"});
}

TEST(SceneLoaderErrorTest, UnknownAndDuplicateKeys) {
  ExpectError(WithLine(6, "  masss: 0.001"), 6, {"ring.masss is not a known key", "did you mean ring.mass?", "ring keys: major_radius"});
  ExpectError(kMinimal + "time_stp: 0.01\n", 18, {"time_stp is not a known key", "did you mean time_step?", "top-level keys"});
  ExpectError(kMinimal + "colour: red\n", 18, {"colour is not a known key (top-level keys: robot,"});
  ExpectError(WithLine(8, "    xyz: [0, 0, 0]\n    rpy_degs: [0, 0, 0]"), 9, {"ring.pose.rpy_degs is not a known key", "did you mean ring.pose.rpy_deg?"});
  ExpectError(WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n  base_pose: {xyz: [0, 0, 0]}"), 3, {"robot.base_pose", "did you mean robot.base?"});
  ExpectError(WithLine(6, "  mass: 0.001\n  mass: 0.002"), 7, {"ring.mass is given twice (also on line 6)"});
  ExpectError(kMinimal + "ring: {}\n", 18, {"ring is given twice (also on line 3)"});
  ExpectError(WithLine(6, "  [1, 2]: 0.001"), 6, {"ring keys must be plain names, got a list"});
}

TEST(SceneLoaderTest, GameKey) {
  EXPECT_EQ(Parse(kMinimal).scene.game, Game::kRingOverPeg);  // the default
  EXPECT_EQ(Parse("game: ring_over_peg\n" + kMinimal).scene.game, Game::kRingOverPeg);
  // The inverted game: the peg has a mass, the ring none (it lies static).
  std::string inverted = "game: peg_into_ring\n" + WithLine(6, "");
  inverted.insert(inverted.find("  length: 0.25\n") + 15, "  mass: 0.02\n");
  const LoadedScene loaded = Parse(inverted);
  EXPECT_EQ(loaded.scene.game, Game::kPegIntoRing);
  EXPECT_EQ(loaded.scene.peg.mass_kg, 0.02);
  EXPECT_STREQ(GameName(loaded.scene.game), "peg_into_ring");
  EXPECT_STREQ(ThrownObjectName(loaded.scene.game), "peg");
  EXPECT_STREQ(TargetObjectName(loaded.scene.game), "ring");
  // The shipped inverted scene.
  const LoadedScene shipped = LoadSceneFile(kScenesDir / "inverted_toss.yaml");
  EXPECT_EQ(shipped.scene.game, Game::kPegIntoRing);
  EXPECT_GT(shipped.scene.peg.mass_kg, 0.0);
}

TEST(SceneLoaderErrorTest, GameKey) {
  ExpectError("game: ring_into_peg\n" + kMinimal, 1, {"game must be one of ring_over_peg, peg_into_ring, got \"ring_into_peg\""});
  ExpectError("game: [peg_into_ring]\n" + kMinimal, 1, {"game must be one of", "got a list"});
  // peg_into_ring: the peg needs a mass (reported at the peg map), the ring must not have one.
  ExpectError("game: peg_into_ring\n" + WithLine(6, ""), 13, {"peg.mass is required but missing from peg (game peg_into_ring"});
  ExpectError("game: peg_into_ring\n" + kMinimal, 7, {"ring.mass is not used in game peg_into_ring"});
  // ring_over_peg: the peg is static.
  ExpectError(WithLine(15, "  length: 0.25\n  mass: 0.02"), 16, {"peg.mass is only for game peg_into_ring"});
  std::string negative = "game: peg_into_ring\n" + WithLine(6, "");
  negative.insert(negative.find("  length: 0.25\n") + 15, "  mass: -1\n");
  ExpectError(negative, 16, {"peg.mass must be > 0, got -1"});
}

TEST(SceneLoaderErrorTest, MissingKeys) {
  ExpectError(WithLine(2, "  gripper_force_limit: 40"), 1, {"robot.urdf is required but missing from robot"});
  ExpectError(WithLine(6, ""), 3, {"ring.mass is required but missing from ring"});
  ExpectError(WithLine(5, ""), 3, {"ring.minor_radius is required"});
  ExpectError(WithLine(8, "    rpy: [0, 0, 0]"), 7, {"ring.pose.xyz is required but missing from ring.pose"});
  ExpectError(kMinimal.substr(0, kMinimal.find("  pose:\n    xyz: [0, 0.76")), 13, {"peg.pose is required but missing from peg"});
  std::string no_platform = kMinimal;
  no_platform.erase(no_platform.find("platform:"), no_platform.find("peg:") - no_platform.find("platform:"));
  ExpectError(no_platform, 1, {"platform is required but missing"});
  ExpectError("# a comment first\nring: {}\n", 2, {"robot is required but missing"});
}

TEST(SceneLoaderErrorTest, WrongTypes) {
  ExpectError(WithLine(6, "  mass: abc"), 6, {"ring.mass must be a number, got \"abc\""});
  ExpectError(WithLine(6, "  mass: \"0.001\""), 6, {"ring.mass must be a number, got \"0.001\" (a quoted or tagged string)"});
  ExpectError(WithLine(6, "  mass: !!float 0.001"), 6, {"ring.mass must be a number", "tagged"});
  ExpectError(WithLine(6, "  mass: 0x10"), 6, {"ring.mass must be a number, got \"0x10\""});
  ExpectError(WithLine(6, "  mass: 1_000"), 6, {"ring.mass must be a number, got \"1_000\""});
  ExpectError(WithLine(6, "  mass: 1,5"), 6, {"ring.mass must be a number, got \"1,5\""});
  ExpectError(WithLine(6, "  mass:"), 6, {"ring.mass must be a number, got nothing"});
  ExpectError(WithLine(6, "  mass: [1]"), 6, {"ring.mass must be a number, got a list"});
  std::string ring_scalar = kMinimal;  // lines 3..8 become "ring: 5"
  ring_scalar.replace(ring_scalar.find("ring:"), ring_scalar.find("platform:") - ring_scalar.find("ring:"), "ring: 5\n");
  ExpectError(ring_scalar, 3, {"ring must be a map, got \"5\""});
  std::string pose_list = kMinimal;  // lines 7..8 become one
  const std::string pose_map = "  pose:\n    xyz: [0.6, 0, 0.43]";
  pose_list.replace(pose_list.find(pose_map), pose_map.size(), "  pose: [0.6, 0, 0.43]");
  ExpectError(pose_list, 7, {"ring.pose must be a map, got a list"});
  ExpectError(WithLine(10, "  size: 0.3"), 10, {"platform.size must be a list of 3 sizes [x, y, z], got \"0.3\""});
  ExpectError(WithLine(10, "  size: [0.3, 0.08]"), 10, {"platform.size must be a list of 3 sizes [x, y, z], got 2 items"});
  ExpectError(WithLine(10, "  size:\n    - 0.3\n    - 0.08\n    - big"), 13, {"platform.size[2] must be a number, got \"big\""});
  ExpectError(kMinimal + "gravity: [0, 0, -9.81, 0]\n", 18, {"gravity must be a list of 3 numbers [x, y, z], got 4 items"});
  ExpectError(kMinimal + "ground: {enabled: yes}\n", 18, {"ground.enabled must be true or false, got \"yes\""});
  ExpectError(WithLine(2, "  urdf: \"\""), 2, {"robot.urdf must be a non-empty string"});
  ExpectError(WithLine(2, "  urdf: [a, b]"), 2, {"robot.urdf must be a non-empty string, got a list"});
  ExpectError(WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n  acceleration_limits: [1, 2]"), 3, {"robot.acceleration_limits must be a map, got a list"});
  ExpectError(WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n  initial_positions: {iiwa_joint_1: one}"), 3, {"robot.initial_positions.iiwa_joint_1 must be a number, got \"one\""});
}

TEST(SceneLoaderErrorTest, NonFiniteNumbers) {
  ExpectError(WithLine(6, "  mass: .nan"), 6, {"ring.mass must be a finite number, got .nan"});
  ExpectError(WithLine(6, "  mass: .inf"), 6, {"ring.mass must be a finite number, got .inf"});
  ExpectError(WithLine(8, "    xyz: [0, -.Inf, 0]"), 8, {"ring.pose.xyz[1] must be a finite number, got -.Inf"});
  ExpectError(WithLine(6, "  mass: nan"), 6, {"ring.mass must be a finite number, got nan"});
  ExpectError(WithLine(6, "  mass: 1e999"), 6, {"ring.mass must be a finite number within the range of a double, got 1e999"});
  ExpectError(kMinimal + "gravity: [0, 0, .NaN]\n", 18, {"gravity[2] must be a finite number"});
}

TEST(SceneLoaderErrorTest, OutOfRangeValues) {
  ExpectError(WithLine(6, "  mass: -0.001"), 6, {"ring.mass must be > 0, got -0.001"});
  ExpectError(WithLine(6, "  mass: 0"), 6, {"ring.mass must be > 0, got 0"});
  ExpectError(WithLine(4, "  major_radius: -0.1"), 4, {"ring.major_radius must be > 0, got -0.1"});
  ExpectError(WithLine(14, "  radius: 0.0"), 14, {"peg.radius must be > 0, got 0.0"});
  ExpectError(WithLine(15, "  length: -1"), 15, {"peg.length must be > 0, got -1"});
  ExpectError(WithLine(10, "  size: [0.3, -0.08, 0.4]"), 10, {"platform.size[1] must be > 0, got -0.08"});
  ExpectError(WithLine(5, "  minor_radius: 0.12"), 5, {"ring.minor_radius must be < ring.major_radius (0.12 >= 0.1)"});
  ExpectError(WithLine(5, "  minor_radius: 0.1"), 5, {"ring.minor_radius must be < ring.major_radius (0.1 >= 0.1)"});
  ExpectError(WithLine(6, "  mass: 0.001\n  friction: -0.5"), 7, {"ring.friction must be >= 0, got -0.5"});
  ExpectError(WithLine(6, "  mass: 0.001\n  rolling_friction: -1e-3"), 7, {"ring.rolling_friction must be >= 0, got -1e-3"});
  ExpectError(WithLine(6, "  mass: 0.001\n  spinning_friction: -1"), 7, {"ring.spinning_friction must be >= 0"});
  ExpectError(WithLine(15, "  length: 0.25\n  friction: -0.2"), 16, {"peg.friction must be >= 0, got -0.2"});
  ExpectError(WithLine(10, "  size: [0.3, 0.08, 0.4]\n  friction: -1"), 11, {"platform.friction must be >= 0, got -1"});
  ExpectError(kMinimal + "ground:\n  friction: -1\n", 19, {"ground.friction must be >= 0, got -1"});
  ExpectError(kMinimal + "time_step: 0\n", 18, {"time_step must be >= 1e-05 and <= 0.01 s, got 0"});
  ExpectError(kMinimal + "time_step: -0.001\n", 18, {"time_step must be >= 1e-05 and <= 0.01 s, got -0.001"});
  ExpectError(kMinimal + "time_step: 0.5\n", 18, {"time_step must be >= 1e-05 and <= 0.01 s, got 0.5"});
  // The same bounds as set timestep and the world (the loader took 0.05 and 1e-300, no world did).
  ExpectError(kMinimal + "time_step: 0.05\n", 18, {"time_step must be >= 1e-05 and <= 0.01 s, got 0.05"});
  ExpectError(kMinimal + "time_step: 1e-300\n", 18, {"time_step must be >= 1e-05 and <= 0.01 s, got 1e-300"});
  EXPECT_NO_THROW(Parse(kMinimal + "time_step: 1e-5\n"));
  ExpectError(WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n  gripper_force_limit: 0"), 3, {"robot.gripper_force_limit must be > 0, got 0"});
  EXPECT_NO_THROW(Parse(kMinimal + "time_step: 0.01\n"));
}

TEST(SceneLoaderErrorTest, ProfileAndPose) {
  ExpectError(WithLine(6, "  mass: 0.001\n  profile: oval"), 7, {"ring.profile must be one of round, flat, dented, got \"oval\""});
  ExpectError(WithLine(6, "  mass: 0.001\n  profile: Round"), 7, {"got \"Round\""});
  ExpectError(WithLine(6, "  mass: 0.001\n  profile: [round]"), 7, {"ring.profile must be one of", "got a list"});
  ExpectError(WithLine(8, "    xyz: [0.6, 0, 0.43]\n    rpy: [0, 0, 0]\n    rpy_deg: [0, 0, 0]"), 10,
              {"ring.pose has both rpy and rpy_deg (the other on line 9); give one of them"});
  ExpectError(WithLine(8, "    rpy_deg: [0, 0, 0]\n    rpy: [0, 0, 0]\n    xyz: [0.6, 0, 0.43]"), 9,
              {"ring.pose has both rpy and rpy_deg (the other on line 8)"});
  ExpectError(WithLine(8, "    xyz: [0.6, 0]"), 8, {"ring.pose.xyz must be a list of 3 numbers [x, y, z], got 2 items"});
  ExpectError(WithLine(8, "    xyz: [0.6, 0, 0.43]\n    rpy_deg: [0, 0]"), 9, {"ring.pose.rpy_deg must be a list of 3 numbers"});
  ExpectError(WithLine(12, "    xyz: [0.6, 0, 0.2]\n    rpy: [0, 0, .inf]"), 13, {"platform.pose.rpy[2] must be a finite number"});
  ExpectError(WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n  base: {xyz: [0, 0]}"), 3, {"robot.base.xyz must be a list of 3 numbers"});
}

TEST(SceneLoaderErrorTest, RobotFile) {
  ExpectError(WithLine(2, "  urdf: models/nope.urdf"), 2,
              {"robot.urdf names a file that does not exist: " + (kScenesDir / "models" / "nope.urdf").string(),
               "(given as \"models/nope.urdf\")"});
  ExpectError(WithLine(2, "  urdf: models"), 2, {"robot.urdf must name a file", "is not a regular file"});
  ExpectError<ModelError>(WithLine(2, "  urdf: ../tests/golden/bad_scenes/urdf/malformed.urdf"), 2,
                          {"robot.urdf: ", "bad_scenes/urdf/malformed.urdf:", "invalid URDF"});
  ExpectError<ModelError>(WithLine(2, "  urdf: ../tests/golden/bad_scenes/urdf/unknown_parent.urdf"), 2,
                          {"robot.urdf: ", "bad_scenes/urdf/unknown_parent.urdf", "forearm"});
}

TEST(SceneLoaderErrorTest, JointsOfTheRobot) {
  const auto robot_lines = [](const std::string& extra) {
    return WithLine(2, "  urdf: models/iiwa14_wsg50.urdf\n" + extra);
  };
  ExpectError(robot_lines("  initial_positions:\n    iiwa_joint_1: 0.1\n    elbow: 0.5"), 5,
              {"robot.initial_positions.elbow is not a joint of iiwa14_wsg50",
               "(movable joints of iiwa14_wsg50: iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5, "
               "iiwa_joint_6, iiwa_joint_7, wsg_finger_left_joint, wsg_finger_right_joint)"});
  ExpectError(robot_lines("  acceleration_limits:\n    iiwa_joint_9: 1"), 4,
              {"robot.acceleration_limits.iiwa_joint_9 is not a joint of iiwa14_wsg50"});
  ExpectError(robot_lines("  initial_positions:\n    iiwa_joint_ee: 0"), 4,
              {"robot.initial_positions.iiwa_joint_ee is a fixed joint (movable joints of iiwa14_wsg50:"});
  ExpectError(robot_lines("  acceleration_limits:\n    wsg_mount: 1"), 4, {"robot.acceleration_limits.wsg_mount is a fixed joint"});
  ExpectError(robot_lines("  initial_positions:\n    iiwa_joint_2: 2.5"), 4,
              {"robot.initial_positions.iiwa_joint_2 = 2.5 rad is outside its limits [-2.094395, 2.094395] rad"});
  ExpectError(robot_lines("  initial_positions_deg:\n    iiwa_joint_1: 171"), 4,
              {"robot.initial_positions_deg.iiwa_joint_1 = 171 deg is outside its limits [-170, 170] deg"});
  ExpectError(robot_lines("  initial_positions:\n    wsg_finger_right_joint: -0.001"), 4,
              {"robot.initial_positions.wsg_finger_right_joint = -0.001 m is outside its limits [0.000000, 0.055000] m"});
  ExpectError(robot_lines("  initial_positions_deg:\n    wsg_finger_right_joint: 1"), 4,
              {"robot.initial_positions_deg.wsg_finger_right_joint = 1 m is outside its limits"});
  ExpectError(robot_lines("  initial_positions: {iiwa_joint_1: 0}\n  initial_positions_deg: {iiwa_joint_2: 10}"), 4,
              {"robot.initial_positions_deg and robot.initial_positions (line 3) exclude each other; give one of them"});
  ExpectError(robot_lines("  acceleration_limits:\n    iiwa_joint_1: 0"), 4, {"robot.acceleration_limits.iiwa_joint_1 must be > 0, got 0"});
  ExpectError(robot_lines("  acceleration_limits:\n    iiwa_joint_1: -8.57"), 4, {"robot.acceleration_limits.iiwa_joint_1 must be > 0, got -8.57"});
  ExpectError(robot_lines("  acceleration_limits: {iiwa_joint_1: 1, iiwa_joint_1: 2}"), 3,
              {"robot.acceleration_limits.iiwa_joint_1 is given twice"});
  ExpectError(robot_lines("  tool_frame: gripper_tip"), 3, {"robot.tool_frame is not a link of iiwa14_wsg50 (links: iiwa_link_0,"});
}

// --- The malformed scenes the golden tests also run ---------------------------------------------

// Loaded the way the golden tests run them (from their folder, by file name), so the messages,
// paths included, are the ones the golden files hold.
TEST(SceneLoaderErrorTest, BadSceneFiles) {
  const fs::path folder = kSourceDir / "tests" / "golden" / "bad_scenes";
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 28u);
  const fs::path saved_cwd = fs::current_path();
  fs::current_path(folder);
  const std::regex located("^[^:]+:[0-9]+: .+");
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const std::string text = ReadFile(file);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(text.rfind(prefix, 0), 0u) << "the first line must be \"# expect: TEXT\"";
    const std::string expected = text.substr(prefix.size(), text.find('\n') - prefix.size());
    ASSERT_FALSE(expected.empty());
    try {
      LoadSceneFile(file);
      ADD_FAILURE() << "loaded without an error";
    } catch (const InputError& e) {
      EXPECT_TRUE(dynamic_cast<const SceneError*>(&e) || dynamic_cast<const ModelError*>(&e)) << e.what();
      const std::string what = e.what();
      EXPECT_TRUE(std::regex_match(what, located)) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(e.where().rfind(file + ":", 0), 0u) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << "expected \"" << expected << "\" in: " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "wrong exception type: " << e.what();
    }
  }
  fs::current_path(saved_cwd);
}

TEST(SceneLoaderErrorTest, MissingOrUnreadableSceneFile) {
  try {
    LoadSceneFile("no/such/scene.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where(), "no/such/scene.yaml");
    EXPECT_EQ(e.message(), "cannot open scene file: No such file or directory");
  }
  try {
    LoadSceneFile(kScenesDir);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where(), kScenesDir.string());
    EXPECT_NE(e.message().find("cannot open scene file: "), std::string::npos);
  }
}

// Whatever the text, only ringtoss::Error comes out: every prefix of the default scene, every
// line deleted, and some byte-level damage.
TEST(SceneLoaderErrorTest, OnlyRingtossErrorsEscape) {
  const std::string text = ReadFile(kScenesDir / "ring_toss.yaml");
  ASSERT_FALSE(text.empty());
  const auto parse = [](const std::string& yaml) {
    try {
      ParseScene(yaml, "damaged.yaml", kScenesDir);
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("damaged.yaml:", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "non-ringtoss exception: " << e.what() << "\nfor:\n" << yaml;
    }
  };
  // Prefixes ending mid-line and at line ends.
  for (std::size_t n = 0; n < text.size(); n += 7) parse(text.substr(0, n));
  // Each line deleted.
  std::vector<std::size_t> starts = {0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts.push_back(i + 1);
  }
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) {
    parse(text.substr(0, starts[i]) + text.substr(starts[i + 1]));
  }
  // Bytes replaced by YAML-significant characters.
  const std::string damage = ":-[]{}&*!|>'\"%@`#,?\t\x01\xff";
  for (std::size_t i = 0, k = 0; i < text.size(); i += 13, ++k) {
    std::string damaged = text;
    damaged[i] = damage[k % damage.size()];
    parse(damaged);
  }
}

}  // namespace
}  // namespace ringtoss
