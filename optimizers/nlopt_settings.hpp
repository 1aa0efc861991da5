#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace evocpg {

// How an NLopt algorithm is run over a SearchSpace's bounds.
struct NloptSettings {
  std::string algorithm = "GN_CRS2_LM";  // one of supported_nlopt_algorithms()
  int max_evaluations = 1000;            // the evaluation budget; never exceeded
  int population = 0;                    // CRS2, ISRES, ESCH; 0 keeps NLopt's default
  // Initial step of the local algorithms as a fraction of each parameter's range; 0 keeps
  // NLopt's default (derived from the bounds).
  double initial_step = 0.0;
  // The first point (x0). Empty: a uniform random point drawn from the seed, so that the
  // seeds of a deterministic local algorithm are different runs.
  std::vector<double> start;
  bool minimize = true;
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the first field that makes no sense.
  void validate() const;

  friend bool operator==(const NloptSettings&, const NloptSettings&) = default;
};

// The settings a saved state records (all but the start, which it records itself).
nlohmann::json to_json(const NloptSettings& settings);

}  // namespace evocpg
