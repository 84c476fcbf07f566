// The shell's tokenizer, number parsing, command table binding and formatting.

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/physics/physics_world.h"
#include "core/text/closest_word.h"
#include "shell/command_table.h"
#include "shell/format.h"
#include "shell/tokenizer.h"

namespace ringtoss::shell {
namespace {

TEST(TokenizerTest, SplitsQuotesEscapesAndComments) {
  EXPECT_EQ(Tokenize("  set joint  iiwa_joint_1 30 deg "),
            (std::vector<std::string>{"set", "joint", "iiwa_joint_1", "30", "deg"}));
  EXPECT_EQ(Tokenize("echo \"two words\" 'it''s' a\\ b"),
            (std::vector<std::string>{"echo", "two words", "its", "a b"}));
  EXPECT_EQ(Tokenize("fk # the flange"), (std::vector<std::string>{"fk"}));
  EXPECT_EQ(Tokenize("echo a#b"), (std::vector<std::string>{"echo", "a#b"}));
  EXPECT_TRUE(Tokenize("   # only a comment").empty());
  EXPECT_TRUE(Tokenize("").empty());
}

TEST(TokenizerTest, RejectsOpenQuotesAndControlCharacters) {
  EXPECT_THROW(Tokenize("echo \"open"), InputError);
  EXPECT_THROW(Tokenize("echo 'open"), InputError);
  EXPECT_THROW(Tokenize(std::string("echo a\0b", 8)), InputError);
  EXPECT_THROW(Tokenize("echo \x1b[31m"), InputError);
}

TEST(TokenizerTest, LenientModeReportsPositions) {
  const Tokenized t = TokenizeLenient("set jo");
  ASSERT_EQ(t.words.size(), 2u);
  EXPECT_EQ(t.words[1].begin, 4u);
  EXPECT_FALSE(t.trailing_space);
  EXPECT_TRUE(TokenizeLenient("set ").trailing_space);
  EXPECT_TRUE(TokenizeLenient("echo \"abc").open_quote);
}

TEST(NumberTest, AcceptsOnlyWholeFiniteNumbers) {
  EXPECT_EQ(ParseNumber("1.5"), 1.5);
  EXPECT_EQ(ParseNumber("-2e-3"), -2e-3);
  EXPECT_EQ(ParseNumber("+4"), 4.0);
  for (const char* bad : {"", "+", "nan", "NaN", "inf", "-inf", "1e999", "1.5m", "0x10", "1,5", " 1", "--1"}) {
    EXPECT_FALSE(ParseNumber(bad).has_value()) << bad;
  }
  EXPECT_EQ(ParseInteger("12"), 12);
  EXPECT_FALSE(ParseInteger("1.0").has_value());
  EXPECT_FALSE(ParseInteger("99999999999999999999").has_value());
}

CommandTable TestTable() {
  CommandTable table;
  auto noop = [](CommandContext&) {};
  table.Add({.name = "set pose",
             .args = {{.name = "X", .kind = ArgKind::kNumber},
                      {.name = "ROLL", .kind = ArgKind::kNumber, .optional = true, .group = "rpy"},
                      {.name = "PITCH", .kind = ArgKind::kNumber, .optional = true, .group = "rpy"},
                      {.name = "UNIT", .kind = ArgKind::kChoice, .optional = true, .choices = {"deg", "rad"}}},
             .summary = "s",
             .handler = noop});
  table.Add({.name = "set many",
             .args = {{.name = "Q", .kind = ArgKind::kNumber, .repeated = true},
                      {.name = "UNIT", .kind = ArgKind::kChoice, .optional = true, .choices = {"deg", "rad"}}},
             .summary = "s",
             .handler = noop});
  table.Add({.name = "go",
             .args = {{.name = "FRAME", .kind = ArgKind::kFrame, .optional = true}},
             .options = {{.name = "--seed", .value_name = "S", .choices = {"a", "b"}},
                         {.name = "--tol", .kind = ArgKind::kNumber, .value_name = "T"},
                         {.name = "--apply", .takes_value = false}},
             .summary = "s",
             .handler = noop});
  return table;
}

TEST(CommandTableTest, MatchesTheLongestCommandName) {
  const CommandTable table = TestTable();
  const MatchedCommand m = table.Match({"set", "pose", "1"});
  EXPECT_EQ(m.command->name, "set pose");
  EXPECT_EQ(m.arg_words, (std::vector<std::string>{"1"}));
  try {
    table.Match({"set"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "set: expected one of: many, pose");
  }
  try {
    table.Match({"set", "posture"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown set command 'posture' (expected one of: many, pose)");
  }
  EXPECT_THROW(table.Match({"fly"}), InputError);
  EXPECT_THROW(TestTable().Add({.name = "go", .handler = [](CommandContext&) {}}), std::logic_error);
}

TEST(CommandTableTest, BindsOptionalGroupsChoicesAndRepeats) {
  const CommandTable table = TestTable();
  const Command& pose = *table.Find("set pose");
  Args a = table.Bind(pose, {"1", "deg"});
  EXPECT_EQ(a.number("X"), 1.0);
  EXPECT_FALSE(a.has("ROLL"));
  EXPECT_EQ(a.word("UNIT"), "deg");
  a = table.Bind(pose, {"1", "2", "3"});
  EXPECT_EQ(a.number("PITCH"), 3.0);
  EXPECT_THROW(table.Bind(pose, {"1", "2", "deg"}), InputError);  // ROLL without PITCH
  EXPECT_THROW(table.Bind(pose, {}), InputError);
  EXPECT_THROW(table.Bind(pose, {"x"}), InputError);
  EXPECT_THROW(table.Bind(pose, {"1", "2", "3", "deg", "extra"}), InputError);
  EXPECT_THROW(table.Bind(pose, {"nan"}), InputError);

  const Command& many = *table.Find("set many");
  a = table.Bind(many, {"1", "2", "3", "rad"});
  EXPECT_EQ(a.numbers("Q"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(a.word("UNIT"), "rad");
  EXPECT_THROW(table.Bind(many, {"deg"}), InputError);
  EXPECT_THROW(table.Bind(many, {"1", "two"}), InputError);
}

TEST(CommandTableTest, BindsOptions) {
  const CommandTable table = TestTable();
  const Command& go = *table.Find("go");
  Args a = table.Bind(go, {"link", "--seed", "b", "--tol=1e-5", "--apply"});
  EXPECT_EQ(a.word("FRAME"), "link");
  EXPECT_EQ(a.word("--seed"), "b");
  EXPECT_EQ(a.number("--tol"), 1e-5);
  EXPECT_TRUE(a.flag("--apply"));
  EXPECT_THROW(table.Bind(go, {"--seed", "c"}), InputError);
  EXPECT_THROW(table.Bind(go, {"--seed"}), InputError);
  EXPECT_THROW(table.Bind(go, {"--tol", "x"}), InputError);
  EXPECT_THROW(table.Bind(go, {"--apply=1"}), InputError);
  EXPECT_THROW(table.Bind(go, {"--apply", "--apply"}), InputError);
  EXPECT_THROW(table.Bind(go, {"--bogus"}), InputError);
}

TEST(CommandTableTest, UsageComesFromTheSpec) {
  const CommandTable table = TestTable();
  EXPECT_EQ(table.Find("set pose")->Usage(), "set pose X [ROLL PITCH] [deg|rad]");
  EXPECT_EQ(table.Find("set many")->Usage(), "set many Q... [deg|rad]");
  EXPECT_EQ(table.Find("go")->Usage(), "go [FRAME] [--seed a|b] [--tol T] [--apply]");
}

TEST(CommandTableTest, TheShellsTableIsConsistent) {
  const CommandTable table = BuildCommandTable();
  ASSERT_FALSE(table.commands().empty());
  for (const Command& command : table.commands()) {
    EXPECT_FALSE(command.summary.empty()) << command.name;
    EXPECT_FALSE(command.help.empty()) << command.name;
    EXPECT_EQ(command.summary.find('\n'), std::string::npos) << command.name;
  }
  for (const char* name : {"help", "load", "show", "set joints", "set joint", "set ring pose", "set peg pose",
                           "set platform pose", "fk", "jacobian", "echo", "source", "quit"}) {
    EXPECT_NE(table.Find(name), nullptr) << name;
  }
}

// The help states the default the world really starts with (it said 50 while the code used 200).
TEST(CommandTableTest, SolverIterationsHelpGivesTheRealDefault) {
  const CommandTable table = BuildCommandTable();
  const Command* command = table.Find("set solver iterations");
  ASSERT_NE(command, nullptr);
  const std::string expected = "(default " + std::to_string(PhysicsSettings{}.solver_iterations) + ")";
  EXPECT_NE(command->summary.find(expected), std::string::npos) << command->summary;
}

// An offending word is echoed at most ~80 bytes (a 10 MB word was echoed whole) and without
// control bytes; typos get a suggestion.
TEST(CommandTableTest, ErrorsQuoteShortlyAndSuggest) {
  const CommandTable table = BuildCommandTable();
  const std::string huge(10'000'000, 'x');
  try {
    table.Match({huge});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u);
    EXPECT_NE(std::string(e.what()).find("(10000000 bytes)"), std::string::npos) << e.what();
  }
  try {
    table.Match({"pl\033]0;x\007"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\033'), std::string::npos) << e.what();
  }
  try {
    table.Match({"plna"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown command 'plna' (did you mean plan? type 'help' for the list)");
  }
  EXPECT_EQ(ClosestWord("stat", {"state", "step"}), "state");
  EXPECT_EQ(ClosestWord("xy", {"fk", "ik"}), std::nullopt);
  EXPECT_EQ(ClosestWord("joint_9", {"joint_1", "joint_2"}), std::nullopt);  // a tie: no guess
  EXPECT_EQ(TypoDistance("plna", "plan"), 1u);
  EXPECT_EQ(TypoDistance("", "abc"), 3u);
  EXPECT_EQ(TypoDistance("kitten", "sitting"), 3u);
}

TEST(FormatTest, FixedIsDeterministicAndSignless) {
  EXPECT_EQ(Fixed(1.0), "1.000000");
  EXPECT_EQ(Fixed(-1e-9), "0.000000");
  EXPECT_EQ(Fixed(-0.0), "0.000000");
  EXPECT_EQ(Fixed(-0.5, 2), "-0.50");
  EXPECT_EQ(Fixed(1.261, 3), "1.261");
  EXPECT_EQ(Fixed(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(Fixed(std::nan("")), "nan");
  EXPECT_EQ(Pad("ab", 4), "ab  ");
  EXPECT_EQ(Pad("ab", 4, false), "  ab");
}

}  // namespace
}  // namespace ringtoss::shell
