#include "core/physics/capsule_box_collision.h"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ringtoss {

SegmentBoxClosest ClosestSegmentBox(const btVector3& a, const btVector3& b, const btVector3& half_extents) {
  const btVector3 d = b - a;
  // Breakpoints: where a coordinate of a + t·d crosses a face plane, t in (0, 1).
  std::array<double, 8> breaks{};
  int count = 0;
  breaks[count++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) continue;
    for (const double bound : {-half_extents[i], double(half_extents[i])}) {
      const double t = (bound - a[i]) / d[i];
      if (t > 0 && t < 1) breaks[count++] = t;
    }
  }
  breaks[count++] = 1.0;
  for (int i = 1; i < count; ++i) {  // insertion sort of at most 8
    for (int j = i; j > 0 && breaks[j - 1] > breaks[j]; --j) std::swap(breaks[j - 1], breaks[j]);
  }
  // On each interval every coordinate stays below, inside or above the box, so the squared
  // distance is Σ over the outside coordinates of (a_i + t·d_i − bound_i)²: a quadratic in t.
  struct Piece {
    double t0, t1, t, f;
    bool flat;  // no outside coordinate varies: f is constant on [t0, t1]
  };
  std::array<Piece, 8> pieces{};
  int piece_count = 0;
  double best_f = INFINITY;
  for (int k = 0; k + 1 < count; ++k) {
    const double t0 = breaks[k], t1 = breaks[k + 1];
    const double mid = 0.5 * (t0 + t1);
    double quadratic = 0.0, linear = 0.0;  // f(t) = quadratic·t² + 2·linear·t + const
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + mid * d[i];
      const double bound = x > half_extents[i] ? half_extents[i] : x < -half_extents[i] ? -half_extents[i] : x;
      if (bound == x) continue;  // inside the slab on this interval
      quadratic += d[i] * d[i];
      linear += (a[i] - bound) * d[i];
    }
    const bool flat = !(quadratic > 0);
    const double t = flat ? mid : std::clamp(-linear / quadratic, t0, t1);
    double f = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + t * d[i];
      const double e = x - std::clamp<double>(x, -half_extents[i], half_extents[i]);
      f += e * e;
    }
    pieces[piece_count++] = {t0, t1, t, f, flat};
    best_f = std::min(best_f, f);
  }
  // The minimisers of a convex function form an interval; take its middle, so that a segment
  // lying parallel to a face gets the middle of the stretch over the face.
  const double tolerance = best_f * 1e-9 + 1e-24;
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < piece_count; ++k) {
    const Piece& p = pieces[k];
    if (p.f > best_f + tolerance) continue;
    lo = std::min(lo, p.flat ? p.t0 : p.t);
    hi = std::max(hi, p.flat ? p.t1 : p.t);
  }
  const double best_t = 0.5 * (lo + hi);
  best_f = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double x = a[i] + best_t * d[i];
    const double e = x - std::clamp<double>(x, -half_extents[i], half_extents[i]);
    best_f += e * e;
  }
  SegmentBoxClosest out;
  out.t = best_t;
  out.point_on_segment = a + best_t * d;
  for (int i = 0; i < 3; ++i) {
    out.point_on_box[i] = std::clamp<double>(out.point_on_segment[i], -half_extents[i], half_extents[i]);
  }
  out.distance = std::sqrt(best_f);
  return out;
}

CapsuleBoxCollisionAlgorithm::CapsuleBoxCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                                           const btCollisionObjectWrapper* body0,
                                                           const btCollisionObjectWrapper* body1, bool swapped)
    : btActivatingCollisionAlgorithm(ci, body0, body1), ci_(ci), manifold_(ci.m_manifold), swapped_(swapped) {}

CapsuleBoxCollisionAlgorithm::~CapsuleBoxCollisionAlgorithm() {
  if (deep_) {
    deep_->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(deep_);
  }
  if (own_manifold_) m_dispatcher->releaseManifold(manifold_);
}

void CapsuleBoxCollisionAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  if (own_manifold_) manifolds.push_back(manifold_);
}

void CapsuleBoxCollisionAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                                    const btCollisionObjectWrapper* body1,
                                                    const btDispatcherInfo& info, btManifoldResult* result) {
  if (!manifold_) {
    manifold_ = m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
    own_manifold_ = true;
  }
  result->setPersistentManifold(manifold_);
  const btCollisionObjectWrapper* capsule_wrap = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* box_wrap = swapped_ ? body0 : body1;
  const auto* capsule = static_cast<const btCapsuleShape*>(capsule_wrap->getCollisionShape());
  const auto* box = static_cast<const btBoxShape*>(box_wrap->getCollisionShape());
  const btTransform& X_WC = capsule_wrap->getWorldTransform();
  const btTransform& X_WB = box_wrap->getWorldTransform();
  btVector3 half_axis_C(0, 0, 0);
  half_axis_C[capsule->getUpAxis()] = capsule->getHalfHeight();
  // The segment in the box's frame; the box without its margin (Bullet's convex core).
  const btVector3 a_B = X_WB.invXform(X_WC(half_axis_C));
  const btVector3 b_B = X_WB.invXform(X_WC(-half_axis_C));
  const SegmentBoxClosest closest = ClosestSegmentBox(a_B, b_B, box->getHalfExtentsWithoutMargin());
  constexpr double kDeep_m = 1e-9;
  if (closest.distance <= kDeep_m) {
    if (!deep_) {
      btCollisionAlgorithmConstructionInfo ci = ci_;
      ci.m_manifold = manifold_;
      void* memory = m_dispatcher->allocateCollisionAlgorithm(sizeof(btConvexConvexAlgorithm));
      deep_ = new (memory) btConvexConvexAlgorithm(manifold_, ci, body0, body1, &penetration_solver_, 0, 3);
    }
    deep_->processCollision(body0, body1, info, result);
    if (own_manifold_) result->refreshContactPoints();
    return;
  }
  const btScalar radii = capsule->getRadius() + box->getMargin();
  const btScalar distance = closest.distance - radii;
  if (distance < manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold) {
    const btVector3 normal_W = X_WB.getBasis() * ((closest.point_on_segment - closest.point_on_box) / closest.distance);
    const btVector3 on_box_W = X_WB(closest.point_on_box) + normal_W * box->getMargin();
    const btVector3 on_capsule_W = X_WB(closest.point_on_segment) - normal_W * capsule->getRadius();
    // The normal on body 1, pointing towards body 0.
    if (swapped_) {
      result->addContactPoint(-normal_W, on_capsule_W, distance);
    } else {
      result->addContactPoint(normal_W, on_box_W, distance);
    }
  }
  if (own_manifold_) result->refreshContactPoints();
}

btCollisionAlgorithm* CapsuleBoxCollisionAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(CapsuleBoxCollisionAlgorithm));
  return new (memory) CapsuleBoxCollisionAlgorithm(ci, body0, body1, m_swapped);
}

}  // namespace ringtoss
