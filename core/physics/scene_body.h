#pragma once
// The scene's bodies as the physics world and its users name them.

#include <string>

namespace ringtoss {

enum class SceneBody { kRobot, kRing, kPeg, kPlatform, kGround };
const char* SceneBodyName(SceneBody body);
// Throws InputError for an unknown name (robot, ring, peg, platform, ground).
SceneBody ParseSceneBody(const std::string& name);

}  // namespace ringtoss
