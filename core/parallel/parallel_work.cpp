#include "core/parallel/parallel_work.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace ringtoss {

std::size_t ParallelOutcome::completed() const {
  return static_cast<std::size_t>(std::count(done.begin(), done.end(), char{1}));
}

ParallelOutcome ParallelFor(std::size_t count, const std::function<void(std::size_t)>& task,
                            const WorkControl& control) {
  ParallelOutcome outcome;
  outcome.done.assign(count, 0);
  outcome.errors.assign(count, nullptr);
  if (count == 0) return outcome;

  unsigned threads = control.threads != 0 ? control.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, count));

  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t finished = 0;  // tasks that ended (normally or by throwing), guarded by mutex
  std::size_t workers_left = threads;

  auto worker = [&] {
    for (;;) {
      if (control.cancelled()) break;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) break;
      try {
        task(i);
        outcome.done[i] = 1;  // each slot written by one thread only
      } catch (...) {
        outcome.errors[i] = std::current_exception();
      }
      std::lock_guard lock(mutex);
      ++finished;
      changed.notify_all();
    }
    std::lock_guard lock(mutex);
    --workers_left;
    changed.notify_all();
  };

  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);

  // The calling thread reports progress; it wakes on every finished task, and every 100 ms so
  // that a cancel is seen even while every task is still running.
  std::size_t reported = 0;
  if (control.progress) control.progress(0, count);
  {
    std::unique_lock lock(mutex);
    while (workers_left > 0) {
      changed.wait_for(lock, std::chrono::milliseconds(100));
      if (finished != reported && control.progress) {
        reported = finished;
        lock.unlock();
        control.progress(reported, count);
        lock.lock();
      }
    }
  }
  for (std::thread& thread : pool) thread.join();
  if (finished != reported && control.progress) control.progress(finished, count);
  outcome.cancelled = finished < count && control.cancelled();
  return outcome;
}

}  // namespace ringtoss
