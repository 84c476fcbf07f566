#pragma once
// Where a ring sits when the gripper pinches its tube: the tube's centre midway between the two
// finger pads, the ring's axis along the squeeze direction (the pads press on the ring's flat
// faces), and the ring's centre one major radius beyond the pads along the gripper's pointing
// direction (so the rest of the ring hangs clear of the gripper).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace ringtoss {

struct PadGeometry {
  Eigen::Vector3d p_WMid = Eigen::Vector3d::Zero();       // midway between the pads' centres
  Eigen::Vector3d squeeze_W = Eigen::Vector3d::UnitX();   // unit, from the first finger to the second
  Eigen::Vector3d pointing_W = Eigen::Vector3d::UnitZ();  // unit, along the fingers, away from the wrist
};

// The pads of the robot's two prismatic fingers at q. Throws InputError if the robot has no such
// pair of fingers with box pads.
PadGeometry ComputePadGeometry(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WBase);

// X_WRing for a ring pinched between the pads at q (see the file comment).
Eigen::Isometry3d RingPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const RingSpec& ring);

// X_WPeg for a peg pinched across its side (the inverted game): its centre midway between the
// pads, its axis along the gripper's third axis (squeeze × pointing), so that with the squeeze
// horizontal the peg stands upright between the pads and, once they open, falls or slides out of
// them. Frame: x = −pointing (from the peg towards the wrist, as the ring's), z the axis, y the
// squeeze direction.
Eigen::Isometry3d PegPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                     const Eigen::Isometry3d& X_WBase);

}  // namespace ringtoss
