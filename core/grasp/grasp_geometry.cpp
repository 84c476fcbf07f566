#include "core/grasp/grasp_geometry.h"

#include <vector>

#include "core/errors.h"
#include "core/grasp/pad_shape.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {
namespace {

ResolvedRoles InferredRoles(const RobotModel& robot) { return ResolveRobotRoles(robot, RobotRoles{}); }

// Finger f's closing direction (towards the other finger) in the hand link's frame.
Eigen::Vector3d ClosingDirection_H(const RobotModel& robot, const ResolvedRoles& roles, int finger) {
  const Joint& joint = robot.joints()[roles.fingers[finger].joint];
  return -(joint.X_PJ.linear() * joint.axis_J).normalized();
}

struct PadPair {
  Eigen::Vector3d p_W[2];
  const CollisionShape* shape[2];
  Eigen::Isometry3d X_WS[2];
};

PadPair PadsAt(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
               const Eigen::Isometry3d& X_WBase) {
  const auto X_WL = ComputeLinkPoses(robot, q, X_WBase);
  PadPair pads;
  for (int f = 0; f < 2; ++f) {
    pads.shape[f] = &PadShape(robot, roles, f);
    pads.X_WS[f] = X_WL[roles.fingers[f].pad_link] * pads.shape[f]->X_LS;
    pads.p_W[f] = pads.X_WS[f].translation();
  }
  return pads;
}

}  // namespace

const CollisionShape& PadShape(const RobotModel& robot, const ResolvedRoles& roles, int finger) {
  const int link = roles.fingers[finger].pad_link;
  const std::vector<CollisionShape>& shapes = robot.links()[link].collisions;
  if (shapes.empty()) throw InputError("pad link " + robot.links()[link].name + " has no collision shapes");
  if (shapes.size() == 1) return shapes.front();
  // Every shape in the hand's frame at the nominal positions: how far each reaches inwards.
  const Eigen::VectorXd q = robot.nominal_positions();
  const auto X_WL = ComputeLinkPoses(robot, q);
  const Eigen::Isometry3d X_HL = X_WL[roles.hand_link].inverse() * X_WL[link];
  const Eigen::Vector3d c_H = ClosingDirection_H(robot, roles, finger);
  const CollisionShape* best = nullptr;
  double best_reach = -std::numeric_limits<double>::infinity();
  for (const CollisionShape& shape : shapes) {
    const Eigen::Isometry3d X_HS = X_HL * shape.X_LS;
    const double reach = X_HS.translation().dot(c_H) + ShapeSupport(shape, X_HS.linear().transpose() * c_H);
    if (reach > best_reach) {
      best_reach = reach;
      best = &shape;
    }
  }
  return *best;
}

double PadGap(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q) {
  const PadPair pads = PadsAt(robot, roles, q, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d d_W = pads.p_W[1] - pads.p_W[0];
  const Eigen::Vector3d u_W = d_W.normalized();
  // Each pad's surface towards the other, from its centre.
  const double inward_m = ShapeSupport(*pads.shape[0], pads.X_WS[0].linear().transpose() * u_W) +
                          ShapeSupport(*pads.shape[1], pads.X_WS[1].linear().transpose() * -u_W);
  return d_W.norm() - inward_m;
}

double PadReach(const RobotModel& robot, const ResolvedRoles& roles) {
  const Eigen::VectorXd q = robot.nominal_positions();
  const PadPair pads = PadsAt(robot, roles, q, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d u_W = (pads.p_W[1] - pads.p_W[0]).normalized();
  return ShapeReachAcross(*pads.shape[0], pads.X_WS[0].linear().transpose() * u_W);
}

double PadFootprintRadius(const RobotModel& robot, const ResolvedRoles& roles) {
  const Eigen::VectorXd q = robot.nominal_positions();
  const PadPair pads = PadsAt(robot, roles, q, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d u_W = (pads.p_W[1] - pads.p_W[0]).normalized();
  return ShapeRadiusAcross(*pads.shape[0], pads.X_WS[0].linear().transpose() * u_W);
}

PadGeometry ComputePadGeometry(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
                               const Eigen::Isometry3d& X_WBase) {
  const PadPair pads = PadsAt(robot, roles, q, X_WBase);
  const Eigen::Isometry3d X_WHand = ComputeLinkPose(robot, q, roles.hand_link, X_WBase);
  PadGeometry g;
  g.p_WMid = 0.5 * (pads.p_W[0] + pads.p_W[1]);
  g.squeeze_W = (pads.p_W[1] - pads.p_W[0]).normalized();
  // Pointing: from the hand's origin towards the pads, without its squeeze component.
  Eigen::Vector3d pointing = g.p_WMid - X_WHand.translation();
  pointing -= pointing.dot(g.squeeze_W) * g.squeeze_W;
  if (pointing.norm() < 1e-9) throw InputError("cannot tell which way the fingers point");
  g.pointing_W = pointing.normalized();
  return g;
}

PadGeometry ComputePadGeometry(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WBase) {
  return ComputePadGeometry(robot, InferredRoles(robot), q, X_WBase);
}

Eigen::Isometry3d RingPoseBetweenPads(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const RingSpec& ring) {
  const PadGeometry g = ComputePadGeometry(robot, roles, q, X_WBase);
  Eigen::Isometry3d X_WRing = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = g.squeeze_W;   // ring axis
  const Eigen::Vector3d x = -g.pointing_W;  // from the ring's centre to the pinched tube
  X_WRing.linear().col(0) = x;
  X_WRing.linear().col(1) = z.cross(x);
  X_WRing.linear().col(2) = z;
  X_WRing.translation() = g.p_WMid + ring.major_radius_m * g.pointing_W;
  return X_WRing;
}

Eigen::Isometry3d RingPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                      const Eigen::Isometry3d& X_WBase, const RingSpec& ring) {
  return RingPoseBetweenPads(robot, InferredRoles(robot), q, X_WBase, ring);
}

Eigen::Isometry3d PegPoseBetweenPads(const RobotModel& robot, const ResolvedRoles& roles, const Eigen::VectorXd& q,
                                     const Eigen::Isometry3d& X_WBase) {
  const PadGeometry g = ComputePadGeometry(robot, roles, q, X_WBase);
  Eigen::Isometry3d X_WPeg = Eigen::Isometry3d::Identity();
  X_WPeg.linear().col(0) = -g.pointing_W;
  X_WPeg.linear().col(1) = g.squeeze_W;
  X_WPeg.linear().col(2) = g.squeeze_W.cross(g.pointing_W);
  X_WPeg.translation() = g.p_WMid;
  return X_WPeg;
}

Eigen::Isometry3d PegPoseBetweenPads(const RobotModel& robot, const Eigen::VectorXd& q,
                                     const Eigen::Isometry3d& X_WBase) {
  return PegPoseBetweenPads(robot, InferredRoles(robot), q, X_WBase);
}

}  // namespace ringtoss
