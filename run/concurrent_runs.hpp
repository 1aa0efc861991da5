#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

#include "core/eval/cancellation.hpp"
#include "run/generation_loop.hpp"

namespace evocpg {

// Runs job(0) .. job(count - 1), each on a thread of its own, starting them in index order
// while fewer than limit() run. limit() is asked again whenever a job ends and every
// `cancellation_poll`, so a pool that grows (DDS workers joining) gets more jobs at once.
// The jobs are handed `halt`, which is cancelled once `stop` is or a job throws: the running
// jobs then stop as a run stops (their completed generations kept), no other job starts,
// and the first exception is rethrown once every started job has returned.
void run_concurrently(std::size_t count, const std::function<std::size_t()>& limit,
                      const std::function<void(std::size_t, const Cancellation& halt)>& job,
                      const Cancellation& stop);

// How many runs go at once on a shared pool: `requested`, or by default (requested 0) enough
// that their batches of `batch` tasks cover the pool, whose size is the larger of
// `capacity` (what is known before any run) and the most workers a run has seen so far (a
// DDS pool grows as workers join). Follow each run's generations with it.
class PoolCoverage final : public GenerationObserver {
 public:
  PoolCoverage(int requested, int capacity, int batch);
  void generation_done(const GenerationOutcome& outcome) override;
  std::size_t limit() const;

 private:
  int requested_;
  int capacity_;
  int batch_;
  std::atomic<int> workers_{0};
};

}  // namespace evocpg
