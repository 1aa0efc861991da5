// Table I: the first QEA process, w1 and w2 against f1 (eq 23), over several seeds beside the
// paper's weights, and the f1 landscape that explains why the seeds disagree.
#include <fmt/format.h>

#include <cmath>

#include "core/eval/local_evaluator.hpp"
#include "experiments/paper/paper_experiment.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

constexpr double kPaperW1 = 4.718;
constexpr double kPaperW2 = -3.907;
constexpr double kGridStep = 0.25;

Evaluation f1_at(const Problem& problem, double w1, double w2) {
  return evaluate_task(*problem.objective, Task{0, {w1, w2}, 0}, Cancellation::never()).evaluation;
}

nlohmann::json describe(const Evaluation& e, double w1, double w2) {
  nlohmann::json point = {
      {"w1", w1}, {"w2", w2}, {"f1", e.fitness}, {"status", to_string(e.status)}};
  for (const char* metric : {"phase_lag_fraction", "amplitude_12", "amplitude_34", "period"}) {
    const auto found = e.metrics.find(metric);
    if (found != e.metrics.end()) point[metric] = found->second;
  }
  return point;
}

std::vector<std::string> row_of(const std::string& label, const nlohmann::json& point) {
  std::vector<std::string> row{label};
  for (const char* key :
       {"w1", "w2", "f1", "phase_lag_fraction", "amplitude_12", "amplitude_34", "period"}) {
    row.push_back(point.contains(key) ? CsvWriter::number(point.at(key).get<double>()) : "");
  }
  row.push_back(point.value("evaluations_to_best", std::string()));
  return row;
}

// The evaluation count at which a run first held its final best.
std::size_t evaluations_to_best(const std::vector<store::GenerationRecord>& history) {
  std::size_t evaluations = 0;
  std::size_t reached = 0;
  double best = std::numeric_limits<double>::infinity();
  for (const store::GenerationRecord& generation : history) {
    evaluations += generation.evaluations.size();
    if (generation.best_fitness < best) {
      best = generation.best_fitness;
      reached = evaluations;
    }
  }
  return reached;
}

// f1 over the config's ranges of w1 and w2 on a grid, as f1_landscape.csv; how much of it
// oscillates and lags by a quarter period.
nlohmann::json f1_landscape(Experiment& experiment, const Problem& problem) {
  const ParameterSpec& w1_range = problem.space.parameters.at(0);
  const ParameterSpec& w2_range = problem.space.parameters.at(1);
  const auto steps = [](const ParameterSpec& range) {
    return static_cast<std::size_t>(std::lround((range.max - range.min) / kGridStep)) + 1;
  };
  const std::size_t n1 = steps(w1_range);
  const std::size_t n2 = steps(w2_range);
  std::vector<Evaluation> grid(n1 * n2);
  experiment.parallel(grid.size(), [&](std::size_t i) {
    grid[i] = f1_at(problem, w1_range.min + kGridStep * static_cast<double>(i / n2),
                    w2_range.min + kGridStep * static_cast<double>(i % n2));
  });
  CsvWriter landscape(experiment.file("f1_landscape.csv"));
  landscape.row({"w1", "w2", "f1", "phase_lag_fraction", "amplitude_12"});
  std::size_t oscillating = 0;
  std::size_t quarter_lag = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Evaluation& e = grid[i];
    const bool ok = e.status == EvalStatus::ok;
    const double lag = ok ? e.metrics.at("phase_lag_fraction") : 0.0;
    if (ok) {
      ++oscillating;
      if (std::fabs(lag - 0.25) <= 0.0025) ++quarter_lag;
    }
    landscape.row({CsvWriter::number(w1_range.min + kGridStep * static_cast<double>(i / n2)),
                   CsvWriter::number(w2_range.min + kGridStep * static_cast<double>(i % n2)),
                   ok ? CsvWriter::number(e.fitness) : "", ok ? CsvWriter::number(lag) : "",
                   ok ? CsvWriter::number(e.metrics.at("amplitude_12")) : ""});
  }
  landscape.close();
  return {{"grid_step", kGridStep},
          {"points", grid.size()},
          {"oscillating", oscillating},
          {"quarter_lag_within_1_percent", quarter_lag}};
}

}  // namespace

void table1(Experiment& experiment) {
  const config::Config base = experiment.load("configs/paper/f1.yaml");
  const Problem problem = make_problem(base);

  nlohmann::json section;
  section["paper"] = describe(f1_at(problem, kPaperW1, kPaperW2), kPaperW1, kPaperW2);
  section["beta"] = base.real("cpg.beta");
  section["u0"] = base.real("cpg.u0");
  section["evaluations_per_run"] = planned(base).evaluations;

  CsvWriter table(experiment.file("table1.csv"));
  table.row({"run", "w1", "w2", "f1", "phase_lag_fraction", "amplitude_12", "amplitude_34",
             "period_s", "evaluations_to_best"});
  table.row(row_of("paper", section["paper"]));
  std::vector<std::string> marks{"paper=" + fmt::format("{},{}", kPaperW1, kPaperW2)};
  nlohmann::json seeds = nlohmann::json::array();
  std::vector<config::Config> configs;
  std::vector<std::string> runs;
  for (int seed = 1; seed <= experiment.options().seeds; ++seed) {
    configs.push_back(experiment.load("configs/paper/f1.yaml", {fmt::format("seed={}", seed)}));
    runs.push_back(fmt::format("runs/seed-{}", seed));
  }
  const std::vector<store::RunSummary> summaries = experiment.optimize(configs, runs);
  for (int seed = 1; seed <= experiment.options().seeds; ++seed) {
    const std::string& run = runs[static_cast<std::size_t>(seed - 1)];
    const store::RunSummary& summary = summaries[static_cast<std::size_t>(seed - 1)];
    const double w1 = summary.best_parameters.at(0).second;
    const double w2 = summary.best_parameters.at(1).second;
    nlohmann::json point = describe(f1_at(problem, w1, w2), w1, w2);
    point["seed"] = seed;
    point["evaluations_to_best"] = std::to_string(evaluations_to_best(experiment.history(run)));
    table.row(row_of(fmt::format("QEA seed {}", seed), point));
    marks.push_back(fmt::format("seed {}={},{}", seed, w1, w2));
    seeds.push_back(point);
  }
  table.close();
  section["qea"] = seeds;

  section["landscape"] = f1_landscape(experiment, problem);
  experiment.record(section);

  std::vector<std::string> arguments{"--grid", experiment.file("f1_landscape.csv").string(),
                                     experiment.file("table1_f1_landscape.png").string()};
  for (const std::string& mark : marks) {
    arguments.push_back("--mark");
    arguments.push_back(mark);
  }
  experiment.plot("plot_f1_landscape.py", arguments);
  fmt::print(
      "table1: paper f1 = {:.3g}; {} QEA seeds; {} of {} oscillating grid points lag "
      "T/4 within 1 %\n",
      section["paper"]["f1"].get<double>(), seeds.size(),
      section["landscape"]["quarter_lag_within_1_percent"].get<std::size_t>(),
      section["landscape"]["oscillating"].get<std::size_t>());
}

}  // namespace evocpg::paper
