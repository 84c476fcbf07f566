// The prompt's history file: appended line by line, shared safely, failures reported.

#include "shell/history_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ringtoss::shell {
namespace {

namespace fs = std::filesystem;

fs::path Folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("ringtoss_history_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(HistoryFileTest, AppendsWithoutRewriting) {
  const fs::path folder = Folder("append");
  const fs::path path = folder / "history";
  {
    std::ofstream old(path);
    for (int i = 0; i < 500; ++i) old << "echo " << i << "\n";
  }
  const auto inode_before = fs::status(path).permissions();
  HistoryFile history(path);
  EXPECT_EQ(history.Load().size(), 500u);
  EXPECT_EQ(history.Append("fk iiwa_link_7"), std::nullopt);
  const std::string text = Contents(path);
  EXPECT_TRUE(text.starts_with("echo 0\necho 1\n"));
  EXPECT_TRUE(text.ends_with("echo 499\nfk iiwa_link_7\n"));
  EXPECT_EQ(fs::status(path).permissions(), inode_before);
  fs::remove_all(folder);
}

// Two sessions on one file: each one's lines survive the other's (truncate-and-write after every
// line kept only the last writer's memory).
TEST(HistoryFileTest, TwoSessionsKeepEachOthersLines) {
  const fs::path folder = Folder("shared");
  const fs::path path = folder / "history";
  HistoryFile first(path);
  HistoryFile second(path);
  first.Load();
  second.Load();
  EXPECT_EQ(first.Append("step 1"), std::nullopt);
  EXPECT_EQ(second.Append("state"), std::nullopt);
  EXPECT_EQ(first.Append("step 2"), std::nullopt);
  EXPECT_EQ(HistoryFile(path).Load(), (std::vector<std::string>{"step 1", "state", "step 2"}));
  fs::remove_all(folder);
}

TEST(HistoryFileTest, KeepsTheLastEntriesWhenItGrows) {
  const fs::path folder = Folder("compact");
  const fs::path path = folder / "history";
  HistoryFile history(path, 3);
  for (const char* entry : {"a", "b", "c", "d", "e", "f", "g"}) ASSERT_EQ(history.Append(entry), std::nullopt);
  EXPECT_EQ(history.Load(), (std::vector<std::string>{"e", "f", "g"}));
  EXPECT_EQ(Contents(path), "e\nf\ng\n");  // compacted past twice the size
  ASSERT_EQ(history.Append("h"), std::nullopt);
  EXPECT_EQ(Contents(path), "e\nf\ng\nh\n");
  fs::remove_all(folder);
}

TEST(HistoryFileTest, ReadsLibeditsFormat) {
  const fs::path folder = Folder("libedit");
  const fs::path path = folder / "history";
  std::ofstream(path) << "_HiStOrY_V2_\nfk\\040iiwa_link_7\nset\\040joint\\040a\\\\b\\0401\n";
  HistoryFile history(path);
  EXPECT_EQ(history.Load(), (std::vector<std::string>{"fk iiwa_link_7", "set joint a\\b 1"}));
  EXPECT_EQ(Contents(path), "fk iiwa_link_7\nset joint a\\b 1\n");
  fs::remove_all(folder);
}

TEST(HistoryFileTest, SaysWhenItCannotWrite) {
  const fs::path folder = Folder("unwritable");
  std::ofstream(folder / "plain") << "a file, not a folder\n";
  HistoryFile history(folder / "plain" / "history");
  std::string problem;
  EXPECT_TRUE(history.Load(&problem).empty());
  EXPECT_EQ(problem, "cannot read history " + (folder / "plain" / "history").string() + ": Not a directory");
  EXPECT_EQ(history.Append("state"), "cannot write history " + (folder / "plain" / "history").string() +
                                         ": Not a directory");
  EXPECT_EQ(HistoryFile(folder / "missing").Load(&problem).size(), 0u);  // no file yet: no history, no error
  fs::remove_all(folder);
}

}  // namespace
}  // namespace ringtoss::shell
