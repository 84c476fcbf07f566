#include "core/kinematics/link_motion.h"

#include <string>
#include <vector>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"

namespace ringtoss {

Eigen::Vector3d LinkMotion::PointAcceleration_W(const Eigen::Vector3d& p_LF) const {
  const Eigen::Vector3d r_W = X_WL.linear() * p_LF;
  return a_W + alpha_W.cross(r_W) + w_W.cross(w_W.cross(r_W));
}

LinkMotion ComputeLinkMotion(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd, int link, const Eigen::Isometry3d& X_WB) {
  const int n = model.num_positions();
  if (qd.size() != n || qdd.size() != n) {
    throw InputError("expected " + std::to_string(n) + " joint velocities and accelerations");
  }
  if (!qd.allFinite() || !qdd.allFinite()) throw InputError("joint velocities and accelerations must be finite");
  if (link < 0 || link >= static_cast<int>(model.links().size())) {
    throw InputError("link index " + std::to_string(link) + " out of range");
  }
  const std::vector<Eigen::Isometry3d> X_WL = ComputeLinkPoses(model, q, X_WB);  // checks q and X_WB
  std::vector<LinkMotion> m(model.links().size());
  m[model.root_link()].X_WL = X_WB;
  // joints() is in tree order, so a parent's motion is known before its child's.
  for (const Joint& joint : model.joints()) {
    const LinkMotion& p = m[joint.parent_link];
    LinkMotion& c = m[joint.child_link];
    c.X_WL = X_WL[joint.child_link];
    const Eigen::Vector3d r = c.X_WL.translation() - X_WL[joint.parent_link].translation();
    // The child's origin as a point of the parent.
    c.w_W = p.w_W;
    c.alpha_W = p.alpha_W;
    c.v_W = p.v_W + p.w_W.cross(r);
    c.a_W = p.a_W + p.alpha_W.cross(r) + p.w_W.cross(p.w_W.cross(r));
    if (joint.type == JointType::kFixed) continue;
    // The axis in the world: the same in the joint frame and in the child frame.
    const Eigen::Vector3d axis_W = c.X_WL.linear() * joint.axis_J;
    // A follower moves at its leader's rate, scaled (as FK poses it).
    const double rate = JointRate(joint, qd);
    const double acceleration = JointRate(joint, qdd);
    if (joint.type == JointType::kPrismatic) {
      // Sliding along an axis that turns with the parent: Coriolis 2 ω × v_rel.
      c.v_W += axis_W * rate;
      c.a_W += axis_W * acceleration + 2.0 * p.w_W.cross(axis_W * rate);
    } else {
      // Revolute: the child's origin is on the axis, fixed in the parent.
      c.w_W += axis_W * rate;
      c.alpha_W += axis_W * acceleration + p.w_W.cross(axis_W * rate);
    }
  }
  return m[link];
}

}  // namespace ringtoss
