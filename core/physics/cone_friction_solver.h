#pragma once
// Bullet's Gauss-Seidel iteration with every rigid-body contact's friction kept in its Coulomb
// cone, |F_t| <= mu·N, and none without a normal force.
//
// Why: for contacts between rigid bodies (the ring or the peg on the platform, the ground, the
// static peg) Bullet 3.24 bounds each of the two friction directions by mu·N on its own (a box:
// |F_t| up to √2·mu·N), and skips a friction row whose normal impulse is 0, so friction applied in
// earlier iterations stays (measured: a resting 1 kg ring had 0.0016 N of friction on 0.0011 N,
// and 1.2 N at no normal force). Bullet's multibody rows already use a cone
// (btMultiBodyConstraintSolver::resolveConeFrictionConstraintRows); the rigid rows here are
// solved the same way: both directions together from the same velocities, the sum scaled onto
// the cone when outside it (towards zero at N = 0), and the change applied to the bodies.

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <algorithm>
#include <cmath>

namespace ringtoss {

template <typename Solver>
class ConeFrictionSolver : public Solver {
 public:
  using Solver::Solver;

 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifoldPtr, int numManifolds, btTypedConstraint** constraints,
                                int numConstraints, const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override {
    auto& friction_rows = this->m_tmpSolverContactFrictionConstraintPool;
    // Interleaved, Bullet pairs each contact with its friction rows by position: leave it as it is.
    if (info.m_solverMode & SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS) {
      return Solver::solveSingleIteration(iteration, bodies, numBodies, manifoldPtr, numManifolds, constraints,
                                          numConstraints, info, debugDrawer);
    }
    // Bullet's iteration without the rigid friction rows (it iterates over the pool's size; the
    // rows stay in place, resizeNoInitialize neither frees nor overwrites them).
    const int count = friction_rows.size();
    friction_rows.resizeNoInitialize(0);
    btScalar residual = Solver::solveSingleIteration(iteration, bodies, numBodies, manifoldPtr, numManifolds,
                                                     constraints, numConstraints, info, debugDrawer);
    friction_rows.resizeNoInitialize(count);
    if (iteration >= info.m_numIterations) return residual;  // contacts only get the first m_numIterations
    const bool two_directions = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0;
    const auto& normal_rows = this->m_tmpSolverContactConstraintPool;
    for (int k = 0; k < normal_rows.size(); ++k) {
      const btSolverConstraint& normal = normal_rows[k];
      btSolverConstraint* rows[2] = {&friction_rows[normal.m_frictionIndex],
                                     two_directions ? &friction_rows[normal.m_frictionIndex + 1] : nullptr};
      const btScalar limit = std::max<btScalar>(0, rows[0]->m_friction * normal.m_appliedImpulse);
      btScalar sum[2] = {0, 0};
      for (int d = 0; d < 2 && rows[d]; ++d) sum[d] = rows[d]->m_appliedImpulse + DeltaImpulse(*rows[d]);
      const btScalar magnitude = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1]);
      const btScalar scale = magnitude > limit ? limit / magnitude : 1;
      for (int d = 0; d < 2 && rows[d]; ++d) {
        btSolverConstraint& row = *rows[d];
        const btScalar delta = sum[d] * scale - row.m_appliedImpulse;
        row.m_appliedImpulse = sum[d] * scale;
        this->m_tmpSolverBodyPool[row.m_solverBodyIdA].internalApplyImpulse(
            row.m_contactNormal1 * this->m_tmpSolverBodyPool[row.m_solverBodyIdA].internalGetInvMass(),
            row.m_angularComponentA, delta);
        this->m_tmpSolverBodyPool[row.m_solverBodyIdB].internalApplyImpulse(
            row.m_contactNormal2 * this->m_tmpSolverBodyPool[row.m_solverBodyIdB].internalGetInvMass(),
            row.m_angularComponentB, delta);
        if (row.m_jacDiagABInv != 0) residual = std::max(residual, (delta / row.m_jacDiagABInv) * (delta / row.m_jacDiagABInv));
      }
    }
    return residual;
  }

 private:
  // The impulse change that would make the row's velocity error zero (Bullet's Gauss-Seidel
  // update before clamping, gResolveSingleConstraintRowGeneric).
  btScalar DeltaImpulse(const btSolverConstraint& c) {
    btSolverBody& a = this->m_tmpSolverBodyPool[c.m_solverBodyIdA];
    btSolverBody& b = this->m_tmpSolverBodyPool[c.m_solverBodyIdB];
    const btScalar v_a = c.m_contactNormal1.dot(a.internalGetDeltaLinearVelocity()) +
                         c.m_relpos1CrossNormal.dot(a.internalGetDeltaAngularVelocity());
    const btScalar v_b = c.m_contactNormal2.dot(b.internalGetDeltaLinearVelocity()) +
                         c.m_relpos2CrossNormal.dot(b.internalGetDeltaAngularVelocity());
    return c.m_rhs - c.m_appliedImpulse * c.m_cfm - (v_a + v_b) * c.m_jacDiagABInv;
  }
};

}  // namespace ringtoss
