// Fig. 8: the second QEA process. The FSR feedback gains k1..k5 (eqs 17-22) of the walk with
// A_x = 3 cm, A_y = 3 cm, A_z = 1 cm, A_tau = 1.7, u_z = 0.6 are tuned against f2 (eq 24)
// from several seeds, and the best gains are walked beside the walk without feedback.
#include <fmt/format.h>

#include <cmath>
#include <numeric>

#include "experiments/paper/paper_experiment.hpp"
#include "experiments/paper/walk_summary.hpp"
#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

// Without --full each QEA walks 10 s (four gait cycles of 2.5 s) and runs 5 individuals x
// 2 observations for 10 generations: 100 walks a seed instead of the config's 620 walks of
// 30 s, so that five seeds take minutes rather than hours on two cores. Every tuned gain
// set is then walked for the paper's full 30 s.
std::vector<std::string> optimisation_overrides(bool full) {
  if (full) return {};
  return {"walk.duration=10", "qea.population=5", "qea.observations=2", "qea.generations=9"};
}

struct Spread {
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation
};

Spread spread(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  if (values.size() < 2) return s;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  return s;
}

nlohmann::json gains_json(const std::vector<std::pair<std::string, double>>& gains) {
  nlohmann::json object = nlohmann::json::object();
  for (const auto& [key, value] : gains) object[key] = value;
  return object;
}

// Each seed's best and mean f2 against generations and evaluations, as fig8_convergence.csv.
void write_convergence(Experiment& experiment, const std::vector<std::string>& runs) {
  CsvWriter convergence(experiment.file("fig8_convergence.csv"));
  convergence.row({"seed", "generation", "evaluations", "best_f2", "mean_f2"});
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::size_t evaluations = 0;
    for (const store::GenerationRecord& generation : experiment.history(runs[i])) {
      evaluations += generation.evaluations.size();
      convergence.row({std::to_string(i + 1), std::to_string(generation.generation),
                       std::to_string(evaluations), CsvWriter::number(generation.best_fitness),
                       CsvWriter::number(generation.mean_fitness)});
    }
  }
  convergence.close();
}

// Each seed's tuned gains, its f2 in the optimisation's walk and its 30 s walk, as
// fig8_seeds.csv and as the summary's "seeds"; best_f2 and full_f2 collect the two f2s.
nlohmann::json write_seed_table(Experiment& experiment, const std::vector<store::RunSummary>& runs,
                                const std::vector<sim::WalkResult>& results,
                                std::vector<double>& best_f2, std::vector<double>& full_f2) {
  CsvWriter table(experiment.file("fig8_seeds.csv"));
  std::vector<std::string> header{"seed"};
  for (const auto& [key, value] : runs.front().best_parameters) header.push_back(key);
  header.push_back("f2_optimised_walk");
  for (const std::string& column : walk_columns()) header.push_back(column + "_30s");
  table.row(header);
  nlohmann::json per_seed = nlohmann::json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> row{std::to_string(i + 1)};
    for (const auto& [key, value] : runs[i].best_parameters) {
      row.push_back(CsvWriter::number(value));
    }
    row.push_back(CsvWriter::number(runs[i].best_fitness));
    const std::vector<std::string> cells = walk_cells(results[i].evaluation);
    row.insert(row.end(), cells.begin(), cells.end());
    table.row(row);
    best_f2.push_back(runs[i].best_fitness);
    full_f2.push_back(results[i].evaluation.fitness);
    per_seed.push_back({{"seed", i + 1},
                        {"gains", gains_json(runs[i].best_parameters)},
                        {"f2_optimised_walk", runs[i].best_fitness},
                        {"evaluations", runs[i].evaluations},
                        {"walk_30s", walk_numbers(results[i].evaluation)}});
  }
  table.close();
  return per_seed;
}

// Walks of the paper's length: each seed's gains, and no feedback. Then the walk without
// feedback over the optimisation's own walk, the f2 the seeds' bests compare with.
std::vector<sim::WalkResult> fig8_walks(Experiment& experiment,
                                        const std::vector<store::RunSummary>& runs, bool full) {
  const std::size_t walks = runs.size() + 2;
  std::vector<sim::WalkResult> results(walks);
  experiment.parallel(walks, [&](std::size_t i) {
    if (i < runs.size()) {
      results[i] = experiment.walk(
          experiment.load(kFig8Config, feedback_overrides(runs[i].best_parameters)), false);
    } else if (i == runs.size()) {
      results[i] = experiment.walk(experiment.load(kFig8Config, {"feedback.enabled=false"}), true);
    } else {
      std::vector<std::string> overrides = optimisation_overrides(full);
      overrides.push_back("feedback.enabled=false");
      results[i] = experiment.walk(experiment.load(kFig8Config, overrides), false);
    }
  });
  return results;
}

}  // namespace

void fig8(Experiment& experiment) {
  const bool full = experiment.options().full;
  const int seeds = experiment.options().seeds;
  std::vector<config::Config> configs;
  std::vector<std::string> names;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<std::string> overrides = optimisation_overrides(full);
    overrides.push_back(fmt::format("seed={}", seed));
    configs.push_back(experiment.load(kFig8Config, overrides));
    names.push_back(fmt::format("runs/seed-{}", seed));
  }
  const std::vector<store::RunSummary> runs = experiment.optimize(configs, names);
  write_convergence(experiment, names);

  const std::vector<sim::WalkResult> results = fig8_walks(experiment, runs, full);
  const sim::WalkResult& open_loop = results[runs.size()];
  const double open_loop_f2_optimised_walk = results[runs.size() + 1].evaluation.fitness;

  std::size_t best = 0;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    if (results[i].evaluation.fitness < results[best].evaluation.fitness) best = i;
  }
  const sim::WalkResult tuned = experiment.walk(
      experiment.load(kFig8Config, feedback_overrides(runs[best].best_parameters)), true);
  experiment.write_trace(open_loop, "fig8_no_feedback.csv", 10);
  experiment.write_trace(tuned, "fig8_feedback.csv", 10);

  std::vector<double> best_f2;
  std::vector<double> full_f2;
  const nlohmann::json per_seed = write_seed_table(experiment, runs, results, best_f2, full_f2);

  const Spread optimised = spread(best_f2);
  const Spread paper_length = spread(full_f2);
  const config::Config optimised_config =
      experiment.load(kFig8Config, optimisation_overrides(full));
  experiment.record({{"optimisation",
                      {{"full_budget", full},
                       {"walk_duration", optimised_config.real("walk.duration")},
                       {"population", optimised_config.integer("qea.population")},
                       {"observations", optimised_config.integer("qea.observations")},
                       {"generations", optimised_config.integer("qea.generations") + 1},
                       {"seeds", seeds}}},
                     {"no_feedback", walk_numbers(open_loop.evaluation)},
                     {"no_feedback_f2_optimised_walk", open_loop_f2_optimised_walk},
                     {"seeds", per_seed},
                     {"f2_optimised_walk_mean", optimised.mean},
                     {"f2_optimised_walk_sd", optimised.sd},
                     {"f2_30s_mean", paper_length.mean},
                     {"f2_30s_sd", paper_length.sd},
                     {"best",
                      {{"seed", best + 1},
                       {"gains", gains_json(runs[best].best_parameters)},
                       {"walk_30s", walk_numbers(tuned.evaluation)}}}});

  experiment.plot("plot_walk.py",
                  {"fig7", experiment.file("fig8.png").string(),
                   "--title=Fig. 8: pelvis pitch and roll, A_x = 3 cm, A_y = 3 cm, A_z = 1 cm, "
                   "A_tau = 1.7, u_z = 0.6",
                   "no feedback=" + experiment.file("fig8_no_feedback.csv").string(),
                   fmt::format("QEA-tuned feedback (seed {})=", best + 1) +
                       experiment.file("fig8_feedback.csv").string()});
  experiment.plot("plot_convergence.py",
                  {experiment.file("fig8_convergence.csv").string(),
                   experiment.file("fig8_convergence.png").string(), "--reference",
                   CsvWriter::number(open_loop_f2_optimised_walk)});
  fmt::print(
      "fig8: f2 without feedback {:.2f} (30 s), {:.2f} ({} s); QEA over {} seeds: best f2 "
      "{:.2f} +- {:.2f} ({} s), {:.2f} +- {:.2f} (30 s)\n",
      open_loop.evaluation.fitness, open_loop_f2_optimised_walk,
      optimised_config.real("walk.duration"), seeds, optimised.mean, optimised.sd,
      optimised_config.real("walk.duration"), paper_length.mean, paper_length.sd);
}

std::vector<std::string> feedback_overrides(
    const std::vector<std::pair<std::string, double>>& gains) {
  std::vector<std::string> overrides{"feedback.enabled=true"};
  for (const auto& [key, value] : gains) {
    overrides.push_back(fmt::format("{}={}", key, CsvWriter::number(value)));
  }
  return overrides;
}

std::vector<std::pair<std::string, double>> tuned_gains(Experiment& experiment) {
  nlohmann::json section = experiment.recorded("fig8");
  if (section.is_null()) {
    fmt::print(stderr, "evocpg experiment {}: no Fig. 8 gains in {} yet, running fig8 first\n",
               experiment.name(), experiment.options().out.string());
    Experiment fig8_experiment(experiment.options(), "fig8");
    fig8(fig8_experiment);
    section = experiment.recorded("fig8");
  }
  return best_gains(section);
}

std::vector<std::pair<std::string, double>> best_gains(const nlohmann::json& fig8_section) {
  std::vector<std::pair<std::string, double>> gains;
  for (const auto& [key, value] : fig8_section.at("best").at("gains").items()) {
    gains.emplace_back(key, value.get<double>());
  }
  return gains;
}

}  // namespace evocpg::paper
