// show collisions: the planner's collision model (bodies, allowed pairs, what is checked).

#include <ostream>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

const char* RoleName(const CollisionBody& b) {
  switch (b.role) {
    case CollisionRole::kRobotLink: return b.world_fixed ? "robot link (fixed to the world)" : "robot link";
    case CollisionRole::kThrown: return "thrown (held from the close to the release)";
    case CollisionRole::kStatic: return "static";
    case CollisionRole::kGround: return "ground (half-space)";
  }
  return "";
}

void ShowCollisions(CommandContext& c) {
  const SceneState& state = c.session.RequireScene();
  const CollisionModel model(state.scene(), state.robot());
  std::ostream& out = c.session.out;
  const auto& bodies = model.bodies();
  std::size_t width = 0;
  for (const CollisionBody& b : bodies) width = std::max(width, b.name.size());
  out << "bodies: " << bodies.size() << "\n";
  for (const CollisionBody& b : bodies) {
    out << "  " << Pad(b.name, width) << "  " << RoleName(b);
    if (b.role != CollisionRole::kGround) out << ", bounding radius " << Fixed(b.bound_radius_m, 4) << " m";
    out << "\n";
  }
  out << "allowed pairs: " << model.allowed_pairs().size() << "\n";
  for (const AllowedPair& p : model.allowed_pairs()) {
    out << "  " << Pad(bodies[p.a].name, width) << "  " << Pad(bodies[p.b].name, width) << "  " << p.why << "\n";
  }
  // The checks at the scene's joint positions: the closest pair now.
  const ClearanceEvent now = ConfigurationClearance(model, state.robot(), state.q(), state.scene().robot.X_WBase);
  out << "clearance_now_m: ";
  if (now.found()) {
    out << Fixed(now.distance_m) << " between " << now.name_a << " and " << now.name_b << "\n";
  } else {
    out << "none (no pair)\n";
  }
  out << "min_clearance_m: " << Fixed(state.scene().min_clearance_m) << " (scene planning.min_clearance; plan "
      << "--min-clearance M)\n";
}

}  // namespace

void RegisterCollisionCommands(CommandTable& table) {
  table.Add({.name = "show collisions",
             .summary = "the planner's collision model: bodies, allowed pairs, the closest pair now",
             .help = "The bodies the planner checks every plan against (plan, show plan's clearance_m lines):\n"
                     "each robot link with URDF collision shapes, the thrown object (at its scene pose until\n"
                     "grasped, then in the hand until the release; the fingers may touch it from the close),\n"
                     "the platform, the target and the ground. Allowed pairs are never checked: links\n"
                     "rigidly attached or adjacent (one joint apart, fixed joints merged), links touching at\n"
                     "q = 0 in the URDF, and links fixed to the world against the ground. clearance_now_m is\n"
                     "the closest checked pair at the current joint positions (negative: penetrating).\n"
                     "Distances are Bullet's GJK/EPA on the URDF primitives and the ring's capsules.",
             .handler = ShowCollisions});
}

}  // namespace ringtoss::shell
