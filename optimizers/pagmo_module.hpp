#pragma once

#include <memory>

#include "core/config/config.hpp"
#include "core/eval/search_space.hpp"
#include "core/optimize/optimizer.hpp"
#include "optimizers/pagmo_optimizer.hpp"

namespace evocpg {

// pagmo2's algorithms live in a module of their own, evocpg_pagmo.so, opened the first time a
// pagmo optimiser is made. Loading libpagmo costs a process about 35 MB of memory (its static
// tables are copied at load) and a part of its start-up; most processes (status, show, a
// worker of a QEA run) never use it. The rest of the pagmo family (its keys, its plan, its
// checks of a config) needs no pagmo and stays in the program.
struct PagmoModule {
  // The evocpg version the module was built as: a module of another build is refused.
  const char* version;
  // The algorithm pagmo.algorithm names, made from the config's settings (ConfigError at a
  // setting pagmo refuses), behind ask/tell (PagmoOptimizer).
  std::unique_ptr<Optimizer> (*make_optimizer)(const config::Config& config,
                                               const PagmoSettings& settings, SearchSpace space,
                                               Repair repair);
};

// The module, opened on first use and kept for the life of the process. Throws
// std::runtime_error naming the module when it cannot be found, opened or is of another build.
const PagmoModule& pagmo_module();

}  // namespace evocpg

// The one symbol the module exports.
extern "C" const evocpg::PagmoModule* evocpg_pagmo_module();
