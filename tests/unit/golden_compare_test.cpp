// The golden comparer (tests/golden/golden_compare.h): numbers of the keys in the tolerance table
// may move within their tolerance; beyond it, on any other key, or in any word, the golden fails.
// Run on the real table and the real toss golden, altered.

#include "tests/golden/golden_compare.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ringtoss::golden {
namespace {

const std::string kGoldenDir = RINGTOSS_SOURCE_DIR "/tests/golden/";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` with the line starting "KEY: " replaced by "KEY: value".
std::string WithLine(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n" + key + ": ");
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return text;
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, key + ": " + value);
  return text;
}

std::string Fixed6(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  return buffer;
}

const KeyTolerance& TableEntry(const std::vector<KeyTolerance>& table, const std::string& glob) {
  for (const KeyTolerance& t : table) {
    if (t.key_glob == glob) return t;
  }
  throw std::runtime_error("no " + glob + " in the table");
}

TEST(GoldenCompareTest, RealTableOnTheTossGolden) {
  const std::vector<KeyTolerance> table =
      ParseTolerances(ReadFile(kGoldenDir + "tolerances.txt"), "tolerances.txt");
  const std::string toss = ReadFile(kGoldenDir + "toss.stdout");
  // The first landing point (the ideal grasp's), whatever its digits are now.
  const std::size_t at = toss.find("\nlanding_point_m: ");
  ASSERT_NE(at, std::string::npos) << "the test alters the first landing_point_m line of toss.stdout";
  const std::size_t begin = at + std::string("\nlanding_point_m: ").size();
  const std::string line = toss.substr(begin, toss.find('\n', begin) - begin);
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf", &x, &y, &z), 3) << line;
  EXPECT_EQ(FirstMismatch(toss, toss, table), std::nullopt);

  const double tolerance = TableEntry(table, "landing_point_m").absolute;
  ASSERT_GE(tolerance, 2e-6) << "the alterations below are in the 6th decimal";
  // Within: half the tolerance on y passes.
  const std::string within = WithLine(toss, "landing_point_m", Fixed6(x) + " " + Fixed6(y + 0.5 * tolerance) + " " + Fixed6(z));
  EXPECT_EQ(FirstMismatch(toss, within, table), std::nullopt);
  // Beyond: twice the tolerance fails, naming the line.
  const std::string beyond = WithLine(toss, "landing_point_m", Fixed6(x) + " " + Fixed6(y + 2.0 * tolerance) + " " + Fixed6(z));
  const std::optional<std::string> mismatch = FirstMismatch(toss, beyond, table);
  ASSERT_TRUE(mismatch.has_value());
  EXPECT_NE(mismatch->find("differs by more than the tolerance"), std::string::npos) << *mismatch;
  EXPECT_NE(mismatch->find("-landing_point_m: " + line), std::string::npos) << *mismatch;
}

TEST(GoldenCompareTest, TextAndUntoleratedKeysStayExact) {
  const std::vector<KeyTolerance> table =
      ParseTolerances(ReadFile(kGoldenDir + "tolerances.txt"), "tolerances.txt");
  const std::string toss = ReadFile(kGoldenDir + "toss.stdout");
  // A planned value (not simulated) is not in the table: one unit in its last digit fails.
  ASSERT_NE(toss.find("\ncircle.radius_m: 0.650000\n"), std::string::npos);
  EXPECT_TRUE(FirstMismatch(toss, WithLine(toss, "circle.radius_m", "0.650001"), table).has_value());
  // Words of a tolerated line must match.
  EXPECT_TRUE(FirstMismatch(toss, WithLine(toss, "over_peg", "no"), table).has_value());
  EXPECT_TRUE(FirstMismatch(toss, WithLine(toss, "landing_point_m", "0.000000 0.700000"), table).has_value());
  // Lines added, removed, or a final newline lost.
  EXPECT_TRUE(FirstMismatch(toss, toss + "extra\n", table).has_value());
  EXPECT_TRUE(FirstMismatch(toss, toss.substr(0, toss.size() - 1), table).has_value());
  // Text and help are never compared loosely, even on a key of the table.
  const std::string help = ReadFile(kGoldenDir + "help.stdout");
  EXPECT_TRUE(FirstMismatch(help, help.substr(0, help.size() / 2) + "x" + help.substr(help.size() / 2 + 1), table)
                  .has_value());
}

TEST(GoldenCompareTest, GlobsAndTableErrors) {
  const std::vector<KeyTolerance> table = ParseTolerances(
      "# a comment\n\nfinal_pose 0.01  # why\nclearance*_m 0.001\n", "t.txt");
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[1].key_glob, "clearance*_m");
  EXPECT_EQ(table[1].absolute, 0.001);
  EXPECT_EQ(FirstMismatch("clearance.minimum_m: 0.0100 at x\n", "clearance.minimum_m: 0.0105 at x\n", table),
            std::nullopt);
  EXPECT_TRUE(FirstMismatch("clearance.minimum_m: 0.0100 at x\n", "clearance.minimum_m: 0.0120 at x\n", table));
  EXPECT_TRUE(FirstMismatch("clearance.minimum_m: 0.0100 at x\n", "clearance.minimum_m: 0.0100 at y\n", table));
  EXPECT_THROW(ParseTolerances("final_pose\n", "t.txt"), std::runtime_error);
  EXPECT_THROW(ParseTolerances("final_pose -1\n", "t.txt"), std::runtime_error);
  try {
    ParseTolerances("ok 1\nfinal_pose abc\n", "t.txt");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "t.txt:2: tolerance must be a number >= 0, got abc");
  }
}

}  // namespace
}  // namespace ringtoss::golden
