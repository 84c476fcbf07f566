#include "core/physics/toss_roles.h"

namespace ringtoss {

TossRoles RolesOf(Game game) {
  switch (game) {
    case Game::kRingOverPeg: return {SceneBody::kRing, SceneBody::kPeg};
    case Game::kPegIntoRing: return {SceneBody::kPeg, SceneBody::kRing};
  }
  return {};
}

}  // namespace ringtoss
