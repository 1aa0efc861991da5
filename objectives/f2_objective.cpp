#include "objectives/f2_objective.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/data/data_directory.hpp"

namespace evocpg {

namespace {

bool changes_cpg(const config::OptimizedParameter& parameter) {
  return parameter.path.rfind("cpg.", 0) == 0 || parameter.path.rfind("gait.", 0) == 0;
}

}  // namespace

std::shared_ptr<const sim::RobotModel> load_robot(const config::Config& config) {
  const bool built_in = config.text("sim.model").empty();
  const std::filesystem::path file =
      built_in ? builtin_robot_model() : config.existing_file("sim.model");
  try {
    return std::make_shared<const sim::RobotModel>(sim::RobotModel::from_file(file));
  } catch (const std::exception& e) {
    throw config::ConfigError(config.where("sim.model"), "sim.model", e.what());
  }
}

F2Objective::F2Objective(const config::Config& config)
    : spec_(compile_walk_spec(config)),
      setters_(bind_walk_parameters(config)),
      robot_(load_robot(config)) {
  if (std::none_of(config.parameters().begin(), config.parameters().end(), changes_cpg)) {
    shared_cpg_ = cpg::make_cpg_model(spec_.cpg, spec_.gait);
  }
}

sim::WalkResult F2Objective::walk(const WalkSpec& spec, bool record_trace,
                                  const Cancellation& cancellation) const {
  const cpg::CpgModelResult own =
      shared_cpg_ ? cpg::CpgModelResult{} : cpg::make_cpg_model(spec.cpg, spec.gait);
  const cpg::CpgModelResult& built = shared_cpg_ ? *shared_cpg_ : own;
  if (!built.model) {
    return {{failure_fitness(), built.status, built.reason, {}}, {}};
  }
  sim::WalkSettings settings = spec.settings();
  settings.record_trace = record_trace;
  return sim::walk(robot_, *built.model, settings, cancellation);
}

sim::WalkResult F2Objective::walk(bool record_trace, const Cancellation& cancellation) const {
  return walk(spec_, record_trace, cancellation);
}

Evaluation F2Objective::evaluate(std::span<const double> values, std::uint64_t,
                                 const Cancellation& cancellation) const {
  return walk(with_values(spec_, setters_, values), false, cancellation).evaluation;
}

double F2Objective::failure_fitness() const {
  return sim::failed_walk_fitness(spec_.walk);
}

}  // namespace evocpg
