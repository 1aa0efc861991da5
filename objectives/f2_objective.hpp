#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/config/config.hpp"
#include "core/eval/objective.hpp"
#include "cpg/cpg_controller.hpp"
#include "objectives/scenarios.hpp"
#include "objectives/walk_spec.hpp"
#include "sim/robot_model.hpp"
#include "sim/walk.hpp"

namespace evocpg {

// Eq 24 over any keys of the walk spec: each candidate's values are written into the spec
// compiled from the config, and the walk it describes is rolled out on the robot. The robot
// model is parsed once and shared by every evaluation; so is the CPG model when no optimised
// key can change it (the feedback gains of the paper's second QEA process).
//
// With scenarios (scenarios.count K > 0) an evaluation is K walks of the candidate, each a
// part of its own under the scenario of its index in the generation's set, and its fitness
// the mean of their eq 24 (experiments/README.md, "Evolving robustness").
class F2Objective final : public Objective {
 public:
  // The config's own spec and `parameters:` (a key the spec does not hold is a ConfigError).
  explicit F2Objective(const config::Config& config);

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override;

  int parts() const override { return scenarios_.count > 0 ? scenarios_.count : 1; }
  Evaluation evaluate_part(std::span<const double> values, std::uint64_t seed, int generation,
                           int part, const Cancellation& cancellation) const override;
  Evaluation combine(std::span<const Evaluation> parts, int generation) const override;

  // The walk of `values` under `scenario` (the held-out trials of experiment robust).
  Evaluation evaluate_under(std::span<const double> values, const Scenario& scenario,
                            const Cancellation& cancellation = Cancellation::never()) const;
  const ScenarioDistribution& scenarios() const { return scenarios_; }

  // The config's own walk (no optimised values applied), with its time series if asked.
  sim::WalkResult walk(bool record_trace,
                       const Cancellation& cancellation = Cancellation::never()) const;
  const sim::RobotModel& robot() const { return *robot_; }

 private:
  sim::WalkResult walk(const WalkSpec& spec, bool record_trace, const Cancellation& cancellation,
                       const Scenario* scenario = nullptr) const;

  WalkSpec spec_;
  ScenarioDistribution scenarios_;
  std::vector<SpecSetter> setters_;
  std::shared_ptr<const sim::RobotModel> robot_;
  std::optional<cpg::CpgModelResult> shared_cpg_;
};

// The robot model a config names (sim.model, empty for the built-in HSR-IX); a file that
// does not parse is a config error at sim.model.
std::shared_ptr<const sim::RobotModel> load_robot(const config::Config& config);

}  // namespace evocpg
