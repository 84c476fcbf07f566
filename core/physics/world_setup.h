#pragma once
// Everything besides the scene that a physics world is built with: the settings and the friction
// overrides (the shell's `set timestep`, `set solver ...`, `set control ...`, `set friction`).
// One builder, so the shell's world and each experiment's private world come out the same.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>

#include "core/model/robot_model.h"
#include "core/physics/physics_world.h"
#include "core/scene/scene.h"

namespace ringtoss {

// A body's friction set after the world is built (PhysicsWorld::SetFriction).
struct FrictionOverride {
  double friction = 1.0;
  std::optional<double> spinning_m, rolling_m;
};

struct WorldSetup {
  PhysicsSettings physics;  // time_step_s is used as is
  std::map<SceneBody, FrictionOverride> friction_overrides;
};

// A fresh world (time 0, robot at q, at rest) with the overrides applied. Throws InputError for
// settings out of range.
std::unique_ptr<PhysicsWorld> BuildWorld(const Scene& scene, const RobotModel& robot, const Eigen::VectorXd& q,
                                         const WorldSetup& setup);

}  // namespace ringtoss
