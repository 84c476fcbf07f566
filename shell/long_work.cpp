#include "shell/long_work.h"

#include <unistd.h>

#include <iostream>
#include <sstream>

#include "core/errors.h"
#include "shell/format.h"

namespace ringtoss::shell {
namespace {

// The flag the SIGINT handler sets. A signal handler can reach nothing else: this is the one
// process-wide variable, and it only ever points at the innermost live LongWork's flag.
std::atomic<std::atomic<bool>*> g_cancel_flag{nullptr};
static_assert(std::atomic<std::atomic<bool>*>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnLongWorkInterrupt(int) {
  if (std::atomic<bool>* flag = g_cancel_flag.load()) flag->store(true);
}

}  // namespace

LongWork::LongWork(const Session& session, std::string label, std::ostream* progress)
    : label_(std::move(label)), progress_(progress), start_(std::chrono::steady_clock::now()) {
  if (!progress_ && session.interactive && isatty(STDERR_FILENO)) progress_ = &std::cerr;
  control_.cancel = &cancel_;
  if (progress_) control_.progress = [this](std::size_t done, std::size_t total) { ShowProgress(done, total); };
  previous_flag_ = g_cancel_flag.exchange(&cancel_);
  struct sigaction action = {};
  action.sa_handler = OnLongWorkInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_action_);
}

LongWork::~LongWork() {
  sigaction(SIGINT, &previous_action_, nullptr);
  g_cancel_flag.store(previous_flag_);
  if (progress_ && shown_width_ > 0) *progress_ << '\r' << std::string(shown_width_, ' ') << '\r' << std::flush;
}

void LongWork::ShowProgress(std::size_t done, std::size_t total) {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::ostringstream line;
  line << label_ << ": " << done << "/" << total << " done, " << Fixed(elapsed_s, 0) << " s";
  if (cancel_.load()) line << " (interrupted: finishing the running ones)";
  else line << " (Ctrl-C stops)";
  std::string text = line.str();
  const std::size_t width = text.size();
  if (width < shown_width_) text += std::string(shown_width_ - width, ' ');
  shown_width_ = std::max(shown_width_, width);
  *progress_ << '\r' << text << std::flush;
}

unsigned ThreadsFromArgs(const Args& args) {
  if (!args.has("--threads")) return 0;
  const long long n = args.integer("--threads");
  if (n < 1 || n > 256) throw InputError("--threads must be 1..256, got " + std::to_string(n));
  return static_cast<unsigned>(n);
}

void ReportInterrupt(Session& session, const std::string& what, std::size_t done, std::size_t total) {
  std::ostringstream message;
  message << what << " interrupted (Ctrl-C): " << done << " of " << total << " done";
  if (session.interactive) {
    session.out << "interrupted: " << done << " of " << total << " done\n";
    return;
  }
  throw Error(message.str());
}

}  // namespace ringtoss::shell
