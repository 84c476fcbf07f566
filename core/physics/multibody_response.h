#pragma once
// The contact Jacobians and the unit-impulse response (M⁻¹·Jᵀ) of a fixed-base btMultiBody whose
// links each have one revolute or prismatic dof, computed once per step for all rows.
//
// Why: Bullet computes both per constraint row, by walking the whole tree (fillContactJacobian-
// MultiDof) and running an articulated-body pass (calcAccelerationDeltasMultiDof): about 7,000
// instructions a row, a third of a held step. Here the body's links are compiled once into a
// MultibodyModel (core/model: the walks the kinematics and dynamics use); once per step the
// joint positions give the link poses (UpdatePoses) and the mass matrix (the same CRBA as
// InverseDynamics), factored once; a row then costs a dot product per dof and a 9×9 triangular
// solve.
//
// Layout as Bullet's: 6 base entries (zero for a fixed base), then one entry per dof.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <vector>

#include "core/model/multibody_data.h"
#include "core/model/multibody_model.h"

namespace ringtoss {

class MultibodyResponse {
 public:
  // Whether this class handles `body` (fixed base, one revolute or prismatic dof per link).
  static bool Supports(const btMultiBody& body);

  // Poses the links at the body's current joint positions (the state Bullet's own rows use: its
  // cached joint rotations and offsets follow them) and factors the mass matrix there. Returns
  // false if the matrix is not positive definite.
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
  MultibodyModel model_;                    // Bullet's links as bodies (multibody_response.cpp)
  MultibodyData data_;
  std::vector<std::vector<BodyIndex>> paths_;  // per link: from the base to the link
  Eigen::VectorXd q_;
  Eigen::MatrixXd M_;
  // M's Cholesky factor L (M = L·Lᵀ), row-major n×n, lower triangle; and 1 / L_jj. Hand-written:
  // for n = 9 Eigen's dynamic-size factor and solves cost several times the arithmetic.
  std::vector<double> L_, inverse_diagonal_;
  mutable std::vector<double> x_;
};

}  // namespace ringtoss
