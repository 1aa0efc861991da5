#pragma once

#include <memory>

#include "core/config/config.hpp"
#include "experiments/problem.hpp"
#include "qea/optimizer.hpp"
#include "qea/qea_settings.hpp"

namespace evocpg {

qea::QeaSettings qea_settings(const config::Config& config, bool minimize);

// The optimiser the config asks for, over the problem's search space.
std::unique_ptr<qea::Optimizer> make_optimizer(const config::Config& config,
                                               const Problem& problem);

}  // namespace evocpg
