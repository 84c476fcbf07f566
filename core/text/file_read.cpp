#include "core/text/file_read.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/errors.h"

namespace ringtoss {

std::string ReadFileText(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(source, "cannot open " + std::string(what) + ": " + std::strerror(EISDIR));
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw InputError(source, "cannot open " + std::string(what) + ": " +
                                 (error != 0 ? std::strerror(error) : "unknown error"));
  }
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const auto n = static_cast<std::size_t>(in.gcount());
    if (text.size() + n > max_bytes) {
      throw InputError(source, std::string(what) + " is larger than " + std::to_string(max_bytes >> 20) +
                                   " MiB (is it the right file?)");
    }
    text.append(buffer, n);
  }
  if (in.bad()) throw InputError(source, "cannot read " + std::string(what) + ": " + std::strerror(errno));
  return text;
}

}  // namespace ringtoss
