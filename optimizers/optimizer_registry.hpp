#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/count_limit.hpp"
#include "core/config/plugin_registry.hpp"
#include "core/config/schema.hpp"
#include "core/eval/problem.hpp"
#include "core/optimize/optimizer.hpp"

namespace evocpg {

// What a config's optimiser will do at most: how many candidates a generation evaluates at
// once (what a run puts on a shared pool), how many generations it runs (for progress and
// ETAs) and how many evaluations it spends.
struct OptimizerPlan {
  int batch_size = 1;
  int generations = 0;
  int evaluations = 0;
};

// One kind of optimiser a config may name (`optimizer.kind: NAME`), the same shape as an
// objective type: adding an optimiser to evocpg is adding one of these, from a program's
// main() before its first config is read (examples/one_plus_lambda_es). The schema, the
// command line, the run store and the evaluators need no change.
struct OptimizerType {
  std::string name;
  std::string summary;  // one line, listed in the documentation of `optimizer.kind`
  // The optimiser's own keys. A key several optimisers read (optimizer.evaluations) is
  // declared by each of them, identically (evaluation_budget_key()).
  std::vector<config::FieldSpec> keys;
  std::vector<config::CountLimit> count_limits;
  // From a config validated against a schema holding `keys`, over the problem's search space;
  // throws config::ConfigError, naming the key, for a config or problem it cannot work with.
  std::function<std::unique_ptr<Optimizer>(const config::Config&, const Problem&)> make;
  std::function<OptimizerPlan(const config::Config&)> plan;
  // The budget keys of a config whose increase a resume continues a run to, its history then
  // that of a run given the larger budget from the start (the optimiser's load() continues a
  // state saved under a smaller budget); none when unset.
  std::function<std::vector<std::string>(const config::Config&)> extendable_budgets = {};
};

using OptimizerRegistry = config::PluginRegistry<OptimizerType>;

// The optimisers of this program: the built-in ones (builtin_optimizers.hpp), then whatever
// the program added before it read its first config.
OptimizerRegistry& optimizer_registry();

// `optimizer.kind`, whose choices are the registered types (the first, qea, by default).
config::FieldSpec optimizer_kind_key(const OptimizerRegistry& registry);

// `optimizer.evaluations`, the budget of every optimiser but QEA (whose budget its
// generations make), and its value: 0 means QEA's budget, qea.population x qea.observations
// x (qea.generations + 1), so that optimisers compare at equal cost by default.
config::FieldSpec evaluation_budget_key();
int evaluation_budget(const config::Config& config);

// The type the config's optimizer.kind names; throws config::ConfigError at that key for a
// kind this program does not know.
const OptimizerType& optimizer_type(const config::Config& config);

// The optimiser the config asks for, over the problem's search space. Throws
// config::ConfigError for a problem without parameters, and whatever the type refuses.
std::unique_ptr<Optimizer> make_optimizer(const config::Config& config, const Problem& problem);

// OptimizerType::extendable_budgets of the config's optimiser.
std::vector<std::string> extendable_budgets(const config::Config& config);

// What the config's optimiser plans (OptimizerPlan); 0 generations for an unknown kind.
OptimizerPlan planned(const config::Config& config);
int planned_generations(const config::Config& config);
int planned_batch_size(const config::Config& config);

// Throws config::ConfigError at `key` when the problem is binary (a repair keeps its bit
// strings feasible, knapsack): `what` cannot search a continuous box there.
void require_continuous(const config::Config& config, const Problem& problem,
                        const std::string& key, const std::string& what);

}  // namespace evocpg
