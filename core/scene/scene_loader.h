#pragma once
// Reads scene files (YAML). Every error names the file, the line and the key:
//   "scenes/bad.yaml:12: ring.minor_radius must be < ring.major_radius (0.12 >= 0.1)"
// Unknown keys, wrong types, missing required keys, non-finite numbers, negative sizes and
// out-of-range values are errors.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace ringtoss {

// A scene and the robot it names. The loader reads the robot's URDF so that joint names in the
// scene (initial positions, acceleration limits) are checked with the scene file's line numbers;
// `robot` already carries the scene's acceleration limits, and the initial positions lie inside
// the joint limits.
struct LoadedScene {
  Scene scene;
  RobotModel robot;
  // "FILE:LINE: warning: ..." for what loads but is doubtful (BuoyancyWarning).
  std::vector<std::string> warnings;
};

// With air on, a thrown body lighter than the air it displaces would float: the message, else
// nullopt. The ring's volume is the round torus's 2π²Rr² (flat and dented rings hold less).
std::optional<std::string> BuoyancyWarning(const Scene& scene);

// Throws SceneError (or ModelError for the URDF it names).
LoadedScene LoadSceneFile(const std::filesystem::path& scene_path);

// Parses scene text. `source_name` names it in messages; relative paths in it (the robot URDF)
// resolve against `base_dir`. Throws SceneError / ModelError.
LoadedScene ParseScene(std::string_view yaml_text, const std::string& source_name,
                 const std::filesystem::path& base_dir);

}  // namespace ringtoss
