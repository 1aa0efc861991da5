#include "experiments/optimizer_factory.hpp"

#include <string>

#include "core/config/config_error.hpp"
#include "qea/nlopt_optimizer.hpp"
#include "qea/polished_qea.hpp"
#include "qea/qea.hpp"
#include "qea/random_search.hpp"

namespace evocpg {

namespace {

int budget(const config::Config& config) {
  const auto evaluations = config.integer("optimizer.evaluations");
  return evaluations > 0 ? static_cast<int>(evaluations) : qea_evaluations(config);
}

// NLopt searches the continuous box of the parameters: a constrained binary encoding (whose
// candidates need a repair) has no such box.
void require_continuous(const config::Config& config, const Problem& problem,
                        const std::string& key, const std::string& what) {
  if (problem.repair) {
    throw config::ConfigError(config.where(key), key,
                              what + " needs continuous parameters; objective " +
                                  config.text("objective") +
                                  " is binary (use optimizer.kind=qea or random)");
  }
}

std::unique_ptr<qea::Optimizer> make_nlopt(const config::Config& config, const Problem& problem) {
  require_continuous(config, problem, "optimizer.kind", "optimizer.kind=nlopt");
  qea::NloptSettings settings;
  settings.algorithm = config.text("optimizer.algorithm");
  settings.max_evaluations = budget(config);
  settings.population = static_cast<int>(config.integer("optimizer.population"));
  settings.initial_step = config.real("optimizer.initial_step");
  settings.minimize = problem.minimize;
  settings.seed = static_cast<std::uint64_t>(config.integer("seed"));
  return std::make_unique<qea::NloptOptimizer>(problem.space, settings);
}

std::unique_ptr<qea::Optimizer> make_random(const config::Config& config, const Problem& problem) {
  qea::RandomSearchSettings settings;
  settings.max_evaluations = budget(config);
  const auto batch = config.integer("optimizer.batch");
  settings.batch =
      batch > 0
          ? static_cast<int>(batch)
          : static_cast<int>(config.integer("qea.population") * config.integer("qea.observations"));
  settings.minimize = problem.minimize;
  settings.seed = static_cast<std::uint64_t>(config.integer("seed"));
  return std::make_unique<qea::RandomSearch>(problem.space, settings, problem.repair);
}

std::unique_ptr<qea::Optimizer> make_qea(const config::Config& config, const Problem& problem) {
  const qea::QeaSettings settings = qea_settings(config, problem.minimize);
  if (config.text("optimizer.polish") == "none") {
    return std::make_unique<qea::Qea>(problem.space, settings, problem.repair);
  }
  require_continuous(config, problem, "optimizer.polish", "optimizer.polish");
  qea::NloptSettings polish;
  polish.algorithm = config.text("optimizer.polish");
  polish.max_evaluations = static_cast<int>(config.integer("optimizer.polish_evaluations"));
  polish.initial_step = config.real("optimizer.polish_step");
  return std::make_unique<qea::PolishedQea>(problem.space, settings, polish);
}

}  // namespace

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

int qea_evaluations(const config::Config& config) {
  return static_cast<int>(config.integer("qea.population") * config.integer("qea.observations") *
                          (config.integer("qea.generations") + 1));
}

std::unique_ptr<qea::Optimizer> make_optimizer(const config::Config& config,
                                               const Problem& problem) {
  if (problem.space.parameters.empty()) {
    throw config::ConfigError(config.where("objective"), "parameters",
                              "nothing to optimise: add a parameters section naming config keys "
                              "with min, max and bits");
  }
  const std::string& kind = config.text("optimizer.kind");
  if (kind == "nlopt") return make_nlopt(config, problem);
  if (kind == "random") return make_random(config, problem);
  return make_qea(config, problem);
}

int planned_generations(const config::Config& config) {
  const std::string& kind = config.text("optimizer.kind");
  if (kind == "nlopt") return budget(config);
  const int per_generation =
      static_cast<int>(config.integer("qea.population") * config.integer("qea.observations"));
  if (kind == "random") {
    const auto batch = config.integer("optimizer.batch");
    const int size = batch > 0 ? static_cast<int>(batch) : per_generation;
    return (budget(config) + size - 1) / size;
  }
  const int generations = static_cast<int>(config.integer("qea.generations")) + 1;
  if (config.text("optimizer.polish") == "none") return generations;
  return generations + static_cast<int>(config.integer("optimizer.polish_evaluations"));
}

}  // namespace evocpg
