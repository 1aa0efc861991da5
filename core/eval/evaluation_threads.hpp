#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/eval/cancellation.hpp"

namespace evocpg {

// Threads that run the tasks of any number of batches, the oldest batch first, so that runs
// sharing them (the concurrent points of a sweep, the seeds of an experiment) share the
// cores rather than each starting a thread per core.
class EvaluationThreads {
 public:
  // threads == 0 means one per hardware core.
  explicit EvaluationThreads(int threads);
  ~EvaluationThreads();
  EvaluationThreads(const EvaluationThreads&) = delete;
  EvaluationThreads& operator=(const EvaluationThreads&) = delete;

  int size() const { return static_cast<int>(threads_.size()); }

  // Calls job(i, thread) for i = 0 .. count - 1 on the threads and returns when each index
  // has run or been skipped: an index that has not started once `skip` is cancelled is
  // skipped. `thread` (0 .. size() - 1) names the thread. The first exception of a job is
  // rethrown once the batch is over, and its remaining indices are skipped.
  void run(std::size_t count, const std::function<void(std::size_t, int)>& job,
           const Cancellation& skip);

 private:
  struct Batch {
    std::size_t count = 0;
    std::size_t next = 0;      // the first index not handed out
    std::size_t finished = 0;  // indices run or skipped
    const std::function<void(std::size_t, int)>* job = nullptr;
    const Cancellation* skip = nullptr;
    std::exception_ptr error;
    std::condition_variable done;
  };

  void work(int thread);

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Batch*> batches_;  // those with indices not yet handed out, oldest first
  bool stopping_ = false;
  std::vector<std::jthread> threads_;
};

}  // namespace evocpg
