#include "optimizers/optimizer_registry.hpp"

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "optimizers/builtin_optimizers.hpp"

namespace evocpg {

OptimizerRegistry& optimizer_registry() {
  static OptimizerRegistry registry = [] {
    OptimizerRegistry builtins("optimizer");
    for (OptimizerType& type : builtin_optimizers()) builtins.add(std::move(type));
    return builtins;
  }();
  return registry;
}

config::FieldSpec optimizer_kind_key(const OptimizerRegistry& registry) {
  std::vector<std::string> names;
  std::string doc = "The optimiser:";
  for (const OptimizerType& type : registry.types()) {
    names.push_back(type.name);
    doc += (names.size() == 1 ? " " : "; ") + type.name + ": " + type.summary;
  }
  return config::declare::choice("optimizer.kind", names.front(), names, doc + ".");
}

config::FieldSpec evaluation_budget_key() {
  using namespace config::declare;
  return integer("optimizer.evaluations", 0, at_least(0), at_most(kMaxEvaluations),
                 "Evaluation budget of every optimizer.kind but qea; 0 means QEA's: "
                 "qea.population x qea.observations x (qea.generations + 1).");
}

int evaluation_budget(const config::Config& config) {
  const auto evaluations = config.integer("optimizer.evaluations");
  if (evaluations > 0) return static_cast<int>(evaluations);
  return static_cast<int>(config.integer("qea.population") * config.integer("qea.observations") *
                          (config.integer("qea.generations") + 1));
}

const OptimizerType& optimizer_type(const config::Config& config) {
  const std::string& kind = config.text("optimizer.kind");
  const OptimizerType* type = optimizer_registry().find(kind);
  if (!type) {
    throw config::ConfigError(config.where("optimizer.kind"), "optimizer.kind",
                              "unknown optimizer " + kind);
  }
  return *type;
}

std::unique_ptr<Optimizer> make_optimizer(const config::Config& config, const Problem& problem) {
  if (problem.space.parameters.empty()) {
    throw config::ConfigError(config.where("objective"), "parameters",
                              "nothing to optimise: add a parameters section naming config keys "
                              "with min, max and bits");
  }
  return optimizer_type(config).make(config, problem);
}

OptimizerPlan planned(const config::Config& config) {
  const OptimizerType* type = optimizer_registry().find(config.text("optimizer.kind"));
  return type ? type->plan(config) : OptimizerPlan{};
}

std::vector<std::string> extendable_budgets(const config::Config& config) {
  const OptimizerType& type = optimizer_type(config);
  return type.extendable_budgets ? type.extendable_budgets(config) : std::vector<std::string>{};
}

int planned_generations(const config::Config& config) {
  return planned(config).generations;
}

int planned_batch_size(const config::Config& config) {
  return planned(config).batch_size;
}

void require_continuous(const config::Config& config, const Problem& problem,
                        const std::string& key, const std::string& what) {
  if (problem.binary()) {
    throw config::ConfigError(config.where(key), key,
                              what + " needs continuous parameters; objective " +
                                  config.text("objective") +
                                  " is binary (use optimizer.kind=qea or random)");
  }
}

}  // namespace evocpg
