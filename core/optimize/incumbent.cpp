#include "core/optimize/incumbent.hpp"

#include <cstdint>

#include "core/optimize/saved_state.hpp"

namespace evocpg {

IncumbentOptimizer::IncumbentOptimizer(const char* name, const char* format, SearchSpace space)
    : space_(std::move(space)), name_(name), format_(format) {
  space_.validate();
}

Solution IncumbentOptimizer::best() const {
  return incumbent_.best((std::string(name_) + "::best").c_str());
}

nlohmann::json IncumbentOptimizer::save() const {
  return saved_state(*this, format_, settings_json(), save_fields());
}

bool IncumbentOptimizer::saved_under_smaller_budget(const nlohmann::json& state) const {
  const std::string field = budget_setting();
  if (field.empty() || !state.is_object() || !state.contains("settings")) return false;
  const nlohmann::json& saved = state.at("settings");
  if (!saved.is_object() || !saved.contains(field) || !saved.at(field).is_number_integer()) {
    return false;
  }
  return saved.at(field).get<std::int64_t>() < settings_json().at(field).get<std::int64_t>();
}

void IncumbentOptimizer::load(const nlohmann::json& state) {
  const bool extended = saved_under_smaller_budget(state);
  nlohmann::json own = state;
  if (extended) own["settings"][budget_setting()] = settings_json().at(budget_setting());
  check_saved_state(own, name_, format_, settings_json());
  std::optional<Solution> best;
  try {
    best = saved_best(own, space_);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(name_) + "::load: " + e.what());
  }
  const bool done = own.at("done").get<bool>();
  std::string reason = own.at("termination_reason").get<std::string>();
  load_fields(own);
  incumbent_.restore(best.has_value(), best.value_or(Solution{}), done, std::move(reason));
  if (extended) continue_under_larger_budget();
}

}  // namespace evocpg
