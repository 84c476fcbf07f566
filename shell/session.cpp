#include "shell/session.h"

#include "core/errors.h"

namespace ringtoss::shell {

SceneState& Session::RequireScene() {
  if (!scene) throw InputError("no scene loaded (use 'load SCENE.yaml')");
  return *scene;
}

PhysicsWorld& Session::RequireWorld() {
  if (!world) ResetWorld();
  return *world;
}

void Session::ResetWorld() {
  const SceneState& state = RequireScene();
  PhysicsSettings settings = physics_settings;
  if (!time_step_overridden) settings.time_step_s = state.scene().time_step_s;
  auto fresh = std::make_unique<PhysicsWorld>(state.scene(), state.robot(), state.q(), settings);
  for (const auto& [body, value] : friction_overrides) {
    fresh->SetFriction(body, value.friction, value.spinning_m, value.rolling_m);
  }
  world = std::move(fresh);
}

std::filesystem::path Session::ResolvePath(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal();
  return (base_dir / p).lexically_normal();
}

}  // namespace ringtoss::shell
