#include "core/execution/robot_contact_watch.h"

#include <algorithm>

#include "core/collision/motion_clearance.h"

namespace ringtoss {

RobotContactWatch::RobotContactWatch(const Scene& scene, const RobotModel& robot, double self_check_every_s)
    : robot_(&robot), X_WBase_(scene.robot.X_WBase), model_(scene, robot), self_check_every_s_(self_check_every_s) {
  const SceneBody thrown = RolesOf(scene.game).thrown;
  for (const SceneBody& b : {SceneBody::kRing, SceneBody::kPeg, SceneBody::kPlatform, SceneBody::kGround}) {
    if (b != thrown && (b != SceneBody::kGround || scene.ground.enabled)) bodies_.push_back(b);
  }
  for (const ObjectSpec& object : scene.objects) bodies_.push_back(SceneBody(object.name));
  for (int b : model_.robot_bodies()) {
    if (model_.bodies()[b].world_fixed) grounded_links_.push_back(model_.bodies()[b].name);
  }
}

void RobotContactWatch::Observe(const PhysicsWorld& world) {
  for (const SceneBody& body : bodies_) {
    if (!world.Touches(SceneBody::kRobot, body)) continue;
    const std::string& name = body.name();
    double force_N = 0.0;
    std::string first_link;
    for (const ContactReport& c : world.Contacts(SceneBody::kRobot)) {
      const bool robot_a = c.body_a == "robot";
      const std::string& other = robot_a ? c.body_b : c.body_a;
      const std::string& link = robot_a ? c.link_a : c.link_b;
      if (other != name) continue;
      if (body == SceneBody::kGround &&
          std::find(grounded_links_.begin(), grounded_links_.end(), link) != grounded_links_.end()) {
        continue;
      }
      if (c.distance_m > 1e-4) continue;  // a speculative point, not a touch (PhysicsWorld::Touches)
      force_N += c.normal_force_N;
      if (first_link.empty()) first_link = link;
    }
    if (first_link.empty()) continue;
    summary_.max_scene_force_N = std::max(summary_.max_scene_force_N, force_N);
    if (!summary_.scene_contact) {
      summary_.scene_contact = true;
      summary_.first_scene_time_s = world.time_s();
      summary_.first_scene_link = first_link;
      summary_.first_scene_body = name;
    }
  }
  if (summary_.self_contact || world.time_s() < next_self_check_s_ - 1e-12) return;
  next_self_check_s_ = world.time_s() + self_check_every_s_;
  ConfigurationQuery query;
  query.scene = false;
  query.thrown = false;
  query.stop_below_m = 0.0;
  const ClearanceEvent e = ConfigurationClearance(model_, *robot_, world.q(), X_WBase_, query);
  if (e.found() && e.distance_m < 0.0) {
    summary_.self_contact = true;
    summary_.first_self_time_s = world.time_s();
    summary_.first_self_a = e.name_a;
    summary_.first_self_b = e.name_b;
  }
}

}  // namespace ringtoss
