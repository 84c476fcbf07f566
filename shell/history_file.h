#pragma once
// The prompt's history file: one entry per line, appended one line at a time, so a kill loses at
// most the line being written and sessions sharing the file keep each other's lines (the old
// truncate-and-rewrite after every line did neither). An flock serialises appends with the
// occasional compaction (keeping the last entries when the file has grown to twice its size).
// Files in libedit's own format (first line _HiStOrY_V2_, entries vis-encoded) are read and
// rewritten plain.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ringtoss::shell {

class HistoryFile {
 public:
  explicit HistoryFile(std::filesystem::path path, std::size_t max_entries = 1000);

  // The saved entries, oldest first (at most max_entries). A missing file is no history; any
  // other failure is in *error ("cannot read history FILE: REASON").
  std::vector<std::string> Load(std::string* error = nullptr);
  // Appends one entry. Returns the error ("cannot write history FILE: REASON"), nullopt when saved.
  std::optional<std::string> Append(std::string_view entry);

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::size_t max_entries_;
};

}  // namespace ringtoss::shell
