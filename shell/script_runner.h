#pragma once
// Runs command lines: one at a time, from a script file or stream (one command per line,
// '#' comments, blank lines skipped), with `source` nesting. The first failing line of a
// script stops it with a ScriptError that carries that line's FILE:LINE.

#include <filesystem>
#include <istream>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "core/text/quote_text.h"
#include "shell/session.h"

namespace ringtoss::shell {

// A failed line inside a script, already located: what() is "FILE:LINE: error: MESSAGE".
class ScriptError : public Error {
 public:
  ScriptError(const std::string& where, const std::string& message)
      : Error(WithoutControlBytes(where + ": error: " + message)) {}
};

inline constexpr int kMaxSourceDepth = 16;
// A command line longer than this is not a script line (a binary file, /dev/zero): an error
// instead of reading on without end.
inline constexpr std::size_t kMaxLineBytes = 1 << 16;

enum class LineRead { kLine, kEnd, kTooLong };
// Reads one line (without its '\n') of at most max_bytes, reading no further on a longer one.
// Sets badbit and returns kEnd when the stream fails.
LineRead ReadBoundedLine(std::istream& input, std::string& line, std::size_t max_bytes = kMaxLineBytes);
// The error for a kTooLong line.
std::string LineTooLongMessage();

// Runs one command line. Throws ringtoss::Error (InputError, ...) on failure; the state is unchanged.
void ExecuteLine(Session& session, std::string_view line);

// Runs every line of `input`, named `source_name` in messages; stops at the first error
// (throws ScriptError) or at `quit`.
void RunStream(Session& session, std::istream& input, const std::string& source_name);

// Opens and runs a script file; relative paths inside it resolve against its folder.
void RunFile(Session& session, const std::filesystem::path& script_path);

}  // namespace ringtoss::shell
