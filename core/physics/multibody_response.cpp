#include "core/physics/multibody_response.h"

#include <cmath>

#include "core/dynamics/multibody_dynamics.h"
#include "core/kinematics/multibody_kinematics.h"
#include "core/physics/bullet_convert.h"

namespace ringtoss {

bool MultibodyResponse::Supports(const btMultiBody& body) {
  if (!body.hasFixedBase()) return false;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btMultibodyLink& link = body.getLink(i);
    if (link.m_dofCount != 1 || link.m_dofOffset != i) return false;
    if (link.m_jointType != btMultibodyLink::eRevolute && link.m_jointType != btMultibodyLink::ePrismatic) return false;
    if (body.getParent(i) >= i) return false;  // parents before children, as Bullet builds them
  }
  return true;
}

namespace {

// Bullet's link frame sits at the link's centre of mass; a body frame here sits at the joint's
// pivot with the link frame's axes, so that the motion is BodyJoint's (X_PJ, then the joint):
// m_dVector runs from the pivot to the centre (link axes), m_eVector from the parent's centre to
// the pivot (parent axes), m_zeroRotParentToThis is R_CP at q = 0; the base frame is Bullet's.
MultibodyModel ModelOf(const btMultiBody& mb) {
  std::vector<MultibodyBody> bodies(mb.getNumLinks());
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const int parent = mb.getParent(i);
    Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
    X_PJ.linear() = ToEigen(btMatrix3x3(link.m_zeroRotParentToThis)).transpose();
    X_PJ.translation() = ToEigen(link.m_eVector) + (parent < 0 ? Eigen::Vector3d::Zero() : ToEigen(mb.getLink(parent).m_dVector));
    const bool prismatic = link.m_jointType == btMultibodyLink::ePrismatic;
    MultibodyBody& body = bodies[i];
    body.parent = BodyIndex(parent);
    body.joint = BodyJoint(prismatic ? BodyJointType::kPrismatic : BodyJointType::kRevolute, X_PJ,
                           ToEigen(prismatic ? link.getAxisBottom(0) : link.getAxisTop(0)));
    body.q = QIndex(i);
    Eigen::Isometry3d X_BCm = Eigen::Isometry3d::Identity();
    X_BCm.translation() = ToEigen(link.m_dVector);
    body.inertia.Add(mb.getLinkMass(i), X_BCm, ToEigen(mb.getLinkInertia(i)).asDiagonal());
  }
  return MultibodyModel(std::move(bodies));
}

}  // namespace

bool MultibodyResponse::Update(const btMultiBody& body) {
  const int n = body.getNumLinks();
  if (body_ != &body || dofs_ != n) {
    body_ = &body;
    dofs_ = n;
    model_ = ModelOf(body);
    data_ = MultibodyData(model_);
    paths_.assign(n, {});
    for (int i = 0; i < n; ++i) model_.PathTo(BodyIndex(i), paths_[i]);
    q_.resize(n);
    M_.resize(n, n);
    L_.resize(n * n);
    inverse_diagonal_.resize(n);
    x_.resize(n);
  }
  for (int i = 0; i < n; ++i) q_(i) = body.getJointPos(i);
  UpdatePoses(model_, q_, Followers::kOwnEntry, ToEigen(body.getBaseWorldTransform()), model_.all_bodies(), data_);
  UpdateJointTransforms(model_, q_, Followers::kOwnEntry, model_.all_bodies(), data_);
  CompositeRigidBodyMassMatrix(model_, data_, M_);
  // In-place Cholesky of the lower triangle.
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) L_[i * n + j] = M_(i, j);
  }
  for (int j = 0; j < n; ++j) {
    double d = L_[j * n + j];
    for (int k = 0; k < j; ++k) d -= L_[j * n + k] * L_[j * n + k];
    if (!(d > 0)) return false;
    const double l_jj = std::sqrt(d);
    L_[j * n + j] = l_jj;
    inverse_diagonal_[j] = 1.0 / l_jj;
    for (int i = j + 1; i < n; ++i) {
      double s = L_[i * n + j];
      for (int k = 0; k < j; ++k) s -= L_[i * n + k] * L_[j * n + k];
      L_[i * n + j] = s * inverse_diagonal_[j];
    }
  }
  return true;
}

void MultibodyResponse::Jacobian(int link, const btVector3& p_W, const btVector3& linear_W, const btVector3& angular_W,
                                 btScalar* jacobian) const {
  for (int i = 0; i < 6 + dofs_; ++i) jacobian[i] = 0;
  if (link < 0) return;  // the fixed base
  const Eigen::Vector3d p = ToEigen(p_W), linear = ToEigen(linear_W), angular = ToEigen(angular_W);
  Eigen::Matrix<double, 6, 1> motion;
  for (const BodyIndex j : paths_[link]) {
    JointMotion_W(model_, data_, j, p, motion);
    jacobian[6 + j.value] = linear.dot(motion.head<3>()) + angular.dot(motion.tail<3>());
  }
}

void MultibodyResponse::Response(const btScalar* jacobian, btScalar* delta_velocity) const {
  const int n = dofs_;
  // L·y = J, then Lᵀ·x = y.
  for (int i = 0; i < n; ++i) {
    double s = jacobian[6 + i];
    for (int k = 0; k < i; ++k) s -= L_[i * n + k] * x_[k];
    x_[i] = s * inverse_diagonal_[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = x_[i];
    for (int k = i + 1; k < n; ++k) s -= L_[k * n + i] * x_[k];
    x_[i] = s * inverse_diagonal_[i];
  }
  for (int i = 0; i < 6; ++i) delta_velocity[i] = 0;
  for (int i = 0; i < n; ++i) delta_velocity[6 + i] = x_[i];
}

}  // namespace ringtoss
