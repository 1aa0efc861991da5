#include "core/optimize/incumbent.hpp"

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

void IncumbentOptimizer::load(const nlohmann::json& state) {
  check_saved_state(state, name_, format_, settings_json());
  std::optional<Solution> best;
  try {
    best = saved_best(state, space_);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(name_) + "::load: " + e.what());
  }
  const bool done = state.at("done").get<bool>();
  std::string reason = state.at("termination_reason").get<std::string>();
  load_fields(state);
  incumbent_.restore(best.has_value(), best.value_or(Solution{}), done, std::move(reason));
}

}  // namespace evocpg
