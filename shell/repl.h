#pragma once
// The interactive prompt: libedit line editing, history and tab completion on a terminal;
// a plain prompt-and-read loop otherwise (--interactive on a pipe).

#include <filesystem>
#include <istream>

#include "shell/session.h"

namespace ringtoss::shell {

// Where the history lives: $RINGTOSS_HISTORY, else $XDG_STATE_HOME/ringtoss/history,
// else ~/.local/state/ringtoss/history. Empty when none can be formed.
std::filesystem::path HistoryPath();

// Reads commands until quit or end of input; errors print on `err` and the loop goes on.
// On a terminal it reads and writes the process's own stdin/stdout (libedit); otherwise `in`
// and session.out. Returns the exit status (0).
int RunRepl(Session& session, bool terminal, std::istream& in, std::ostream& err);

}  // namespace ringtoss::shell
