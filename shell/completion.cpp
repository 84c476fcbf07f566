#include "shell/completion.h"

#include <algorithm>
#include <filesystem>

#include "shell/tokenizer.h"

namespace ringtoss::shell {
namespace {

std::vector<std::string> NameWords(const std::string& name) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i <= name.size()) {
    const std::size_t j = std::min(name.find(' ', i), name.size());
    if (j > i) words.push_back(name.substr(i, j - i));
    i = j + 1;
  }
  return words;
}

std::vector<std::string> PathCandidates(const Session& session, const std::string& partial) {
  namespace fs = std::filesystem;
  const std::size_t slash = partial.rfind('/');
  const std::string dir_text = slash == std::string::npos ? "" : partial.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? partial : partial.substr(slash + 1);
  fs::path dir = dir_text.empty() ? fs::path(".") : fs::path(dir_text);
  if (dir.is_relative() && !session.base_dir.empty()) dir = session.base_dir / dir;
  std::vector<std::string> found;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(base, 0) != 0 || (name[0] == '.' && (base.empty() || base[0] != '.'))) continue;
    std::error_code type_ec;
    found.push_back(dir_text + name + (it->is_directory(type_ec) ? "/" : ""));
  }
  return found;
}

std::vector<std::string> ArgCandidates(const Session& session, const ArgSpec& spec, const std::string& partial) {
  switch (spec.kind) {
    case ArgKind::kChoice: return spec.choices;
    case ArgKind::kJoint:
      return session.scene ? session.scene->robot().position_names() : std::vector<std::string>{};
    case ArgKind::kFrame: {
      std::vector<std::string> names;
      if (session.scene) {
        for (const Link& link : session.scene->robot().links()) names.push_back(link.name);
      }
      return names;
    }
    case ArgKind::kBody: {
      std::vector<std::string> names = {"robot", "ring", "peg", "platform", "ground"};
      if (session.scene) {
        for (const ObjectSpec& object : session.scene->scene().objects) names.push_back(object.name);
      }
      return names;
    }
    case ArgKind::kPath: return PathCandidates(session, partial);
    case ArgKind::kCommand: {
      std::vector<std::string> names;
      for (const Command& command : session.commands.commands()) names.push_back(NameWords(command.name)[0]);
      return names;
    }
    default: return {};
  }
}

}  // namespace

Completion Complete(const Session& session, std::string_view line) {
  const Tokenized tokens = TokenizeLenient(line);
  Completion result;
  std::vector<std::string> before;
  for (const Word& word : tokens.words) before.push_back(word.text);
  if (tokens.trailing_space || tokens.words.empty()) {
    result.word_begin = line.size();
  } else {
    result.word_begin = tokens.words.back().begin;
    result.partial = before.back();
    before.pop_back();
  }

  std::vector<std::string> candidates;
  // The command whose whole name the finished words start with (the longest), if any.
  const Command* command = nullptr;
  std::size_t command_words = 0;
  for (const Command& c : session.commands.commands()) {
    const auto name = NameWords(c.name);
    if (name.size() <= before.size() && name.size() > command_words &&
        std::equal(name.begin(), name.end(), before.begin())) {
      command = &c;
      command_words = name.size();
    }
  }
  // Next words of longer command names ("set" -> joint, joints, ring, ...).
  for (const Command& c : session.commands.commands()) {
    const auto name = NameWords(c.name);
    if (name.size() > before.size() && std::equal(before.begin(), before.end(), name.begin())) {
      candidates.push_back(name[before.size()]);
    }
  }
  if (command) {
    if (result.partial.rfind("--", 0) == 0) {
      for (const OptionSpec& option : command->options) candidates.push_back(option.name);
    } else {
      // Positional index, skipping options and their values.
      std::size_t index = 0;
      for (std::size_t i = command_words; i < before.size(); ++i) {
        const auto option = std::find_if(command->options.begin(), command->options.end(),
                                         [&](const OptionSpec& o) { return o.name == before[i]; });
        if (option != command->options.end()) {
          if (option->takes_value) i += static_cast<std::size_t>(option->value_count);
          continue;
        }
        ++index;
      }
      const std::vector<ArgSpec>& specs = command->args;
      if (!specs.empty()) {
        const ArgSpec* spec = nullptr;
        if (index < specs.size()) {
          spec = &specs[index];
        } else if (specs.back().repeated) {
          spec = &specs.back();
        }
        // An optional argument may be skipped: offer the next one's words too.
        for (std::size_t k = spec ? static_cast<std::size_t>(spec - specs.data()) : specs.size(); k < specs.size();
             ++k) {
          if (specs[k].kind == ArgKind::kCommand) {
            // A command name of several words ("help set "): the words that may follow those typed.
            const std::vector<std::string> typed(before.begin() + static_cast<std::ptrdiff_t>(command_words), before.end());
            for (const Command& c : session.commands.commands()) {
              const auto name = NameWords(c.name);
              if (name.size() > typed.size() && std::equal(typed.begin(), typed.end(), name.begin())) {
                candidates.push_back(name[typed.size()]);
              }
            }
            break;
          }
          const auto more = ArgCandidates(session, specs[k], result.partial);
          candidates.insert(candidates.end(), more.begin(), more.end());
          if (!specs[k].optional) break;
        }
      }
      // An option value being typed: offer its choices.
      if (before.size() > command_words) {
        const auto option = std::find_if(command->options.begin(), command->options.end(),
                                         [&](const OptionSpec& o) { return o.name == before.back(); });
        if (option != command->options.end() && option->takes_value) candidates = option->choices;
      }
    }
  }
  for (const std::string& candidate : candidates) {
    if (candidate.rfind(result.partial, 0) == 0) result.candidates.push_back(candidate);
  }
  std::sort(result.candidates.begin(), result.candidates.end());
  result.candidates.erase(std::unique(result.candidates.begin(), result.candidates.end()), result.candidates.end());
  return result;
}

std::string CommonPrefix(const std::vector<std::string>& candidates) {
  if (candidates.empty()) return "";
  std::string prefix = candidates.front();
  for (const std::string& candidate : candidates) {
    std::size_t n = 0;
    while (n < prefix.size() && n < candidate.size() && prefix[n] == candidate[n]) ++n;
    prefix.resize(n);
  }
  return prefix;
}

}  // namespace ringtoss::shell
