// RobotModel: URDF parsing through urdfdom (names, tree order, limits, inertials, shapes, notes)
// and its errors.

#include "core/model/robot_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "core/errors.h"

namespace ringtoss {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// A branching tree. The file lists b_rev before a_cont; urdfdom lists a link's child joints by
// name, so the tree order is base, wheel (a_cont), arm (b_rev), tool (c_fixed), slider (d_prism).
constexpr const char* kTreeUrdf = R"(<?xml version="1.0"?>
<robot name="tree">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
      <mass value="2.5"/>
      <inertia ixx="0.4" ixy="0.01" ixz="0.02" iyy="0.5" iyz="0.03" izz="0.6"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
    <collision>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="package://tree/meshes/base.stl"/></geometry>
    </collision>
    <visual>
      <geometry><mesh filename="package://tree/meshes/base.dae"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="b_rev" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1" upper="2" velocity="3" effort="4"/>
  </joint>
  <link name="arm"/>
  <joint name="a_cont" type="continuous">
    <parent link="base"/>
    <child link="wheel"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="wheel"/>
  <joint name="c_fixed" type="fixed">
    <parent link="arm"/>
    <child link="tool"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
  <joint name="d_prism" type="prismatic">
    <parent link="arm"/>
    <child link="slider"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.5" velocity="0.25" effort="50"/>
    <mimic joint="b_rev" multiplier="1"/>
  </joint>
  <link name="slider"/>
  <gazebo reference="base"><mu1>0.2</mu1></gazebo>
  <gazebo reference="arm"><mu1>0.2</mu1></gazebo>
  <transmission name="t1"><type>SimpleTransmission</type></transmission>
</robot>
)";

std::string IiwaPath() { return RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf"; }

// Replaces the first occurrence of `from` in kTreeUrdf.
std::string TreeWith(const std::string& from, const std::string& to) {
  std::string text = kTreeUrdf;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parses `text` expecting a ModelError; returns it.
ModelError ParseError(const std::string& text, const std::string& source = "bad.urdf") {
  try {
    RobotModel::FromUrdfString(text, source);
  } catch (const ModelError& e) {
    return e;
  }
  ADD_FAILURE() << "no ModelError for:\n" << text;
  return ModelError("none");
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(RobotModelTest, TreeNamesAndOrder) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  EXPECT_EQ(model.name(), "tree");
  ASSERT_EQ(model.links().size(), 5u);
  ASSERT_EQ(model.joints().size(), 4u);
  const char* const links[] = {"base", "wheel", "arm", "tool", "slider"};
  const char* const joints[] = {"a_cont", "b_rev", "c_fixed", "d_prism"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(model.links()[i].name, links[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(model.joints()[i].name, joints[i]);
  EXPECT_EQ(model.root_link(), 0);

  // Joint k leads to link k + 1; parents come first.
  for (int j = 0; j < 4; ++j) {
    const Joint& joint = model.joints()[j];
    EXPECT_EQ(joint.child_link, j + 1);
    EXPECT_LT(joint.parent_link, joint.child_link);
    EXPECT_EQ(model.links()[joint.child_link].parent_joint, j);
  }
  EXPECT_EQ(model.links()[0].parent_joint, -1);
  EXPECT_EQ(model.joints()[0].parent_link, 0);  // a_cont: base -> wheel
  EXPECT_EQ(model.joints()[1].parent_link, 0);  // b_rev: base -> arm
  EXPECT_EQ(model.joints()[2].parent_link, 2);  // c_fixed: arm -> tool
  EXPECT_EQ(model.joints()[3].parent_link, 2);  // d_prism: arm -> slider
  EXPECT_EQ(model.links()[0].child_joints, (std::vector<int>{0, 1}));
  EXPECT_EQ(model.links()[2].child_joints, (std::vector<int>{2, 3}));

  EXPECT_EQ(model.joints()[0].type, JointType::kContinuous);
  EXPECT_EQ(model.joints()[1].type, JointType::kRevolute);
  EXPECT_EQ(model.joints()[2].type, JointType::kFixed);
  EXPECT_EQ(model.joints()[3].type, JointType::kPrismatic);

  ASSERT_EQ(model.num_positions(), 3);
  EXPECT_EQ(model.movable_joints(), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(model.position_names(), (std::vector<std::string>{"a_cont", "b_rev", "d_prism"}));
  EXPECT_EQ(model.joints()[0].q_index, 0);
  EXPECT_EQ(model.joints()[1].q_index, 1);
  EXPECT_EQ(model.joints()[2].q_index, -1);
  EXPECT_EQ(model.joints()[3].q_index, 2);
}

TEST(RobotModelTest, TreeJointGeometry) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  const Joint& rev = model.joints()[model.GetJointIndex("b_rev")];
  EXPECT_TRUE(rev.axis_J.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));  // "0 0 2" normalised
  EXPECT_TRUE(rev.X_PJ.translation().isApprox(Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_TRUE(rev.X_PJ.linear().isIdentity(1e-15));
  const Joint& cont = model.joints()[model.GetJointIndex("a_cont")];
  EXPECT_TRUE(cont.axis_J.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(cont.X_PJ.translation().isApprox(Eigen::Vector3d(0.3, 0, 0)));
  const Joint& prism = model.joints()[model.GetJointIndex("d_prism")];
  EXPECT_TRUE(prism.axis_J.isApprox(Eigen::Vector3d::UnitY()));
}

TEST(RobotModelTest, TreeLimits) {
  RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  // q: a_cont (continuous, no <limit>), b_rev, d_prism.
  EXPECT_EQ(model.lower_limits(), Eigen::Vector3d(-kInf, -1, 0));
  EXPECT_EQ(model.upper_limits(), Eigen::Vector3d(kInf, 2, 0.5));
  EXPECT_EQ(model.velocity_limits(), Eigen::Vector3d(kInf, 3, 0.25));
  EXPECT_EQ(model.effort_limits(), Eigen::Vector3d(kInf, 4, 50));
  EXPECT_EQ(model.acceleration_limits(), Eigen::Vector3d(kInf, kInf, kInf));
  EXPECT_EQ(model.nominal_positions(), Eigen::Vector3d(0, 0.5, 0.25));

  model.SetAccelerationLimit("b_rev", 7.5);
  model.SetAccelerationLimit("d_prism", 2.0);
  EXPECT_EQ(model.acceleration_limits(), Eigen::Vector3d(kInf, 7.5, 2.0));
  EXPECT_THROW(model.SetAccelerationLimit("c_fixed", 1.0), InputError);
  EXPECT_THROW(model.SetAccelerationLimit("nope", 1.0), InputError);
  EXPECT_THROW(model.SetAccelerationLimit("b_rev", -1.0), InputError);
  EXPECT_THROW(model.SetAccelerationLimit("b_rev", 0.0), InputError);
  EXPECT_THROW(model.SetAccelerationLimit("b_rev", std::nan("")), InputError);
  EXPECT_EQ(model.acceleration_limits(), Eigen::Vector3d(kInf, 7.5, 2.0));  // unchanged by failures
}

TEST(RobotModelTest, ContinuousJointKeepsVelocityAndEffortOfItsLimit) {
  const RobotModel model = RobotModel::FromUrdfString(
      TreeWith(R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="9" effort="8"/>)"),
      "tree.urdf");
  const Joint& cont = model.joints()[model.GetJointIndex("a_cont")];
  EXPECT_EQ(cont.limits.lower, -kInf);  // a continuous joint has no position limits
  EXPECT_EQ(cont.limits.upper, kInf);
  EXPECT_EQ(cont.limits.velocity, 9);
  EXPECT_EQ(cont.limits.effort, 8);
}

TEST(RobotModelTest, TreeInertial) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  const Link& base = model.links()[0];
  ASSERT_TRUE(base.inertial.has_value());
  EXPECT_EQ(base.inertial->mass_kg, 2.5);
  EXPECT_TRUE(base.inertial->X_LCm.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  Eigen::Matrix3d R_LCm;
  R_LCm << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // yaw 90°
  EXPECT_TRUE(base.inertial->X_LCm.linear().isApprox(R_LCm, 1e-15));
  Eigen::Matrix3d I;
  I << 0.4, 0.01, 0.02, 0.01, 0.5, 0.03, 0.02, 0.03, 0.6;
  EXPECT_EQ(base.inertial->I_Cm_kgm2, I);
  EXPECT_FALSE(model.links()[model.GetLinkIndex("arm")].inertial.has_value());
}

TEST(RobotModelTest, TreeCollisionShapes) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  const std::vector<CollisionShape>& shapes = model.links()[0].collisions;
  ASSERT_EQ(shapes.size(), 3u);  // the mesh is skipped
  EXPECT_EQ(shapes[0].type, ShapeType::kBox);
  EXPECT_EQ(shapes[0].box_size_m, Eigen::Vector3d(0.2, 0.3, 0.1));
  EXPECT_TRUE(shapes[0].X_LS.translation().isApprox(Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_EQ(shapes[1].type, ShapeType::kCylinder);
  EXPECT_EQ(shapes[1].radius_m, 0.05);
  EXPECT_EQ(shapes[1].length_m, 0.4);
  // roll 90°: the cylinder's z runs along the link's -y.
  EXPECT_TRUE((shapes[1].X_LS.linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_EQ(shapes[2].type, ShapeType::kSphere);
  EXPECT_EQ(shapes[2].radius_m, 0.07);
  EXPECT_TRUE(shapes[2].X_LS.isApprox(Eigen::Isometry3d::Identity()));
  for (int i = 1; i < 5; ++i) EXPECT_TRUE(model.links()[i].collisions.empty());
}

TEST(RobotModelTest, TreeNotes) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  const std::vector<std::string> expected = {
      "skipped 2 top-level <gazebo> elements (first at line 59)",
      "skipped top-level <transmission> element (line 61)",
      "link base: mesh collision skipped (package://tree/meshes/base.stl)",
  };
  EXPECT_EQ(model.notes(), expected);
}

TEST(RobotModelTest, MimicIsRecorded) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  EXPECT_TRUE(model.has_mimic_joints());
  const Joint& slider = model.joints()[model.GetJointIndex("d_prism")];
  ASSERT_TRUE(slider.mimic.has_value());
  EXPECT_EQ(slider.mimic->leader_joint, model.GetJointIndex("b_rev"));
  EXPECT_EQ(slider.mimic->leader_q_index, model.joints()[model.GetJointIndex("b_rev")].q_index);
  EXPECT_EQ(slider.mimic->multiplier, 1.0);
  EXPECT_EQ(slider.mimic->offset, 0.0);
  EXPECT_FALSE(model.joints()[model.GetJointIndex("b_rev")].mimic.has_value());
  const RobotModel geared = RobotModel::FromUrdfString(
      TreeWith("<mimic joint=\"b_rev\" multiplier=\"1\"/>", "<mimic joint=\"b_rev\" multiplier=\"-0.5\" offset=\"0.2\"/>"),
      "tree.urdf");
  const Joint& geared_slider = geared.joints()[geared.GetJointIndex("d_prism")];
  ASSERT_TRUE(geared_slider.mimic.has_value());
  EXPECT_EQ(geared_slider.mimic->multiplier, -0.5);
  EXPECT_EQ(geared_slider.mimic->offset, 0.2);
  // q: a_cont, b_rev, d_prism. ApplyMimic writes the follower's entry from its leader.
  Eigen::VectorXd q = (Eigen::VectorXd(3) << 0.3, 0.4, 9.0).finished();
  geared.ApplyMimic(q);
  EXPECT_EQ(q, (Eigen::VectorXd(3) << 0.3, 0.4, -0.5 * 0.4 + 0.2).finished());
  Eigen::VectorXd qd = (Eigen::VectorXd(3) << 0.3, 0.4, 9.0).finished();
  geared.ApplyMimicToRates(qd);
  EXPECT_EQ(qd, (Eigen::VectorXd(3) << 0.3, 0.4, -0.5 * 0.4).finished());
  EXPECT_FALSE(RobotModel::FromUrdfFile(IiwaPath()).has_mimic_joints());
}

// Drake's contact-point idiom: a sphere of radius 0 is skipped with a note, collision or visual.
TEST(RobotModelTest, ZeroRadiusSpheresAreSkippedWithANote) {
  const RobotModel model = RobotModel::FromUrdfString(
      TreeWith("<collision>\n      <geometry><sphere radius=\"0.07\"/></geometry>\n    </collision>",
               "<collision><origin xyz=\"0.1 0 0\"/><geometry><sphere radius=\"0\"/></geometry></collision>"
               "<visual><geometry><sphere radius=\"0.0\"/></geometry></visual>"),
      "tree.urdf");
  const std::vector<CollisionShape>& shapes = model.links()[0].collisions;
  ASSERT_EQ(shapes.size(), 2u);  // the box and the cylinder; the mesh and the point are skipped
  EXPECT_EQ(shapes[0].type, ShapeType::kBox);
  EXPECT_EQ(shapes[1].type, ShapeType::kCylinder);
  EXPECT_TRUE(model.links()[0].visuals.empty());
  const std::vector<std::string>& notes = model.notes();
  EXPECT_NE(std::find(notes.begin(), notes.end(), "link base: collision sphere of radius 0 (a contact point) skipped"),
            notes.end());
  EXPECT_NE(std::find(notes.begin(), notes.end(), "link base: visual sphere of radius 0 skipped"), notes.end());
}

TEST(RobotModelTest, MeshVisualIsKeptByNameOnly) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  const Link& base = model.links()[0];
  EXPECT_TRUE(base.visuals.empty());
  EXPECT_EQ(base.mesh_visuals, std::vector<std::string>{"package://tree/meshes/base.dae"});
}

TEST(RobotModelTest, VisualPrimitivesWithColours) {
  const char* urdf = R"(<robot name="v">
  <material name="red"><color rgba="1 0 0 0.5"/></material>
  <link name="a">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry><material name="red"/></visual>
    <visual><geometry><cylinder radius="0.05" length="0.4"/></geometry></visual>
    <visual><geometry><sphere radius="0.07"/></geometry><material name="none_given"/></visual>
  </link>
</robot>)";
  const RobotModel model = RobotModel::FromUrdfString(urdf, "v.urdf");
  const std::vector<VisualShape>& v = model.links()[0].visuals;
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].shape.type, ShapeType::kBox);
  EXPECT_EQ(v[0].shape.box_size_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_TRUE(v[0].shape.X_LS.translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_TRUE(v[0].has_color);
  EXPECT_EQ(v[0].rgba, Eigen::Vector4d(1, 0, 0, 0.5));
  EXPECT_EQ(v[1].shape.type, ShapeType::kCylinder);
  EXPECT_FALSE(v[1].has_color);
  EXPECT_EQ(v[2].shape.type, ShapeType::kSphere);
  EXPECT_FALSE(v[2].has_color);  // a material without a colour keeps the default
  EXPECT_TRUE(model.links()[0].collisions.empty());
  EXPECT_TRUE(model.notes().empty());
  // A bad visual is an error like a bad collision.
  EXPECT_THROW(RobotModel::FromUrdfString(
                   R"(<robot name="v"><link name="a"><visual><geometry><sphere radius="-1"/></geometry></visual></link></robot>)",
                   "v.urdf"),
               ModelError);
}

TEST(RobotModelTest, DefaultRobotHasVisualsOnEveryDrawnLink) {
  const RobotModel model = RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/iiwa14_wsg50.urdf");
  for (const Link& link : model.links()) {
    if (link.collisions.empty()) continue;
    EXPECT_FALSE(link.visuals.empty()) << link.name;
    for (const VisualShape& v : link.visuals) EXPECT_TRUE(v.has_color) << link.name;
  }
}

TEST(RobotModelTest, Lookups) {
  const RobotModel model = RobotModel::FromUrdfString(kTreeUrdf, "tree.urdf");
  EXPECT_EQ(model.FindLink("tool"), 3);
  EXPECT_EQ(model.FindLink("nope"), std::nullopt);
  EXPECT_EQ(model.FindJoint("d_prism"), 3);
  EXPECT_EQ(model.FindJoint("tool"), std::nullopt);
  EXPECT_EQ(model.GetLinkIndex("slider"), 4);
  EXPECT_EQ(model.GetJointIndex("b_rev"), 1);
  try {
    model.GetLinkIndex("nope");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown link 'nope' (links: base, wheel, arm, tool, slider)");
  }
  try {
    model.GetJointIndex("arm");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown joint 'arm' (joints: a_cont, b_rev, c_fixed, d_prism)");
  }
}

TEST(RobotModelTest, TypeNames) {
  EXPECT_STREQ(JointTypeName(JointType::kFixed), "fixed");
  EXPECT_STREQ(JointTypeName(JointType::kRevolute), "revolute");
  EXPECT_STREQ(JointTypeName(JointType::kContinuous), "continuous");
  EXPECT_STREQ(JointTypeName(JointType::kPrismatic), "prismatic");
  EXPECT_STREQ(ShapeTypeName(ShapeType::kBox), "box");
  EXPECT_STREQ(ShapeTypeName(ShapeType::kCylinder), "cylinder");
  EXPECT_STREQ(ShapeTypeName(ShapeType::kSphere), "sphere");
  EXPECT_STREQ(ShapeTypeName(ShapeType::kCapsule), "capsule");
}

TEST(RobotModelTest, SingleLinkHasNoPositions) {
  const RobotModel model = RobotModel::FromUrdfString(R"(<robot name="r"><link name="only"/></robot>)", "one.urdf");
  EXPECT_EQ(model.links().size(), 1u);
  EXPECT_TRUE(model.joints().empty());
  EXPECT_EQ(model.num_positions(), 0);
  EXPECT_EQ(model.lower_limits().size(), 0);
  EXPECT_TRUE(model.notes().empty());
}

// ------------------------------------------------------------------------------------------------
// Errors

TEST(RobotModelErrorTest, MalformedXml) {
  const ModelError e = ParseError(TreeWith("</link>\n  <joint name=\"b_rev\"", "\n  <joint name=\"b_rev\""));
  EXPECT_TRUE(Contains(e.what(), "bad.urdf:")) << e.what();
  EXPECT_TRUE(Contains(e.what(), "invalid URDF: malformed XML: end tag </robot> does not match <link>")) << e.what();
  EXPECT_TRUE(Contains(ParseError("<robot name=\"r\"><link name=\"a\"/>").what(), "never closed"));
  EXPECT_TRUE(Contains(ParseError("<robot name=\"r\"><link name=a/></robot>").what(), "not quoted"));
  EXPECT_TRUE(Contains(ParseError("<robot name=\"r\"><!-- <link name=\"a\"/></robot>").what(), "unterminated comment"));
}

TEST(RobotModelErrorTest, MalformedXmlLine) {
  const ModelError e = ParseError("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n", "m.urdf");
  EXPECT_EQ(e.where(), "m.urdf:3");
}

TEST(RobotModelErrorTest, NotARobot) {
  const ModelError e = ParseError("<model name=\"r\"><link name=\"a\"/></model>");
  EXPECT_STREQ(e.what(), "bad.urdf: invalid URDF: Could not find the 'robot' element in the xml file");
  EXPECT_TRUE(Contains(ParseError("").what(), "bad.urdf: invalid URDF:"));
  EXPECT_TRUE(Contains(ParseError("<robot name=\"r\"></robot>").what(), "No link elements"));
}

TEST(RobotModelErrorTest, UnknownLink) {
  const ModelError e = ParseError(TreeWith("<child link=\"tool\"/>", "<child link=\"ghost\"/>"));
  EXPECT_EQ(e.where(), "bad.urdf");
  EXPECT_TRUE(Contains(e.what(), "bad.urdf: invalid URDF: ")) << e.what();
  EXPECT_TRUE(Contains(e.what(), "child link [ghost] of joint [c_fixed] not found")) << e.what();
}

TEST(RobotModelErrorTest, FloatingAndPlanarJoints) {
  const ModelError floating = ParseError(TreeWith("name=\"c_fixed\" type=\"fixed\"", "name=\"c_fixed\" type=\"floating\""));
  EXPECT_EQ(floating.where(), "bad.urdf:44");  // the joint's line
  EXPECT_STREQ(floating.what(),
               "bad.urdf:44: invalid URDF: joint 'c_fixed' is floating; only fixed, revolute, continuous and "
               "prismatic joints are supported");
  const ModelError planar = ParseError(TreeWith("name=\"c_fixed\" type=\"fixed\"", "name=\"c_fixed\" type=\"planar\""));
  EXPECT_TRUE(Contains(planar.what(), "joint 'c_fixed' is planar")) << planar.what();
}

TEST(RobotModelErrorTest, BadJoints) {
  // urdfdom's own checks.
  EXPECT_TRUE(Contains(ParseError(TreeWith("<limit lower=\"-1\" upper=\"2\" velocity=\"3\" effort=\"4\"/>", "")).what(),
                       "Joint [b_rev] is of type REVOLUTE but it does not specify limits"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("type=\"revolute\"", "type=\"spherical\"")).what(), "b_rev"));
  // Ours.
  EXPECT_TRUE(Contains(ParseError(TreeWith("<axis xyz=\"0 0 2\"/>", "<axis xyz=\"0 0 0\"/>")).what(),
                       "joint 'b_rev' has a zero axis"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("lower=\"-1\" upper=\"2\"", "lower=\"3\" upper=\"2\"")).what(),
                       "joint 'b_rev' lower limit 3 is above upper limit 2"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("velocity=\"3\"", "velocity=\"-3\"")).what(),
                       "joint 'b_rev' velocity limit must be >= 0"));
}

TEST(RobotModelErrorTest, BadLinks) {
  EXPECT_TRUE(Contains(ParseError(TreeWith("<mass value=\"2.5\"/>", "<mass value=\"-2.5\"/>")).what(),
                       "link 'base' mass must be finite and >= 0"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("<sphere radius=\"0.07\"/>", "<sphere radius=\"-0.07\"/>")).what(),
                       "link 'base' collision sphere radius must be positive"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("<box size=\"0.2 0.3 0.1\"/>", "<box size=\"0.2 0 0.1\"/>")).what(),
                       "link 'base' collision box size must be positive"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("<link name=\"tool\"/>", "<link name=\"tool\"/><link name=\"tool\"/>")).what(),
                       "link 'tool' is not unique"));
}

TEST(RobotModelErrorTest, BadMimics) {
  const std::string mimic = "<mimic joint=\"b_rev\" multiplier=\"1\"/>";
  EXPECT_STREQ(ParseError(TreeWith(mimic, "<mimic joint=\"ghost\"/>")).what(),
               "bad.urdf:50: invalid URDF: joint 'd_prism' mimics 'ghost', which is not a joint of the robot");
  EXPECT_STREQ(ParseError(TreeWith(mimic, "<mimic joint=\"c_fixed\"/>")).what(),
               "bad.urdf:50: invalid URDF: joint 'd_prism' mimics 'c_fixed', which is fixed");
  EXPECT_STREQ(ParseError(TreeWith(mimic, "<mimic joint=\"d_prism\"/>")).what(),
               "bad.urdf:50: invalid URDF: joint 'd_prism' mimics itself");
  // A chain of mimics: b_rev follows a_cont, d_prism follows b_rev.
  EXPECT_STREQ(ParseError(TreeWith("<limit lower=\"-1\" upper=\"2\" velocity=\"3\" effort=\"4\"/>",
                                   "<limit lower=\"-1\" upper=\"2\" velocity=\"3\" effort=\"4\"/><mimic joint=\"a_cont\"/>"))
                   .what(),
               "bad.urdf:50: invalid URDF: joint 'd_prism' mimics 'b_rev', which itself mimics 'a_cont'; a leader "
               "must move independently");
  EXPECT_STREQ(ParseError(TreeWith("<origin xyz=\"0 0 0.2\" rpy=\"0 0 0\"/>",
                                   "<origin xyz=\"0 0 0.2\" rpy=\"0 0 0\"/><mimic joint=\"b_rev\"/>"))
                   .what(),
               "bad.urdf:44: invalid URDF: joint 'c_fixed' is fixed but has a <mimic>");
}

// urdfdom returns a link it could not read with what it had so far (mass 0, no collisions).
TEST(RobotModelErrorTest, UrdfdomMessagesAboutAReturnedLinkAreErrors) {
  EXPECT_STREQ(ParseError(TreeWith("<mass value=\"2.5\"/>", "<mass value=\"nan\"/>")).what(),
               "bad.urdf:4: invalid URDF: link 'base' could not be read (urdfdom: Inertial: mass [nan] is not a float; "
               "Could not parse inertial element for Link [base])");
  EXPECT_STREQ(ParseError(TreeWith("<mass value=\"2.5\"/>", "")).what(),
               "bad.urdf:4: invalid URDF: link 'base' could not be read (urdfdom: Inertial element must have a mass "
               "element; Could not parse inertial element for Link [base])");
  EXPECT_TRUE(Contains(ParseError(TreeWith("ixx=\"0.4\"", "ixx=\"0.4kg\"")).what(),
                       "bad.urdf:4: invalid URDF: link 'base' could not be read (urdfdom: Inertial: inertia element ixx "
                       "is not a valid double"));
  EXPECT_TRUE(Contains(ParseError(TreeWith("iyz=\"0.03\" ", "")).what(), "link 'base' could not be read"));
  // A geometry urdfdom cannot read drops the link's collisions.
  const ModelError geometry = ParseError(TreeWith("<sphere radius=\"0.07\"/>", "<sphere/>"));
  EXPECT_TRUE(Contains(geometry.what(), "bad.urdf:4: invalid URDF: link 'base' could not be read (urdfdom: Sphere shape "
                                        "must have a radius attribute"))
      << geometry.what();
}

TEST(RobotModelErrorTest, InertiaMustBePhysicallyValid) {
  const std::string inertia = "<inertia ixx=\"0.4\" ixy=\"0.01\" ixz=\"0.02\" iyy=\"0.5\" iyz=\"0.03\" izz=\"0.6\"/>";
  const auto with = [&](const std::string& mass, const std::string& values) {
    return TreeWith("<mass value=\"2.5\"/>\n      " + inertia, "<mass value=\"" + mass + "\"/><inertia " + values + "/>");
  };
  EXPECT_STREQ(ParseError(with("1", "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.05\"")).what(),
               "bad.urdf:4: invalid URDF: link 'base' inertia breaks the triangle inequality: principal moments 0.01, "
               "0.02, 0.05 kg·m² (the two smaller must add up to at least the largest) (ixx 0.01, iyy 0.02, izz 0.05, "
               "ixy 0, ixz 0, iyz 0 kg·m²)");
  EXPECT_STREQ(ParseError(with("1", "ixx=\"0.01\" ixy=\"0.02\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"")).what(),
               "bad.urdf:4: invalid URDF: link 'base' inertia is not positive definite: principal moments -0.01, 0.01, "
               "0.03 kg·m² (ixx 0.01, iyy 0.01, izz 0.01, ixy 0.02, ixz 0, iyz 0 kg·m²)");
  EXPECT_TRUE(Contains(ParseError(with("1", "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"")).what(),
                       "link 'base' inertia is not positive definite: principal moments 0, 0, 0 kg·m²"));
  EXPECT_TRUE(Contains(ParseError(with("1", "ixx=\"-0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"")).what(),
                       "link 'base' inertia is not positive definite"));
  EXPECT_STREQ(ParseError(with("0", "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"")).what(),
               "bad.urdf:4: invalid URDF: link 'base' has mass 0 but a nonzero inertia (ixx 0.01, iyy 0.01, izz 0.01, "
               "ixy 0, ixz 0, iyz 0 kg·m²)");
  // Valid: a massless frame, and a thin plate exactly on the boundary (0.01 + 0.1 = 0.11).
  EXPECT_NO_THROW(RobotModel::FromUrdfString(
      with("0", "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\""), "ok.urdf"));
  EXPECT_NO_THROW(RobotModel::FromUrdfString(
      with("2", "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.11\""), "ok.urdf"));
}

TEST(RobotModelErrorTest, TreeStructure) {
  // Two roots.
  EXPECT_TRUE(Contains(ParseError(TreeWith("<link name=\"tool\"/>", "<link name=\"tool\"/><link name=\"stray\"/>")).what(),
                       "Two root links found"));
  // A cycle: arm -> tool -> arm.
  const std::string cycle = TreeWith("<link name=\"tool\"/>",
                                     "<link name=\"tool\"/><joint name=\"loop\" type=\"fixed\"><parent link=\"tool\"/>"
                                     "<child link=\"arm\"/></joint>");
  EXPECT_TRUE(Contains(ParseError(cycle).what(), "closes a cycle")) << ParseError(cycle).what();
  // A link that is its own child.
  EXPECT_TRUE(Contains(ParseError("<robot name=\"r\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\">"
                                  "<parent link=\"a\"/><child link=\"a\"/></joint></robot>")
                           .what(),
                       "closes a cycle"));
}

TEST(RobotModelErrorTest, MissingFile) {
  try {
    RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes/models/no_such_robot.urdf");
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.where(), RINGTOSS_SOURCE_DIR "/scenes/models/no_such_robot.urdf");
    EXPECT_EQ(e.message(), "cannot open URDF file: No such file or directory");
  }
  EXPECT_THROW(RobotModel::FromUrdfFile(RINGTOSS_SOURCE_DIR "/scenes"), ModelError);
}

TEST(RobotModelErrorTest, ParserNeverPrints) {
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  EXPECT_THROW(RobotModel::FromUrdfString(TreeWith("<child link=\"tool\"/>", "<child link=\"ghost\"/>"), "x"), ModelError);
  EXPECT_THROW(RobotModel::FromUrdfString("<robot/>", "x"), ModelError);
  EXPECT_THROW(RobotModel::FromUrdfString("<robot name=\"r\"><link/></robot>", "x"), ModelError);
  RobotModel::FromUrdfString(kTreeUrdf, "x");
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// Random byte edits of a valid URDF: the parser either succeeds or throws a ringtoss::Error.
TEST(RobotModelErrorTest, SurvivesMutatedInput) {
  std::mt19937 rng(20240613);
  const std::string original = kTreeUrdf;
  const std::string alphabet = "<>/=\"' \n&;#!?-[]abcdefghijklmnopqrstuvwxyz0123456789.e+\x01\xff";
  int parsed = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !text.empty(); ++k) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: text.erase(at, 1 + rng() % 8); break;
        case 2: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        case 3: text.insert(at, text.substr(rng() % text.size(), rng() % 40)); break;
      }
    }
    try {
      RobotModel::FromUrdfString(text, "fuzz.urdf");
      ++parsed;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.urdf", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(parsed, 0);
}

TEST(RobotModelErrorTest, DeepNestingIsRefused) {
  std::string text = "<robot name=\"r\"><link name=\"a\"/>";
  for (int i = 0; i < 100000; ++i) text += "<x>";
  for (int i = 0; i < 100000; ++i) text += "</x>";
  text += "</robot>";
  EXPECT_TRUE(Contains(ParseError(text).what(), "nested more than"));
}

// ------------------------------------------------------------------------------------------------
// The project's robot

TEST(RobotModelIiwaTest, LoadsOurModel) {
  const RobotModel model = RobotModel::FromUrdfFile(IiwaPath());
  EXPECT_EQ(model.name(), "iiwa14_wsg50");
  EXPECT_TRUE(model.notes().empty()) << model.notes().front();
  EXPECT_EQ(model.links()[model.root_link()].name, "iiwa_link_0");
  const std::vector<std::string> positions = {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3",
                                              "iiwa_joint_4", "iiwa_joint_5", "iiwa_joint_6",
                                              "iiwa_joint_7", "wsg_finger_left_joint", "wsg_finger_right_joint"};
  EXPECT_EQ(model.position_names(), positions);
  for (const char* link : {"iiwa_link_0", "iiwa_link_1", "iiwa_link_2", "iiwa_link_3", "iiwa_link_4", "iiwa_link_5",
                           "iiwa_link_6", "iiwa_link_7", "iiwa_link_ee", "wsg_body", "wsg_finger_left",
                           "wsg_finger_right", "wsg_grasp_frame"}) {
    EXPECT_TRUE(model.FindLink(link).has_value()) << link;
  }
  EXPECT_EQ(model.links().size(), 13u);
  EXPECT_EQ(model.joints()[model.GetJointIndex("iiwa_joint_ee")].type, JointType::kFixed);
  EXPECT_EQ(model.joints()[model.GetJointIndex("wsg_mount")].type, JointType::kFixed);

  // Published limits (robot-parameters): ±170°, ±120°, ±170°, ±120°, ±170°, ±120°, ±175°; fingers 0 .. 0.055 m.
  const double deg = kPi / 180.0;
  Eigen::VectorXd upper(9);
  upper << 170 * deg, 120 * deg, 170 * deg, 120 * deg, 170 * deg, 120 * deg, 175 * deg, 0.055, 0.055;
  Eigen::VectorXd lower = -upper;
  lower.tail<2>().setZero();
  EXPECT_TRUE(model.upper_limits().isApprox(upper, 1e-10));
  EXPECT_TRUE(model.lower_limits().isApprox(lower, 1e-10));
  Eigen::VectorXd velocity(7);
  velocity << 85, 85, 100, 75, 130, 135, 135;
  EXPECT_TRUE(model.velocity_limits().head<7>().isApprox(velocity * deg, 1e-12));
  Eigen::VectorXd effort(9);
  effort << 320, 320, 176, 176, 110, 40, 40, 80, 80;
  EXPECT_EQ(model.effort_limits(), effort);
  for (int i = 0; i < 9; ++i) {
    const Joint& joint = model.joints()[model.movable_joints()[i]];
    EXPECT_EQ(joint.type, i < 7 ? JointType::kRevolute : JointType::kPrismatic) << joint.name;
  }

  // Every link of ours uses primitives only, and every arm link has an inertial.
  for (int i = 0; i <= 7; ++i) {
    const Link& link = model.links()[model.GetLinkIndex("iiwa_link_" + std::to_string(i))];
    EXPECT_TRUE(link.inertial.has_value()) << link.name;
    EXPECT_FALSE(link.collisions.empty()) << link.name;
  }
  const Link& link_1 = model.links()[model.GetLinkIndex("iiwa_link_1")];
  EXPECT_EQ(link_1.inertial->mass_kg, 5.76);
  EXPECT_TRUE(link_1.inertial->X_LCm.translation().isApprox(Eigen::Vector3d(0, -0.03, 0.12)));
  EXPECT_EQ(link_1.inertial->I_Cm_kgm2.diagonal(), Eigen::Vector3d(0.033, 0.0333, 0.0123));
}

}  // namespace
}  // namespace ringtoss
