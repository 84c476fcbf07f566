#pragma once
// Long work (sweeps, trials, reach maps) from the shell: a progress line, and Ctrl-C to stop it.
//
//   LongWork work(session, "sweep friction");
//   SweepResult r = RunSweep(..., work.control());
//   if (work.interrupted()) ...  // print what finished, say how much
//
// While a LongWork lives, SIGINT sets its cancel flag (ParallelFor then starts no more tasks; the
// running ones finish) instead of doing what it did before; the previous handler (the prompt's,
// or the default) comes back when it ends. The progress line ("\r"-updated, cleared at the end)
// goes to stderr only when the session is interactive and stderr is a terminal; batch output has
// none.

#include <atomic>
#include <chrono>
#include <csignal>
#include <iosfwd>
#include <string>

#include "core/parallel/parallel_work.h"
#include "shell/session.h"

namespace ringtoss::shell {

class LongWork {
 public:
  // progress: where the progress line goes; nullptr: stderr when interactive on a terminal, else
  // nowhere.
  LongWork(const Session& session, std::string label, std::ostream* progress = nullptr);
  ~LongWork();
  LongWork(const LongWork&) = delete;
  LongWork& operator=(const LongWork&) = delete;

  // For ParallelFor: the cancel flag, the progress callback, the thread count (0: every core).
  const WorkControl& control() const { return control_; }
  void set_threads(unsigned threads) { control_.threads = threads; }
  bool interrupted() const { return cancel_.load(); }

 private:
  void ShowProgress(std::size_t done, std::size_t total);

  std::string label_;
  std::ostream* progress_ = nullptr;
  std::size_t shown_width_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> cancel_{false};
  WorkControl control_;
  std::atomic<bool>* previous_flag_ = nullptr;
  struct sigaction previous_action_ = {};
};

// The --threads N option of a long command: 0 (every core) when absent; InputError unless 1..256.
unsigned ThreadsFromArgs(const Args& args);

// After an interrupted LongWork: at the prompt, prints "interrupted: DONE of TOTAL done" (the
// command then ends normally, with the rows it has); in a script, throws Error so that the script
// stops (a batch run should not go on with half a table as if it were whole).
void ReportInterrupt(Session& session, const std::string& what, std::size_t done, std::size_t total);

}  // namespace ringtoss::shell
