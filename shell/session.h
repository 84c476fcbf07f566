#pragma once
// What one run of the shell works on: the scene state, the command table, where output goes,
// and where relative paths resolve.

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>

#include "core/scene/scene_state.h"
#include "shell/command_table.h"

namespace ringtoss::shell {

struct Session {
  Session(const CommandTable& table, std::ostream& output) : commands(table), out(output) {}

  const CommandTable& commands;
  std::ostream& out;
  std::unique_ptr<SceneState> scene;  // null until a scene is loaded
  // Relative paths in commands resolve against the folder of the file being run (empty: cwd).
  std::filesystem::path base_dir;
  int source_depth = 0;
  bool interactive = false;
  bool quit_requested = false;

  // Throws InputError when no scene is loaded.
  SceneState& RequireScene();
  std::filesystem::path ResolvePath(const std::string& path) const;
};

}  // namespace ringtoss::shell
