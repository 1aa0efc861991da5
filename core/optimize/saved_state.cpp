#include "core/optimize/saved_state.hpp"

#include <stdexcept>
#include <string>

#include "core/json/json_number.hpp"

namespace evocpg {

nlohmann::json saved_state(const Optimizer& optimizer, std::string_view format,
                           nlohmann::json settings, nlohmann::json own_fields) {
  nlohmann::json best = nullptr;
  if (optimizer.has_best()) {
    const Solution solution = optimizer.best();
    if (solution.bits.empty()) {
      best = {{"values", solution.values}, {"fitness", json_number(solution.fitness)}};
    } else {
      best = {{"bits", to_bit_text(solution.bits)}, {"fitness", json_number(solution.fitness)}};
    }
  }
  nlohmann::json state = std::move(own_fields);
  state["format"] = std::string(format);
  state["settings"] = std::move(settings);
  state["best"] = std::move(best);
  state["done"] = optimizer.done();
  state["termination_reason"] = optimizer.termination_reason();
  return state;
}

void check_saved_state(const nlohmann::json& state, std::string_view who, std::string_view format,
                       const nlohmann::json& settings) {
  const std::string prefix = std::string(who) + "::load: ";
  if (!state.is_object() || state.value("format", std::string()) != format) {
    throw std::invalid_argument(prefix + "not a state of format " + std::string(format));
  }
  const nlohmann::json& saved = state.at("settings");
  if (saved == settings) return;
  for (const auto& [field, value] : settings.items()) {
    if (!saved.contains(field) || saved.at(field) != value) {
      throw std::invalid_argument(prefix + "state was saved with another setting of " + field);
    }
  }
  throw std::invalid_argument(prefix + "state was saved with settings this optimiser lacks");
}

std::optional<Solution> saved_best(const nlohmann::json& state, const SearchSpace& space) {
  const nlohmann::json& best = state.at("best");
  if (best.is_null()) return std::nullopt;
  Solution solution;
  if (best.contains("bits")) {
    solution.bits = bits_from_text(best.at("bits").get<std::string>(), space.total_bits());
    solution.values = space.decode(solution.bits);
  } else {
    solution.values = best.at("values").get<std::vector<double>>();
    if (solution.values.size() != space.parameters.size()) {
      throw std::invalid_argument("best has " + std::to_string(solution.values.size()) +
                                  " values, the space " + std::to_string(space.parameters.size()) +
                                  " parameters");
    }
  }
  solution.fitness = number_from_json(best.at("fitness"));
  return solution;
}

}  // namespace evocpg
