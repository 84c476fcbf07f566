#pragma once
// The robot's roles (RobotRoles, scene keys under robot) resolved against its model: the q indices
// of the arm, the two fingers with their pad links, the throw joints. Planning and grasping read
// the robot through these only, never through joint names or types of a particular robot.
//
// Roles a scene leaves out are inferred (CompleteRobotRoles), so that scenes written before the
// role keys keep loading as they did: the fingers are the robot's only two prismatic joints that
// share a parent link, each pad the finger's own child link, the arm the chain from the URDF's
// root to the fingers' parent, the throw joint the arm's first joint, no elbow joint.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace ringtoss {

// A role that does not fit the robot. key() is the role's key under robot ("gripper.finger_joints",
// "arm.tip_link", "throw_joints"), item() the list item (-1: the key itself); the message starts
// with "robot.KEY".
class RoleError : public InputError {
 public:
  RoleError(std::string key, int item, const std::string& message)
      : InputError(message), key_(std::move(key)), item_(item) {}
  const std::string& key() const { return key_; }
  int item() const { return item_; }

 private:
  std::string key_;
  int item_ = -1;
};

struct FingerRole {
  int joint = -1;     // index into RobotModel::joints()
  int q_index = -1;   // its entry in q (a <mimic> follower's too: kept equal to the leader's)
  int pad_link = -1;  // the link whose collision shapes are the pad (core/grasp/pad_shape.h)
};

struct ResolvedRoles {
  std::vector<int> arm_q_indices;  // the arm chain's movable joints, from the base to the tip
  std::array<FingerRole, 2> fingers;
  int hand_link = -1;              // the fingers' common parent link
  std::vector<int> throw_joints;   // indices into RobotModel::joints()
  std::optional<int> elbow_q_index;
  std::vector<int> finger_q_indices() const { return {fingers[0].q_index, fingers[1].q_index}; }
};

// `given` with its empty fields inferred (see the file comment). Throws RoleError when a role
// cannot be inferred (a robot without such a pair of fingers).
RobotRoles CompleteRobotRoles(const RobotModel& robot, RobotRoles given);

// Completes and checks the roles. Throws RoleError naming the key and what is wrong: an unknown
// link or joint (with the list of valid ones), a finger that is not prismatic, fingers that do
// not share a parent or do not open in opposite directions, a pad link without collision shapes or
// not carried by its finger, a throw joint outside the arm chain or not revolute, ...
ResolvedRoles ResolveRobotRoles(const RobotModel& robot, const RobotRoles& roles);

}  // namespace ringtoss
