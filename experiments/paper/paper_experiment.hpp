#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/store/run_store.hpp"
#include "sim/walk.hpp"

namespace evocpg {
class EvaluatorProvider;
}

// `evocpg experiment table1|fig6|fig7|fig8|robustness|animation|engines|all`: the paper's results
// (and the robustness trials beyond it) regenerated into one directory, each as CSVs, PNGs
// and a section of summary.json. experiments/README.md is the report built from them.
namespace evocpg::paper {

// The walk of Fig. 8, whose tuned gains the robustness trials and the animation use.
inline constexpr const char* kFig8Config = "configs/paper/fig8.yaml";

struct ExperimentOptions {
  std::filesystem::path out;     // DIR: one sub-directory per experiment, and summary.json
  std::filesystem::path source;  // the repository whose configs/ and scripts/ are used
  int workers = 0;               // local threads, or DDS workers to spawn; 0: every core
  bool dds = false;              // optimise over DDS (evaluator.kind=dds) instead of locally
  int seeds = 5;                 // QEA runs of Table I and Fig. 8
  int concurrent = 0;            // of those run at once; 0: enough to keep the pool busy
  bool full = false;             // Fig. 8's QEA at the paper's budget (30 s walks) instead
  // evaluator.* overrides for every run (DDS domain, Cyclone configuration, timeouts): they
  // change where the work runs, never a result.
  std::vector<std::string> evaluator_settings;
  // sim.engine of every config loaded (empty: the configs' own); an experiment's own
  // overrides still win, so `engines` can walk one engine's gains in the other.
  std::string engine;
};

// SIGINT/SIGTERM during an experiment: what is committed stays, exit status 130.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the experiments share: where their files go, how configs are loaded (with the
// evaluator the options ask for), optimisations kept in run stores, walks side by side,
// plots, and the summary.
class Experiment {
 public:
  Experiment(ExperimentOptions options, std::string name);
  ~Experiment();
  Experiment(const Experiment&) = delete;
  Experiment& operator=(const Experiment&) = delete;

  const ExperimentOptions& options() const { return options_; }
  const std::string& name() const { return name_; }
  // DIR/<name>/<file>
  std::filesystem::path file(const std::string& file) const;

  // A config of the repository (e.g. "configs/paper/fig8.yaml") with overrides.
  config::Config load(const std::string& config_file,
                      const std::vector<std::string>& overrides = {}) const;

  // The optimisations `configs` describe, each kept in the run store DIR/<name>/<runs[i]>:
  // finished ones are read back, the others run (interrupted ones resumed), up to
  // options().concurrent at once on one shared pool (0: enough to keep it busy). Summaries
  // in the order of `configs`. Throws Interrupted if the stop signal ended any of them.
  std::vector<store::RunSummary> optimize(const std::vector<config::Config>& configs,
                                          const std::vector<std::string>& runs);
  // Every committed generation of that run.
  std::vector<store::GenerationRecord> history(const std::string& run) const;

  // job(0) .. job(count - 1) on threads() threads; throws Interrupted on a stop signal.
  void parallel(std::size_t count, const std::function<void(std::size_t)>& job) const;
  int threads() const;

  // The walk a config describes (no optimised values applied).
  sim::WalkResult walk(const config::Config& config, bool record_trace) const;
  // Writes the walk's time series as DIR/<name>/<file> (every `every`-th sample).
  void write_trace(const sim::WalkResult& walk, const std::string& file, int every) const;
  // Writes the robot's link positions over the walk as DIR/<name>/<file>, JSON.
  void write_skeleton(const sim::WalkResult& walk, const config::Config& config,
                      const std::string& file, int every) const;

  // scripts/<script> with `arguments`; a failed plot is reported and makes the command's exit
  // status 1, after every number has been written.
  void plot(const std::string& script, const std::vector<std::string>& arguments);
  bool plots_failed() const { return plots_failed_; }

  // Replaces this experiment's section of DIR/summary.json.
  void record(const nlohmann::json& section) const;
  // Another experiment's section, null when it has not been recorded.
  nlohmann::json recorded(const std::string& experiment) const;

 private:
  ExperimentOptions options_;
  std::string name_;
  std::unique_ptr<EvaluatorProvider> evaluators_;  // made by the first optimize()
  bool plots_failed_ = false;
};

// Each writes into DIR/<its name> and records its section of summary.json.
void table1(Experiment& experiment);
void fig6(Experiment& experiment);
void fig7(Experiment& experiment);
void fig8(Experiment& experiment);
// Both need the gains of fig8 (and run it first when DIR has none).
void robustness(Experiment& experiment);
void animation(Experiment& experiment);
// Walks evolved to survive disturbances (configs/robust/<engine>.yaml), measured on held-out
// scenarios and edge curves in both engines; needs the gains of fig8 too.
void robust(Experiment& experiment);
// fig7, fig8 and robustness in each engine (DIR/engines/<engine>/, each with its own
// summary.json), then the same gaits side by side and the tuned gains walked across engines.
void engines(Experiment& experiment);

// The tuned feedback gains Fig. 8 recorded in DIR, running fig8 first when there are none.
std::vector<std::pair<std::string, double>> tuned_gains(Experiment& experiment);
// The best seed's gains of a recorded Fig. 8 section.
std::vector<std::pair<std::string, double>> best_gains(const nlohmann::json& fig8_section);
// Overrides that walk a config with feedback on and these gains.
std::vector<std::string> feedback_overrides(
    const std::vector<std::pair<std::string, double>>& gains);

}  // namespace evocpg::paper
