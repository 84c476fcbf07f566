#include "core/scene/robot_roles.h"

#include <algorithm>
#include <cmath>

namespace ringtoss {
namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string Item(const std::string& key, int i) { return "robot." + key + "[" + std::to_string(i) + "]"; }

std::vector<std::string> MovableJointNames(const RobotModel& robot, bool prismatic_only) {
  std::vector<std::string> names;
  for (const int j : robot.movable_joints()) {
    if (!prismatic_only || robot.joints()[j].type == JointType::kPrismatic) names.push_back(robot.joints()[j].name);
  }
  return names;
}

// The joints from `link` up to (not beyond) `ancestor`, child first; nullopt if `ancestor` is not
// above `link` (or is it).
std::optional<std::vector<int>> JointsUpTo(const RobotModel& robot, int link, int ancestor) {
  std::vector<int> joints;
  while (link != ancestor) {
    const int j = robot.links()[link].parent_joint;
    if (j < 0) return std::nullopt;
    joints.push_back(j);
    link = robot.joints()[j].parent_link;
  }
  return joints;
}

bool AllFixed(const RobotModel& robot, const std::vector<int>& joints) {
  return std::all_of(joints.begin(), joints.end(), [&](int j) { return robot.joints()[j].q_index < 0; });
}

int NamedLink(const RobotModel& robot, const std::string& name, const std::string& key, int item, bool with_shapes) {
  const std::optional<int> link = robot.FindLink(name);
  if (link && (!with_shapes || !robot.links()[*link].collisions.empty())) return *link;
  std::vector<std::string> names;
  for (const Link& l : robot.links()) {
    if (!with_shapes || !l.collisions.empty()) names.push_back(l.name);
  }
  const std::string at = item < 0 ? "robot." + key : Item(key, item);
  if (link) {
    throw RoleError(key, item, at + " '" + name + "' has no collision shapes (links of " + robot.name() +
                                   " with collision shapes: " + Join(names) + ")");
  }
  throw RoleError(key, item, at + " '" + name + "' is not a link of " + robot.name() + " (links: " + Join(names) + ")");
}

int NamedJoint(const RobotModel& robot, const std::string& name, const std::string& key, int item,
               const std::vector<std::string>& valid, const char* valid_what) {
  const std::optional<int> joint = robot.FindJoint(name);
  const std::string at = item < 0 ? "robot." + key : Item(key, item);
  if (!joint) {
    throw RoleError(key, item, at + " '" + name + "' is not a joint of " + robot.name() + " (" + valid_what + ": " +
                                   Join(valid) + ")");
  }
  if (robot.joints()[*joint].q_index < 0) {
    throw RoleError(key, item, at + " '" + name + "' is a fixed joint (" + valid_what + ": " + Join(valid) + ")");
  }
  return *joint;
}

Eigen::Vector3d OpeningAxisInParent(const Joint& joint) { return (joint.X_PJ.linear() * joint.axis_J).normalized(); }

}  // namespace

RobotRoles CompleteRobotRoles(const RobotModel& robot, RobotRoles roles) {
  if (roles.finger_joints.empty()) {
    std::vector<int> prismatic;
    for (const int j : robot.movable_joints()) {
      if (robot.joints()[j].type == JointType::kPrismatic) prismatic.push_back(j);
    }
    if (prismatic.size() != 2 ||
        robot.joints()[prismatic[0]].parent_link != robot.joints()[prismatic[1]].parent_link) {
      const std::vector<std::string> names = MovableJointNames(robot, true);
      throw RoleError("gripper.finger_joints", -1,
                      "robot.gripper.finger_joints is not given, and " + robot.name() + " has " +
                          std::to_string(names.size()) + " prismatic joints" +
                          (names.empty() ? std::string() : " (" + Join(names) + ")") +
                          ", not one pair on a common link to take as the fingers; name the two finger joints");
    }
    for (const int j : prismatic) roles.finger_joints.push_back(robot.joints()[j].name);
  }
  if (roles.pad_links.empty()) {
    for (const std::string& name : roles.finger_joints) {
      const std::optional<int> j = robot.FindJoint(name);
      if (!j) return roles;  // ResolveRobotRoles names the bad joint
      roles.pad_links.push_back(robot.links()[robot.joints()[*j].child_link].name);
    }
  }
  if (roles.arm_base_link.empty()) roles.arm_base_link = robot.links()[robot.root_link()].name;
  if (roles.arm_tip_link.empty() && !roles.finger_joints.empty()) {
    if (const std::optional<int> j = robot.FindJoint(roles.finger_joints.front())) {
      roles.arm_tip_link = robot.links()[robot.joints()[*j].parent_link].name;
    }
  }
  if (roles.throw_joints.empty()) {
    const std::optional<int> base = robot.FindLink(roles.arm_base_link);
    const std::optional<int> tip = robot.FindLink(roles.arm_tip_link);
    if (base && tip) {
      if (const auto path = JointsUpTo(robot, *tip, *base)) {
        for (auto it = path->rbegin(); it != path->rend(); ++it) {
          if (robot.joints()[*it].q_index >= 0) {
            roles.throw_joints.push_back(robot.joints()[*it].name);
            break;
          }
        }
      }
    }
  }
  return roles;
}

ResolvedRoles ResolveRobotRoles(const RobotModel& robot, const RobotRoles& given) {
  const RobotRoles roles = CompleteRobotRoles(robot, given);
  ResolvedRoles out;

  // The gripper.
  const std::string fingers_key = "gripper.finger_joints";
  if (roles.finger_joints.size() != 2) {
    throw RoleError(fingers_key, -1, "robot.gripper.finger_joints must list the gripper's 2 finger joints, got " +
                                         std::to_string(roles.finger_joints.size()));
  }
  const std::vector<std::string> prismatic = MovableJointNames(robot, true);
  for (int f = 0; f < 2; ++f) {
    const int j = NamedJoint(robot, roles.finger_joints[f], fingers_key, f, prismatic, "prismatic joints");
    const Joint& joint = robot.joints()[j];
    if (joint.type != JointType::kPrismatic) {
      throw RoleError(fingers_key, f, Item(fingers_key, f) + " '" + joint.name + "' is a " + JointTypeName(joint.type) +
                                          " joint; a finger slides (prismatic joints: " + Join(prismatic) + ")");
    }
    out.fingers[f].joint = j;
    out.fingers[f].q_index = joint.q_index;
  }
  const Joint& a = robot.joints()[out.fingers[0].joint];
  const Joint& b = robot.joints()[out.fingers[1].joint];
  if (out.fingers[0].joint == out.fingers[1].joint) {
    throw RoleError(fingers_key, 1, Item(fingers_key, 1) + " names " + a.name + " again; give two different fingers");
  }
  if (a.parent_link != b.parent_link) {
    throw RoleError(fingers_key, 1, "robot.gripper.finger_joints: " + a.name + " hangs from " +
                                        robot.links()[a.parent_link].name + ", " + b.name + " from " +
                                        robot.links()[b.parent_link].name + "; the fingers must share the hand link");
  }
  if (OpeningAxisInParent(a).dot(OpeningAxisInParent(b)) > -0.99) {
    throw RoleError(fingers_key, 1, "robot.gripper.finger_joints: " + a.name + " and " + b.name +
                                        " do not open in opposite directions (a parallel gripper's fingers do)");
  }
  for (int f = 0; f < 2; ++f) {
    const Joint& joint = f == 0 ? a : b;
    const Joint& other = f == 0 ? b : a;
    if (!joint.mimic) continue;
    if (joint.mimic->leader_joint != out.fingers[1 - f].joint || joint.mimic->multiplier != 1.0 ||
        joint.mimic->offset != 0.0) {
      throw RoleError(fingers_key, f, Item(fingers_key, f) + " '" + joint.name + "' is a <mimic> follower, but not of " +
                                          other.name + " with multiplier 1 and offset 0 (the fingers move alike)");
    }
  }
  if (a.limits.lower != b.limits.lower || a.limits.upper != b.limits.upper) {
    throw RoleError(fingers_key, 1, "robot.gripper.finger_joints: " + a.name + " and " + b.name +
                                        " have different position limits; the fingers move alike");
  }
  out.hand_link = a.parent_link;

  const std::string pads_key = "gripper.pad_links";
  if (roles.pad_links.size() != 2) {
    throw RoleError(pads_key, -1, "robot.gripper.pad_links must list one link per finger (2), got " +
                                      std::to_string(roles.pad_links.size()));
  }
  for (int f = 0; f < 2; ++f) {
    const int link = NamedLink(robot, roles.pad_links[f], pads_key, f, true);
    const Joint& finger = robot.joints()[out.fingers[f].joint];
    const auto path = JointsUpTo(robot, link, finger.child_link);
    if (!path || !AllFixed(robot, *path)) {
      throw RoleError(pads_key, f, Item(pads_key, f) + " '" + roles.pad_links[f] + "' is not carried by finger " +
                                       finger.name + " (its child link " + robot.links()[finger.child_link].name +
                                       ", or a link fixed to it)");
    }
    out.fingers[f].pad_link = link;
  }

  // The arm.
  const int base = NamedLink(robot, roles.arm_base_link, "arm.base_link", -1, false);
  const int tip = NamedLink(robot, roles.arm_tip_link, "arm.tip_link", -1, false);
  const auto chain = JointsUpTo(robot, tip, base);
  if (!chain) {
    throw RoleError("arm.tip_link", -1, "robot.arm.tip_link '" + roles.arm_tip_link + "' is not below robot.arm.base_link '" +
                                            roles.arm_base_link + "' in " + robot.name() + "'s tree");
  }
  for (const int j : *chain) {
    const Joint& joint = robot.joints()[j];
    if (joint.q_index < 0) continue;
    if (joint.mimic) {
      throw RoleError("arm.tip_link", -1, "robot.arm: joint " + joint.name + " on the arm's chain is a <mimic> follower");
    }
    out.arm_q_indices.push_back(joint.q_index);
  }
  std::sort(out.arm_q_indices.begin(), out.arm_q_indices.end());
  if (out.arm_q_indices.empty()) {
    throw RoleError("arm.tip_link", -1, "robot.arm: no movable joint between '" + roles.arm_base_link + "' and '" +
                                            roles.arm_tip_link + "'");
  }
  const auto hand_path = JointsUpTo(robot, out.hand_link, tip);
  if (!hand_path || !AllFixed(robot, *hand_path)) {
    throw RoleError("arm.tip_link", -1, "robot.arm.tip_link '" + roles.arm_tip_link + "' does not carry the hand: the fingers' link " +
                                            robot.links()[out.hand_link].name +
                                            " must be the arm's tip or fixed to it");
  }
  std::vector<std::string> arm_names;
  for (const int k : out.arm_q_indices) arm_names.push_back(robot.joints()[robot.movable_joints()[k]].name);
  const auto arm_joint = [&](const std::string& name, const std::string& key, int item) {
    const int j = NamedJoint(robot, name, key, item, arm_names, "arm joints");
    const std::string at = item < 0 ? "robot." + key : Item(key, item);
    const int k = robot.joints()[j].q_index;
    if (std::find(out.arm_q_indices.begin(), out.arm_q_indices.end(), k) == out.arm_q_indices.end()) {
      throw RoleError(key, item, at + " '" + name + "' is not on the arm's chain (arm joints: " + Join(arm_names) + ")");
    }
    return j;
  };

  // The throw.
  if (roles.throw_joints.empty()) throw RoleError("throw_joints", -1, "robot.throw_joints must name at least one joint");
  for (int i = 0; i < static_cast<int>(roles.throw_joints.size()); ++i) {
    const int j = arm_joint(roles.throw_joints[i], "throw_joints", i);
    const JointType type = robot.joints()[j].type;
    if (type != JointType::kRevolute && type != JointType::kContinuous) {
      throw RoleError("throw_joints", i, Item("throw_joints", i) + " '" + roles.throw_joints[i] + "' is a " +
                                             JointTypeName(type) + " joint; a throw joint turns (revolute)");
    }
    out.throw_joints.push_back(j);
  }
  if (!roles.elbow_joint.empty()) {
    out.elbow_q_index = robot.joints()[arm_joint(roles.elbow_joint, "elbow_joint", -1)].q_index;
  }
  return out;
}

}  // namespace ringtoss
