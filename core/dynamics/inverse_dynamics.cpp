#include "core/dynamics/inverse_dynamics.h"

#include <cmath>
#include <string>

#include "core/dynamics/multibody_dynamics.h"
#include "core/errors.h"
#include "core/kinematics/multibody_kinematics.h"

namespace ringtoss {

InverseDynamics::InverseDynamics(const RobotModel& model)
    : model_(&model), data_(model.multibody()), zero_(Eigen::VectorXd::Zero(model.num_positions())) {}

void InverseDynamics::CheckVector(const Eigen::VectorXd& v, const char* what) const {
  if (v.size() != model_->num_positions()) {
    throw InputError("expected " + std::to_string(model_->num_positions()) + " joint " + what + ", got " +
                     std::to_string(v.size()));
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw InputError("joint " + model_->joints()[model_->movable_joints()[i]].name + " " + what +
                       " must be finite");
    }
  }
}

void InverseDynamics::Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                              const Eigen::Vector3d& gravity_W, const Eigen::Isometry3d& X_WB, Eigen::VectorXd& tau) {
  CheckVector(q, "positions");
  CheckVector(qd, "velocities");
  CheckVector(qdd, "accelerations");
  if (!gravity_W.allFinite()) throw InputError("gravity must be finite");
  if (!X_WB.matrix().allFinite()) throw InputError("base pose must be finite");
  tau.resize(model_->num_positions());
  // A fixed base accelerating upward at −g is the same as gravity acting on every body.
  const Eigen::Vector3d dv_base_B = -(X_WB.linear().transpose() * gravity_W);
  RecursiveNewtonEuler(model_->multibody(), q, qd, qdd, dv_base_B, data_, tau);
}

Eigen::VectorXd InverseDynamics::Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_W,
                                         const Eigen::Isometry3d& X_WB) {
  Eigen::VectorXd tau(model_->num_positions());
  Compute(q, qd, qdd, gravity_W, X_WB, tau);
  return tau;
}

Eigen::MatrixXd InverseDynamics::MassMatrix(const Eigen::VectorXd& q) {
  CheckVector(q, "positions");
  const MultibodyModel& bodies = model_->multibody();
  UpdateJointTransforms(bodies, q, Followers::kOwnEntry, bodies.all_bodies(), data_);
  Eigen::MatrixXd M(model_->num_positions(), model_->num_positions());
  CompositeRigidBodyMassMatrix(bodies, data_, M);
  return M;
}

Eigen::VectorXd InverseDynamics::GravityTorques(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity_W,
                                                const Eigen::Isometry3d& X_WB) {
  return Compute(q, zero_, zero_, gravity_W, X_WB);
}

}  // namespace ringtoss
