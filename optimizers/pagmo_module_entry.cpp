#include "optimizers/pagmo_algorithm_makers.hpp"
#include "optimizers/pagmo_module.hpp"

namespace evocpg {

namespace {

std::unique_ptr<Optimizer> make_pagmo_optimizer(const config::Config& config,
                                                const PagmoSettings& settings, SearchSpace space,
                                                Repair repair) {
  return std::make_unique<PagmoOptimizer>(std::move(space), make_pagmo_algorithm(config), settings,
                                          std::move(repair));
}

const PagmoModule kModule = {.version = EVOCPG_PACKAGE_VERSION,
                             .make_optimizer = make_pagmo_optimizer};

}  // namespace

}  // namespace evocpg

extern "C" __attribute__((visibility("default"))) const evocpg::PagmoModule* evocpg_pagmo_module() {
  return &evocpg::kModule;
}
