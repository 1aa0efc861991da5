#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/count_limit.hpp"
#include "core/config/schema.hpp"
#include "cpg/f1.hpp"
#include "cpg/gait.hpp"
#include "cpg/matsuoka.hpp"
#include "sim/walk.hpp"

namespace evocpg {

// The paper's controller and walk as typed values, compiled once from a validated config:
// the cpg (eqs 1-3), gait (eqs 4-16), feedback (eqs 17-22), f1 (eq 23), sim, walk and f2
// (eq 24) sections, each in the struct of the module it configures. The modules never see
// the config itself, so they stay usable (and testable) without one.
struct WalkSpec {
  cpg::MatsuokaParams cpg;
  cpg::GaitParams gait;
  cpg::F1Params f1;
  // Everything of the walk but the two optional parts below, which settings() adds.
  sim::WalkSettings walk;
  bool soft_contact = true;
  sim::SoftContact contact;
  sim::Push push;  // an impulse of 0 is no push

  // The walk as sim::walk() takes it.
  sim::WalkSettings settings() const;
};

WalkSpec compile_walk_spec(const config::Config& config);

// The config keys of the spec's sections, and the counts of steps and samples they make.
std::vector<config::FieldSpec> walk_spec_keys();
std::vector<config::CountLimit> walk_spec_count_limits();

// Writes one optimised value into a spec: what a `parameters:` key becomes once, at load.
using SpecSetter = std::function<void(WalkSpec& spec, double value)>;

// The setter of a real-valued key of the spec's sections; empty for any other key.
SpecSetter walk_spec_setter(std::string_view path);

// The setters of the config's `parameters:`, in their order. Throws config::ConfigError at
// the parameter for a key the walk spec does not hold (it could not change the objective).
std::vector<SpecSetter> bind_walk_parameters(const config::Config& config);

// The spec with `values` written by `setters` (one value each, in order).
WalkSpec with_values(const WalkSpec& base, const std::vector<SpecSetter>& setters,
                     std::span<const double> values);

}  // namespace evocpg
