// The task's roles: which body is thrown and which is its target, for both games, as the table
// says and as a world built from each game's scene uses them.

#include "core/physics/toss_roles.h"

#include <gtest/gtest.h>

#include "core/physics/physics_world.h"
#include "core/scene/scene_state.h"

namespace ringtoss {
namespace {

TEST(TossRolesTest, RingOverPegThrowsTheRingAtThePeg) {
  const TossRoles roles = RolesOf(Game::kRingOverPeg);
  EXPECT_EQ(roles.thrown, SceneBody::kRing);
  EXPECT_EQ(roles.target, SceneBody::kPeg);
}

TEST(TossRolesTest, PegIntoRingThrowsThePegAtTheRing) {
  const TossRoles roles = RolesOf(Game::kPegIntoRing);
  EXPECT_EQ(roles.thrown, SceneBody::kPeg);
  EXPECT_EQ(roles.target, SceneBody::kRing);
}

TEST(TossRolesTest, TheWorldThrowsTheBodyItsGameNames) {
  for (const char* file : {"ring_toss.yaml", "inverted_toss.yaml"}) {
    const SceneState state = SceneState::LoadFile(std::string(RINGTOSS_SOURCE_DIR) + "/scenes/" + file);
    PhysicsWorld world(state.scene(), state.robot(), state.q(), PhysicsSettings{});
    const TossRoles expected = RolesOf(state.scene().game);
    EXPECT_EQ(world.roles().thrown, expected.thrown) << file;
    EXPECT_EQ(world.roles().target, expected.target) << file;
    EXPECT_EQ(world.roles().thrown.name(), ThrownObjectName(state.scene().game)) << file;
    EXPECT_EQ(world.roles().target.name(), TargetObjectName(state.scene().game)) << file;
    // Only the thrown body is free: the thrown state carries a velocity, the static target's ring
    // (peg_into_ring) refuses one.
    BodyState moving = world.body_state(world.roles().thrown);
    moving.v_WB = Eigen::Vector3d(0.1, 0, 0);
    EXPECT_NO_THROW(world.SetBodyState(world.roles().thrown, moving)) << file;
    if (expected.target == SceneBody::kRing) {
      BodyState ring = world.body_state(SceneBody::kRing);
      ring.v_WB = Eigen::Vector3d(0.1, 0, 0);
      EXPECT_THROW(world.SetBodyState(SceneBody::kRing, ring), InputError) << file;
    }
  }
}

}  // namespace
}  // namespace ringtoss
