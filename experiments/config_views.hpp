#pragma once

#include "core/config/config.hpp"
#include "core/cpg/f1.hpp"
#include "core/cpg/feedback.hpp"
#include "core/cpg/gait.hpp"
#include "core/cpg/matsuoka.hpp"
#include "sim/walk.hpp"

namespace evocpg {

// The typed parameter structs of each module, read from a validated config. The modules
// never see the config itself, so they stay usable (and testable) without one.
cpg::MatsuokaParams matsuoka_params(const config::Config& config);
cpg::GaitParams gait_params(const config::Config& config);
cpg::F1Params f1_params(const config::Config& config);
cpg::FeedbackGains feedback_gains(const config::Config& config);
sim::WalkSettings walk_settings(const config::Config& config);

}  // namespace evocpg
