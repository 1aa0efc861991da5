#pragma once

#include <pagmo/algorithm.hpp>

#include "core/config/config.hpp"

namespace evocpg {

// The algorithm the config's pagmo.algorithm names, made from its pagmo.<algorithm>.* settings
// (pagmo_algorithms.hpp) with gen = 1 (an evolve is one generation) and its memory on where it
// has one, seeded later. Throws config::ConfigError naming a setting that pagmo refuses.
pagmo::algorithm make_pagmo_algorithm(const config::Config& config);

}  // namespace evocpg
