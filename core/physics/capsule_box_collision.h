#pragma once
// Closest points between a capsule and a box in closed form, as a Bullet collision algorithm: the
// ring's capsule pieces against the pads and the platform, and the robot's capsules against boxes.
//
// Why: Bullet runs GJK for every capsule-box pair (about 5,200 instructions a call, a sixth of a
// held step). The capsule is a segment swept by a sphere and the box (with Bullet's margin) a
// smaller box swept by a sphere, so their distance is the segment's distance to the inner box
// minus both radii: a convex piecewise-quadratic function of the segment parameter, minimised
// exactly between its breakpoints (where the segment crosses a face plane of the inner box).
// Where a flat stretch of the segment lies parallel to a face (the pads on the ring's tube) the
// middle of that stretch is taken, so the point does not wander along the line contact as GJK's
// does. A segment that enters the inner box (deep penetration) is handed to Bullet's GJK/EPA.
//
// Register both orders: dispatcher.registerCollisionCreateFunc(CAPSULE_SHAPE_PROXYTYPE,
// BOX_SHAPE_PROXYTYPE, &create) and (BOX, CAPSULE) with a second CreateFunc whose m_swapped is true.

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <LinearMath/btVector3.h>

#include <memory>

namespace ringtoss {

// The closest points of the segment [a, b] and the box |x_i| <= half_extents_i (both in the box's
// frame): point_on_segment, point_on_box, and the segment parameter t in [0, 1] of the first.
// Returns the distance, 0 when the segment touches or enters the box.
struct SegmentBoxClosest {
  double distance = 0.0;
  double t = 0.0;
  btVector3 point_on_segment{0, 0, 0};
  btVector3 point_on_box{0, 0, 0};
};
SegmentBoxClosest ClosestSegmentBox(const btVector3& a, const btVector3& b, const btVector3& half_extents);

class CapsuleBoxCollisionAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  CapsuleBoxCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                               const btCollisionObjectWrapper* body1, bool swapped);
  ~CapsuleBoxCollisionAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;  // no continuous collision detection, as for Bullet's convex pairs without CCD
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override;

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  btCollisionAlgorithmConstructionInfo ci_;
  btPersistentManifold* manifold_ = nullptr;
  bool own_manifold_ = false;
  bool swapped_;  // body 0 is the box
  btGjkEpaPenetrationDepthSolver penetration_solver_;
  btCollisionAlgorithm* deep_ = nullptr;  // GJK/EPA on the same manifold, made when first needed
};

}  // namespace ringtoss
