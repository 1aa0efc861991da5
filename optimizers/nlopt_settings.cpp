#include "optimizers/nlopt_settings.hpp"

#include <cmath>
#include <stdexcept>

#include "optimizers/nlopt_handle.hpp"

namespace evocpg {

void NloptSettings::validate() const {
  nlopt_algorithm_named(algorithm);
  if (max_evaluations < 1) {
    throw std::invalid_argument("NloptSettings.max_evaluations must be at least 1");
  }
  if (population < 0) throw std::invalid_argument("NloptSettings.population must be >= 0");
  if (!(initial_step >= 0.0 && initial_step <= 1.0)) {
    throw std::invalid_argument("NloptSettings.initial_step must be in [0, 1]");
  }
  for (const double x : start) {
    if (!std::isfinite(x)) throw std::invalid_argument("NloptSettings.start must be finite");
  }
}

nlohmann::json to_json(const NloptSettings& settings) {
  return {{"algorithm", settings.algorithm},   {"max_evaluations", settings.max_evaluations},
          {"population", settings.population}, {"initial_step", settings.initial_step},
          {"minimize", settings.minimize},     {"seed", settings.seed}};
}

}  // namespace evocpg
