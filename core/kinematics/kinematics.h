#pragma once
// Forward kinematics and geometric Jacobians over a RobotModel.
// X_WB: pose of the robot's root link in the world. q: as in RobotModel.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/model/robot_model.h"

namespace ringtoss {

// Poses of every link in the world, indexed like RobotModel::links(). Throws InputError
// if q has the wrong size or is not finite.
std::vector<Eigen::Isometry3d> ComputeLinkPoses(const RobotModel& model, const Eigen::VectorXd& q,
                                                const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

// Pose of one link in the world.
Eigen::Isometry3d ComputeLinkPose(const RobotModel& model, const Eigen::VectorXd& q, int link,
                                  const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

// 6×n geometric Jacobian of a point F fixed in link `link` (p_LF in the link frame), expressed in
// the world: rows 0..2 map q̇ to the linear velocity of F (m/s), rows 3..5 to the link's angular
// velocity (rad/s). Columns follow q; joints not between the root and the link give zero columns.
Eigen::Matrix<double, 6, Eigen::Dynamic> ComputeGeometricJacobian(
    const RobotModel& model, const Eigen::VectorXd& q, int link,
    const Eigen::Vector3d& p_LF = Eigen::Vector3d::Zero(),
    const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

}  // namespace ringtoss
