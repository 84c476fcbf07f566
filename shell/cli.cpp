#include "shell/cli.h"

#include <cstring>
#include <istream>
#include <new>
#include <ostream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/scene/scene_loader.h"
#include "core/scene/scene_state.h"
#include "core/text/quote_text.h"
#include "shell/repl.h"
#include "shell/script_runner.h"
#include "shell/stdout_buffer.h"

namespace ringtoss::shell {
namespace {

constexpr const char* kUsage =
    "usage: ringtoss [SCENE.yaml] [SCRIPT.rts ...] [-c COMMAND]... [-f SCRIPT]...\n"
    "                [--batch|--interactive] [--help] [--version]\n"
    "\n"
    "A shell around a ring-tossing scene: a KUKA iiwa 14 with a WSG 50 gripper, a torus ring,\n"
    "a platform and a peg. SCENE.yaml (the one argument ending in .yaml or .yml) is loaded\n"
    "first; then each SCRIPT and -c COMMAND runs in the order given. With none of them, the\n"
    "shell reads commands from standard input: interactively (prompt, line editing, history,\n"
    "tab completion) when stdin and stdout are terminals, as a batch script otherwise.\n"
    "\n"
    "  -c COMMAND     run one command (repeatable)\n"
    "  -f SCRIPT      run a script file, whatever its name (repeatable)\n"
    "  --batch        never prompt, even on a terminal; the first error exits with status 1\n"
    "  --interactive  prompt after the scripts and commands have run (errors do not exit)\n"
    "  --help         print this help\n"
    "  --version      print the version\n"
    "\n"
    "In batch mode the first error prints FILE:LINE: error: MESSAGE on stderr and exits 1.\n"
    "History: $RINGTOSS_HISTORY, else $XDG_STATE_HOME/ringtoss/history, else\n"
    "~/.local/state/ringtoss/history. Type 'help' at the prompt for the commands.\n";

struct Step {
  enum class Kind { kScript, kCommand } kind;
  std::string text;
  int ordinal = 0;  // for -c: which -c it was (1-based)
};

struct Options {
  std::string scene;
  std::vector<Step> steps;
  bool batch = false;
  bool interactive = false;
  bool help = false;
  bool version = false;
};

bool IsSceneFile(const std::string& arg) {
  auto ends_with = [&](const char* suffix) {
    const std::string s(suffix);
    return arg.size() >= s.size() && arg.compare(arg.size() - s.size(), s.size(), s) == 0;
  };
  return ends_with(".yaml") || ends_with(".yml");
}

Options ParseArgs(int argc, const char* const* argv) {
  Options options;
  int command_count = 0;
  bool only_files = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!only_files && (arg == "-c" || arg == "-f")) {
      if (i + 1 >= argc) throw InputError("option " + arg + " needs " + (arg == "-c" ? "a COMMAND" : "a SCRIPT"));
      if (arg == "-c") {
        options.steps.push_back({Step::Kind::kCommand, argv[++i], ++command_count});
      } else {
        options.steps.push_back({Step::Kind::kScript, argv[++i], 0});
      }
    } else if (!only_files && arg == "--batch") {
      options.batch = true;
    } else if (!only_files && arg == "--interactive") {
      options.interactive = true;
    } else if (!only_files && (arg == "--help" || arg == "-h")) {
      options.help = true;
    } else if (!only_files && arg == "--version") {
      options.version = true;
    } else if (!only_files && arg == "--") {
      only_files = true;
    } else if (!only_files && arg.size() > 1 && arg[0] == '-') {
      throw InputError("unknown option " + QuotedWord(arg) + " (see ringtoss --help)");
    } else if (IsSceneFile(arg)) {
      if (!options.scene.empty()) {
        throw InputError("two scene files given (" + QuotedWord(options.scene) + " and " + QuotedWord(arg) + "); load one, or use -c 'load FILE'");
      }
      options.scene = arg;
    } else {
      options.steps.push_back({Step::Kind::kScript, arg, 0});
    }
  }
  if (options.batch && options.interactive) throw InputError("--batch and --interactive exclude each other");
  return options;
}

// Prints an error in the FILE:LINE: error: MESSAGE form.
void Report(std::ostream& out, std::ostream& err, const std::string& where, const Error& e) {
  out.flush();
  // Messages quote what files and commands held: never pass a terminal escape on.
  if (dynamic_cast<const ScriptError*>(&e)) {
    err << WithoutControlBytes(e.what()) << "\n";
    return;
  }
  const auto* input = dynamic_cast<const InputError*>(&e);
  if (where.empty() && input && !input->where().empty()) {
    // A file error of its own (a scene file on the command line): FILE:LINE: error: MESSAGE.
    err << WithoutControlBytes(input->where() + ": error: " + input->message()) << "\n";
  } else {
    err << WithoutControlBytes((where.empty() ? "" : where + ": ") + "error: " + e.what()) << "\n";
  }
}

}  // namespace

namespace {

int RunMainUnchecked(int argc, const char* const* argv, bool terminal, std::istream& in, std::ostream& out,
                     std::ostream& err) {
  Options options;
  try {
    options = ParseArgs(argc, argv);
  } catch (const Error& e) {
    err << "ringtoss: error: " << e.what() << "\n";
    return 1;
  }
  if (options.help) {
    out << kUsage;
    return 0;
  }
  if (options.version) {
    out << "ringtoss " << RINGTOSS_VERSION << "\n";
    return 0;
  }

  const CommandTable table = BuildCommandTable();
  Session session(table, out);
  const bool interactive_errors = options.interactive;
  try {
    if (!options.scene.empty()) {
      try {
        LoadedScene file = LoadSceneFile(options.scene);
        const std::vector<std::string> warnings = std::move(file.warnings);
        session.scene = std::make_unique<SceneState>(std::move(file));
        // As `load` prints them: on the session's output.
        for (const std::string& warning : warnings) out << WithoutControlBytes(warning) << "\n";
      } catch (const Error& e) {
        Report(out, err, "", e);
        if (!interactive_errors) return 1;
      }
    }
    for (const Step& step : options.steps) {
      if (session.quit_requested) break;
      try {
        if (step.kind == Step::Kind::kScript) {
          RunFile(session, step.text);
        } else {
          ExecuteLine(session, step.text);
        }
      } catch (const Error& e) {
        Report(out, err, step.kind == Step::Kind::kCommand ? "-c:" + std::to_string(step.ordinal) : "", e);
        if (!interactive_errors) return 1;
      }
    }
    out.flush();
    if (session.quit_requested) return 0;
    const bool read_stdin = options.steps.empty() || options.interactive;
    if (!read_stdin) return 0;
    if (options.interactive || (terminal && !options.batch)) return RunRepl(session, terminal, in, err);
    RunStream(session, in, "<stdin>");
    out.flush();
    return 0;
  } catch (const Error& e) {
    Report(out, err, "", e);
    return 1;
  } catch (const std::bad_alloc&) {
    out.flush();
    err << "ringtoss: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    out.flush();
    err << "ringtoss: error: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int RunMain(int argc, const char* const* argv, bool terminal, std::istream& in, std::ostream& out,
            std::ostream& err) {
  const int status = RunMainUnchecked(argc, argv, terminal, in, out, err);
  // Output that could not be written is a failure, not a success with nothing to show.
  out.flush();
  if (!out) {
    const auto* buffer = dynamic_cast<const StdoutBuffer*>(out.rdbuf());
    const int error = buffer ? buffer->error() : 0;
    err << "ringtoss: error: cannot write standard output" << (error != 0 ? std::string(": ") + std::strerror(error) : "")
        << "\n";
    return 1;
  }
  return status;
}

}  // namespace ringtoss::shell
