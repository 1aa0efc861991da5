#include "experiments/compare/comparison_report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "experiments/compare/anytime_statistics.hpp"

namespace evocpg::compare {

namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

}  // namespace

std::string write_problem_report(const ComparedProblem& problem,
                                 const std::vector<RunTrace>& traces,
                                 const std::filesystem::path& directory) {
  std::ofstream curves = open_for_writing(directory / (problem.name + "_curves.csv"));
  std::ofstream table = open_for_writing(directory / (problem.name + "_summary.csv"));
  curves << "optimizer,evaluations,q25,median,q75\n";
  table << "optimizer,runs,final_q25,final_median,final_q75,reached,median_evaluations_to_"
           "target,median_wall_time_s,median_evaluations,largest_batch\n";

  std::string markdown = fmt::format(
      "### {}\n\nBudget {} evaluations, target {} ({:.6g}).\n\n"
      "| optimiser | runs | best: median [q25, q75] | reached target | evaluations to target "
      "(median) | wall time per run (median) | parallel batch |\n"
      "|---|---|---|---|---|---|---|\n",
      problem.title, problem.budget, problem.target_text, problem.target);
  for (const ComparedOptimizer& contestant : problem.optimizers) {
    std::vector<RunTrace> runs;
    for (const RunTrace& trace : traces) {
      if (trace.optimizer == contestant.name) runs.push_back(trace);
    }
    if (runs.empty()) continue;
    for (const int evaluations : checkpoints(problem.budget, 120)) {
      std::vector<double> values;
      for (const RunTrace& run : runs) values.push_back(best_after(run, evaluations));
      const Quartiles q = quartiles(values);
      curves << fmt::format("{},{},{:.17g},{:.17g},{:.17g}\n", contestant.name, evaluations, q.q25,
                            q.median, q.q75);
    }
    const OptimizerSummary s = summarize(runs, problem.target, problem.minimize, problem.budget);
    table << fmt::format("{},{},{:.17g},{:.17g},{:.17g},{},{},{:.6g},{},{}\n", s.optimizer, s.runs,
                         s.final_best.q25, s.final_best.median, s.final_best.q75, s.reached,
                         s.median_evaluations_to_target
                             ? fmt::format("{}", *s.median_evaluations_to_target)
                             : std::string(),
                         s.median_wall_time_s, s.median_evaluations, s.largest_batch);
    const std::string to_target = s.median_evaluations_to_target
                                      ? fmt::format("{:.0f}", *s.median_evaluations_to_target)
                                      : std::string("not reached by half");
    const std::string used = s.median_evaluations < problem.budget
                                 ? fmt::format(" ({:.0f} evaluations used)", s.median_evaluations)
                                 : std::string();
    markdown +=
        fmt::format("| {} | {} | {:.4g} [{:.4g}, {:.4g}] | {}/{} | {} | {:.3g} s{} | {} |\n",
                    s.optimizer, s.runs, s.final_best.median, s.final_best.q25, s.final_best.q75,
                    s.reached, s.runs, to_target, s.median_wall_time_s, used, s.largest_batch);
  }
  return markdown + "\n";
}

}  // namespace evocpg::compare
