#include "core/physics/world_setup.h"

namespace ringtoss {

std::unique_ptr<PhysicsWorld> BuildWorld(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q,
                                         const WorldSetup& setup) {
  auto world = std::make_unique<PhysicsWorld>(scene, robot, q, setup.physics);
  for (const auto& [body, value] : setup.friction_overrides) {
    world->SetFriction(body, value.friction, value.spinning_m, value.rolling_m);
  }
  return world;
}

}  // namespace ringtoss
