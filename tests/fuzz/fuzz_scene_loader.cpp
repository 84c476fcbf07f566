// Fuzzes the scene loader on arbitrary YAML; relative paths resolve against scenes/ so that a
// valid robot key reaches the URDF parser. Every failure must be a ringtoss::Error.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "core/scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    ringtoss::ParseScene(text, "fuzz.yaml", RINGTOSS_SOURCE_DIR "/scenes");
  } catch (const ringtoss::Error&) {
  }
  return 0;
}
