#include "shell/session.h"

#include "core/errors.h"

namespace ringtoss::shell {

SceneState& Session::RequireScene() {
  if (!scene) throw InputError("no scene loaded (use 'load SCENE.yaml')");
  return *scene;
}

std::filesystem::path Session::ResolvePath(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal();
  return (base_dir / p).lexically_normal();
}

}  // namespace ringtoss::shell
