// Fuzzes the command line path: tokenizer, command matching, argument binding and the handlers,
// on a session with the default scene loaded. Every failure must be a ringtoss::Error.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "shell/command_table.h"
#include "shell/script_runner.h"
#include "shell/session.h"
#include "shell/tokenizer.h"

namespace {

struct Fixture {
  ringtoss::shell::CommandTable table = ringtoss::shell::BuildCommandTable();
  std::ostringstream out;
  ringtoss::shell::Session session{table, out};
  Fixture() { ringtoss::shell::ExecuteLine(session, "load " RINGTOSS_SOURCE_DIR "/scenes/ring_toss.yaml"); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fixture;  // loaded once: the robot model is the expensive part
  const std::string line(reinterpret_cast<const char*>(data), size);
  try {
    const auto words = ringtoss::shell::Tokenize(line);
    // Commands that open files would let the fuzzer wander the filesystem (or block on a FIFO).
    if (!words.empty() && (words[0] == "load" || words[0] == "source")) return 0;
    ringtoss::shell::ExecuteLine(fixture.session, line);
  } catch (const ringtoss::Error&) {
  }
  fixture.session.quit_requested = false;
  fixture.out.str("");
  return 0;
}
