#include "qea/fitness_json.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace evocpg::qea {

nlohmann::json fitness_to_json(double fitness) {
  if (std::isfinite(fitness)) return fitness;
  if (std::isnan(fitness)) return "nan";
  return fitness > 0.0 ? "inf" : "-inf";
}

double fitness_from_json(const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  const std::string text = value.get<std::string>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::invalid_argument("fitness '" + text + "' is not a number");
}

}  // namespace evocpg::qea
