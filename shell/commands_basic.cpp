// help, echo, source, quit.

#include <ostream>

#include "core/errors.h"
#include "core/text/quote_text.h"
#include "shell/commands.h"
#include "shell/format.h"
#include "shell/script_runner.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

void PrintCommandList(const CommandTable& table, std::ostream& out) {
  std::size_t width = 0;
  for (const Command& command : table.commands()) width = std::max(width, command.name.size());
  out << "commands (help COMMAND for details):\n";
  for (const Command& command : table.commands()) {
    out << "  " << Pad(command.name, width) << "  " << command.summary << "\n";
  }
}

void PrintCommandHelp(const Command& command, std::ostream& out) {
  out << "usage: " << command.Usage() << "\n" << command.summary << "\n";
  if (!command.help.empty()) out << "\n" << command.help << (command.help.back() == '\n' ? "" : "\n");
}

void Help(CommandContext& c) {
  const CommandTable& table = c.session.commands;
  std::ostream& out = c.session.out;
  if (!c.args.has("COMMAND")) {
    PrintCommandList(table, out);
    return;
  }
  const std::vector<std::string>& words = c.args.words("COMMAND");
  std::string name;
  for (const auto& word : words) name += (name.empty() ? "" : " ") + word;
  if (const Command* command = table.Find(name)) {
    PrintCommandHelp(*command, out);
    // Longer commands that start with this one ("show" and "show plan").
    bool first = true;
    for (const Command* other : table.WithPrefix(words)) {
      if (other == command) continue;
      out << (first ? "\nsee also:\n" : "") << "  " << other->Usage() << "\n      " << other->summary << "\n";
      first = false;
    }
    return;
  }
  const auto family = table.WithPrefix(words);
  if (family.empty()) throw InputError("no command named " + QuotedWord(name) + " (type 'help' for the list)");
  for (const Command* command : family) out << "  " << command->Usage() << "\n      " << command->summary << "\n";
}

void Echo(CommandContext& c) {
  std::string text;
  for (const auto& word : c.args.words("TEXT")) text += (text.empty() ? "" : " ") + word;
  c.session.out << text << "\n";
}

void Source(CommandContext& c) { RunFile(c.session, c.session.ResolvePath(c.args.word("FILE"))); }

void Quit(CommandContext& c) { c.session.quit_requested = true; }

}  // namespace

void RegisterBasicCommands(CommandTable& table) {
  table.Add({.name = "help",
             .args = {{.name = "COMMAND", .kind = ArgKind::kCommand, .optional = true, .repeated = true}},
             .summary = "list the commands, or describe one",
             .help = "help            lists every command with a one-line summary.\n"
                     "help COMMAND    prints the command's usage and details; for a command family\n"
                     "                (help set, help show) it lists each member.\n"
                     "Usage notation: [X] optional, X... one or more, a|b one of the words.",
             .handler = Help});
  table.Add({.name = "echo",
             .args = {{.name = "TEXT", .optional = true, .repeated = true}},
             .summary = "print the words, separated by single spaces",
             .help = "Useful in scripts to label output. Quotes group words; # starts a comment.",
             .handler = Echo});
  table.Add({.name = "source",
             .args = {{.name = "FILE", .kind = ArgKind::kPath}},
             .summary = "run the commands of a script file",
             .help = "Runs FILE one line at a time: one command per line, # comments, blank lines skipped.\n"
                       "A relative FILE resolves against the folder of the script that sources it (or the\n"
                       "working folder at the prompt). Scripts may nest 16 levels deep. The first failing\n"
                       "line stops the script with FILE:LINE: error: MESSAGE.",
             .handler = Source});
  table.Add({.name = "quit",
             .summary = "leave the shell (also: end of input, Ctrl-D)",
             .help = "Stops reading commands, including those of the scripts still to run.",
             .handler = Quit});
}

}  // namespace ringtoss::shell
