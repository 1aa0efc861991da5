#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/search_space.hpp"

namespace evocpg {

// One point the optimiser wants evaluated. `index` is its position in the generation's
// batch; with the run seed and the generation it is all an objective may draw randomness from.
struct Candidate {
  std::size_t index = 0;
  std::vector<std::uint8_t> bits;  // after repair, exactly what the fitness belongs to
  std::vector<double> values;      // SearchSpace::decode(bits)
};

struct Solution {
  std::vector<std::uint8_t> bits;
  std::vector<double> values;
  double fitness = 0.0;
};

// Ask/tell: the optimiser never calls the objective, so evaluators are free to batch,
// distribute and retry. Every optimiser is deterministic given its seed and the fitnesses told.
class Optimizer {
 public:
  virtual ~Optimizer() = default;

  // Generation of the batch the next ask() returns (0 for the initial population).
  virtual int generation() const = 0;
  // The current generation's candidates; calling it twice without tell() returns the same batch.
  virtual const std::vector<Candidate>& ask() = 0;
  // One fitness per candidate of the last ask(), in the same order.
  virtual void tell(const std::vector<double>& fitness) = 0;

  virtual bool done() const = 0;
  virtual std::string termination_reason() const = 0;  // empty while not done
  virtual bool has_best() const = 0;
  virtual Solution best() const = 0;

  // Complete state (Q-bits, stored solutions, generator, counters) for checkpoints:
  // load(save()) followed by the same tells gives bit-identical asks.
  virtual nlohmann::json save() const = 0;
  virtual void load(const nlohmann::json& state) = 0;
};

}  // namespace evocpg
