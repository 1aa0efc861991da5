#include "experiments/f2_objective.hpp"

#include "core/config/config_error.hpp"
#include "experiments/config_views.hpp"
#include "experiments/f1_objective.hpp"

namespace evocpg {

namespace {

bool changes_cpg(const std::string& path) {
  return path.rfind("cpg.", 0) == 0 || path.rfind("gait.", 0) == 0;
}

cpg::CpgModelResult cpg_model(const config::Config& config) {
  return cpg::make_cpg_model(matsuoka_params(config), gait_params(config));
}

}  // namespace

std::shared_ptr<const sim::RobotModel> load_robot(const config::Config& config) {
  const bool built_in = config.text("sim.model").empty();
  const std::filesystem::path file =
      built_in ? std::filesystem::path(EVOCPG_BUILTIN_MODEL) : config.existing_file("sim.model");
  try {
    return std::make_shared<const sim::RobotModel>(sim::RobotModel::from_file(file));
  } catch (const std::exception& e) {
    throw config::ConfigError(config.where("sim.model"), "sim.model", e.what());
  }
}

F2Objective::F2Objective(config::Config base, std::vector<std::string> paths)
    : base_(std::move(base)), paths_(std::move(paths)), robot_(load_robot(base_)) {
  if (std::none_of(paths_.begin(), paths_.end(), changes_cpg)) shared_cpg_ = cpg_model(base_);
}

sim::WalkResult F2Objective::walk(const config::Config& config, bool record_trace,
                                  const Cancellation& cancellation) const {
  const cpg::CpgModelResult own = shared_cpg_ ? cpg::CpgModelResult{} : cpg_model(config);
  const cpg::CpgModelResult& built = shared_cpg_ ? *shared_cpg_ : own;
  if (!built.model) {
    return {{failure_fitness(), built.status, built.reason, {}}, {}};
  }
  sim::WalkSettings settings = walk_settings(config);
  settings.record_trace = record_trace;
  return sim::walk(robot_, *built.model, settings, cancellation);
}

Evaluation F2Objective::evaluate(std::span<const double> values, std::uint64_t,
                                 const Cancellation& cancellation) const {
  return walk(with_values(base_, paths_, values), false, cancellation).evaluation;
}

double F2Objective::failure_fitness() const {
  return 2.0 * base_.real("f2.fall_penalty");
}

}  // namespace evocpg
