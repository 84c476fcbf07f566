#pragma once
// The task's roles in the scene's bodies.

#include "core/physics/scene_body.h"
#include "core/scene/scene.h"

namespace ringtoss {

// Which body the robot throws and which one it should land on, by the scene's game: the ring
// over the (static) peg, or the peg into the (static) ring. Every game branch of the world and
// of stepping until a landing is this one table.
struct TossRoles {
  SceneBody thrown = SceneBody::kRing;
  SceneBody target = SceneBody::kPeg;
};
TossRoles RolesOf(Game game);

}  // namespace ringtoss
