#include "core/grasp/grasp_geometry.h"

#include <vector>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {

PadGeometry ComputePadGeometry(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WBase) {
  std::vector<int> fingers;
  for (int k = 0; k < robot.num_positions(); ++k) {
    if (robot.joints()[robot.movable_joints()[k]].type == JointType::kPrismatic) fingers.push_back(k);
  }
  if (fingers.size() != 2) throw InputError("the robot needs exactly two prismatic finger joints for a grasp");
  const auto X_WL = ComputeLinkPoses(robot, q, X_WBase);
  Eigen::Vector3d pad_W[2];
  for (int f = 0; f < 2; ++f) {
    const Joint& joint = robot.joints()[robot.movable_joints()[fingers[f]]];
    const Link& link = robot.links()[joint.child_link];
    const CollisionShape* pad = nullptr;
    for (const CollisionShape& shape : link.collisions) {
      if (shape.type == ShapeType::kBox) pad = &shape;
    }
    if (!pad) throw InputError("finger link " + link.name + " has no box pad");
    pad_W[f] = X_WL[joint.child_link] * pad->X_LS.translation();
  }
  const Joint& first = robot.joints()[robot.movable_joints()[fingers[0]]];
  const Eigen::Isometry3d& X_WHand = X_WL[first.parent_link];
  PadGeometry g;
  g.p_WMid = 0.5 * (pad_W[0] + pad_W[1]);
  g.squeeze_W = (pad_W[1] - pad_W[0]).normalized();
  // Pointing: from the hand's origin towards the pads, without its squeeze component.
  Eigen::Vector3d pointing = g.p_WMid - X_WHand.translation();
  pointing -= pointing.dot(g.squeeze_W) * g.squeeze_W;
  if (pointing.norm() < 1e-9) throw InputError("cannot tell which way the fingers point");
  g.pointing_W = pointing.normalized();
  return g;
}

Eigen::Isometry3d RingPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const RingSpec& ring) {
  const PadGeometry g = ComputePadGeometry(robot, q, X_WBase);
  Eigen::Isometry3d X_WRing = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = g.squeeze_W;   // ring axis
  const Eigen::Vector3d x = -g.pointing_W;  // from the ring's centre to the pinched tube
  X_WRing.linear().col(0) = x;
  X_WRing.linear().col(1) = z.cross(x);
  X_WRing.linear().col(2) = z;
  X_WRing.translation() = g.p_WMid + ring.major_radius_m * g.pointing_W;
  return X_WRing;
}

Eigen::Isometry3d PegPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                     const Eigen::Isometry3d& X_WBase) {
  const PadGeometry g = ComputePadGeometry(robot, q, X_WBase);
  Eigen::Isometry3d X_WPeg = Eigen::Isometry3d::Identity();
  X_WPeg.linear().col(0) = -g.pointing_W;
  X_WPeg.linear().col(1) = g.squeeze_W;
  X_WPeg.linear().col(2) = g.squeeze_W.cross(g.pointing_W);
  X_WPeg.translation() = g.p_WMid;
  return X_WPeg;
}

}  // namespace ringtoss
