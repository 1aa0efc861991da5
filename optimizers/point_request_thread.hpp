#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace evocpg {

// Turns a solver that calls its objective itself, one point at a time (NLopt), into one whose
// owner is asked for each value: the solver runs on a thread of its own and blocks inside
// each objective call until answer() supplies the value. Only one of the two threads runs at
// any time, so the solver's computation stays sequential and deterministic.
class PointRequestThread {
 public:
  // What the solver calls as its objective. nullopt means the owner is going away: the
  // solver must stop at once (NLopt: nlopt_force_stop) and call it no more.
  using Objective = std::function<std::optional<double>(const std::vector<double>& point)>;
  using Solver = std::function<void(const Objective& objective)>;

  // Starts the solver and returns once it requests its first point or finishes. An exception
  // the solver throws is rethrown here or by answer().
  explicit PointRequestThread(Solver solver);
  // Stops the solver if it is still waiting for a value and joins its thread.
  ~PointRequestThread();
  PointRequestThread(const PointRequestThread&) = delete;
  PointRequestThread& operator=(const PointRequestThread&) = delete;

  bool finished() const { return state_ == State::finished; }
  // The point the solver waits for; only while !finished().
  const std::vector<double>& request() const { return point_; }
  // Hands the value of request() to the solver and returns once it requests the next point or
  // finishes. Throws std::logic_error once finished().
  void answer(double value);

 private:
  enum class State { solving, requesting, finished };

  std::optional<double> objective(const std::vector<double>& point);
  void wait_until_solver_pauses(std::unique_lock<std::mutex>& lock);

  std::mutex mutex_;
  std::condition_variable changed_;
  State state_ = State::solving;
  bool cancelled_ = false;
  std::vector<double> point_;
  double value_ = 0.0;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace evocpg
