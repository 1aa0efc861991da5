#pragma once

#include <bit>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/optimize/optimizer.hpp"

namespace evocpg::qea::testing {

using Objective = std::function<double(const Candidate&)>;

// Everything an optimiser asked, bit for bit, and its final best: two runs are the same run
// exactly when their histories compare equal.
struct History {
  std::vector<std::vector<std::uint64_t>> asked;  // bit patterns of each candidate's values
  std::vector<std::vector<std::uint8_t>> asked_bits;
  std::uint64_t best_fitness_bits = 0;
  bool operator==(const History&) const = default;
};

inline void record(History& history, const Candidate& candidate) {
  std::vector<std::uint64_t> point;
  for (const double x : candidate.values) point.push_back(std::bit_cast<std::uint64_t>(x));
  history.asked.push_back(std::move(point));
  history.asked_bits.push_back(candidate.bits);
}

// Asks, evaluates and tells `generations` times (or until done when negative).
inline void run(Optimizer& optimizer, const Objective& objective, History& history,
                int generations = -1) {
  for (int g = 0; g != generations && !optimizer.done(); ++g) {
    const std::vector<Candidate> batch = optimizer.ask();
    std::vector<double> fitness;
    for (const Candidate& candidate : batch) {
      record(history, candidate);
      fitness.push_back(objective(candidate));
    }
    optimizer.tell(fitness);
  }
  if (optimizer.done() && optimizer.has_best()) {
    history.best_fitness_bits = std::bit_cast<std::uint64_t>(optimizer.best().fitness);
  }
}

// The same optimiser run uninterrupted, and stopped after `stop_after` generations, saved to
// JSON text, loaded into a fresh instance from `make` and continued to the end.
template <typename Make>
History uninterrupted(const Make& make, const Objective& objective) {
  auto optimizer = make();
  History history;
  run(*optimizer, objective, history);
  return history;
}

template <typename Make>
History resumed(const Make& make, const Objective& objective, int stop_after) {
  History history;
  std::string checkpoint;
  {
    auto first = make();
    run(*first, objective, history, stop_after);
    checkpoint = first->save().dump();
  }
  auto second = make();
  second->load(nlohmann::json::parse(checkpoint));
  run(*second, objective, history);
  return history;
}

}  // namespace evocpg::qea::testing
