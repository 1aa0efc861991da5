#include "run/concurrent_runs.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace evocpg {

namespace {

// A signal handler cancels `stop` and cannot wake a condition variable: the driver looks at
// it this often, which bounds how late the jobs hear of it.
constexpr std::chrono::milliseconds cancellation_poll(50);

}  // namespace

void run_concurrently(std::size_t count, const std::function<std::size_t()>& limit,
                      const std::function<void(std::size_t, const Cancellation& halt)>& job,
                      const Cancellation& stop) {
  Cancellation halt;
  std::mutex mutex;
  std::condition_variable ended;
  std::size_t running = 0;
  std::exception_ptr error;
  std::vector<std::jthread> threads;
  threads.reserve(count);

  std::unique_lock lock(mutex);
  std::size_t next = 0;
  for (;;) {
    if (stop.cancelled() || error) halt.cancel();
    if (halt.cancelled() || next == count) {
      if (running == 0) break;
    } else {
      const std::size_t allowed = std::max<std::size_t>(1, limit());
      while (next < count && running < allowed) {
        ++running;
        threads.emplace_back([&, index = next] {
          std::exception_ptr failure;
          try {
            job(index, halt);
          } catch (...) {
            failure = std::current_exception();
          }
          const std::lock_guard guard(mutex);
          if (failure && !error) error = failure;
          --running;
          ended.notify_one();
        });
        ++next;
      }
    }
    ended.wait_for(lock, cancellation_poll);
  }
  lock.unlock();
  threads.clear();  // joins: each has signalled its end, so none is left waiting on `mutex`
  if (error) std::rethrow_exception(error);
}

PoolCoverage::PoolCoverage(int requested, int capacity, int batch)
    : requested_(requested), capacity_(capacity), batch_(std::max(1, batch)) {}

void PoolCoverage::generation_done(const GenerationOutcome& outcome) {
  int seen = workers_.load();
  while (outcome.workers > seen && !workers_.compare_exchange_weak(seen, outcome.workers)) {
  }
}

std::size_t PoolCoverage::limit() const {
  if (requested_ > 0) return static_cast<std::size_t>(requested_);
  const int pool = std::max({1, capacity_, workers_.load()});
  return static_cast<std::size_t>((pool + batch_ - 1) / batch_);
}

}  // namespace evocpg
