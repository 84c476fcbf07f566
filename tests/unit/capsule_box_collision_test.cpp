// The closed-form capsule-box contact (core/physics/capsule_box_collision.h) against a dense
// sampling of the segment and against Bullet's own GJK on the same pairs.

#include "core/physics/capsule_box_collision.h"

#include <gtest/gtest.h>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace ringtoss {
namespace {

TEST(CapsuleBoxCollisionTest, SegmentBoxDistanceIsTheMinimumOverTheSegment) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int kSamples = 20001;
  for (int trial = 0; trial < 300; ++trial) {
    const btVector3 h(0.05 + 0.5 * std::abs(u(rng)), 0.05 + 0.5 * std::abs(u(rng)), 0.05 + 0.5 * std::abs(u(rng)));
    const btVector3 a(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const btVector3 b = trial % 10 == 0 ? a + btVector3(u(rng), u(rng), 0) : btVector3(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const SegmentBoxClosest c = ClosestSegmentBox(a, b, h);
    double sampled = INFINITY;
    for (int k = 0; k < kSamples; ++k) {
      const btVector3 p = a + (b - a) * (double(k) / (kSamples - 1));
      btVector3 q;
      for (int i = 0; i < 3; ++i) q[i] = std::clamp<double>(p[i], -h[i], h[i]);
      sampled = std::min<double>(sampled, (p - q).length());
    }
    EXPECT_LE(c.distance, sampled + 1e-12) << trial;
    EXPECT_NEAR(c.distance, sampled, 1e-3 * (b - a).length() / (kSamples - 1) * 10 + 1e-9) << trial;
    EXPECT_NEAR((c.point_on_segment - c.point_on_box).length(), c.distance, 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(c.point_on_box[i]), h[i] + 1e-15);
  }
}

TEST(CapsuleBoxCollisionTest, FlatStretchGivesItsMiddle) {
  // A segment lying 0.1 above the top face, overhanging its -x edge: the middle of the part over the face.
  const btVector3 h(0.5, 0.5, 0.5);
  const SegmentBoxClosest c = ClosestSegmentBox(btVector3(-1.0, 0, 0.6), btVector3(0.3, 0, 0.6), h);
  EXPECT_NEAR(c.distance, 0.1, 1e-15);
  EXPECT_NEAR(c.point_on_segment.x(), -0.1, 1e-12);  // middle of [-0.5, 0.3]
}

// One capsule and one box in a collision world, with or without the closed-form algorithm.
struct PairWorld {
  explicit PairWorld(bool closed_form) : dispatcher(&configuration) {
    box_capsule.m_swapped = true;
    if (closed_form) {
      dispatcher.registerCollisionCreateFunc(CAPSULE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, &capsule_box);
      dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CAPSULE_SHAPE_PROXYTYPE, &box_capsule);
    }
    world = std::make_unique<btCollisionWorld>(&dispatcher, &broadphase, &configuration);
  }
  ~PairWorld() {
    if (added) {
      for (btCollisionObject* o : {&first, &second}) world->removeCollisionObject(o);
    }
  }
  // The deepest point after one collision pass: distance, normal on the second object.
  bool Collide(btCollisionShape& a, const btTransform& X_a, btCollisionShape& b, const btTransform& X_b,
               double& distance, btVector3& normal) {
    // Fresh objects every time: a pair keeps the algorithm made for its first shapes.
    if (added) {
      for (btCollisionObject* o : {&first, &second}) world->removeCollisionObject(o);
    }
    first.setCollisionShape(&a);
    first.setWorldTransform(X_a);
    second.setCollisionShape(&b);
    second.setWorldTransform(X_b);
    world->addCollisionObject(&first);
    world->addCollisionObject(&second);
    added = true;
    world->updateAabbs();
    world->performDiscreteCollisionDetection();
    bool found = false;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        if (found && point.getDistance() >= distance) continue;
        found = true;
        distance = point.getDistance();
        // As the normal from the second object towards the first.
        normal = manifold->getBody1() == &second ? point.m_normalWorldOnB : -point.m_normalWorldOnB;
      }
      manifold->clearManifold();
    }
    return found;
  }
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  CapsuleBoxCollisionAlgorithm::CreateFunc capsule_box, box_capsule;
  std::unique_ptr<btCollisionWorld> world;
  btCollisionObject first, second;
  bool added = false;
};

TEST(CapsuleBoxCollisionTest, AgreesWithBulletsGjkNearContact) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PairWorld closed(true), gjk(false);
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    btCapsuleShape capsule(0.03, 0.04);  // the ring's pieces: r = 3 cm
    btBoxShape box(btVector3(0.01, 0.02, 0.005));
    box.setMargin(0.001);
    btTransform X_box;
    X_box.setIdentity();
    btQuaternion turn(btVector3(u(rng), u(rng), u(rng)).normalized(), 3.0 * u(rng));
    // The capsule placed so that its surface is within ±2 mm of the box along a random direction.
    btVector3 direction(u(rng), u(rng), u(rng));
    direction.normalize();
    btTransform X_capsule(turn, direction * (0.05 + 0.02 * u(rng)));
    double d_closed = 0, d_gjk = 0;
    btVector3 n_closed(0, 0, 0), n_gjk(0, 0, 0);
    const bool swap = trial % 2 == 1;
    const bool a = swap ? closed.Collide(box, X_box, capsule, X_capsule, d_closed, n_closed)
                        : closed.Collide(capsule, X_capsule, box, X_box, d_closed, n_closed);
    const bool b = swap ? gjk.Collide(box, X_box, capsule, X_capsule, d_gjk, n_gjk)
                        : gjk.Collide(capsule, X_capsule, box, X_box, d_gjk, n_gjk);
    EXPECT_EQ(a, b) << trial << " " << d_closed << " " << d_gjk << " dir " << direction.x() << " " << direction.y() << " " << direction.z() << " centre " << X_capsule.getOrigin().length();
    if (!a || !b) continue;
    ++compared;
    EXPECT_NEAR(d_closed, d_gjk, 1e-6) << trial;
    EXPECT_GT(n_closed.dot(n_gjk), 1 - 1e-4) << trial;
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
}  // namespace ringtoss
