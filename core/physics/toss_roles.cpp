#include "core/physics/toss_roles.h"

namespace ringtoss {

TossRoles RolesOf(Game game) {
  switch (game) {
    case Game::kRingOverPeg: return {SceneBody::kRing, SceneBody::kPeg};
    case Game::kPegIntoRing: return {SceneBody::kPeg, SceneBody::kRing};
  }
  return {};
}

AirBody ThrownAirBody(const Scene& scene, const TossRoles& roles, const RingShapeOptions& ring_options) {
  return roles.thrown == SceneBody::kPeg ? PegAirBody(scene.peg) : RingAirBody(scene.ring, ring_options);
}

}  // namespace ringtoss
