#pragma once
// Tab completion from the command table: command names word by word, then each argument by
// its kind (joint, frame and body names from the loaded scene; file paths; choices; options).
// Pure: the REPL feeds it the text before the cursor.

#include <string>
#include <string_view>
#include <vector>

#include "shell/session.h"

namespace ringtoss::shell {

struct Completion {
  std::size_t word_begin = 0;           // where the word being completed starts in the line
  std::string partial;                  // that word as typed so far (unquoted)
  std::vector<std::string> candidates;  // full replacements for it, sorted, unique
};

Completion Complete(const Session& session, std::string_view line_before_cursor);

// The longest common prefix of the candidates.
std::string CommonPrefix(const std::vector<std::string>& candidates);

}  // namespace ringtoss::shell
