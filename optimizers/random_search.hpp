#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/random.hpp"
#include "core/eval/search_space.hpp"
#include "core/optimize/incumbent.hpp"
#include "core/optimize/optimizer.hpp"

namespace evocpg {

struct RandomSearchSettings {
  int max_evaluations = 1000;  // the evaluation budget; never exceeded
  int batch = 20;              // candidates per generation (all evaluated in parallel)
  bool minimize = true;
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the first field that makes no sense.
  void validate() const;

  friend bool operator==(const RandomSearchSettings&, const RandomSearchSettings&) = default;
};

// The floor every optimiser must beat: independent bit strings, each bit 0 or 1 with
// probability 1/2 (uniform over the same binary grid QEA searches), repaired like QEA's and
// decoded. Repairs draw from derive_seed(seed, generation, candidate index); a NaN fitness
// never becomes best().
class RandomSearch final : public IncumbentOptimizer {
 public:
  RandomSearch(SearchSpace space, RandomSearchSettings settings, Repair repair = {});

  int generation() const override { return generation_; }
  // Throws std::logic_error once done().
  const std::vector<Candidate>& ask() override;
  // Throws std::invalid_argument when the count does not match ask(), std::logic_error once
  // done().
  void tell(const std::vector<double>& fitness) override;

 private:
  nlohmann::json settings_json() const override;
  nlohmann::json save_fields() const override;
  // Accepts only a state saved with the same settings over a space of the same size.
  void load_fields(const nlohmann::json& state) override;

  void draw_batch();

  RandomSearchSettings settings_;
  Repair repair_;
  int total_bits_ = 0;

  int generation_ = 0;
  int evaluations_ = 0;
  Rng rng_;
  std::vector<Candidate> batch_;
};

}  // namespace evocpg
