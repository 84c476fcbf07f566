#pragma once
// Where a ring sits when the gripper pinches its tube: the tube's centre midway between the two
// finger pads, the ring's axis along the squeeze direction (the pads press on the ring's flat
// faces), and the ring's centre one major radius beyond the pads along the gripper's pointing
// direction (so the rest of the ring hangs clear of the gripper).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/model/robot_model.h"
#include "core/scene/robot_roles.h"
#include "core/scene/scene.h"

namespace ringtoss {

struct PadGeometry {
  Eigen::Vector3d p_WMid = Eigen::Vector3d::Zero();       // midway between the pads' centres
  Eigen::Vector3d squeeze_W = Eigen::Vector3d::UnitX();   // unit, from the first finger to the second
  Eigen::Vector3d pointing_W = Eigen::Vector3d::UnitZ();  // unit, along the fingers, away from the wrist
};

// Finger f's pad: of its pad link's collision shapes (any primitive), the one reaching furthest
// towards the other finger.
const CollisionShape& PadShape(const RobotModel& robot, const ResolvedRoles& roles, int finger);

// The gap between the two pads' inner surfaces at q (along the line between the pads' centres).
double PadGap(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q);

// How far the first pad reaches around its centre across the squeeze (half its length, for a box
// pad): the room it needs beside what it pinches.
double PadReach(const RobotModel& robot, const ResolvedRoles& roles);
// The radius of the first pad's footprint across the squeeze (the half-diagonal of a box pad's
// face): how close to what it pinches any of its corners comes.
double PadFootprintRadius(const RobotModel& robot, const ResolvedRoles& roles);

// The pads of the gripper's two fingers (the scene's robot.gripper roles) at q.
PadGeometry ComputePadGeometry(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
                               const Eigen::Isometry3d& X_WBase);
// The same with the roles inferred from the robot (robot_roles.h); throws RoleError (an
// InputError) when it has no such gripper. Likewise the two functions below.
PadGeometry ComputePadGeometry(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WBase);

// X_WRing for a ring pinched between the pads at q (see the file comment).
Eigen::Isometry3d RingPoseBetweenPads(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const RingSpec& ring);
Eigen::Isometry3d RingPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const RingSpec& ring);

// X_WPeg for a peg pinched across its side (the inverted game): its centre midway between the
// pads, its axis along the gripper's third axis (squeeze × pointing), so that with the squeeze
// horizontal the peg stands upright between the pads and, once they open, falls or slides out of
// them. Frame: x = −pointing (from the peg towards the wrist, as the ring's), z the axis, y the
// squeeze direction.
Eigen::Isometry3d PegPoseBetweenPads(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
                                     const Eigen::Isometry3d& X_WBase);
Eigen::Isometry3d PegPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                     const Eigen::Isometry3d& X_WBase);

}  // namespace ringtoss
