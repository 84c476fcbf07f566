#pragma once
// The contact Jacobians and the unit-impulse response (M⁻¹·Jᵀ) of a fixed-base btMultiBody whose
// links each have one revolute or prismatic dof, computed once per step for all rows.
//
// Why: Bullet computes both per constraint row, by walking the whole tree (fillContactJacobian-
// MultiDof) and running an articulated-body pass (calcAccelerationDeltasMultiDof): about 7,000
// instructions a row, a third of a held step. Here the joint axes and link centres are read once
// per step, the mass matrix is built from them (composite rigid bodies) and factored once;
// a row then costs a dot product per dof and a 9×9 triangular solve.
//
// Layout as Bullet's: 6 base entries (zero for a fixed base), then one entry per dof.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

namespace ringtoss {

class MultibodyResponse {
 public:
  // Whether this class handles `body` (fixed base, one revolute or prismatic dof per link).
  static bool Supports(const btMultiBody& body);

  // Reads the body's current link poses (its cached world transforms, as Bullet's own rows use
  // them) and factors its mass matrix. Returns false if the matrix is not positive definite.
  bool Update(const btMultiBody& body);
  const btMultiBody* body() const { return body_; }

  // The row of a constraint on `link` at world point p_W: linear direction `linear_W` and angular
  // direction `angular_W` (either may be zero), into jacobian[0 .. 6 + dofs).
  void Jacobian(int link, const btVector3& p_W, const btVector3& linear_W, const btVector3& angular_W,
                btScalar* jacobian) const;
  // The change of the generalized velocity per unit impulse along `jacobian`: M⁻¹·Jᵀ, same layout.
  void Response(const btScalar* jacobian, btScalar* delta_velocity) const;

 private:
  const btMultiBody* body_ = nullptr;
  int dofs_ = 0;
  std::vector<int> parent_;                // per link
  std::vector<std::vector<int>> chain_;    // per link: itself, then its ancestors up to the root
  std::vector<btVector3> w_W_, v_W_;       // per link: ω and the centre's velocity per unit joint rate
  std::vector<btVector3> c_W_;             // per link: the centre of mass
  std::vector<btVector3> v_O_;             // per dof: its motion's linear part at the base
  std::vector<btScalar> composite_mass_;   // per link: its subtree's mass, first and second moment
  std::vector<btVector3> composite_h_;
  std::vector<btMatrix3x3> composite_J_;
  // M's Cholesky factor L (M = L·Lᵀ), row-major n×n, lower triangle; and 1 / L_jj. Hand-written:
  // for n = 9 Eigen's dynamic-size factor and solves cost several times the arithmetic.
  std::vector<double> L_, inverse_diagonal_;
  mutable std::vector<double> x_;
};

}  // namespace ringtoss
