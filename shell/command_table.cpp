#include "shell/command_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "core/errors.h"
#include "core/text/closest_word.h"
#include "core/text/quote_text.h"

namespace ringtoss::shell {
namespace {

std::vector<std::string> SplitWords(std::string_view name) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < name.size()) {
    const std::size_t j = name.find(' ', i);
    const std::size_t end = j == std::string_view::npos ? name.size() : j;
    if (end > i) words.emplace_back(name.substr(i, end - i));
    i = end + 1;
  }
  return words;
}

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string text;
  for (const auto& choice : choices) text += (text.empty() ? "" : "|") + choice;
  return text;
}

std::string Quote(std::string_view word) { return QuotedWord(word); }

bool Accepts(ArgKind kind, const std::vector<std::string>& choices, std::string_view word) {
  switch (kind) {
    case ArgKind::kNumber: return ParseNumber(word).has_value();
    case ArgKind::kInteger: return ParseInteger(word).has_value();
    case ArgKind::kChoice: return std::find(choices.begin(), choices.end(), word) != choices.end();
    default: return true;
  }
}

// Why a word that looks like a number is not one we take (empty: it does not look like one).
std::string NumberProblem(std::string_view word) {
  std::string_view digits = word;
  if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    // from_chars says out of range for both ends; strtod tells them apart.
    const double magnitude = std::strtod(std::string(digits).c_str(), nullptr);
    return magnitude == 0.0 || std::abs(magnitude) < 1.0 ? " (it underflows a double, below 2.2e-308: write 0 for zero)"
                                                          : " (beyond a double's range, 1.8e308)";
  }
  if (ec == std::errc() && end == digits.data() + digits.size() && !std::isfinite(value)) return " (not finite)";
  // "10deg": a number with a unit glued on.
  for (const std::string_view unit : {"deg", "rad"}) {
    if (word.size() > unit.size() && word.ends_with(unit) && ParseNumber(word.substr(0, word.size() - unit.size()))) {
      return " (write " + std::string(word.substr(0, word.size() - unit.size())) + " " + std::string(unit) +
             ", with a space)";
    }
  }
  return "";
}

// Throws when `word` is not of the argument's kind.
void Check(const std::string& name, ArgKind kind, const std::vector<std::string>& choices,
           std::string_view word) {
  if (Accepts(kind, choices, word)) return;
  switch (kind) {
    case ArgKind::kNumber:
      throw InputError(name + " must be a finite number, got " + Quote(word) + NumberProblem(word));
    case ArgKind::kInteger: {
      std::string_view digits = word;
      if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) digits.remove_prefix(1);
      const bool all_digits = !digits.empty() && digits.find_first_not_of("0123456789") == std::string_view::npos;
      throw InputError(name + " must be a whole number, got " + Quote(word) +
                       (all_digits ? " (beyond 9223372036854775807)" : ""));
    }
    case ArgKind::kChoice: {
      const auto near = ClosestWord(word, choices);
      throw InputError(name + " must be one of " + JoinChoices(choices) + ", got " + Quote(word) +
                       (near ? " (did you mean " + *near + "?)" : ""));
    }
    default:
      return;
  }
}

}  // namespace

std::optional<double> ParseNumber(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  if (word.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> ParseInteger(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  if (word.empty()) return std::nullopt;
  long long value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

// --- Args ---

bool Args::has(std::string_view name) const { return values_.find(name) != values_.end(); }

const std::vector<std::string>& Args::words(std::string_view name) const {
  static const std::vector<std::string> kNone;
  const auto it = values_.find(name);
  return it == values_.end() ? kNone : it->second;
}

const std::string& Args::word(std::string_view name) const {
  const auto& values = words(name);
  if (values.empty()) throw std::logic_error("argument " + std::string(name) + " was not given");
  return values.front();
}

double Args::number(std::string_view name) const {
  const auto it = numbers_.find(name);
  if (it == numbers_.end() || it->second.empty()) {
    throw std::logic_error("argument " + std::string(name) + " is not a number argument");
  }
  return it->second.front();
}

long long Args::integer(std::string_view name) const {
  // Bind checked the word already.
  return *ParseInteger(word(name));
}

std::vector<double> Args::numbers(std::string_view name) const {
  const auto it = numbers_.find(name);
  return it == numbers_.end() ? std::vector<double>{} : it->second;
}

// --- Command ---

int Command::name_words() const { return static_cast<int>(SplitWords(name).size()); }

std::string Command::Usage() const {
  if (!this->usage.empty()) return this->usage;
  std::string usage = name;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const ArgSpec& arg = args[i];
    std::string text = arg.kind == ArgKind::kChoice ? JoinChoices(arg.choices) : arg.name;
    if (arg.repeated) text += "...";
    // An optional group prints as one bracket: [R P Y].
    if (arg.optional && !arg.group.empty()) {
      const bool first = i == 0 || args[i - 1].group != arg.group;
      const bool last = i + 1 == args.size() || args[i + 1].group != arg.group;
      text = (first ? "[" : "") + text + (last ? "]" : "");
    } else if (arg.optional) {
      text = "[" + text + "]";
    }
    usage += " " + text;
  }
  for (const OptionSpec& option : options) {
    std::string text = option.name;
    if (option.takes_value) {
      text += " " + (option.choices.empty() ? option.value_name : JoinChoices(option.choices));
    }
    usage += " [" + text + "]";
  }
  return usage;
}

// --- CommandTable ---

void CommandTable::Add(Command command) {
  if (Find(command.name)) throw std::logic_error("duplicate command '" + command.name + "'");
  if (!command.handler) throw std::logic_error("command '" + command.name + "' has no handler");
  const auto at = std::lower_bound(commands_.begin(), commands_.end(), command.name,
                                   [](const Command& c, const std::string& n) { return c.name < n; });
  commands_.insert(at, std::move(command));
}

const Command* CommandTable::Find(std::string_view name) const {
  for (const Command& command : commands_) {
    if (command.name == name) return &command;
  }
  return nullptr;
}

std::vector<const Command*> CommandTable::WithPrefix(const std::vector<std::string>& words) const {
  std::vector<const Command*> found;
  for (const Command& command : commands_) {
    const auto name = SplitWords(command.name);
    if (name.size() < words.size()) continue;
    if (std::equal(words.begin(), words.end(), name.begin())) found.push_back(&command);
  }
  return found;
}

MatchedCommand CommandTable::Match(const std::vector<std::string>& words) const {
  MatchedCommand best;
  std::size_t best_length = 0;
  for (const Command& command : commands_) {
    const auto name = SplitWords(command.name);
    if (name.size() > words.size() || name.size() <= best_length) continue;
    if (std::equal(name.begin(), name.end(), words.begin())) {
      best.command = &command;
      best_length = name.size();
    }
  }
  if (best.command) {
    best.arg_words.assign(words.begin() + static_cast<std::ptrdiff_t>(best_length), words.end());
    return best;
  }
  if (words.empty()) throw InputError("empty command");
  // Name what could follow the longest prefix that some command starts with.
  for (std::size_t length = words.size(); length >= 1; --length) {
    const std::vector<std::string> prefix(words.begin(), words.begin() + static_cast<std::ptrdiff_t>(length));
    const auto candidates = WithPrefix(prefix);
    if (candidates.empty()) continue;
    std::string joined;
    for (std::size_t i = 0; i < length; ++i) joined += (i ? " " : "") + words[i];
    std::vector<std::string> nexts;
    for (const Command* candidate : candidates) {
      const auto name = SplitWords(candidate->name);
      const std::string next = name[length];
      if (std::find(nexts.begin(), nexts.end(), next) == nexts.end()) nexts.push_back(next);
    }
    std::string list;
    for (const auto& next : nexts) list += (list.empty() ? "" : ", ") + next;
    if (length < words.size()) {
      const auto near = ClosestWord(words[length], nexts);
      throw InputError("unknown " + joined + " command " + Quote(words[length]) +
                       (near ? " (did you mean " + joined + " " + *near + "? expected one of: " + list + ")"
                             : " (expected one of: " + list + ")"));
    }
    throw InputError(joined + ": expected one of: " + list);
  }
  std::vector<std::string> firsts;
  for (const Command& command : commands_) {
    const std::string first = SplitWords(command.name).front();
    if (std::find(firsts.begin(), firsts.end(), first) == firsts.end()) firsts.push_back(first);
  }
  if (const auto near = ClosestWord(words[0], firsts)) {
    throw InputError("unknown command " + Quote(words[0]) + " (did you mean " + *near + "? type 'help' for the list)");
  }
  throw InputError("unknown command " + Quote(words[0]) + " (type 'help' for the list)");
}

std::vector<std::string> CommandTable::ChoicesAsSeen(const Command& command, const ArgSpec& spec) const {
  std::vector<std::string> choices = spec.choices;
  if (spec.kind != ArgKind::kChoice || &spec != &command.args.front()) return choices;
  // "show bogus": the longer commands ("show plan") are choices too, as far as the user can tell.
  const std::vector<std::string> name = SplitWords(command.name);
  for (const Command* other : WithPrefix(name)) {
    if (other == &command) continue;
    const std::string next = SplitWords(other->name)[name.size()];
    if (std::find(choices.begin(), choices.end(), next) == choices.end()) choices.push_back(next);
  }
  return choices;
}

Args CommandTable::Bind(const Command& command, const std::vector<std::string>& arg_words) const {
  Args args;
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < arg_words.size(); ++i) {
    const std::string& word = arg_words[i];
    const bool looks_like_option = word.size() > 2 && word.compare(0, 2, "--") == 0 && !ParseNumber(word);
    if (!looks_like_option) {
      positional.push_back(word);
      continue;
    }
    std::string name = word;
    std::optional<std::string> inline_value;
    if (const auto eq = word.find('='); eq != std::string::npos) {
      name = word.substr(0, eq);
      inline_value = word.substr(eq + 1);
    }
    const auto option = std::find_if(command.options.begin(), command.options.end(),
                                     [&](const OptionSpec& o) { return o.name == name; });
    if (option == command.options.end()) {
      std::string known;
      std::vector<std::string> names;
      for (const auto& o : command.options) {
        known += (known.empty() ? "" : ", ") + o.name;
        names.push_back(o.name);
      }
      const auto near = ClosestWord(name, names);
      throw InputError("unknown option " + Quote(name) +
                       (known.empty() ? " (this command takes none)"
                                      : (near ? " (did you mean " + *near + "? options: " : " (options: ") + known + ")"));
    }
    if (args.has(name)) throw InputError("option " + name + " given twice");
    if (!option->takes_value) {
      if (inline_value) throw InputError("option " + name + " takes no value");
      args.values_[name] = {};
      continue;
    }
    const std::string wanted = option->choices.empty() ? option->value_name : JoinChoices(option->choices);
    std::vector<std::string> values;
    if (inline_value && option->value_count == 1) {
      values.push_back(*inline_value);
    } else if (inline_value) {
      throw InputError("option " + name + " takes " + std::to_string(option->value_count) + " values (" + wanted +
                       "), not " + name + "=...");
    } else {
      for (int k = 0; k < option->value_count; ++k) {
        if (i + 1 >= arg_words.size()) {
          throw InputError("option " + name + (option->value_count == 1 ? " needs a value (" : " needs values (") +
                           wanted + ")");
        }
        values.push_back(arg_words[++i]);
      }
    }
    std::vector<double> numbers;
    for (const std::string& value : values) {
      Check(name, option->choices.empty() ? option->kind : ArgKind::kChoice, option->choices, value);
      if (option->kind == ArgKind::kNumber) numbers.push_back(*ParseNumber(value));
    }
    args.values_[name] = std::move(values);
    if (option->kind == ArgKind::kNumber) args.numbers_[name] = std::move(numbers);
  }

  const std::string usage = " (usage: " + command.Usage() + ")";
  std::size_t next = 0;
  const ArgSpec* skipped = nullptr;  // the last optional argument passed over
  std::size_t skipped_at = 0;        // at which word
  for (const ArgSpec& spec : command.args) {
    if (spec.repeated) {
      // Takes every remaining word; when more arguments follow, only the words it accepts.
      const bool last = &spec == &command.args.back();
      std::vector<std::string> taken;
      while (next < positional.size() && (last || Accepts(spec.kind, spec.choices, positional[next]))) {
        taken.push_back(positional[next++]);
      }
      if (taken.empty() && !spec.optional) throw InputError("missing " + spec.name + usage);
      std::vector<double> numbers;
      for (const auto& word : taken) {
        Check(spec.name, spec.kind, spec.choices, word);
        if (spec.kind == ArgKind::kNumber) numbers.push_back(*ParseNumber(word));
      }
      if (!taken.empty()) {
        args.values_[spec.name] = std::move(taken);
        if (spec.kind == ArgKind::kNumber) args.numbers_[spec.name] = std::move(numbers);
      }
      continue;
    }
    if (next >= positional.size()) {
      if (!spec.optional) throw InputError("missing " + spec.name + usage);
      continue;
    }
    const std::string& word = positional[next];
    if (spec.optional && !Accepts(spec.kind, spec.choices, word)) {
      skipped = &spec;
      skipped_at = next;
      continue;
    }
    Check(spec.name, spec.kind, ChoicesAsSeen(command, spec), word);
    args.values_[spec.name] = {word};
    if (spec.kind == ArgKind::kNumber) args.numbers_[spec.name] = {*ParseNumber(word)};
    ++next;
  }
  if (next < positional.size()) {
    // A word that fits nothing: most likely a misspelt optional word ("grad" for deg|rad).
    if (skipped && skipped->kind == ArgKind::kChoice && next + 1 == positional.size() && !ParseNumber(positional[next])) {
      Check(skipped->name, skipped->kind, ChoicesAsSeen(command, *skipped), positional[next]);
    }
    // A bad value where an optional number was due ("1 2 3 4 5 x" for VX..WZ): say what it should be.
    if (skipped && skipped_at == next && (skipped->kind == ArgKind::kNumber || skipped->kind == ArgKind::kInteger)) {
      Check(skipped->name, skipped->kind, skipped->choices, positional[next]);
    }
    throw InputError("unexpected argument " + Quote(positional[next]) + usage);
  }

  // Optional groups: all or none.
  for (const ArgSpec& spec : command.args) {
    if (spec.group.empty()) continue;
    std::string names;
    int given = 0;
    int total = 0;
    for (const ArgSpec& other : command.args) {
      if (other.group != spec.group) continue;
      names += (names.empty() ? "" : " ") + other.name;
      ++total;
      given += args.has(other.name) ? 1 : 0;
    }
    if (given != 0 && given != total) throw InputError(names + " must be given together" + usage);
  }
  return args;
}

}  // namespace ringtoss::shell
