#include "shell/history_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.h"
#include "core/text/file_write.h"

namespace ringtoss::shell {
namespace {

constexpr std::string_view kLibeditCookie = "_HiStOrY_V2_";

// An open, flock'ed history file; the lock and descriptor go with it.
class LockedFile {
 public:
  LockedFile(const std::filesystem::path& path, int flags) : fd_(::open(path.c_str(), flags | O_CLOEXEC, 0600)) {
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0) Close();
  }
  ~LockedFile() { Close(); }
  LockedFile(const LockedFile&) = delete;
  LockedFile& operator=(const LockedFile&) = delete;
  int fd() const { return fd_; }
  // Whether `path` still names this file (a compaction may have renamed a new one over it).
  bool IsAt(const std::filesystem::path& path) const {
    struct stat open_file = {};
    struct stat named = {};
    return ::fstat(fd_, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 && open_file.st_ino == named.st_ino &&
           open_file.st_dev == named.st_dev;
  }

 private:
  void Close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int fd_;
};

std::string OneEntry(std::string_view entry) {
  std::string line(entry);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return line;
}

// libedit's strvis encoding as its history files use it: \ooo octal and \\ .
std::string Unvis(std::string_view text) {
  const auto octal = [&](std::size_t k) { return k < text.size() && text[k] >= '0' && text[k] <= '7'; };
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && octal(i + 1) && octal(i + 2) && octal(i + 3)) {
      out += static_cast<char>(((text[i + 1] - '0') << 6) | ((text[i + 2] - '0') << 3) | (text[i + 3] - '0'));
      i += 3;
    } else if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\\') {
      out += '\\';
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

bool ReadAll(int fd, std::string& text) {
  char buffer[1 << 14];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) return true;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

HistoryFile::HistoryFile(std::filesystem::path path, std::size_t max_entries)
    : path_(std::move(path)), max_entries_(max_entries) {}

std::vector<std::string> HistoryFile::Load(std::string* error) {
  auto fail = [&](int code) {
    if (error) *error = "cannot read history " + path_.string() + ": " + std::strerror(code);
    return std::vector<std::string>{};
  };
  const LockedFile file(path_, O_RDONLY);
  if (file.fd() < 0) return errno == ENOENT ? std::vector<std::string>{} : fail(errno);
  std::string text;
  if (!ReadAll(file.fd(), text)) return fail(errno);
  std::vector<std::string> entries;
  bool libedit = false;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (entries.empty() && !libedit && line == kLibeditCookie) {
      libedit = true;
    } else if (!line.empty()) {
      entries.push_back(libedit ? Unvis(line) : std::string(line));
    }
    begin = end + 1;
  }
  const bool compact = libedit || entries.size() > 2 * max_entries_;
  if (entries.size() > max_entries_) {
    entries.erase(entries.begin(), entries.end() - static_cast<std::ptrdiff_t>(max_entries_));
  }
  if (compact) {
    std::string kept;
    for (const std::string& entry : entries) kept += OneEntry(entry) + "\n";
    try {
      WriteFileAtomically(path_, kept, "history");  // under the lock: no append is lost
    } catch (const Error& e) {
      if (error) *error = e.what();
    }
  }
  return entries;
}

std::optional<std::string> HistoryFile::Append(std::string_view entry) {
  const std::string line = OneEntry(entry) + "\n";
  for (int attempt = 0; attempt < 3; ++attempt) {
    const LockedFile file(path_, O_WRONLY | O_APPEND | O_CREAT);
    if (file.fd() < 0) return "cannot write history " + path_.string() + ": " + std::strerror(errno);
    if (!file.IsAt(path_)) continue;  // compacted meanwhile: append to the new file
    const ssize_t n = ::write(file.fd(), line.data(), line.size());
    if (n != static_cast<ssize_t>(line.size())) {
      return "cannot write history " + path_.string() + ": " + std::strerror(n < 0 ? errno : EIO);
    }
    return std::nullopt;
  }
  return "cannot write history " + path_.string() + ": it keeps being replaced";
}

}  // namespace ringtoss::shell
