#include "core/kinematics/link_motion.h"

#include <string>

#include "core/errors.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/multibody_kinematics.h"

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
  LinkMotion m;
  m.X_WL = ComputeLinkPose(model, q, link, X_WB);  // checks q and X_WB
  const MultibodyModel& bodies = model.multibody();
  const LinkIndex l(link);
  const BodyIndex b = bodies.body_of_link(l);
  if (!b.valid()) return m;  // fixed to the base: at rest
  // The forward pass of RNEA without gravity (the base at rest), then from the body's spatial
  // motion to the link origin's classical one: a = R (v̇ + ω × v) at the body's origin.
  MultibodyData data;
  UpdateJointTransforms(bodies, q, Followers::kTrackLeader, bodies.all_bodies(), data);
  UpdateMotions(bodies, qd, qdd, Followers::kTrackLeader, Eigen::Vector3d::Zero(), data);
  const BodyMotion& c = data.motion[b.value];
  const Eigen::Matrix3d R_WC = m.X_WL.linear() * bodies.X_BL(l).linear().transpose();
  const Eigen::Vector3d r = R_WC * bodies.X_BL(l).translation();  // the link's origin as a point of C
  m.w_W = R_WC * c.w;
  m.alpha_W = R_WC * c.dw;
  m.v_W = R_WC * c.v + m.w_W.cross(r);
  m.a_W = R_WC * (c.dv + c.w.cross(c.v)) + m.alpha_W.cross(r) + m.w_W.cross(m.w_W.cross(r));
  return m;
}

}  // namespace ringtoss
