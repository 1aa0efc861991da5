#pragma once

#include <memory>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/count_limit.hpp"
#include "core/config/schema.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer.hpp"
#include "qea/qea_settings.hpp"

namespace evocpg {

// The config keys of the optimisers (qea.*, optimizer.*) and the counts of candidates and
// evaluations they make.
std::vector<config::FieldSpec> optimizer_keys();
std::vector<config::CountLimit> optimizer_count_limits();

qea::QeaSettings qea_settings(const config::Config& config, bool minimize);

// QEA's evaluation budget: qea.population x qea.observations x (qea.generations + 1), the
// default budget of the other optimisers so that they compare at equal cost.
int qea_evaluations(const config::Config& config);

// The optimiser the config asks for (optimizer.kind, optimizer.polish), over the problem's
// search space. Throws config::ConfigError for a combination that cannot work (NLopt or a
// polish on a binary problem such as the knapsack).
std::unique_ptr<Optimizer> make_optimizer(const config::Config& config, const Problem& problem);

// How many generations the optimiser will run at most (for progress reports): NLopt's
// generations are single evaluations.
int planned_generations(const config::Config& config);

// How many candidates the optimiser's generations evaluate at once (QEA's population x
// observations, random search's batch, 1 for NLopt), for sharing a pool between runs.
int planned_batch_size(const config::Config& config);

}  // namespace evocpg
