#include "core/physics/direct_contact_solver.h"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <algorithm>
#include <mutex>
#include <vector>


namespace ringtoss {
namespace {
constexpr btScalar kSpinningRegularization = 1e-6;

// Bullet's Dantzig LCP (btDantzigLCP.cpp) keeps its error flag in a process-wide variable
// (s_error, a .bss symbol of libBulletDynamics): worlds solving at once on different threads
// read and reset each other's flag, so a solve could fail, fall back to Gauss-Seidel, and change
// the result with the thread count (measured: the same toss 4x on 2 threads, 4 landing errors).
// One Dantzig solve at a time in the process.
bool SolveDantzig(btDantzigSolver& solver, const btMatrixXu& A, const btVectorXu& b, btVectorXu& x,
                  const btVectorXu& lo, const btVectorXu& hi, const btAlignedObjectArray<int>& dependencies,
                  int iterations) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  return solver.solveMLCP(A, b, x, lo, hi, dependencies, iterations);
}
}  // namespace

DirectContactSolver::DirectContactSolver(int max_direct_rows)
    : ConeFrictionSolver(&dantzig_), max_direct_rows_(max_direct_rows) {}

bool DirectContactSolver::DirectApplies() const {
  const int rows = m_allConstraintPtrArray.size() + m_multiBodyAllConstraintPtrArray.size() +
                   m_multiBodySpinningFrictionContactConstraints.size();
  // Spinning friction rows are added below; rolling friction rows are not handled (the robot's
  // contacts have none; Bullet's MLCP handles neither).
  return !iterative_only_ && m_multiBodyNormalContactConstraints.size() > 0 && rows <= max_direct_rows_ &&
         m_multiBodyTorsionalFrictionContactConstraints.size() == 0 &&
         m_tmpSolverContactRollingFrictionConstraintPool.size() == 0;
}

namespace {

// Whether `point` touches `body` on a capsule or a cylinder (a compound's child, or the body's own
// shape): a round primitive pressed by a flat pad touches it along a line.
bool TouchesOnRoundPrimitive(const btCollisionObject* body, bool body_is_0, const btManifoldPoint& point) {
  const btCollisionShape* shape = body->getCollisionShape();
  if (shape->isCompound()) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    const int child = body_is_0 ? point.m_index0 : point.m_index1;
    if (child < 0 || child >= compound->getNumChildShapes()) return false;
    shape = compound->getChildShape(child);
  }
  return shape->getShapeType() == CAPSULE_SHAPE_PROXYTYPE || shape->getShapeType() == CYLINDER_SHAPE_PROXYTYPE;
}

}  // namespace

void DirectContactSolver::KeepOnePointPerPinchingLink(btPersistentManifold** manifolds, int count) {
  // A manifold between a dynamic rigid body and a multibody link, with the normal from the link
  // into the body (the first point's: a manifold's points share one normal up to collision noise).
  struct Touch {
    btPersistentManifold* manifold;
    const btCollisionObject* body;
    const btMultiBodyLinkCollider* link;
    btVector3 normal;
  };
  std::vector<Touch> touches;
  for (int m = 0; m < count; ++m) {
    btPersistentManifold* manifold = manifolds[m];
    if (manifold->getNumContacts() == 0) continue;
    const auto* link0 = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const auto* link1 = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    if ((link0 == nullptr) == (link1 == nullptr)) continue;
    const btCollisionObject* body = link0 ? manifold->getBody1() : manifold->getBody0();
    if (btRigidBody::upcast(body) == nullptr || body->isStaticOrKinematicObject()) continue;
    // getNormalWorldOnB points from body 1 towards body 0.
    const btVector3 normal_on_1 = manifold->getContactPoint(0).m_normalWorldOnB;
    touches.push_back({manifold, body, link0 ? link0 : link1, link1 ? normal_on_1 : -normal_on_1});
  }
  constexpr btScalar kOpposed = -0.5;  // cos 120°
  for (const Touch& t : touches) {
    bool pinched = false;
    for (const Touch& u : touches) {
      pinched = pinched || (u.body == t.body && u.link->m_multiBody == t.link->m_multiBody && u.link != t.link &&
                            u.normal.dot(t.normal) < kOpposed);
    }
    // Only line contacts: a face pressed on a pad (the flat and dented profiles) needs its
    // manifold's spread of points, or the two pads' single points sit at different corners and the
    // squeeze becomes a couple that spins the ring out of the grasp.
    bool line_contact = true;
    for (const Touch& u : touches) {
      if (u.body != t.body || u.link != t.link) continue;
      for (int p = 0; p < u.manifold->getNumContacts(); ++p) {
        line_contact = line_contact &&
                       TouchesOnRoundPrimitive(u.body, u.manifold->getBody0() == u.body, u.manifold->getContactPoint(p));
      }
    }
    if (!pinched || !line_contact) continue;
    // This manifold (one per piece of the body touching the link) keeps its deepest point; the
    // pair's other manifolds are reduced on their own turn. Not one point for the whole pair:
    // where a pad spans two pieces, the deepest point jumps between them from step to step,
    // differently on the two pads, and the squeeze becomes a couple (at friction 0.3 the ring
    // turned 90 degrees in the lift).
    btPersistentManifold* manifold = t.manifold;
    int deepest = 0;
    for (int p = 1; p < manifold->getNumContacts(); ++p) {
      if (manifold->getContactPoint(p).getDistance() < manifold->getContactPoint(deepest).getDistance()) deepest = p;
    }
    for (int p = manifold->getNumContacts() - 1; p >= 0; --p) {
      if (p == deepest) continue;
      // removeContactPoint moves the last point into p: follow the kept one if it was last.
      if (deepest == manifold->getNumContacts() - 1) deepest = p;
      manifold->removeContactPoint(p);
    }
  }
}

// Side s (0: A, 1: B) of a row on a rigid body. Both row types name these fields alike.
template <typename Row>
DirectContactSolver::Side DirectContactSolver::RigidSide(const Row& c, int s) const {
  Side side;
  side.solver_body = s == 0 ? c.m_solverBodyIdA : c.m_solverBodyIdB;
  const btSolverBody& body = m_tmpSolverBodyPool[side.solver_body];
  side.linear_jacobian = s == 0 ? c.m_contactNormal1 : c.m_contactNormal2;
  side.angular_jacobian = s == 0 ? c.m_relpos1CrossNormal : c.m_relpos2CrossNormal;
  // What a unit impulse on this row does to the body (as Bullet applies it).
  side.delta_linear = side.linear_jacobian * body.internalGetInvMass();
  side.delta_angular = s == 0 ? c.m_angularComponentA : c.m_angularComponentB;
  return side;
}

void DirectContactSolver::AddRigidRow(const btSolverConstraint& c) {
  for (int s = 0; s < 2; ++s) sides_.push_back(RigidSide(c, s));
}

void DirectContactSolver::AddMultibodyRow(const btMultiBodySolverConstraint& c) {
  for (int s = 0; s < 2; ++s) {
    Side side;
    const btMultiBody* multibody = s == 0 ? c.m_multiBodyA : c.m_multiBodyB;
    if (multibody) {
      const int index = s == 0 ? c.m_jacAindex : c.m_jacBindex;
      side.multibody = multibody;
      side.jacobian = &m_data.m_jacobians[index];
      side.delta_velocity = &m_data.m_deltaVelocitiesUnitImpulse[index];
      side.dofs = multibody->getNumDofs() + 6;
      side.first_dof = multibody->hasFixedBase() ? 6 : 0;
    } else {
      side = RigidSide(c, s);
    }
    sides_.push_back(side);
  }
}

// Velocity change along side b's jacobian from a unit impulse on side a (zero unless one body).
btScalar DirectContactSolver::Coupling(const Side& a, const Side& b) const {
  if (a.multibody || b.multibody) {
    if (a.multibody != b.multibody) return 0;
    btScalar sum = 0;
    for (int k = a.first_dof; k < a.dofs; ++k) sum += a.delta_velocity[k] * b.jacobian[k];
    return sum;
  }
  if (a.solver_body != b.solver_body) return 0;
  return b.linear_jacobian.dot(a.delta_linear) + b.angular_jacobian.dot(a.delta_angular);
}

void DirectContactSolver::createMLCPFast(const btContactSolverInfo& info) {
  direct_ = DirectApplies();
  if (!direct_) return;
  // Bullet's MLCP set-up leaves out the spinning (torsional) friction rows: append them, bounded
  // by their coefficient times their normal row's impulse (|x| <= mu_spin * x_normal, as Gauss-Seidel
  // bounds them). Bullet's result pass then applies them with the others.
  const int first_contact = m_multiBodyNonContactConstraints.size();
  for (int k = 0; k < m_multiBodySpinningFrictionContactConstraints.size(); ++k) {
    btMultiBodySolverConstraint& spinning = m_multiBodySpinningFrictionContactConstraints[k];
    m_multiBodyAllConstraintPtrArray.push_back(&spinning);
    m_multiBodyLimitDependencies.push_back(first_contact + spinning.m_frictionIndex);
  }
  const int rigid = m_allConstraintPtrArray.size();
  const int multi = m_multiBodyAllConstraintPtrArray.size();
  const int n = rigid + multi;
  const int spinning_rows = m_multiBodySpinningFrictionContactConstraints.size();
  sides_.resize(0);
  b_.resize(n);
  b_split_.resize(n);
  lo_.resize(n);
  hi_.resize(n);
  x_.resize(n);
  x_split_.resize(n);
  friction_of_.resize(n);
  const bool warmstart = (info.m_solverMode & SOLVER_USE_WARMSTARTING) != 0;
  // The two row types share their field names, not a base class.
  auto fill = [&](int i, const auto& c, bool has_split) {
    // Right-hand sides as velocity errors (Bullet stores them premultiplied by 1 / A_ii).
    const bool degenerate = btFuzzyZero(c.m_jacDiagABInv);
    b_[i] = degenerate ? 0 : c.m_rhs / c.m_jacDiagABInv;
    b_split_[i] = degenerate || !has_split ? 0 : c.m_rhsPenetration / c.m_jacDiagABInv;
    lo_[i] = c.m_lowerLimit;
    hi_[i] = c.m_upperLimit;
    x_[i] = warmstart ? c.m_appliedImpulse : 0;
    x_split_[i] = warmstart && has_split ? c.m_appliedPushImpulse : 0;
  };
  for (int i = 0; i < rigid; ++i) {
    AddRigidRow(*m_allConstraintPtrArray[i]);
    friction_of_[i] = m_limitDependencies[i];
    fill(i, *m_allConstraintPtrArray[i], true);
  }
  for (int j = 0; j < multi; ++j) {
    AddMultibodyRow(*m_multiBodyAllConstraintPtrArray[j]);
    const int normal = m_multiBodyLimitDependencies[j];
    friction_of_[rigid + j] = normal < 0 ? -1 : normal + rigid;
    fill(rigid + j, *m_multiBodyAllConstraintPtrArray[j], false);  // Bullet has no split impulse for multibodies
  }
  // Solve order: every row that bounds others (normals, joints) before every friction row. The
  // Dantzig pivoting fixes the friction bounds from the impulses it has when it reaches the first
  // friction row; in Bullet's order the rigid friction rows come before the multibody normals, so
  // the pads' friction was bounded by normals not yet solved (friction on a contact that ended up
  // with no normal impulse, and missing friction on one that had).
  order_.resize(0);
  for (int i = 0; i < n; ++i) {
    if (friction_of_[i] < 0) order_.push_back(i);
  }
  for (int i = 0; i < n; ++i) {
    if (friction_of_[i] >= 0) order_.push_back(i);
  }
  position_.resize(n);
  for (int k = 0; k < n; ++k) position_[order_[k]] = k;
  auto permute = [&](btVectorXu& v) {
    scratch_.resize(n);
    for (int k = 0; k < n; ++k) scratch_[k] = v[order_[k]];
    for (int k = 0; k < n; ++k) v[k] = scratch_[k];
  };
  permute(b_);
  permute(b_split_);
  permute(lo_);
  permute(hi_);
  permute(x_);
  permute(x_split_);
  permuted_friction_of_.resize(n);
  for (int k = 0; k < n; ++k) {
    const int normal = friction_of_[order_[k]];
    permuted_friction_of_[k] = normal < 0 ? -1 : position_[normal];
  }
  a_.resize(n, n);
  for (int pi = 0; pi < n; ++pi) {
    const int i = order_[pi];
    for (int pj = 0; pj <= pi; ++pj) {
      const int j = order_[pj];
      btScalar sum = 0;
      for (int s = 0; s < 2; ++s) {
        for (int t = 0; t < 2; ++t) sum += Coupling(sides_[2 * i + s], sides_[2 * j + t]);
      }
      if (i == j) sum += info.m_globalCfm / info.m_timeStep;
      // All spinning rows of a pinch are the same row up to sign (the ring's and the hand's turn
      // about the squeeze axis: both fingers turn with the hand), a singular block for the
      // pivoting; a relative 1e-6 on their diagonal shares the torque between them and leaves a
      // twist rate of ~1e-6 of the unresisted one.
      if (i == j && i >= n - spinning_rows) sum *= 1 + kSpinningRegularization;
      a_.setElem(pi, pj, sum);
      a_.setElem(pj, pi, sum);
    }
  }
}

// Whether x is a usable solution: finite, below Bullet's own acceptance bound (its Dantzig wrapper
// tests the input x, not the result, in 3.24), and solving the rows that are not friction
// (A x = b + w with x = lo, w >= 0 | x = hi, w <= 0 | lo < x < hi, w = 0). Friction rows are
// left out: the pivoting fixes their bounds from the normals' impulses when it reaches the first
// friction row, so they only approximate |f| <= mu·f_n by design. A step that fails is handed to
// Gauss-Seidel.
bool DirectContactSolver::SolutionIsSound(const btVectorXu& b, const btVectorXu& x) const {
  constexpr btScalar kMaxImpulse = 1000;       // N·s or N·m·s per step, as btDantzigSolver intends
  constexpr btScalar kRelativeResidual = 1e-6;  // of the largest velocity error on the rows
  const int n = b.rows();
  btScalar worst_m_per_s = 0, b_max = 0;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || std::abs(x[i]) >= kMaxImpulse) return false;
    b_max = std::max(b_max, std::abs(b[i]));
  }
  for (int i = 0; i < n && permuted_friction_of_[i] < 0; ++i) {  // non-friction rows come first
    btScalar w = -b[i];
    for (int j = 0; j < n; ++j) w += a_(i, j) * x[j];
    const btScalar slack = 1e-9 * (1 + std::abs(lo_[i]) + std::abs(hi_[i]));
    btScalar violation = 0;
    if (x[i] < lo_[i] - slack || x[i] > hi_[i] + slack) {
      return false;
    } else if (x[i] <= lo_[i] + slack) {
      violation = std::max<btScalar>(0, -w);
    } else if (x[i] >= hi_[i] - slack) {
      violation = std::max<btScalar>(0, w);
    } else {
      violation = std::abs(w);
    }
    worst_m_per_s = std::max(worst_m_per_s, violation);
  }
  return worst_m_per_s <= kRelativeResidual * (1 + b_max);
}

// The pivoting bounds each friction row by its normal's impulse at the moment it reaches the
// first friction row; normals that change later leave friction where there is no normal force
// (measured: pads' friction rows with zero normal in most held steps), which glued the released
// peg of the inverted game to an opening finger for 0.17 s. So while some friction row is off its
// bound, solve again with the bounds fixed from the last normals, and clamp what remains.
bool DirectContactSolver::SolveWithFrictionBounds(const btVectorXu& b, btVectorXu& x, int iterations) {
  constexpr int kBoundPasses = 3;
  if (!SolveDantzig(dantzig_, a_, b, x, lo_, hi_, permuted_friction_of_, iterations)) return false;
  const int n = b.rows();
  box_lo_.resize(n);
  box_hi_.resize(n);
  no_friction_.resize(n);
  auto off_bounds = [&]() {
    bool off = false;
    for (int i = 0; i < n; ++i) {
      const int normal = permuted_friction_of_[i];
      box_lo_[i] = lo_[i];
      box_hi_[i] = hi_[i];
      no_friction_[i] = -1;
      if (normal < 0) continue;
      box_hi_[i] = std::abs(hi_[i] * x[normal]);
      box_lo_[i] = -box_hi_[i];
      off = off || std::abs(x[i]) > box_hi_[i] * (1 + 1e-9) + 1e-12;
    }
    return off;
  };
  for (int pass = 0; pass < kBoundPasses && off_bounds(); ++pass) {
    if (!SolveDantzig(dantzig_, a_, b, x, box_lo_, box_hi_, no_friction_, iterations)) return false;
  }
  if (off_bounds()) {
    for (int i = 0; i < n; ++i) x[i] = std::clamp(x[i], box_lo_[i], box_hi_[i]);
  }
  return true;
}

bool DirectContactSolver::solveMLCP(const btContactSolverInfo& info) {
  setNumFallbacks(0);
  const int rigid = m_allConstraintPtrArray.size();
  const int multi = m_multiBodyAllConstraintPtrArray.size();
  bool solved = direct_ && SolveWithFrictionBounds(b_, x_, info.m_numIterations);
  if (solved && !SolutionIsSound(b_, x_)) {
    solved = false;
    ++rejected_solves_;
  }
  bool split = false;
  for (int i = 0; solved && info.m_splitImpulse && i < rigid; ++i) split = split || b_split_[i] != 0;
  if (split) solved = SolveWithFrictionBounds(b_split_, x_split_, info.m_numIterations);
  if (solved && split && !SolutionIsSound(b_split_, x_split_)) {
    solved = false;
    ++rejected_solves_;
  }
  if (!solved) {
    // Returning false makes Bullet run its Gauss-Seidel iterations on the same rows.
    if (rigid + multi > 0) ++iterative_solves_;
    return false;
  }
  ++direct_solves_;
  m_x.resize(rigid);
  m_xSplit.resize(rigid);
  m_multiBodyX.resize(multi);
  for (int i = 0; i < rigid; ++i) {
    m_x[i] = x_[position_[i]];
    m_xSplit[i] = split ? x_split_[position_[i]] : m_allConstraintPtrArray[i]->m_appliedPushImpulse;
  }
  for (int j = 0; j < multi; ++j) m_multiBodyX[j] = x_[position_[rigid + j]];
  return true;
}

}  // namespace ringtoss
