// Robot roles (scene keys robot.arm, robot.gripper, robot.throw_joints, robot.elbow_joint): what is
// inferred when they are left out, that the shipped scenes give them all, one bad input per check
// with its line, and pads of other shapes than boxes (gap, reach, support against brute force).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/grasp/grasp_geometry.h"
#include "core/grasp/pad_shape.h"
#include "core/model/robot_model.h"
#include "core/scene/robot_roles.h"
#include "core/scene/scene_loader.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;
const fs::path kScenesDir = fs::path(RINGTOSS_SOURCE_DIR) / "scenes";

const std::string kHead =
    "robot:\n"                             // 1
    "  urdf: models/iiwa14_wsg50.urdf\n";  // 2
const std::string kTail =
    "ring: {major_radius: 0.1, minor_radius: 0.03, mass: 0.001, pose: {xyz: [0.6, 0, 0.43]}}\n"
    "platform: {size: [0.3, 0.08, 0.4], pose: {xyz: [0.6, 0, 0.2]}}\n"
    "peg: {radius: 0.02, length: 0.25, pose: {xyz: [0, 0.7, 0.125]}}\n";

LoadedScene Parse(const std::string& robot_lines) {
  return ParseScene(kHead + robot_lines + kTail, "test.yaml", kScenesDir);
}

void ExpectError(const std::string& robot_lines, int line, const std::vector<std::string>& parts) {
  SCOPED_TRACE(robot_lines);
  try {
    Parse(robot_lines);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where(), "test.yaml:" + std::to_string(line)) << e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(e.message().find(part), std::string::npos) << "missing \"" << part << "\" in: " << e.what();
    }
  }
}

TEST(RobotRolesTest, LeftOutRolesAreInferredAsBefore) {
  const LoadedScene l = Parse("");
  const RobotRoles& r = l.scene.robot.roles;
  EXPECT_EQ(r.finger_joints, (std::vector<std::string>{"wsg_finger_left_joint", "wsg_finger_right_joint"}));
  EXPECT_EQ(r.pad_links, (std::vector<std::string>{"wsg_finger_left", "wsg_finger_right"}));
  EXPECT_EQ(r.arm_base_link, "iiwa_link_0");
  EXPECT_EQ(r.arm_tip_link, "wsg_body");
  EXPECT_EQ(r.throw_joints, (std::vector<std::string>{"iiwa_joint_1"}));
  EXPECT_TRUE(r.elbow_joint.empty());
  const ResolvedRoles resolved = ResolveRobotRoles(l.robot, r);
  EXPECT_EQ(resolved.arm_q_indices, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(resolved.finger_q_indices(), (std::vector<int>{7, 8}));
  EXPECT_EQ(l.robot.links()[resolved.hand_link].name, "wsg_body");
}

TEST(RobotRolesTest, EveryShippedSceneNamesItsRoles) {
  for (const char* name : {"ring_toss.yaml", "ring_toss_flat.yaml", "ring_toss_dented.yaml", "inverted_toss.yaml",
                           "panda_toss.yaml", "ur5e_toss.yaml"}) {
    SCOPED_TRACE(name);
    const std::string text = [&] {
      std::ifstream in(kScenesDir / name);
      return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    for (const char* key : {"  arm:", "  gripper:", "    finger_joints:", "    pad_links:", "  throw_joints:"}) {
      EXPECT_NE(text.find(key), std::string::npos) << key;
    }
    const LoadedScene l = LoadSceneFile(kScenesDir / name);
    const ResolvedRoles r = ResolveRobotRoles(l.robot, l.scene.robot.roles);
    EXPECT_GE(r.arm_q_indices.size(), 6u);
    EXPECT_EQ(r.throw_joints.size(), 1u);
  }
}

TEST(RobotRolesTest, ArmChainSetsThePlannedJoints) {
  // The arm up to link 4 only: joints 1 .. 4; the hand is then not carried by the tip.
  ExpectError("  arm: {base_link: iiwa_link_0, tip_link: iiwa_link_4}\n", 3,
              {"robot.arm.tip_link 'iiwa_link_4' does not carry the hand", "wsg_body"});
  const LoadedScene l = Parse("  arm: {base_link: iiwa_link_2, tip_link: iiwa_link_7}\n  throw_joints: [iiwa_joint_3]\n");
  EXPECT_EQ(ResolveRobotRoles(l.robot, l.scene.robot.roles).arm_q_indices, (std::vector<int>{2, 3, 4, 5, 6}));
}

TEST(RobotRolesTest, BadRolesAreSceneErrorsAtTheirLine) {
  ExpectError("  arm: {base_link: iiwa_link_0, tip_link: wsg_fingers}\n", 3,
              {"robot.arm.tip_link 'wsg_fingers' is not a link of iiwa14_wsg50 (links: iiwa_link_0"});
  ExpectError("  arm: {base_link: iiwa_link_7, tip_link: iiwa_link_0}\n", 3,
              {"robot.arm.tip_link 'iiwa_link_0' is not below robot.arm.base_link 'iiwa_link_7'"});
  ExpectError("  arm: {base_link: iiwa_link_0}\n", 3, {"robot.arm.tip_link is required"});
  ExpectError("  gripper:\n    finger_joints:\n      - wsg_finger_left_joint\n      - iiwa_joint_7\n", 6,
              {"robot.gripper.finger_joints[1] 'iiwa_joint_7' is a revolute joint; a finger slides",
               "prismatic joints: wsg_finger_left_joint, wsg_finger_right_joint"});
  ExpectError("  gripper:\n    finger_joints: [wsg_finger_left_joint]\n", 4,
              {"robot.gripper.finger_joints must list the gripper's 2 finger joints, got 1"});
  ExpectError("  gripper:\n    finger_joints: [wsg_finger_left_joint, wsg_finger_left_joint]\n", 4,
              {"names wsg_finger_left_joint again"});
  ExpectError("  gripper:\n    finger_joints: [wsg_finger_left_joint, nope]\n", 4,
              {"robot.gripper.finger_joints[1] 'nope' is not a joint of iiwa14_wsg50"});
  ExpectError("  gripper:\n    finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]\n"
              "    pad_links: [wsg_finger_left, wsg_body]\n",
              5, {"robot.gripper.pad_links[1] 'wsg_body' is not carried by finger wsg_finger_right_joint"});
  ExpectError("  gripper:\n    finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]\n"
              "    pad_links: [wsg_finger_left, wsg_grasp_frame]\n",
              5, {"'wsg_grasp_frame' has no collision shapes"});
  ExpectError("  gripper:\n    finger_joint: [a, b]\n", 4, {"did you mean robot.gripper.finger_joints?"});
  ExpectError("  throw_joints: [wsg_finger_left_joint]\n", 3,
              {"robot.throw_joints[0] 'wsg_finger_left_joint' is not on the arm's chain (arm joints: iiwa_joint_1"});
  ExpectError("  throw_joints: []\n", 3, {"robot.throw_joints must list at least one name"});
  ExpectError("  elbow_joint: iiwa_joint_9\n", 3, {"robot.elbow_joint 'iiwa_joint_9' is not a joint"});
  ExpectError("  throw_joints: iiwa_joint_1\n", 3, {"robot.throw_joints must be a list of names"});
}

// A hand with two fingers whose pads are `pad` (URDF geometry), each 0.03 m off the centre line
// at q = 0, opening along ±y; the pads' centres 0.05 m along z.
RobotModel Hand(const std::string& pad) {
  auto finger = [&](const char* name, const char* sign) {
    return std::string("<joint name=\"") + name + "_joint\" type=\"prismatic\"><parent link=\"hand\"/><child link=\"" +
           name + "\"/><axis xyz=\"0 " + sign + "1 0\"/><limit lower=\"0\" upper=\"0.04\" effort=\"50\" velocity=\"1\"/>"
           "</joint><link name=\"" + name + "\"><inertial><mass value=\"0.01\"/><inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\""
           " iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/></inertial><collision><origin xyz=\"0 " + sign + "0.03 0.05\"/>"
           "<geometry>" + pad + "</geometry></collision></link>";
  };
  const std::string urdf =
      "<robot name=\"hand\"><link name=\"base\"/><joint name=\"turn\" type=\"revolute\"><parent link=\"base\"/>"
      "<child link=\"hand\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/></joint>"
      "<link name=\"hand\"><inertial><mass value=\"0.5\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\""
      " izz=\"1e-3\"/></inertial></link>" +
      finger("left", "") + finger("right", "-") + "</robot>";
  return RobotModel::FromUrdfString(urdf, "hand.urdf");
}

TEST(RobotRolesTest, CylinderAndSpherePadsGiveTheirOwnGapAndReach) {
  // A cylinder pad, axis along z (the finger), radius 5 mm, 30 mm long: the pads' inner surfaces
  // are 2 (0.03 + q) - 2 (0.005) apart, and each reaches 15 mm along the finger.
  const RobotModel cyl = Hand("<cylinder radius=\"0.005\" length=\"0.03\"/>");
  const ResolvedRoles rc = ResolveRobotRoles(cyl, RobotRoles{});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(cyl.num_positions());
  EXPECT_NEAR(PadGap(cyl, rc, q), 0.05, 1e-12);
  q(rc.fingers[0].q_index) = q(rc.fingers[1].q_index) = 0.02;
  EXPECT_NEAR(PadGap(cyl, rc, q), 0.09, 1e-12);
  EXPECT_NEAR(PadReach(cyl, rc), 0.015, 1e-12);
  EXPECT_NEAR(PadFootprintRadius(cyl, rc), std::hypot(0.015, 0.005), 1e-12);
  const PadGeometry g = ComputePadGeometry(cyl, rc, q, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(g.squeeze_W.isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(g.pointing_W.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(g.p_WMid.isApprox(Eigen::Vector3d(0, 0, 0.05), 1e-12));

  const RobotModel sph = Hand("<sphere radius=\"0.008\"/>");
  const ResolvedRoles rs = ResolveRobotRoles(sph, RobotRoles{});
  EXPECT_NEAR(PadGap(sph, rs, Eigen::VectorXd::Zero(sph.num_positions())), 0.06 - 0.016, 1e-12);
  EXPECT_NEAR(PadReach(sph, rs), 0.008, 1e-12);
}

// The support function against the largest projection over a dense sampling of the surface.
TEST(RobotRolesTest, ShapeSupportMatchesBruteForce) {
  std::vector<CollisionShape> shapes(4);
  shapes[0].type = ShapeType::kBox;
  shapes[0].box_size_m = Eigen::Vector3d(0.02, 0.08, 0.012);
  shapes[1].type = ShapeType::kCylinder;
  shapes[1].radius_m = 0.01;
  shapes[1].length_m = 0.05;
  shapes[2].type = ShapeType::kCapsule;
  shapes[2].radius_m = 0.01;
  shapes[2].length_m = 0.05;
  shapes[3].type = ShapeType::kSphere;
  shapes[3].radius_m = 0.02;
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (const CollisionShape& s : shapes) {
    SCOPED_TRACE(ShapeTypeName(s.type));
    double best = -1.0;
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double a = 2 * std::numbers::pi * j / n, t = double(i) / n;
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        switch (s.type) {
          case ShapeType::kBox: {  // the corners are the extremes
            p = 0.5 * Eigen::Vector3d((j & 1) ? 1 : -1, (j & 2) ? 1 : -1, (j & 4) ? 1 : -1).cwiseProduct(s.box_size_m);
            break;
          }
          case ShapeType::kCylinder:
            p = Eigen::Vector3d(s.radius_m * std::cos(a), s.radius_m * std::sin(a), (t - 0.5) * s.length_m);
            break;
          case ShapeType::kCapsule: {  // the cap spheres' surfaces
            const double polar = std::numbers::pi * t;
            const Eigen::Vector3d d(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
            p = s.radius_m * d + Eigen::Vector3d(0, 0, (d.z() > 0 ? 0.5 : -0.5) * s.length_m);
            break;
          }
          case ShapeType::kSphere: {
            const double polar = std::numbers::pi * t;
            p = s.radius_m * Eigen::Vector3d(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
            break;
          }
        }
        best = std::max(best, p.dot(u));
      }
    }
    EXPECT_NEAR(ShapeSupport(s, u), best, 2e-6);
    // Along an axis: exactly the half-extent.
    EXPECT_EQ(ShapeSupport(s, Eigen::Vector3d::UnitZ()),
              s.type == ShapeType::kBox       ? 0.006
              : s.type == ShapeType::kCapsule ? 0.035
              : s.type == ShapeType::kCylinder ? 0.025
                                               : 0.02);
  }
}

}  // namespace
}  // namespace ringtoss
