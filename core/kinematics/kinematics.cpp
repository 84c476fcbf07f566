#include "core/kinematics/kinematics.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/kinematics/multibody_kinematics.h"

namespace ringtoss {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

void CheckPositions(const RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.num_positions()) {
    throw InputError("expected " + std::to_string(model.num_positions()) + " joint positions, got " +
                     std::to_string(q.size()));
  }
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q(i))) {
      throw InputError("joint " + model.joints()[model.movable_joints()[i]].name + " position must be finite");
    }
  }
}

void CheckLink(const RobotModel& model, int link) {
  if (link < 0 || link >= static_cast<int>(model.links().size())) {
    throw InputError("link index " + std::to_string(link) + " out of range (the model has " +
                     std::to_string(model.links().size()) + " links)");
  }
}

void CheckBasePose(const Isometry3d& X_WB) {
  if (!X_WB.matrix().allFinite()) throw InputError("base pose must be finite");
}

}  // namespace

std::vector<Isometry3d> ComputeLinkPoses(const RobotModel& model, const Eigen::VectorXd& q, const Isometry3d& X_WB) {
  CheckPositions(model, q);
  CheckBasePose(X_WB);
  const MultibodyModel& bodies = model.multibody();
  const int num_links = bodies.num_links();
  // One allocation: the bodies' poses go after the links' and are cut off at the end.
  std::vector<Isometry3d> X_WL(num_links + bodies.num_bodies());
  const std::span<Isometry3d> X_WC(X_WL.data() + num_links, bodies.num_bodies());
  UpdatePoses(bodies, q, Followers::kTrackLeader, X_WB, bodies.all_bodies(), X_WC);
  for (int l = 0; l < num_links; ++l) {
    const LinkIndex link(l);
    const Isometry3d& X_WBody = WorldPose(X_WC, X_WB, bodies.body_of_link(link));
    X_WL[l] = bodies.is_body_frame(link) ? X_WBody : X_WBody * bodies.X_BL(link);
  }
  X_WL.resize(num_links);
  return X_WL;
}

Isometry3d ComputeLinkPose(const RobotModel& model, const Eigen::VectorXd& q, int link, const Isometry3d& X_WB) {
  CheckPositions(model, q);
  CheckLink(model, link);
  CheckBasePose(X_WB);
  const MultibodyModel& bodies = model.multibody();
  const LinkIndex l(link);
  return X_WB * BodyPoseInBase(bodies, q, Followers::kTrackLeader, bodies.body_of_link(l)) * bodies.X_BL(l);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ComputeGeometricJacobian(const RobotModel& model, const Eigen::VectorXd& q,
                                                                  int link, const Vector3d& p_LF,
                                                                  const Isometry3d& X_WB) {
  CheckPositions(model, q);
  CheckLink(model, link);
  CheckBasePose(X_WB);
  if (!p_LF.allFinite()) throw InputError("point p_LF must be finite");

  const MultibodyModel& bodies = model.multibody();
  const LinkIndex l(link);
  MultibodyData data;
  bodies.PathTo(bodies.body_of_link(l), data.path);
  UpdatePoses(bodies, q, Followers::kTrackLeader, X_WB, data.path, data);
  const Vector3d p_WF = WorldPose(data.X_WC, X_WB, bodies.body_of_link(l)) * (bodies.X_BL(l) * p_LF);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.num_positions());
  AddJacobianColumns(bodies, data, data.path, p_WF, Followers::kTrackLeader, J);
  return J;
}

}  // namespace ringtoss
