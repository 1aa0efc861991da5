#include "core/eval/evaluation_threads.hpp"

#include <algorithm>

namespace evocpg {

EvaluationThreads::EvaluationThreads(int threads) {
  const int count =
      threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  threads_.reserve(static_cast<std::size_t>(count));
  for (int t = 0; t < count; ++t) threads_.emplace_back([this, t] { work(t); });
}

EvaluationThreads::~EvaluationThreads() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  threads_.clear();  // joins; every batch has returned by now, since run() waits for its own
}

void EvaluationThreads::run(std::size_t count, const std::function<void(std::size_t, int)>& job,
                            const Cancellation& skip) {
  if (count == 0) return;
  Batch batch;
  batch.count = count;
  batch.job = &job;
  batch.skip = &skip;
  std::unique_lock lock(mutex_);
  batches_.push_back(&batch);
  ready_.notify_all();
  batch.done.wait(lock, [&] { return batch.finished == batch.count; });
  if (batch.error) std::rethrow_exception(batch.error);
}

void EvaluationThreads::work(int thread) {
  std::unique_lock lock(mutex_);
  for (;;) {
    ready_.wait(lock, [&] { return stopping_ || !batches_.empty(); });
    if (batches_.empty()) return;  // stopping, with nothing left to hand out
    Batch& batch = *batches_.front();
    const std::size_t index = batch.next++;
    if (batch.next == batch.count) batches_.pop_front();
    if (!batch.error && !batch.skip->cancelled()) {
      lock.unlock();
      try {
        (*batch.job)(index, thread);
      } catch (...) {
        lock.lock();
        if (!batch.error) batch.error = std::current_exception();
        lock.unlock();
      }
      lock.lock();
    }
    // The batch lives on the stack of run(), which returns once the last index is counted.
    if (++batch.finished == batch.count) batch.done.notify_one();
  }
}

}  // namespace evocpg
