// Whole-file writes that never leave a half-written file, and capped whole-file reads.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/text/file_read.h"
#include "core/text/file_write.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;

fs::path TestFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("ringtoss_file_io_" + name + "_" + std::to_string(getpid()));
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

std::size_t EntriesIn(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++n;
  return n;
}

TEST(FileWriteTest, ReplacesTheFileWhole) {
  const fs::path folder = TestFolder("replace");
  const fs::path path = folder / "a.csv";
  WriteFileAtomically(path, "old\n", "the file");
  WriteFileAtomically(path, "new text\n", "the file");
  EXPECT_EQ(Contents(path), "new text\n");
  EXPECT_EQ(EntriesIn(folder), 1u);  // no temporary left behind
  fs::remove_all(folder);
}

// A write that fails part way (here: the file-size limit, as `ulimit -f` sets it) leaves the old
// file as it was and says why; writing in place used to leave the first part of the new text.
TEST(FileWriteTest, AFailedWriteKeepsTheOldFile) {
  const fs::path folder = TestFolder("fail");
  const fs::path path = folder / "big.csv";
  const std::string old_text(100'000, 'o');
  WriteFileAtomically(path, old_text, "the file");

  rlimit saved = {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 50'000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    WriteFileAtomically(path, std::string(200'000, 'n'), "the file");
  } catch (const InputError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);

  EXPECT_EQ(message, path.string() + ": cannot write the file: File too large");
  EXPECT_EQ(Contents(path), old_text);
  EXPECT_EQ(EntriesIn(folder), 1u);
  fs::remove_all(folder);
}

TEST(FileWriteTest, SaysWhyItCannotWrite) {
  try {
    WriteFileAtomically("/no/such/folder/x.svg", "x", "the plot");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/no/such/folder/x.svg: cannot write the plot: No such file or directory");
  }
  const fs::path folder = TestFolder("dir");
  EXPECT_THROW(WriteFileAtomically(folder, "x", "the plot"), InputError);
  EXPECT_TRUE(fs::is_directory(folder));
  fs::remove_all(folder);
}

TEST(FileReadTest, CapsTheSize) {
  EXPECT_THROW(ReadFileText("/dev/zero", 1 << 20, "scene file"), InputError);
  try {
    ReadFileText("/dev/zero", 1 << 20, "scene file");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: scene file is larger than 1 MiB (is it the right file?)");
  }
  const fs::path folder = TestFolder("read");
  WriteFileAtomically(folder / "a.txt", "abc", "the file");
  EXPECT_EQ(ReadFileText(folder / "a.txt", 3, "file"), "abc");
  EXPECT_THROW(ReadFileText(folder / "a.txt", 2, "file"), InputError);
  EXPECT_THROW(ReadFileText(folder / "none.txt", 2, "file"), InputError);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace ringtoss
