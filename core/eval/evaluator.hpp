#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/cancellation.hpp"
#include "core/eval/evaluation.hpp"

namespace evocpg {

struct Task {
  std::size_t index = 0;  // position in the batch; results come back in this order
  std::vector<double> values;
  std::uint64_t seed = 0;
};

struct TaskResult {
  Evaluation evaluation;
  double wall_time_s = 0.0;
  std::string worker;  // who computed it, for the record; never part of the result's value
};

// Evaluates a batch of candidates of one objective. Implementations (a local thread pool,
// the DDS master) differ in where the work runs, never in what it returns.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Once `cancellation` is cancelled no further task is started and the running ones are
  // abandoned; the call then throws Cancelled unless every task already had its result.
  virtual std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                           const Cancellation& cancellation) = 0;
  virtual std::string description() const = 0;
  virtual int workers() const = 0;
};

}  // namespace evocpg
