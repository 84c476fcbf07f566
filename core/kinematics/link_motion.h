#pragma once
// A link's pose, velocity and acceleration along a joint motion (q, q̇, q̈): the forward pass of
// recursive Newton-Euler in the world frame, for the load a held object puts on the hand. The base
// is fixed at X_WB. Velocities and accelerations are of the link frame's origin (classical, not
// spatial: a_W is d/dt v_W) and of the link's orientation.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/model/robot_model.h"

namespace ringtoss {

struct LinkMotion {
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();      // m/s, of L's origin
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();      // rad/s
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();      // m/s², of L's origin
  Eigen::Vector3d alpha_W = Eigen::Vector3d::Zero();  // rad/s²

  // Acceleration of a point fixed in L at p_LF: a + α × r + ω × (ω × r).
  Eigen::Vector3d PointAcceleration_W(const Eigen::Vector3d& p_LF) const;
};

// Motion of link `link` at (q, qd, qdd), one entry per q each. Throws InputError for a wrong size, a
// value that is not finite, or a bad link index.
LinkMotion ComputeLinkMotion(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd, int link,
                             const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity());

}  // namespace ringtoss
