#include "shell/script_runner.h"

#include <fstream>
#include <new>

#include "shell/tokenizer.h"

namespace ringtoss::shell {
namespace {

// Restores the session's base folder and depth when a nested run ends, however it ends.
class NestedRun {
 public:
  NestedRun(Session& session, std::filesystem::path base_dir)
      : session_(session), saved_base_dir_(session.base_dir) {
    session_.base_dir = std::move(base_dir);
    ++session_.source_depth;
  }
  ~NestedRun() {
    session_.base_dir = saved_base_dir_;
    --session_.source_depth;
  }
  NestedRun(const NestedRun&) = delete;
  NestedRun& operator=(const NestedRun&) = delete;

 private:
  Session& session_;
  std::filesystem::path saved_base_dir_;
};

}  // namespace

void ExecuteLine(Session& session, std::string_view line) {
  const std::vector<std::string> words = Tokenize(line);
  if (words.empty()) return;
  const MatchedCommand matched = session.commands.Match(words);
  try {
    const Args args = session.commands.Bind(*matched.command, matched.arg_words);
    CommandContext context{session, args};
    matched.command->handler(context);
  } catch (const ScriptError&) {
    throw;  // from a nested script: already located
  } catch (const Error& e) {
    throw InputError(matched.command->name + ": " + e.what());
  }
}

LineRead ReadBoundedLine(std::istream& input, std::string& line, std::size_t max_bytes) {
  line.clear();
  std::streambuf* buffer = input.rdbuf();
  if (!buffer || !input.good()) return LineRead::kEnd;
  bool any = false;
  for (;;) {
    int c = 0;
    try {
      c = buffer->sbumpc();
    } catch (...) {
      input.setstate(std::ios::badbit);
      return LineRead::kEnd;
    }
    if (c == std::char_traits<char>::eof()) {
      input.setstate(std::ios::eofbit);
      return any ? LineRead::kLine : LineRead::kEnd;
    }
    any = true;
    if (c == '\n') return LineRead::kLine;
    if (line.size() >= max_bytes) return LineRead::kTooLong;
    line.push_back(static_cast<char>(c));
  }
}

std::string LineTooLongMessage() {
  return "line longer than " + std::to_string(kMaxLineBytes) + " bytes (not a script?)";
}

void RunStream(Session& session, std::istream& input, const std::string& source_name) {
  std::string line;
  int line_number = 0;
  while (!session.quit_requested) {
    const LineRead read = ReadBoundedLine(input, line);
    if (read == LineRead::kEnd) break;
    ++line_number;
    if (read == LineRead::kTooLong) {
      throw ScriptError(source_name + ":" + std::to_string(line_number), LineTooLongMessage());
    }
    try {
      ExecuteLine(session, line);
      if (!session.out) throw Error("cannot write the output");
    } catch (const ScriptError&) {
      throw;
    } catch (const Error& e) {
      throw ScriptError(source_name + ":" + std::to_string(line_number), e.what());
    } catch (const std::bad_alloc&) {
      throw ScriptError(source_name + ":" + std::to_string(line_number), "out of memory");
    } catch (const std::exception& e) {
      throw ScriptError(source_name + ":" + std::to_string(line_number),
                        std::string("internal error: ") + e.what());
    }
  }
  if (input.bad()) {
    throw ScriptError(source_name + ":" + std::to_string(line_number + 1), "cannot read the input");
  }
}

void RunFile(Session& session, const std::filesystem::path& script_path) {
  if (session.source_depth >= kMaxSourceDepth) {
    throw InputError("scripts nested deeper than " + std::to_string(kMaxSourceDepth) +
                     " levels (does " + script_path.string() + " source itself?)");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(script_path, ec)) {
    throw InputError(script_path.string(), "is a directory, not a script");
  }
  std::ifstream input(script_path);
  if (!input) throw InputError(script_path.string(), "cannot open script file");
  NestedRun nested(session, script_path.parent_path());
  RunStream(session, input, script_path.string());
}

}  // namespace ringtoss::shell
