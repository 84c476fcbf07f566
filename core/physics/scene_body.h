#pragma once
// A body of the physics world by its name: the robot, the ring, the peg, the platform, the ground,
// or one of the scene's objects (scene key `objects`). A value: two bodies are the same when
// their names are; whether the world has it is the world's to say (PhysicsWorld::FindBody).

#include <compare>
#include <string>
#include <utility>

namespace ringtoss {

class SceneBody {
 public:
  explicit SceneBody(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }
  friend bool operator==(const SceneBody&, const SceneBody&) = default;
  friend auto operator<=>(const SceneBody&, const SceneBody&) = default;

  // The bodies every scene has (the ground unless ground.enabled is false).
  static const SceneBody kRobot, kRing, kPeg, kPlatform, kGround;

 private:
  std::string name_;
};

inline const SceneBody SceneBody::kRobot{"robot"};
inline const SceneBody SceneBody::kRing{"ring"};
inline const SceneBody SceneBody::kPeg{"peg"};
inline const SceneBody SceneBody::kPlatform{"platform"};
inline const SceneBody SceneBody::kGround{"ground"};

}  // namespace ringtoss
