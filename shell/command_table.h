#pragma once
// The command table: every shell command is one registration (name, argument spec, one-line
// summary, long help, handler). Parsing, `help` and tab completion all come from this table.
// A command's name may have several words ("set joint", "show"); a line names the command with
// the longest matching prefix of its words.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ringtoss::shell {

struct Session;

// What a word may be. Joint/frame/body/path kinds are words the handler checks against the scene;
// the kind tells completion what to offer.
enum class ArgKind {
  kNumber,   // a finite decimal number
  kInteger,  // a whole number
  kWord,     // any word
  kChoice,   // one of ArgSpec::choices
  kJoint,    // a movable joint of the robot
  kFrame,    // a link (frame) of the robot
  kBody,     // a scene body: robot, ring, peg, platform, ground, or a scene object
  kPath,     // a file path
  kCommand,  // a command name (for help)
};

struct ArgSpec {
  std::string name;  // shown in usage: X, FRAME, ...
  ArgKind kind = ArgKind::kWord;
  bool optional = false;
  bool repeated = false;  // takes every remaining word (at least one unless optional)
  std::vector<std::string> choices{};
  // Optional arguments sharing a group are given all together or not at all (e.g. R P Y).
  std::string group{};
};

// A named option: "--seed VALUE" or a flag "--apply".
struct OptionSpec {
  std::string name;  // with the dashes: "--seed"
  bool takes_value = true;
  ArgKind kind = ArgKind::kWord;
  std::string value_name{};  // shown in usage
  std::vector<std::string> choices{};
  int value_count = 1;  // words taken after the name ("--distance MIN MAX STEPS": 3); no "=" then
};

// The arguments of one command line, bound to the command's spec.
class Args {
 public:
  bool has(std::string_view name) const;  // a positional argument or option was given
  const std::string& word(std::string_view name) const;
  double number(std::string_view name) const;
  long long integer(std::string_view name) const;
  // Every word bound to a repeated argument (empty if it was optional and absent).
  const std::vector<std::string>& words(std::string_view name) const;
  std::vector<double> numbers(std::string_view name) const;
  bool flag(std::string_view option_name) const { return has(option_name); }

 private:
  friend class CommandTable;
  std::map<std::string, std::vector<std::string>, std::less<>> values_;
  std::map<std::string, std::vector<double>, std::less<>> numbers_;
};

struct CommandContext {
  Session& session;
  const Args& args;
};

struct Command {
  std::string name;
  std::vector<ArgSpec> args{};
  std::vector<OptionSpec> options{};
  std::string summary{};  // one line, for `help`
  std::string help{};     // long help, for `help NAME`
  std::function<void(CommandContext&)> handler{};
  // Replaces the generated usage where the spec cannot say it (e.g. keyword-value pairs).
  std::string usage{};

  std::string Usage() const;
  int name_words() const;
};

// A command matched on a line, with the words that follow its name.
struct MatchedCommand {
  const Command* command = nullptr;
  std::vector<std::string> arg_words;
};

class CommandTable {
 public:
  // Throws std::logic_error on a duplicate name (a programming error, caught by the tests).
  void Add(Command command);

  const std::vector<Command>& commands() const { return commands_; }
  const Command* Find(std::string_view name) const;
  // Commands whose name starts with these words (e.g. every "set ..." for {"set"}).
  std::vector<const Command*> WithPrefix(const std::vector<std::string>& words) const;

  // Longest-prefix match of `words` against command names. Throws InputError for an unknown
  // or incomplete command, naming the candidates.
  MatchedCommand Match(const std::vector<std::string>& words) const;

  // Binds the words to the command's spec; throws InputError ("expected ..., got ...").
  Args Bind(const Command& command, const std::vector<std::string>& arg_words) const;

 private:
  // An argument's choices, with the next words of longer commands when it is the first argument.
  std::vector<std::string> ChoicesAsSeen(const Command& command, const ArgSpec& spec) const;

  std::vector<Command> commands_;  // sorted by name
};

// Strict number parsing: the whole word, finite. nullopt otherwise.
std::optional<double> ParseNumber(std::string_view word);
std::optional<long long> ParseInteger(std::string_view word);

// The command table with every command of the shell registered.
CommandTable BuildCommandTable();

}  // namespace ringtoss::shell
