#include "core/physics/multibody_response.h"

#include <algorithm>
#include <cmath>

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

bool MultibodyResponse::Update(const btMultiBody& body) {
  const int n = body.getNumLinks();
  if (body_ != &body || dofs_ != n) {
    body_ = &body;
    dofs_ = n;
    parent_.resize(n);
    chain_.assign(n, {});
    for (int i = 0; i < n; ++i) {
      parent_[i] = body.getParent(i);
      for (int j = i; j >= 0; j = body.getParent(j)) chain_[i].push_back(j);
    }
    w_W_.resize(n);
    v_W_.resize(n);
    c_W_.resize(n);
    v_O_.resize(n);
    composite_mass_.resize(n);
    composite_h_.resize(n);
    composite_J_.resize(n);
    L_.resize(n * n);
    inverse_diagonal_.resize(n);
    x_.resize(n);
  }
  for (int i = 0; i < n; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const btMatrix3x3& R_WL = link.m_cachedWorldTransform.getBasis();
    c_W_[i] = link.m_cachedWorldTransform.getOrigin();
    // Bullet's motion subspace, in the link's (centre-of-mass) frame: top = angular velocity,
    // bottom = the centre's linear velocity, per unit joint rate.
    w_W_[i] = R_WL * link.getAxisTop(0);
    v_W_[i] = R_WL * link.getAxisBottom(0);
  }
  // M by the composite-rigid-body algorithm, in world axes about a point O at the base: M_ij =
  // S_i · (I_j^c S_j) for i = j or an ancestor of j, where S_j = (ω_j, v_j − ω_j × (c_j − O)) is
  // dof j's motion about O and I_j^c the inertia of the subtree at link j, kept as its mass m,
  // first moment h = Σ m_k (c_k − O) and second moment J = Σ I_k + m_k ((r·r) 1 − r rᵀ), r = c_k − O.
  const btVector3 O = body.getBasePos();
  for (int k = 0; k < n; ++k) {
    const btMatrix3x3& R = body.getLink(k).m_cachedWorldTransform.getBasis();
    const btScalar m = body.getLinkMass(k);
    const btVector3 r = c_W_[k] - O;
    composite_mass_[k] = m;
    composite_h_[k] = m * r;
    btMatrix3x3 J = R.scaled(body.getLinkInertia(k)) * R.transpose();
    const btScalar rr = r.dot(r);
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) J[a][b] += m * ((a == b ? rr : 0) - r[a] * r[b]);
    }
    composite_J_[k] = J;
  }
  for (int k = n - 1; k >= 0; --k) {  // children after parents: accumulate leaves first
    const int p = parent_[k];
    if (p < 0) continue;
    composite_mass_[p] += composite_mass_[k];
    composite_h_[p] += composite_h_[k];
    composite_J_[p] += composite_J_[k];
  }
  std::fill(L_.begin(), L_.end(), 0.0);
  for (int j = 0; j < n; ++j) v_O_[j] = v_W_[j] - w_W_[j].cross(c_W_[j] - O);
  for (int j = 0; j < n; ++j) {
    // (L, p) = I_j^c S_j: p = m v + ω × h, L = J ω + h × v.
    const btVector3& w = w_W_[j];
    const btVector3& v = v_O_[j];
    const btVector3 p = composite_mass_[j] * v + w.cross(composite_h_[j]);
    const btVector3 L = composite_J_[j] * w + composite_h_[j].cross(v);
    for (const int i : chain_[j]) L_[j * n + i] = w_W_[i].dot(L) + v_O_[i].dot(p);
  }
  // In-place Cholesky of the lower triangle.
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
  for (const int j : chain_[link]) {
    const btVector3 v_point = v_W_[j] + w_W_[j].cross(p_W - c_W_[j]);
    jacobian[6 + j] = linear_W.dot(v_point) + angular_W.dot(w_W_[j]);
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
