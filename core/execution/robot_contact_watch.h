#pragma once
// Watches a running world for what a robot owner must never see: the robot touching the scene
// (platform, peg or ring target, ground; a link fixed to the world on the ground excepted) or
// itself. Scene contacts come from the world's contacts after every step, with the largest total
// normal force per body; self contact from the planner's collision model on the simulated joint
// positions (the physics world does not collide the arm with itself), every self_check_every_s.

#include <optional>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/physics/physics_world.h"

namespace ringtoss {

struct RobotContactSummary {
  bool scene_contact = false;
  double max_scene_force_N = 0.0;   // the largest total normal force on one body in one step
  double first_scene_time_s = 0.0;  // world time
  std::string first_scene_link, first_scene_body;  // e.g. iiwa_link_4, platform
  bool self_contact = false;
  double first_self_time_s = 0.0;
  std::string first_self_a, first_self_b;
};

class RobotContactWatch {
 public:
  RobotContactWatch(const Scene& scene, const RobotModel& robot, double self_check_every_s = 0.005);
  // After each step of `world`.
  void Observe(const PhysicsWorld& world);
  const RobotContactSummary& summary() const { return summary_; }

 private:
  const RobotModel* robot_;
  Eigen::Isometry3d X_WBase_;
  CollisionModel model_;
  std::vector<SceneBody> bodies_;         // the scene bodies the robot must not touch
  std::vector<std::string> grounded_links_;  // fixed to the world: may touch the ground
  double self_check_every_s_;
  double next_self_check_s_ = -1.0;
  RobotContactSummary summary_;
};

}  // namespace ringtoss
