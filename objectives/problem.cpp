#include "objectives/problem.hpp"

#include "core/config/config_error.hpp"
#include "objectives/objective_registry.hpp"

namespace evocpg {

Problem make_problem(const config::Config& config) {
  const std::string& name = config.text("objective");
  const ObjectiveType* type = objective_registry().find(name);
  if (!type) {
    throw config::ConfigError(config.where("objective"), "objective", "unknown objective " + name);
  }
  return type->make(config);
}

void refuse_parameters_changing_nothing(const config::Config& config) {
  for (const config::OptimizedParameter& parameter : config.parameters()) {
    const std::string ignored = objective_ignores(parameter.spec.name, config);
    if (ignored.empty()) continue;
    throw config::ConfigError(parameter.where, "parameters." + parameter.spec.name,
                              "optimising it would change nothing: " + ignored);
  }
}

std::vector<double> current_values(const config::Config& config, const Problem& problem) {
  std::vector<double> values;
  for (const auto& path : problem.config_paths) values.push_back(config.real(path));
  return values;
}

void use_config_parameters(const config::Config& config, Problem& problem) {
  for (const auto& parameter : config.parameters()) {
    problem.space.parameters.push_back(parameter.spec);
    problem.config_paths.push_back(parameter.spec.name);
  }
}

void require_no_parameters(const config::Config& config) {
  if (!config.parameters().empty()) {
    const auto& first = config.parameters().front();
    throw config::ConfigError(first.where, "parameters",
                              "objective " + config.text("objective") +
                                  " has its own search space; remove the parameters section");
  }
}

}  // namespace evocpg
