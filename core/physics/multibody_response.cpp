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
    lin_.resize(n);
    Iw_.resize(n);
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
  // M = Σ_k J_kᵀ diag(m_k, I_k) J_k over the links k, J_k the centre Jacobian of link k, whose
  // column j (an ancestor of k, or k) is (ω_j, v_j + ω_j × (c_k − c_j)). Lower triangle only:
  // along a chain an ancestor has the smaller index.
  std::fill(L_.begin(), L_.end(), 0.0);
  for (int k = 0; k < n; ++k) {
    const std::vector<int>& chain = chain_[k];
    const btScalar m = body.getLinkMass(k);
    const btMatrix3x3& R = body.getLink(k).m_cachedWorldTransform.getBasis();
    const btVector3& I = body.getLinkInertia(k);
    for (std::size_t a = 0; a < chain.size(); ++a) {
      const int j = chain[a];
      lin_[a] = v_W_[j] + w_W_[j].cross(c_W_[k] - c_W_[j]);
      // I_W·ω = R·diag(I)·Rᵀ·ω
      const btVector3 w_L = R.transpose() * w_W_[j];
      Iw_[a] = R * btVector3(I.x() * w_L.x(), I.y() * w_L.y(), I.z() * w_L.z());
    }
    for (std::size_t a = 0; a < chain.size(); ++a) {
      for (std::size_t b = 0; b <= a; ++b) {
        // chain[b] is chain[a] or below it: the larger index, the row.
        L_[chain[b] * n + chain[a]] += m * lin_[a].dot(lin_[b]) + Iw_[a].dot(w_W_[chain[b]]);
      }
    }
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
