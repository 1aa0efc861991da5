#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "qea/qea.hpp"

namespace evocpg::qea::testing {

using Objective = std::function<double(const Candidate&)>;

// One ask/tell round; returns the batch that was evaluated.
inline std::vector<Candidate> run_generation(Qea& qea, const Objective& objective) {
  std::vector<Candidate> batch = qea.ask();
  std::vector<double> fitness;
  fitness.reserve(batch.size());
  for (const Candidate& candidate : batch) fitness.push_back(objective(candidate));
  qea.tell(fitness);
  return batch;
}

inline double count_ones(const Candidate& candidate) {
  double ones = 0.0;
  for (std::uint8_t bit : candidate.bits) ones += bit;
  return ones;
}

// A search space of `parameters` unsigned integers of `bits` bits each, decoded to [0, 1].
inline SearchSpace bit_space(int parameters, int bits) {
  SearchSpace space;
  for (int p = 0; p < parameters; ++p) space.parameters.push_back({"p", 0.0, 1.0, bits});
  return space;
}

}  // namespace evocpg::qea::testing
