#include "experiments/compare/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/eval/parallel_for.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/compare/compared_run.hpp"
#include "experiments/compare/comparison_plan.hpp"
#include "experiments/compare/comparison_report.hpp"
#include "run/usage_error.hpp"

namespace evocpg::compare {

namespace {

template <typename T>
std::vector<T> select(std::vector<T> all, const std::vector<std::string>& names,
                      const std::string& what) {
  if (names.empty()) return all;
  std::vector<T> chosen;
  for (const std::string& name : names) {
    const auto found =
        std::find_if(all.begin(), all.end(), [&](const T& item) { return item.name == name; });
    if (found == all.end()) throw UsageError("unknown " + what + " '" + name + "'");
    chosen.push_back(*found);
  }
  return chosen;
}

struct PendingRun {
  const ComparedProblem* problem;
  const ComparedOptimizer* optimizer;
  int seed;
  std::filesystem::path file;
};

std::filesystem::path trace_file(const std::filesystem::path& out, const std::string& problem,
                                 const std::string& optimizer, int seed) {
  return out / "runs" / problem / optimizer / ("seed-" + std::to_string(seed) + ".json");
}

// Each finished run is written at once, so an interrupted comparison continues where it
// stopped when started again with the same --out.
void run_all(const std::vector<PendingRun>& pending, int jobs) {
  std::mutex output;
  parallel_for(pending.size(), jobs, [&](std::size_t i) {
    const PendingRun& run = pending[i];
    const RunTrace trace = run_compared(*run.problem, *run.optimizer, run.seed);
    std::filesystem::create_directories(run.file.parent_path());
    write_file_atomically(run.file, to_json(trace).dump() + "\n");
    const std::lock_guard lock(output);
    fmt::print(stderr, "[{}/{}] {} {} seed {}: best {:.6g} after {} evaluations, {:.1f} s\n", i + 1,
               pending.size(), run.problem->name, run.optimizer->name, run.seed,
               trace.best_so_far.empty() ? 0.0 : trace.best_so_far.back(), trace.best_so_far.size(),
               trace.wall_time_s);
  });
}

}  // namespace

std::string run_comparison(const ComparisonRequest& args) {
  const std::filesystem::path& out = args.out;
  std::vector<ComparedProblem> problems =
      select(default_comparison(args.source), args.problems, "problem");
  if (!args.optimizers.empty()) {
    for (auto& problem : problems) {
      std::vector<ComparedOptimizer> kept;
      for (const std::string& name : args.optimizers) {
        for (const auto& optimizer : problem.optimizers) {
          if (optimizer.name == name) kept.push_back(optimizer);
        }
      }
      problem.optimizers = kept;
    }
  }

  std::vector<PendingRun> pending;
  for (const auto& problem : problems) {
    for (const auto& optimizer : problem.optimizers) {
      for (int seed = 1; seed <= args.seeds; ++seed) {
        const auto file = trace_file(out, problem.name, optimizer.name, seed);
        if (!std::filesystem::exists(file)) pending.push_back({&problem, &optimizer, seed, file});
      }
    }
  }
  const int jobs = args.jobs > 0
                       ? args.jobs
                       : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  fmt::print(stderr, "evocpg experiment compare: {} runs to do on {} threads -> {}\n",
             pending.size(), jobs, out.string());
  std::filesystem::create_directories(out);
  run_all(pending, jobs);

  // What scripts/plot_compare.py needs to title and scale each problem's plot.
  nlohmann::json plot_info = nlohmann::json::array();
  std::string markdown;
  for (const auto& problem : problems) {
    plot_info.push_back({{"name", problem.name},
                         {"title", problem.title},
                         {"fitness_label", problem.fitness_label},
                         {"minimize", problem.minimize},
                         {"target", problem.target},
                         {"target_text", problem.target_text},
                         {"budget", problem.budget}});
    std::vector<RunTrace> traces;
    for (const auto& optimizer : problem.optimizers) {
      for (int seed = 1; seed <= args.seeds; ++seed) {
        std::ifstream in(trace_file(out, problem.name, optimizer.name, seed));
        traces.push_back(trace_from_json(nlohmann::json::parse(in)));
      }
    }
    markdown += write_problem_report(problem, traces, out);
  }
  std::ofstream(out / "summary.md") << markdown;
  std::ofstream(out / "problems.json") << plot_info.dump(2) << "\n";
  return markdown;
}

}  // namespace evocpg::compare
