#pragma once
// The command line: ringtoss [SCENE.yaml] [SCRIPT.rts ...] [-c COMMAND]... [-f SCRIPT]...
//                            [--batch|--interactive] [--help] [--version]

#include <iosfwd>

namespace ringtoss::shell {

// `terminal`: stdin and stdout are both terminals. Returns the exit status:
// 0 on success, 1 on the first error in batch mode or on a bad command line.
int RunMain(int argc, const char* const* argv, bool terminal, std::istream& in, std::ostream& out,
            std::ostream& err);

}  // namespace ringtoss::shell
