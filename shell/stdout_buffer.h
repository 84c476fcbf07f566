#pragma once
// Standard output as a stream buffer of our own on file descriptor 1, which keeps the reason of
// its first failed write (errno): std::cout through stdio loses it, and a full disk or /dev/full
// would only show as a bad stream (or not at all: stdio's last buffer fails after main).

#include <array>
#include <streambuf>

namespace ringtoss::shell {

class StdoutBuffer : public std::streambuf {
 public:
  explicit StdoutBuffer(int fd = 1);
  ~StdoutBuffer() override;
  StdoutBuffer(const StdoutBuffer&) = delete;
  StdoutBuffer& operator=(const StdoutBuffer&) = delete;

  // errno of the first write that failed; 0 while every write has succeeded.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  bool WriteOut();

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 14> buffer_{};
};

}  // namespace ringtoss::shell
