#pragma once
// The task's roles in the scene's bodies.

#include "core/physics/air_wrench.h"
#include "core/physics/ring_shape.h"
#include "core/physics/scene_body.h"
#include "core/scene/scene.h"

namespace ringtoss {

// Which body the robot throws (a free body) and which one it should land on (static), by the
// scene's game: the ring over the peg, or the peg into the ring. Every game branch of the world
// and of stepping until a landing is in this file.
struct TossRoles {
  SceneBody thrown = SceneBody::kRing;
  SceneBody target = SceneBody::kPeg;
};
TossRoles RolesOf(Game game);

// The thrown body as the air sees it (its pieces as the world collides them).
AirBody ThrownAirBody(const Scene& scene, const TossRoles& roles, const RingShapeOptions& ring_options);

}  // namespace ringtoss
