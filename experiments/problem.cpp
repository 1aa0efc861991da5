#include "experiments/problem.hpp"

#include <cmath>
#include <stdexcept>

#include "core/config/config_error.hpp"
#include "experiments/f1_objective.hpp"
#include "experiments/f2_objective.hpp"
#include "qea/problems/dejong.hpp"
#include "qea/problems/knapsack.hpp"

namespace evocpg {

namespace {

class DeJongObjective final : public Objective {
 public:
  DeJongObjective(qea::DeJongFunction function, bool noise) : function_(function), noise_(noise) {}

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation&) const override {
    return {qea::dejong(function_, values, noise_, seed), EvalStatus::ok, "", {}};
  }
  double failure_fitness() const override { return HUGE_VAL; }

 private:
  qea::DeJongFunction function_;
  bool noise_;
};

class KnapsackObjective final : public Objective {
 public:
  explicit KnapsackObjective(qea::KnapsackInstance instance) : instance_(std::move(instance)) {}

  Evaluation evaluate(std::span<const double> values, std::uint64_t,
                      const Cancellation&) const override {
    std::vector<std::uint8_t> selected(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) selected[i] = values[i] >= 0.5 ? 1 : 0;
    const double weight = qea::total_weight(instance_, selected);
    Evaluation evaluation{qea::total_profit(instance_, selected),
                          EvalStatus::ok,
                          "",
                          {{"weight", weight}, {"capacity", instance_.capacity}}};
    if (weight > instance_.capacity) {
      evaluation = {failure_fitness(), EvalStatus::invalid, "the selection exceeds the capacity",
                    evaluation.metrics};
    }
    return evaluation;
  }
  double failure_fitness() const override { return 0.0; }

 private:
  qea::KnapsackInstance instance_;
};

void require_no_parameters(const config::Config& config, const std::string& objective) {
  if (!config.parameters().empty()) {
    const auto& first = config.parameters().front();
    throw config::ConfigError(
        first.where, "parameters",
        "objective " + objective + " has its own search space; remove the parameters section");
  }
}

qea::KnapsackInstance knapsack_instance(const config::Config& config) {
  const double capacity = config.real("knapsack.capacity");
  const std::optional<double> given = capacity > 0 ? std::optional<double>(capacity) : std::nullopt;
  if (config.text("knapsack.instance").empty()) {
    qea::KnapsackInstance instance = qea::generate_knapsack(
        static_cast<std::size_t>(config.integer("knapsack.items")),
        static_cast<std::uint64_t>(config.integer("knapsack.instance_seed")));
    if (given) instance.capacity = *given;
    return instance;
  }
  const auto file = config.existing_file("knapsack.instance");
  try {
    return qea::load_knapsack(file, given);
  } catch (const std::runtime_error& e) {
    throw config::ConfigError(config.where("knapsack.instance"), "knapsack.instance", e.what());
  }
}

}  // namespace

Problem make_problem(const config::Config& config) {
  const std::string& name = config.text("objective");
  Problem problem;
  if (name.rfind("dejong", 0) == 0) {
    require_no_parameters(config, name);
    const auto function = static_cast<qea::DeJongFunction>(std::stoi(name.substr(6)));
    problem.objective = std::make_unique<DeJongObjective>(function, config.boolean("dejong.noise"));
    problem.space = qea::dejong_search_space(function);
    problem.minimize = true;
    return problem;
  }
  if (name == "knapsack") {
    require_no_parameters(config, name);
    qea::KnapsackInstance instance = knapsack_instance(config);
    problem.space = qea::knapsack_search_space(instance);
    problem.repair = qea::knapsack_repair(instance);
    problem.objective = std::make_unique<KnapsackObjective>(std::move(instance));
    problem.minimize = false;
    return problem;
  }
  // Objectives over config keys: the `parameters:` section says which keys are optimised.
  for (const auto& parameter : config.parameters()) {
    problem.space.parameters.push_back(
        {parameter.path, parameter.min, parameter.max, parameter.bits});
    problem.config_paths.push_back(parameter.path);
  }
  if (name == "f1") {
    problem.objective = std::make_unique<F1Objective>(config, problem.config_paths);
    problem.minimize = true;
    return problem;
  }
  if (name == "f2") {
    problem.objective = std::make_unique<F2Objective>(config, problem.config_paths);
    problem.minimize = true;
    return problem;
  }
  throw config::ConfigError(config.where("objective"), "objective", "unknown objective " + name);
}

std::vector<double> current_values(const config::Config& config, const Problem& problem) {
  std::vector<double> values;
  for (const auto& path : problem.config_paths) values.push_back(config.real(path));
  return values;
}

}  // namespace evocpg
