#include "optimizers/point_request_thread.hpp"

#include <stdexcept>
#include <utility>

namespace evocpg {

PointRequestThread::PointRequestThread(Solver solver) {
  thread_ = std::thread([this, solver = std::move(solver)] {
    try {
      solver([this](const std::vector<double>& point) { return objective(point); });
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
    const std::lock_guard lock(mutex_);
    state_ = State::finished;
    changed_.notify_all();
  });
  std::unique_lock lock(mutex_);
  try {
    wait_until_solver_pauses(lock);
  } catch (...) {
    // The solver has finished, so the thread ends at once; no destructor will join it.
    lock.unlock();
    thread_.join();
    throw;
  }
}

PointRequestThread::~PointRequestThread() {
  {
    const std::lock_guard lock(mutex_);
    cancelled_ = true;
    changed_.notify_all();
  }
  thread_.join();
}

void PointRequestThread::answer(double value) {
  std::unique_lock lock(mutex_);
  if (state_ != State::requesting) {
    throw std::logic_error("PointRequestThread::answer: the solver has finished");
  }
  value_ = value;
  state_ = State::solving;
  changed_.notify_all();
  wait_until_solver_pauses(lock);
}

std::optional<double> PointRequestThread::objective(const std::vector<double>& point) {
  std::unique_lock lock(mutex_);
  if (cancelled_) return std::nullopt;
  point_ = point;
  state_ = State::requesting;
  changed_.notify_all();
  changed_.wait(lock, [this] { return state_ == State::solving || cancelled_; });
  if (cancelled_) return std::nullopt;
  return value_;
}

void PointRequestThread::wait_until_solver_pauses(std::unique_lock<std::mutex>& lock) {
  changed_.wait(lock, [this] { return state_ != State::solving; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace evocpg
