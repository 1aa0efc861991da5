#pragma once

#include <atomic>
#include <stdexcept>

namespace evocpg {

// Asks work in progress to stop: whoever may have to abandon a computation (an evaluator, an
// objective's rollout, a worker's task of a run that ended) is handed one explicitly and polls
// it. cancel() is one lock-free store, so a signal handler may call it.
class Cancellation {
 public:
  Cancellation() = default;
  Cancellation(const Cancellation&) = delete;
  Cancellation& operator=(const Cancellation&) = delete;

  // True when it had been cancelled already.
  bool cancel() noexcept { return cancelled_.exchange(true, std::memory_order_relaxed); }
  bool cancelled() const noexcept { return cancelled_.load(std::memory_order_relaxed); }

  // One that is never cancelled, for work nobody interrupts (a single `evocpg eval`, a test).
  static const Cancellation& never() {
    static const Cancellation none;
    return none;
  }

 private:
  static_assert(std::atomic<bool>::is_always_lock_free);
  std::atomic<bool> cancelled_{false};
};

// Thrown by Evaluator::evaluate when its batch was cancelled before every task had a result:
// the batch has no results, and nothing of it may be recorded.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace evocpg
