#include "objectives/sleep_objective.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <utility>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "core/config/section_table.hpp"
#include "core/eval/random.hpp"
#include "core/eval/seeding.hpp"
#include "objectives/dejong.hpp"

namespace evocpg {

namespace {

using Clock = std::chrono::steady_clock;

// The sleep objective's keys, bound once to SleepSettings, whose initialisers are their
// defaults.
const config::SectionTable<SleepSettings>& sleep_table() {
  using namespace config::declare;
  static const auto table = [] {
    config::SectionTable<SleepSettings> t;
    t.real(
        "sleep.min_ms", [](auto& s) -> auto& { return s.min_ms; }, at_least(0), at_most(3.6e6),
        "ms", "Shortest evaluation of the sleep benchmark objective.");
    t.real(
        "sleep.max_ms", [](auto& s) -> auto& { return s.max_ms; }, at_least(0), at_most(3.6e6),
        "ms", "Longest evaluation of the sleep benchmark objective (at least sleep.min_ms).");
    t.choice<SleepSpread>(
        "sleep.spread", [](auto& s) -> auto& { return s.spread; },
        {{"uniform", SleepSpread::kUniform}, {"log_uniform", SleepSpread::kLogUniform}},
        "How the durations are spread over [sleep.min_ms, sleep.max_ms], drawn "
        "from each task's seed; log_uniform needs sleep.min_ms > 0.");
    t.integer(
        "sleep.dimensions", [](auto& s) -> auto& { return s.dimensions; }, at_least(1),
        at_most(1000),
        "Variables of the sphere function the sleep objective returns, each in [-5.12, "
        "5.12] with 18 bits.");
    t.integer(
         "sleep.parts", [](auto& s) -> auto& { return s.parts; }, at_least(1), at_most(1000),
         "Parts of an evaluation, each a sleep of its own (as an f2 evaluation's scenario "
         "walks are): the master hands each out as a task.")
        .added_later();
    return t;
  }();
  return table;
}

std::vector<config::FieldSpec> sleep_keys() {
  return sleep_table().keys();
}

SleepSettings sleep_settings(const config::Config& config) {
  const SleepSettings settings = sleep_table().decode(config);
  if (settings.max_ms < settings.min_ms) {
    throw config::ConfigError(config.where("sleep.max_ms"), "sleep.max_ms",
                              "less than sleep.min_ms");
  }
  if (settings.spread == SleepSpread::kLogUniform && settings.min_ms <= 0) {
    throw config::ConfigError(config.where("sleep.min_ms"), "sleep.min_ms",
                              "must be above 0 for sleep.spread=log_uniform");
  }
  return settings;
}

SearchSpace sphere_space(int dimensions) {
  SearchSpace space;
  for (int v = 1; v <= dimensions; ++v) {
    std::string name = "x";
    name += std::to_string(v);
    space.parameters.push_back(ParameterSpec{std::move(name), -5.12, 5.12, 18});
  }
  return space;
}

}  // namespace

std::chrono::nanoseconds sleep_duration(const SleepSettings& settings, std::uint64_t seed) {
  Rng rng(seed);
  const double u = rng.uniform01();
  const double ms = settings.spread == SleepSpread::kLogUniform
                        ? settings.min_ms * std::pow(settings.max_ms / settings.min_ms, u)
                        : settings.min_ms + (settings.max_ms - settings.min_ms) * u;
  // u < 1, but pow and the rounding of the product may still land a hair outside.
  const double bounded = std::fmin(settings.max_ms, std::fmax(settings.min_ms, ms));
  return std::chrono::nanoseconds(std::llround(bounded * 1e6));
}

Evaluation SleepObjective::evaluate(std::span<const double> values, std::uint64_t seed,
                                    const Cancellation& cancellation) const {
  if (settings_.parts > 1) return evaluate_whole(*this, values, seed, 0, cancellation);
  return sleep(values, seed, cancellation);
}

Evaluation SleepObjective::evaluate_part(std::span<const double> values, std::uint64_t seed,
                                         int generation, int part,
                                         const Cancellation& cancellation) const {
  if (settings_.parts == 1) {
    return Objective::evaluate_part(values, seed, generation, part, cancellation);
  }
  return sleep(values, derive_seed(seed, static_cast<std::uint64_t>(part), 0), cancellation);
}

Evaluation SleepObjective::combine(std::span<const Evaluation> parts, int generation) const {
  if (settings_.parts == 1) return Objective::combine(parts, generation);
  Evaluation combined = parts.front();
  combined.metrics["sleep_s"] = 0.0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Evaluation& part = parts[k];
    if (part.status != EvalStatus::ok) return part;
    combined.metrics["sleep_s"] += part.metrics.at("sleep_s");
    // Each task's own length, so that a benchmark can pack the tasks the master handed out
    // rather than the candidates.
    combined.metrics["part." + std::to_string(k) + ".sleep_s"] = part.metrics.at("sleep_s");
  }
  return combined;
}

Evaluation SleepObjective::sleep(std::span<const double> values, std::uint64_t seed,
                                 const Cancellation& cancellation) const {
  const std::chrono::nanoseconds duration = sleep_duration(settings_, seed);
  const auto end = Clock::now() + duration;
  for (auto now = Clock::now(); now < end; now = Clock::now()) {
    if (cancellation.cancelled()) {
      return {failure_fitness(), EvalStatus::cancelled, "cancelled while sleeping", {}};
    }
    std::this_thread::sleep_for(std::min<Clock::duration>(end - now, cancellation_poll));
  }
  return {dejong_sphere(values),
          EvalStatus::ok,
          "",
          {{"sleep_s", std::chrono::duration<double>(duration).count()}}};
}

double SleepObjective::failure_fitness() const {
  return HUGE_VAL;
}

ObjectiveType sleep_objective_type() {
  return {"sleep",
          "benchmark: sleeps a duration drawn from the task's seed, returns a sphere",
          sleep_keys(),
          {},
          [](const config::Config& config) {
            require_no_parameters(config);
            const SleepSettings settings = sleep_settings(config);
            Problem problem;
            problem.space = sphere_space(settings.dimensions);
            problem.objective = std::make_unique<SleepObjective>(settings);
            problem.minimize = true;
            return problem;
          },
          {}};
}

}  // namespace evocpg
