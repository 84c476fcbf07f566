#pragma once
// Long work (sweeps, trials, reach maps) as independent tasks run across the machine's cores, with
// progress and cancellation. Each task writes only its own result slot, so the results do not
// depend on how many threads ran them or in which order.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <vector>

namespace ringtoss {

// How the caller watches and stops long work. `cancel` is set from outside (the shell's Ctrl-C
// handler); tasks not yet started are then skipped. `progress(done, total)` is called on the
// calling thread only (never concurrently), whenever the count of finished tasks changes.
struct WorkControl {
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(std::size_t done, std::size_t total)> progress{};
  unsigned threads = 0;  // 0: std::thread::hardware_concurrency()

  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
};

struct ParallelOutcome {
  std::vector<char> done;                   // per task: ran to the end without throwing
  std::vector<std::exception_ptr> errors;   // per task: what it threw (null if nothing)
  bool cancelled = false;                   // work was cancelled before every task started
  std::size_t completed() const;
};

// Runs task(i) once for every i in [0, count) on up to control.threads threads. Blocks until every
// started task has finished. A task's exception is kept in errors[i]; the other tasks go on.
ParallelOutcome ParallelFor(std::size_t count, const std::function<void(std::size_t)>& task,
                            const WorkControl& control = {});

}  // namespace ringtoss
