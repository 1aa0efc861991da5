#include "experiments/optimizer_factory.hpp"

#include <string>

#include "core/config/config_error.hpp"
#include "qea/qea.hpp"

namespace evocpg {

qea::QeaSettings qea_settings(const config::Config& config, bool minimize) {
  qea::QeaSettings s;
  s.population = static_cast<int>(config.integer("qea.population"));
  s.observations = static_cast<int>(config.integer("qea.observations"));
  s.max_generations = static_cast<int>(config.integer("qea.generations"));
  for (int i = 0; i < 8; ++i) {
    s.rotation_table[i] = config.real("qea.rotation.theta" + std::to_string(i + 1));
  }
  s.local_group_size = static_cast<int>(config.integer("qea.local_group"));
  s.local_period = static_cast<int>(config.integer("qea.local_period"));
  s.global_period = static_cast<int>(config.integer("qea.global_period"));
  s.gamma = config.real("qea.gamma");
  s.h_epsilon = config.real("qea.h_epsilon");
  s.minimize = minimize;
  s.seed = static_cast<std::uint64_t>(config.integer("seed"));
  return s;
}

std::unique_ptr<qea::Optimizer> make_optimizer(const config::Config& config,
                                               const Problem& problem) {
  if (problem.space.parameters.empty()) {
    throw config::ConfigError(config.where("objective"), "parameters",
                              "nothing to optimise: add a parameters section naming config keys "
                              "with min, max and bits");
  }
  return std::make_unique<qea::Qea>(problem.space, qea_settings(config, problem.minimize),
                                    problem.repair);
}

}  // namespace evocpg
