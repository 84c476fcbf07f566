#include "shell/session.h"

#include <ostream>

#include "core/collision/collision_model.h"
#include "core/collision/motion_clearance.h"
#include "core/text/number_text.h"

#include "core/errors.h"
#include "core/text/file_write.h"

namespace ringtoss::shell {

SceneState& Session::RequireScene() {
  if (!scene) throw InputError("no scene loaded (use 'load SCENE.yaml')");
  return *scene;
}

PhysicsWorld& Session::RequireWorld() {
  if (!world) ResetWorld();
  return *world;
}

WorldSetup Session::CurrentWorldSetup() const {
  return WorldSetup{physics_settings, friction_overrides};
}

void Session::ResetWorld() {
  const SceneState& state = RequireScene();
  world = BuildWorld(state.scene(), state.robot(), state.q(), CurrentWorldSetup());
  // A robot that starts inside the scene is pushed out violently by the first steps: say so.
  const CollisionModel model(state.scene(), state.robot());
  ConfigurationQuery query;
  query.thrown = false;
  const ClearanceEvent e = ConfigurationClearance(model, state.robot(), state.q(), state.scene().robot.X_WBase, query);
  if (e.found() && e.distance_m < 0.0) {
    out << "warning: the robot starts in contact: " << e.name_a << " is " << FixedText(-e.distance_m) << " m inside "
        << e.name_b << "; the first steps will push them apart\n";
  }
}

std::filesystem::path Session::ResolvePath(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal();
  return (base_dir / p).lexically_normal();
}

void Session::WriteOutputFile(const std::string& file, std::string_view text, std::string_view what) const {
  try {
    WriteFileAtomically(ResolvePath(file), text, what);
  } catch (const InputError& e) {
    throw InputError(file, e.message());
  }
}

}  // namespace ringtoss::shell
