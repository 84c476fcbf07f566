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
  const BodyIndex b = bodies.body_of_link(LinkIndex(link));
  if (!b.valid()) return m;  // fixed to the base: at rest
  // The forward pass of RNEA without gravity (the base at rest), then from the body's spatial
  // motion to the link origin's classical one: a = R (v̇ + ω × v) at the body's origin.
  MultibodyData data;
  UpdateJointTransforms(bodies, q, Followers::kTrackLeader, bodies.all_bodies(), data);
  UpdatePoses(bodies, q, Followers::kTrackLeader, X_WB, bodies.all_bodies(), data);
  UpdateMotions(bodies, qd, qdd, Followers::kTrackLeader, Eigen::Vector3d::Zero(), data);
  const Eigen::Isometry3d& X_WC = data.X_WC[b.value];
  const Eigen::Matrix3d& R_WC = X_WC.linear();
  const int i = b.value;
  m.w_W = R_WC * data.w[i];
  m.alpha_W = R_WC * data.dw[i];
  const Eigen::Vector3d r = m.X_WL.translation() - X_WC.translation();  // the link's origin as a point of C
  m.v_W = R_WC * data.v[i] + m.w_W.cross(r);
  m.a_W = R_WC * (data.dv[i] + data.w[i].cross(data.v[i])) + m.alpha_W.cross(r) + m.w_W.cross(m.w_W.cross(r));
  return m;
}

}  // namespace ringtoss
