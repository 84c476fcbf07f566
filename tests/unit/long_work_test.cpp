// Ctrl-C during long work, for real: SIGINT raised while a ParallelFor runs under a LongWork
// stops it (tasks not started are skipped, the running ones finish), and the handler that was
// there before comes back afterwards.

#include "shell/long_work.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <sstream>
#include <thread>

#include "shell/command_table.h"
#include "shell/session.h"

namespace ringtoss::shell {
namespace {

std::atomic<int> g_outer_signals{0};
void OuterHandler(int) { ++g_outer_signals; }

struct OuterHandlerScope {
  OuterHandlerScope() {
    struct sigaction action = {};
    action.sa_handler = OuterHandler;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &saved);
  }
  ~OuterHandlerScope() { sigaction(SIGINT, &saved, nullptr); }
  struct sigaction saved = {};
};

TEST(LongWorkTest, SigintCancelsTheWorkAndTheOldHandlerComesBack) {
  OuterHandlerScope outer;
  g_outer_signals = 0;
  CommandTable table;
  std::ostringstream out;
  Session session(table, out);
  std::ostringstream progress;
  constexpr std::size_t kTasks = 200;
  ParallelOutcome outcome;
  {
    LongWork work(session, "test work", &progress);
    work.set_threads(2);
    outcome = ParallelFor(
        kTasks,
        [](std::size_t i) {
          if (i == 10) std::raise(SIGINT);  // as a terminal's Ctrl-C would
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        },
        work.control());
    EXPECT_TRUE(work.interrupted());
  }
  EXPECT_TRUE(outcome.cancelled);
  EXPECT_GE(outcome.completed(), 11u);       // the task that raised it, and those before
  EXPECT_LE(outcome.completed(), 10u + 3u);  // at most the two running ones more
  EXPECT_EQ(g_outer_signals.load(), 0);      // the work's handler took it, not the outer one
  // The progress line went where it was told, "\r"-updated, and was cleared at the end.
  const std::string text = progress.str();
  EXPECT_NE(text.find("\rtest work: 0/200 done"), std::string::npos);
  EXPECT_EQ(text.back(), '\r');
  // Afterwards SIGINT is the outer handler's again.
  std::raise(SIGINT);
  EXPECT_EQ(g_outer_signals.load(), 1);
}

TEST(LongWorkTest, NoProgressInBatchAndNoCancelWithoutSigint) {
  CommandTable table;
  std::ostringstream out;
  Session session(table, out);  // not interactive: no progress line
  LongWork work(session, "batch work");
  EXPECT_FALSE(work.control().progress);
  const ParallelOutcome outcome = ParallelFor(20, [](std::size_t) {}, work.control());
  EXPECT_FALSE(outcome.cancelled);
  EXPECT_EQ(outcome.completed(), 20u);
  EXPECT_FALSE(work.interrupted());
}

}  // namespace
}  // namespace ringtoss::shell
