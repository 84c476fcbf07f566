#pragma once
// An extra object of the scene (scene key `objects`): a box, cylinder or sphere, static (no mass)
// or a free rigid body. Its frame is at the shape's centre (its centre of mass), a cylinder's z
// along its axis. The physics world collides it, and the planner keeps the robot clear of it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "core/model/robot_model.h"

namespace ringtoss {

struct ObjectSpec {
  std::string name;
  CollisionShape shape;  // box, cylinder or sphere; its X_LS is the identity
  double mass_kg = 0.0;  // 0: static
  double friction = 1.0;
  Eigen::Isometry3d X_WObject = Eigen::Isometry3d::Identity();
  bool is_free() const { return mass_kg > 0.0; }
};

// The solid object's principal moments of inertia about its centre, along its frame's axes (kg·m²).
Eigen::Vector3d ObjectPrincipalInertia(const ObjectSpec& object);

// Names the scene's own bodies take; an object may not use them.
inline constexpr const char* kReservedBodyNames[] = {"robot", "ring", "peg", "platform", "ground"};

}  // namespace ringtoss
