#include "experiments/paper/paper_experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "core/eval/parallel_for.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/script_process.hpp"
#include "objectives/f2_objective.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/concurrent_runs.hpp"
#include "run/evaluator_provider.hpp"
#include "run/evocpg_schema.hpp"
#include "run/run_execution.hpp"
#include "run/stop_signal.hpp"
#include "run/walk_trace_files.hpp"

namespace evocpg::paper {

namespace {

nlohmann::json read_summary(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return nlohmann::json::object();
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(file.string() + ": not a summary written by evocpg experiment (" +
                             error.what() + "); move it away to start again");
  }
}

}  // namespace

Experiment::Experiment(ExperimentOptions options, std::string name)
    : options_(std::move(options)), name_(std::move(name)) {
  std::filesystem::create_directories(options_.out / name_);
}

Experiment::~Experiment() = default;

std::filesystem::path Experiment::file(const std::string& file) const {
  return options_.out / name_ / file;
}

config::Config Experiment::load(const std::string& config_file,
                                const std::vector<std::string>& overrides) const {
  std::vector<std::string> all;
  if (!options_.engine.empty()) all.push_back("sim.engine=" + options_.engine);
  all.insert(all.end(), overrides.begin(), overrides.end());
  if (options_.dds) {
    all.push_back("evaluator.kind=dds");
    all.push_back(fmt::format("evaluator.spawn={}", options_.workers));
  } else {
    all.push_back("evaluator.kind=local");
  }
  all.insert(all.end(), options_.evaluator_settings.begin(), options_.evaluator_settings.end());
  return config::Config::load(options_.source / config_file, all, evocpg::evocpg_schema());
}

std::vector<store::RunSummary> Experiment::optimize(const std::vector<config::Config>& configs,
                                                    const std::vector<std::string>& runs) {
  std::vector<store::RunSummary> summaries(configs.size());
  std::vector<std::size_t> pending;
  int smallest_batch = 0;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::filesystem::path directory = file(runs.at(i));
    if (store::holds_run(directory)) summaries[i] = store::RunReader(directory).summary();
    if (summaries[i].status == "finished") continue;
    pending.push_back(i);
    const int batch = planned_batch_size(configs[i]);
    smallest_batch = smallest_batch == 0 ? batch : std::min(smallest_batch, batch);
  }
  if (pending.empty()) return summaries;
  if (!evaluators_) {
    evaluators_ =
        std::make_unique<EvaluatorProvider>(configs[pending.front()], options_.dds ? 1 : threads());
  }
  PoolCoverage pool(options_.concurrent, evaluators_->capacity(), smallest_batch);
  run_concurrently(
      pending.size(), [&] { return pool.limit(); },
      [&](std::size_t k, const Cancellation& halt) {
        const std::size_t i = pending[k];
        const std::filesystem::path directory = file(runs[i]);
        const auto store = store::holds_run(directory) ? store::SqliteRunStore::open(directory)
                                                       : store::SqliteRunStore::create(directory);
        const SharedRun shared{runs[i], halt, &pool};
        summaries[i] = execute_run(configs[i], configs[i].source(), directory, *store, *evaluators_,
                                   pending.size() > 1 ? &shared : nullptr);
      },
      stop_requested);
  for (const std::size_t i : pending) {
    if (summaries[i].status != "finished") {
      throw Interrupted(
          fmt::format("{} stopped after {} generations; the same command continues it",
                      file(runs[i]).string(), summaries[i].generations));
    }
  }
  return summaries;
}

std::vector<store::GenerationRecord> Experiment::history(const std::string& run) const {
  return store::RunReader(file(run)).history();
}

int Experiment::threads() const {
  if (options_.workers > 0) return options_.workers;
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

void Experiment::parallel(std::size_t count, const std::function<void(std::size_t)>& job) const {
  parallel_for(count, threads(), job, &stop_requested);
  if (stop_requested.cancelled()) throw Interrupted("stopped; the same command starts again");
}

sim::WalkResult Experiment::walk(const config::Config& config, bool record_trace) const {
  return F2Objective(config).walk(record_trace);
}

void Experiment::write_trace(const sim::WalkResult& walk, const std::string& name,
                             int every) const {
  std::ofstream out(file(name));
  write_walk_csv(out, walk.trace, static_cast<std::size_t>(every));
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + file(name).string());
}

void Experiment::write_skeleton(const sim::WalkResult& walk, const config::Config& config,
                                const std::string& name, int every) const {
  write_file_atomically(
      file(name),
      walk_skeleton(*load_robot(config), walk.trace, static_cast<std::size_t>(every)).dump() +
          "\n");
}

void Experiment::plot(const std::string& script, const std::vector<std::string>& arguments) {
  const std::optional<std::string> failure =
      run_script(options_.source / "scripts" / script, arguments);
  if (failure) {
    plots_failed_ = true;
    fmt::print(stderr,
               "evocpg experiment {}: {} failed ({}); its data is in {} (scripts/setup installs "
               "python3-matplotlib)\n",
               name_, script, *failure, file("").string());
  }
}

void Experiment::record(const nlohmann::json& section) const {
  const std::filesystem::path summary_file = options_.out / "summary.json";
  nlohmann::json summary = read_summary(summary_file);
  summary[name_] = section;
  write_file_atomically(summary_file, summary.dump(2) + "\n");
}

nlohmann::json Experiment::recorded(const std::string& experiment) const {
  const nlohmann::json summary = read_summary(options_.out / "summary.json");
  return summary.contains(experiment) ? summary.at(experiment) : nlohmann::json();
}

}  // namespace evocpg::paper
