#include "core/parallel/parallel_work.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace ringtoss {
namespace {

TEST(ParallelWorkTest, EveryTaskRunsOnceWhateverTheThreadCount) {
  for (unsigned threads : {1u, 2u, 7u}) {
    std::vector<std::atomic<int>> runs(50);
    std::vector<std::size_t> progress;
    WorkControl control{.progress = [&](std::size_t done, std::size_t) { progress.push_back(done); },
                        .threads = threads};
    const ParallelOutcome outcome = ParallelFor(runs.size(), [&](std::size_t i) { ++runs[i]; }, control);
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
    EXPECT_EQ(outcome.completed(), runs.size());
    EXPECT_FALSE(outcome.cancelled);
    ASSERT_FALSE(progress.empty());
    EXPECT_EQ(progress.front(), 0u);
    EXPECT_EQ(progress.back(), runs.size());
    for (std::size_t k = 1; k < progress.size(); ++k) EXPECT_GT(progress[k], progress[k - 1]);
  }
}

TEST(ParallelWorkTest, AThrowingTaskIsKeptAndTheOthersFinish) {
  const ParallelOutcome outcome = ParallelFor(
      10, [](std::size_t i) { if (i == 3) throw std::runtime_error("task 3"); }, WorkControl{.threads = 2});
  EXPECT_EQ(outcome.completed(), 9u);
  EXPECT_FALSE(outcome.done[3]);
  ASSERT_TRUE(outcome.errors[3]);
  EXPECT_THROW(std::rethrow_exception(outcome.errors[3]), std::runtime_error);
}

TEST(ParallelWorkTest, CancelSkipsTheTasksNotYetStarted) {
  std::atomic<bool> cancel{false};
  std::atomic<int> ran{0};
  WorkControl control{.cancel = &cancel, .threads = 1};
  const ParallelOutcome outcome = ParallelFor(
      100, [&](std::size_t i) { ++ran; if (i == 4) cancel = true; }, control);
  EXPECT_EQ(ran.load(), 5);
  EXPECT_EQ(outcome.completed(), 5u);
  EXPECT_TRUE(outcome.cancelled);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_TRUE(outcome.done[i]);
  for (std::size_t i = 5; i < 100; ++i) EXPECT_FALSE(outcome.done[i]);
}

}  // namespace
}  // namespace ringtoss
