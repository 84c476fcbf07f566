#include "shell/repl.h"

#include <histedit.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <cerrno>
#include <new>
#include <optional>
#include <string>

#include "shell/completion.h"
#include "shell/history_file.h"
#include "shell/script_runner.h"

namespace ringtoss::shell {
namespace {

constexpr const char* kPrompt = "ringtoss> ";

// Runs one line at the prompt; an error prints and leaves the state unchanged.
void RunPromptLine(Session& session, const std::string& line, std::ostream& err) {
  try {
    ExecuteLine(session, line);
  } catch (const ScriptError& e) {
    session.out.flush();
    err << WithoutControlBytes(e.what()) << "\n";
  } catch (const std::bad_alloc&) {
    session.out.flush();
    err << "error: out of memory (the state is unchanged)\n";
  } catch (const std::exception& e) {
    session.out.flush();
    err << "error: " << WithoutControlBytes(e.what()) << "\n";
  }
  session.out.flush();
}

const char* Prompt(EditLine*) { return kPrompt; }

Session* SessionOf(EditLine* el) {
  void* data = nullptr;
  el_get(el, EL_CLIENTDATA, &data);
  return static_cast<Session*>(data);
}

unsigned char CompleteCommand(EditLine* el, int) {
  Session* session = SessionOf(el);
  const LineInfo* info = el_line(el);
  const std::string before(info->buffer, info->cursor);
  const Completion completion = Complete(*session, before);
  if (completion.candidates.empty()) return CC_ERROR;
  const std::string prefix = CommonPrefix(completion.candidates);
  if (completion.candidates.size() == 1) {
    std::string insert = prefix.substr(completion.partial.size());
    if (prefix.empty() || prefix.back() != '/') insert += ' ';
    el_insertstr(el, insert.c_str());
    return CC_REDISPLAY;
  }
  if (prefix.size() > completion.partial.size()) {
    el_insertstr(el, prefix.substr(completion.partial.size()).c_str());
    return CC_REDISPLAY;
  }
  std::fputc('\n', stdout);
  for (const std::string& candidate : completion.candidates) std::fprintf(stdout, "%s  ", candidate.c_str());
  std::fputc('\n', stdout);
  return CC_REDISPLAY;
}

// Ctrl-C at the prompt abandons the line instead of ending the shell.
void OnInterrupt(int) {}

int RunEditLine(Session& session, std::ostream& err) {
  struct sigaction action = {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);  // no SA_RESTART: el_gets returns on Ctrl-C

  EditLine* el = el_init("ringtoss", stdin, stdout, stderr);
  History* hist = history_init();
  HistEvent event;
  history(hist, &event, H_SETSIZE, 1000);
  history(hist, &event, H_SETUNIQUE, 1);
  const std::filesystem::path history_path = HistoryPath();
  std::optional<HistoryFile> history_file;
  bool history_warned = false;  // an unwritable history is said once, not after every line
  auto warn = [&](const std::string& problem) {
    if (history_warned) return;
    history_warned = true;
    err << "warning: " << problem << " (this session's history is not saved)\n" << std::flush;
  };
  if (!history_path.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(history_path.parent_path(), ec);
    history_file.emplace(history_path);
    std::string problem;
    for (const std::string& entry : history_file->Load(&problem)) history(hist, &event, H_ENTER, entry.c_str());
    if (!problem.empty()) warn(problem);
  }
  std::string last_saved;
  el_set(el, EL_CLIENTDATA, &session);
  el_set(el, EL_PROMPT, Prompt);
  el_set(el, EL_EDITOR, "emacs");
  el_set(el, EL_HIST, history, hist);
  el_set(el, EL_ADDFN, "ringtoss-complete", "complete a command, name or path", CompleteCommand);
  el_set(el, EL_BIND, "^I", "ringtoss-complete", nullptr);
  el_source(el, nullptr);  // the user's ~/.editrc

  session.out << "ringtoss " << RINGTOSS_VERSION << " — type 'help' for commands, 'quit' or Ctrl-D to leave\n"
              << std::flush;
  while (!session.quit_requested) {
    int count = 0;
    const char* raw = el_gets(el, &count);
    if (!raw) {
      if (count == -1 && errno == EINTR) {
        session.out << "\n" << std::flush;
        continue;
      }
      session.out << "\n" << std::flush;
      break;
    }
    std::string line(raw);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    history(hist, &event, H_ENTER, line.c_str());
    if (history_file && line != last_saved) {
      if (const auto problem = history_file->Append(line)) warn(*problem);
      last_saved = line;
    }
    RunPromptLine(session, line, err);
  }
  history_end(hist);
  el_end(el);
  return 0;
}

}  // namespace

std::filesystem::path HistoryPath() {
  if (const char* explicit_path = std::getenv("RINGTOSS_HISTORY"); explicit_path && *explicit_path) {
    return explicit_path;
  }
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state) {
    return std::filesystem::path(state) / "ringtoss" / "history";
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return std::filesystem::path(home) / ".local" / "state" / "ringtoss" / "history";
  }
  return {};
}

int RunRepl(Session& session, bool terminal, std::istream& in, std::ostream& err) {
  session.interactive = true;
  if (terminal) return RunEditLine(session, err);
  std::string line;
  while (!session.quit_requested) {
    session.out << kPrompt << std::flush;
    const LineRead read = ReadBoundedLine(in, line);
    if (read == LineRead::kEnd) {
      session.out << "\n";
      break;
    }
    if (read == LineRead::kTooLong) {
      // Not a person typing (a binary file, /dev/zero): stop rather than read on without end.
      session.out.flush();
      err << "error: " << LineTooLongMessage() << "; stopped reading\n";
      break;
    }
    RunPromptLine(session, line, err);
  }
  return 0;
}

}  // namespace ringtoss::shell
