#include "core/text/file_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include "core/errors.h"

namespace ringtoss {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& path, std::string_view what, int error) {
  throw InputError(path.string(), "cannot write " + std::string(what) + ": " + std::strerror(error));
}

// A name beside the target that no other writer (thread or process) uses at the same time.
fs::path TemporaryPath(const fs::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  fs::path temporary = path;
  temporary.replace_filename(name);
  return temporary;
}

}  // namespace

void WriteFileAtomically(const fs::path& path, std::string_view text, std::string_view what) {
  if (path.filename().empty()) Fail(path, what, EISDIR);
  std::error_code ec;
  if (fs::is_directory(path, ec)) Fail(path, what, EISDIR);
  // A new file gets the umask's permissions (the kernel applies it); a replaced one keeps its own.
  mode_t mode = 0666;
  struct stat old = {};
  const bool replacing = ::stat(path.c_str(), &old) == 0;
  if (replacing) mode = old.st_mode & 07777;
  const fs::path temporary = TemporaryPath(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) Fail(path, what, errno);
  auto give_up = [&](int error) {
    ::close(fd);
    ::unlink(temporary.c_str());
    Fail(path, what, error);
  };
  if (replacing && ::fchmod(fd, mode) != 0) give_up(errno);
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) give_up(n < 0 ? errno : EIO);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    Fail(path, what, error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    Fail(path, what, error);
  }
}

}  // namespace ringtoss
