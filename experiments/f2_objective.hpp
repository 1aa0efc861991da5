#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/cpg/cpg_controller.hpp"
#include "core/eval/objective.hpp"
#include "sim/robot_model.hpp"
#include "sim/walk.hpp"

namespace evocpg {

// Eq 24 over any config keys: each candidate's values are written into the base config at
// `paths` and the walk that config describes is rolled out on the robot. The robot model is
// parsed once and shared by every evaluation; so is the CPG model when no optimised key can
// change it (the feedback gains of the paper's second QEA process).
class F2Objective final : public Objective {
 public:
  F2Objective(config::Config base, std::vector<std::string> paths);

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override;

  // The walk of a config (no optimised values applied), with its time series if asked.
  sim::WalkResult walk(const config::Config& config, bool record_trace,
                       const Cancellation& cancellation = Cancellation::never()) const;

 private:
  config::Config base_;
  std::vector<std::string> paths_;
  std::shared_ptr<const sim::RobotModel> robot_;
  std::optional<cpg::CpgModelResult> shared_cpg_;
};

// The robot model a config names (sim.model, empty for the built-in HSR-IX); a file that
// does not parse is a config error at sim.model.
std::shared_ptr<const sim::RobotModel> load_robot(const config::Config& config);

}  // namespace evocpg
