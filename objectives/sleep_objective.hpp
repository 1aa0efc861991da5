#pragma once

#include <chrono>
#include <cstdint>
#include <span>

#include "core/eval/objective.hpp"
#include "objectives/objective_registry.hpp"

namespace evocpg {

// A benchmark objective that models evaluation time and computes nothing: an evaluation
// sleeps a duration drawn from the task's seed and returns De Jong's sphere of the values.
// Both are pure functions of the task, so a run is bit-identical on any worker, and a
// distributed run of it measures the evaluator's own cost at any task length on a machine
// that could not run that many real evaluations at once.
enum class SleepSpread { kUniform, kLogUniform };

struct SleepSettings {
  double min_ms = 20.0;
  double max_ms = 200.0;
  SleepSpread spread = SleepSpread::kUniform;
  int dimensions = 3;
  int parts = 1;  // sleeps an evaluation is made of, each drawn from (seed, part)
};

// The duration the task of `seed` sleeps: in [min_ms, max_ms], uniform or log-uniform,
// drawn with Rng(seed) so that it is the same on every host.
std::chrono::nanoseconds sleep_duration(const SleepSettings& settings, std::uint64_t seed);

class SleepObjective final : public Objective {
 public:
  explicit SleepObjective(SleepSettings settings) : settings_(settings) {}

  // Sleeps in steps of at most `cancellation_poll`, so that an abandoned task ends within one
  // step; metric `sleep_s` is the drawn duration.
  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override;

  // With settings.parts > 1, each part sleeps its own duration; sleep_s of the whole is the sum,
  // part.<k>.sleep_s part k's.
  int parts() const override { return settings_.parts; }
  Evaluation evaluate_part(std::span<const double> values, std::uint64_t seed, int generation,
                           int part, const Cancellation& cancellation) const override;
  Evaluation combine(std::span<const Evaluation> parts, int generation) const override;

  static constexpr std::chrono::milliseconds cancellation_poll{10};

 private:
  Evaluation sleep(std::span<const double> values, std::uint64_t seed,
                   const Cancellation& cancellation) const;

  SleepSettings settings_;
};

// `objective: sleep` and its keys (`sleep.*`).
ObjectiveType sleep_objective_type();

}  // namespace evocpg
