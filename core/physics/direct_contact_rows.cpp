// DirectContactSolver's own constraint rows for contacts between a multibody and another body:
// the same rows Bullet 3.24's btMultiBodyConstraintSolver builds (normal, lateral friction,
// spinning friction; the same right-hand sides, bounds and scalings, so that its Gauss-Seidel and
// result passes use them unchanged), with the Jacobians and unit-impulse responses from
// MultibodyResponse instead of a tree walk and an articulated-body pass per row.
// tests/unit/direct_contact_rows_test.cpp compares every field with Bullet's own rows.

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

#include "core/physics/direct_contact_solver.h"

namespace ringtoss {
namespace {

// Contact point flags whose rows Bullet builds differently (per-contact CFM/ERP, stiffness and
// damping): such manifolds are left to Bullet.
constexpr int kUnhandledPointFlags =
    BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP | BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
constexpr int kUnhandledSolverModes = SOLVER_USE_ARTICULATED_WARMSTARTING | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;

const btMultiBody* MultibodyOf(const btCollisionObject* object) {
  const auto* link = btMultiBodyLinkCollider::upcast(object);
  return link ? link->m_multiBody : nullptr;
}

}  // namespace

const MultibodyResponse* DirectContactSolver::ResponseFor(const btMultiBody* body) {
  BodyResponse* entry = nullptr;
  for (BodyResponse& r : responses_) {
    if (r.body == body) entry = &r;
  }
  if (!entry) {
    responses_.push_back({body, std::make_unique<MultibodyResponse>(), false, false});
    entry = &responses_.back();
  }
  if (!entry->current) {
    entry->current = true;
    entry->usable = MultibodyResponse::Supports(*body) && entry->response->Update(*body);
  }
  return entry->usable ? entry->response.get() : nullptr;
}

bool DirectContactSolver::OwnRowsApply(const btPersistentManifold& manifold, const btContactSolverInfo& info) {
  if (!own_rows_ || (info.m_solverMode & kUnhandledSolverModes) != 0) return false;
  const btMultiBody* a = MultibodyOf(manifold.getBody0());
  const btMultiBody* b = MultibodyOf(manifold.getBody1());
  if ((a == nullptr) == (b == nullptr)) return false;  // no multibody, or two sides of multibodies
  for (const btCollisionObject* object : {manifold.getBody0(), manifold.getBody1()}) {
      if (object->hasAnisotropicFriction(btCollisionObject::CF_ANISOTROPIC_FRICTION |
                                       btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION)) {
      return false;
    }
  }
  for (int p = 0; p < manifold.getNumContacts(); ++p) {
    const btManifoldPoint& point = manifold.getContactPoint(p);
      if ((point.m_contactPointFlags & kUnhandledPointFlags) != 0 || point.m_combinedRollingFriction > 0) return false;
  }
  return ResponseFor(a ? a : b) != nullptr;
}

void DirectContactSolver::AddOwnRows(btPersistentManifold* manifold, const btContactSolverInfo& info) {
  btCollisionObject* object0 = const_cast<btCollisionObject*>(manifold->getBody0());
  btCollisionObject* object1 = const_cast<btCollisionObject*>(manifold->getBody1());
  const auto* link0 = btMultiBodyLinkCollider::upcast(object0);
  const auto* link1 = btMultiBodyLinkCollider::upcast(object1);
  const int solver_body0 = link0 ? -1 : getOrInitSolverBody(*object0, info.m_timeStep);
  const int solver_body1 = link1 ? -1 : getOrInitSolverBody(*object1, info.m_timeStep);
  auto init = [&](btMultiBodySolverConstraint& row, btManifoldPoint& point) {
    row = btMultiBodySolverConstraint();
    row.m_solverBodyIdA = solver_body0;
    row.m_solverBodyIdB = solver_body1;
    row.m_multiBodyA = link0 ? link0->m_multiBody : nullptr;
    row.m_linkA = link0 ? link0->m_link : -1;
    row.m_multiBodyB = link1 ? link1->m_multiBody : nullptr;
    row.m_linkB = link1 ? link1->m_link : -1;
    row.m_originalContactPoint = &point;
  };
  const bool two_directions = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0;
  for (int p = 0; p < manifold->getNumContacts(); ++p) {
    btManifoldPoint& point = manifold->getContactPoint(p);
    if (point.getDistance() > manifold->getContactProcessingThreshold()) {
      point.m_appliedImpulse = 0;  // no warm start from a point that takes no part
      point.m_prevRHS = 0;
      continue;
    }
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints.expandNonInitializing();
    init(normal, point);
    SetupOwnRow(normal, RowKind::kNormal, point.m_normalWorldOnB, point, info);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();

    btPlaneSpace1(point.m_normalWorldOnB, point.m_lateralFrictionDir1, point.m_lateralFrictionDir2);
    point.m_lateralFrictionDir1.normalize();
    point.m_lateralFrictionDir2.normalize();
    if (point.m_combinedSpinningFriction > 0) {
      btMultiBodySolverConstraint& spinning = m_multiBodySpinningFrictionContactConstraints.expandNonInitializing();
      init(spinning, point);
      spinning.m_frictionIndex = normal_index;
      SetupOwnRow(spinning, RowKind::kSpinning, point.m_normalWorldOnB, point, info);
    }
    for (int d = 0; d < (two_directions ? 2 : 1); ++d) {
      btMultiBodySolverConstraint& friction = m_multiBodyFrictionContactConstraints.expandNonInitializing();
      init(friction, point);
      friction.m_frictionIndex = normal_index;
      SetupOwnRow(friction, RowKind::kFriction, d == 0 ? point.m_lateralFrictionDir1 : point.m_lateralFrictionDir2,
                  point, info);
    }
    if (two_directions && (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION)) {
      point.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
    }
  }
}

void DirectContactSolver::SetupOwnRow(btMultiBodySolverConstraint& row, RowKind kind, const btVector3& axis,
                                      btManifoldPoint& point, const btContactSolverInfo& info) {
  const bool spinning = kind == RowKind::kSpinning;
  const bool friction = kind != RowKind::kNormal;
  const btScalar h = info.m_timeStep;
  // A spinning row constrains the turn about the axis; the others the velocity along it.
  const btVector3 zero(0, 0, 0);
  const btVector3 linear = spinning ? zero : axis;
  const btVector3 angular = spinning ? axis : zero;
  // Normal rows: the world's CFM and ERP; lateral friction rows: the friction ones. Spinning rows
  // use the plain global CFM below.
  const btScalar cfm = (friction ? info.m_frictionCFM : info.m_globalCfm) / h;
  const btScalar erp = friction ? info.m_frictionERP : info.m_erp2;

  btScalar denominator = 0, relative_velocity = 0;
  // One side at a time: s = 0 is body A (the axis as given), s = 1 body B (the axis reversed).
  for (int s = 0; s < 2; ++s) {
    btMultiBody* multibody = s == 0 ? row.m_multiBodyA : row.m_multiBodyB;
    const btVector3& p_W = s == 0 ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
    const btScalar sign = s == 0 ? 1 : -1;
    btVector3& cross = s == 0 ? row.m_relpos1CrossNormal : row.m_relpos2CrossNormal;
    btVector3& normal = s == 0 ? row.m_contactNormal1 : row.m_contactNormal2;
    if (multibody) {
      const int link = s == 0 ? row.m_linkA : row.m_linkB;
      const int n = multibody->getNumDofs() + 6;
      int& delta_index = s == 0 ? row.m_deltaVelAindex : row.m_deltaVelBindex;
      int& jacobian_index = s == 0 ? row.m_jacAindex : row.m_jacBindex;
      delta_index = multibody->getCompanionId();
      if (delta_index < 0) {
        delta_index = m_data.m_deltaVelocities.size();
        multibody->setCompanionId(delta_index);
        m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + n);
      }
      jacobian_index = m_data.m_jacobians.size();
      m_data.m_jacobians.resize(jacobian_index + n);
      m_data.m_deltaVelocitiesUnitImpulse.resize(jacobian_index + n);
      btScalar* jacobian = &m_data.m_jacobians[jacobian_index];
      btScalar* delta = &m_data.m_deltaVelocitiesUnitImpulse[jacobian_index];
      const MultibodyResponse& response = *ResponseFor(multibody);
      response.Jacobian(link, p_W, sign * linear, sign * angular, jacobian);
      response.Response(jacobian, delta);
      const btVector3 link_origin_W =
          link < 0 ? multibody->getBasePos() : multibody->getLink(link).m_cachedWorldTransform.getOrigin();
      cross = spinning ? sign * axis : sign * (p_W - link_origin_W).cross(axis);
      normal = sign * linear;
      const btScalar* v = multibody->getVelocityVector();
      for (int i = 0; i < n; ++i) {
        denominator += jacobian[i] * delta[i];
        relative_velocity += v[i] * jacobian[i];
      }
    } else {
      const int solver_body = s == 0 ? row.m_solverBodyIdA : row.m_solverBodyIdB;
      btSolverBody& body = m_tmpSolverBodyPool[solver_body];
      btRigidBody* rigid = body.m_originalBody;
      const btVector3 r_W = p_W - body.getWorldTransform().getOrigin();
      cross = spinning ? sign * axis : sign * r_W.cross(axis);
      normal = sign * linear;
      btVector3& angular_component = s == 0 ? row.m_angularComponentA : row.m_angularComponentB;
      angular_component = rigid ? rigid->getInvInertiaTensorWorld() * cross * rigid->getAngularFactor() : zero;
      if (rigid) {
        if (spinning) {
          denominator += (rigid->getInvInertiaTensorWorld() * cross).dot(cross);
          relative_velocity += normal.dot(body.m_linearVelocity + body.m_externalForceImpulse) +
                               cross.dot(body.m_angularVelocity);
        } else {
          denominator += rigid->getInvMass() + axis.dot((sign * angular_component).cross(r_W));
          relative_velocity += (rigid->getVelocityInLocalPoint(r_W) +
                                (rigid->getTotalTorque() * rigid->getInvInertiaTensorWorld() * h).cross(r_W) +
                                rigid->getTotalForce() * rigid->getInvMass() * h)
                                   .dot(normal);
        }
      }
    }
  }
  const btScalar d = denominator + (spinning ? info.m_globalCfm : cfm);
  row.m_jacDiagABInv = d > SIMD_EPSILON ? info.m_sor / d : 0;
  row.m_friction = spinning ? point.m_combinedSpinningFriction : point.m_combinedFriction;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;
  row.m_rhsPenetration = 0;
  if (spinning) {
    row.m_rhs = -relative_velocity * row.m_jacDiagABInv;
    row.m_lowerLimit = -row.m_friction;
    row.m_upperLimit = row.m_friction;
    row.m_cfm = info.m_globalCfm * row.m_jacDiagABInv;
    return;
  }
  btScalar positional_error = 0;
  btScalar velocity_error = -relative_velocity;
  if (friction) {
    // A friction anchor also pulls the two contact points back together along the direction.
    if (point.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) {
      positional_error = -(point.getPositionWorldOnA() - point.getPositionWorldOnB()).dot(axis) * erp / h;
    }
    row.m_lowerLimit = -row.m_friction;
    row.m_upperLimit = row.m_friction;
  } else {
    velocity_error += std::max<btScalar>(
        0, restitutionCurve(relative_velocity, point.m_combinedRestitution, info.m_restitutionVelocityThreshold));
    // Apart: close the gap within the step; penetrating: push out at the ERP rate.
    const btScalar distance = point.getDistance() + info.m_linearSlop;
    if (distance > 0) {
      velocity_error -= distance / h;
    } else {
      positional_error = -distance * erp / h;
    }
    row.m_lowerLimit = 0;
    row.m_upperLimit = 1e10;
  }
  row.m_rhs = (positional_error + velocity_error) * row.m_jacDiagABInv;
  row.m_cfm = cfm * row.m_jacDiagABInv;
}

void DirectContactSolver::convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) {
  if (!iterative_only_) KeepOnePointPerPinchingLink(manifolds, count);
  for (BodyResponse& r : responses_) r.current = false;
  own_manifolds_.clear();
  other_manifolds_.clear();
  for (int m = 0; m < count; ++m) {
    (OwnRowsApply(*manifolds[m], info) ? own_manifolds_ : other_manifolds_).push_back(manifolds[m]);
  }
  for (btPersistentManifold* manifold : own_manifolds_) AddOwnRows(manifold, info);
  if (check_rows_ && !own_manifolds_.empty()) CheckOwnRows(own_manifolds_.data(), own_manifolds_.size(), info);
  // The rest, and the multibody constraints (joint limits, the finger gear), as Bullet builds them.
  btMultiBodyConstraintSolver::convertContacts(other_manifolds_.data(), other_manifolds_.size(), info);
}

void DirectContactSolver::CheckOwnRows(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) {
  const int normals = m_multiBodyNormalContactConstraints.size();
  const int frictions = m_multiBodyFrictionContactConstraints.size();
  const int spinnings = m_multiBodySpinningFrictionContactConstraints.size();
  const int jacobians = m_data.m_jacobians.size();
  for (int m = 0; m < count; ++m) convertMultiBodyContact(manifolds[m], info);
  // Scalars relative to their size, with a floor of 1e-9 (N·s for impulses): a right-hand side of
  // 1e-12 N·s carries no more digits than the cancellation that made it.
  auto difference = [&](btScalar ours, btScalar theirs) {
    const double scale = std::max<double>({1e-9, std::abs(ours), std::abs(theirs)});
    max_row_difference_ = std::max(max_row_difference_, std::abs(double(ours) - double(theirs)) / scale);
  };
  auto vector_difference = [&](const btVector3& ours, const btVector3& theirs) {
    const double scale = std::max<double>({1e-12, ours.length(), theirs.length()});
    max_row_difference_ = std::max(max_row_difference_, double((ours - theirs).length()) / scale);
  };
  auto compare = [&](btMultiBodyConstraintArray& rows, int own_count, bool normal_rows) {
    if (rows.size() != 2 * own_count) {
      max_row_difference_ = INFINITY;  // Bullet made a different number of rows
      return;
    }
    for (int i = 0; i < own_count; ++i) {
      const btMultiBodySolverConstraint& a = rows[i];
      const btMultiBodySolverConstraint& b = rows[own_count + i];
      ++checked_rows_;
      for (auto [x, y] : {std::pair{a.m_jacDiagABInv, b.m_jacDiagABInv}, {a.m_rhs, b.m_rhs}, {a.m_cfm, b.m_cfm},
                          {a.m_lowerLimit, b.m_lowerLimit}, {a.m_upperLimit, b.m_upperLimit}, {a.m_friction, b.m_friction},
                          {a.m_rhsPenetration, b.m_rhsPenetration}, {btScalar(a.m_appliedImpulse), btScalar(b.m_appliedImpulse)}}) {
        difference(x, y);
      }
      // The friction rows name their normal row, the normal rows their first friction row.
      const int index_b = b.m_frictionIndex - (normal_rows ? frictions : normals);
      if (a.m_frictionIndex != index_b || a.m_solverBodyIdA != b.m_solverBodyIdA ||
          a.m_solverBodyIdB != b.m_solverBodyIdB || a.m_multiBodyA != b.m_multiBodyA ||
          a.m_multiBodyB != b.m_multiBodyB || (a.m_multiBodyA && a.m_linkA != b.m_linkA) ||
          (a.m_multiBodyB && a.m_linkB != b.m_linkB)) {  // Bullet leaves a rigid side's link unset
        max_row_difference_ = INFINITY;
      }
      vector_difference(a.m_contactNormal1, b.m_contactNormal1);
      vector_difference(a.m_contactNormal2, b.m_contactNormal2);
      vector_difference(a.m_relpos1CrossNormal, b.m_relpos1CrossNormal);
      vector_difference(a.m_relpos2CrossNormal, b.m_relpos2CrossNormal);
      if (!a.m_multiBodyA) vector_difference(a.m_angularComponentA, b.m_angularComponentA);
      if (!a.m_multiBodyB) vector_difference(a.m_angularComponentB, b.m_angularComponentB);
      for (int s = 0; s < 2; ++s) {
        const btMultiBody* body = s == 0 ? a.m_multiBodyA : a.m_multiBodyB;
        if (!body) continue;
        const int ia = s == 0 ? a.m_jacAindex : a.m_jacBindex;
        const int ib = s == 0 ? b.m_jacAindex : b.m_jacBindex;
        for (int k = 0; k < 6; ++k) max_row_difference_ = std::max<double>(max_row_difference_, std::abs(m_data.m_deltaVelocitiesUnitImpulse[ib + k]));
        // Bullet fills a fixed base's six entries too, though its velocity and response there
        // are zero: only the dofs' entries take part.
        double j_scale = 1e-12, d_scale = 1e-12;
        for (int k = 6; k < body->getNumDofs() + 6; ++k) {
          j_scale = std::max<double>(j_scale, std::abs(m_data.m_jacobians[ib + k]));
          d_scale = std::max<double>(d_scale, std::abs(m_data.m_deltaVelocitiesUnitImpulse[ib + k]));
        }
        for (int k = 6; k < body->getNumDofs() + 6; ++k) {
          max_row_difference_ = std::max(
              max_row_difference_, std::abs(double(m_data.m_jacobians[ia + k] - m_data.m_jacobians[ib + k])) / j_scale);
          max_row_difference_ = std::max(max_row_difference_,
                                         std::abs(double(m_data.m_deltaVelocitiesUnitImpulse[ia + k] -
                                                         m_data.m_deltaVelocitiesUnitImpulse[ib + k])) /
                                             d_scale);
        }
      }
    }
    rows.resize(own_count);
  };
  compare(m_multiBodyNormalContactConstraints, normals, true);
  compare(m_multiBodyFrictionContactConstraints, frictions, false);
  compare(m_multiBodySpinningFrictionContactConstraints, spinnings, false);
  m_data.m_jacobians.resize(jacobians);
  m_data.m_deltaVelocitiesUnitImpulse.resize(jacobians);
}

}  // namespace ringtoss
