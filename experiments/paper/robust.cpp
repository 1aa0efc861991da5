// Beyond the paper: walks evolved to survive disturbances they were not trained on. QEA,
// random search and CMA-ES evolve the feedback gains with the gait's own parameters against
// the mean eq 24 over disturbance scenarios (configs/robust/<engine>.yaml), at equal walk
// budgets and over several seeds, with common random numbers redrawn every generation, every
// few, or never. Each run's best is chosen on a validation set, then every chosen controller,
// the paper's gait without feedback and with the Fig. 8 gains are walked on a held-out
// scenario set and along edge curves (pushes, slopes, friction, mass), in the engine they were
// trained in and in the other one.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "experiments/paper/paper_experiment.hpp"
#include "experiments/paper/walk_cache.hpp"
#include "objectives/f2_objective.hpp"
#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr std::uint64_t kValidationSeed = 1001;  // scenario seeds apart from training's (1)
constexpr std::uint64_t kHeldOutSeed = 2002;
constexpr int kValidationScenarios = 16;
constexpr int kHeldOutScenarios = 200;
constexpr int kShortlist = 4;     // a run's best candidates that go to validation
constexpr int kCrnSeeds = 2;      // seeds of the redraw comparison's extra runs
constexpr int kNominalWalk = 20;  // s

const char* other_engine(const std::string& engine) {
  return engine == "bullet" ? "mujoco" : "bullet";
}

// One way to train: an optimiser, and how often the scenarios are redrawn.
struct Training {
  std::string name;  // "qea", "random", "cmaes", "cmaes redraw 4", ...
  std::vector<std::string> overrides;
  bool main = true;  // one of the optimisers compared (not only a redraw variant)
};

std::vector<Training> trainings(const config::Config& base) {
  const long batch = base.integer("qea.population") * base.integer("qea.observations");
  const std::string budget = std::to_string(batch * (base.integer("qea.generations") + 1));
  const std::vector<std::string> cmaes = {"optimizer.kind=pagmo", "pagmo.algorithm=cmaes",
                                          "pagmo.population=" + std::to_string(batch),
                                          "optimizer.evaluations=" + budget};
  const auto with = [](std::vector<std::string> overrides, const std::string& more) {
    overrides.push_back(more);
    return overrides;
  };
  return {
      {"qea", {}, true},
      {"random", {"optimizer.kind=random", "optimizer.evaluations=" + budget}, true},
      {"cmaes", cmaes, true},
      {"cmaes redraw 4", with(cmaes, "scenarios.redraw_every=4"), false},
      {"cmaes one set", with(cmaes, "scenarios.redraw_every=0"), false},
  };
}

std::string run_name(const Training& training, int seed) {
  std::string name = training.name;
  std::replace(name.begin(), name.end(), ' ', '-');
  return fmt::format("runs/{}-seed-{}", name, seed);
}

// A controller to walk: a config with, when it has parameters, their values.
struct Controller {
  std::string name;
  std::string config_file;
  std::vector<std::string> overrides;
  std::vector<double> values;
  std::string trained_in;  // engine, or empty for the paper's hand-set gaits
};

// A walk's disturbance, named for the tables and curves.
struct Trial {
  std::string group;   // "heldout", "validation", "push", "slope", "friction", "mass", "nominal"
  double level = 0.0;  // N s, rad, friction coefficient or mass factor
  double direction = 0.0;  // rad
  double time = 0.0;       // s: of the push
  Scenario scenario;
};

struct Outcome {
  bool fell = true;
  double time_walked = 0.0;
  double f2 = 0.0;
  double distance_ratio = 0.0;
  double ds_fraction = 0.0;
};

Outcome outcome_of(const Evaluation& e) {
  const auto metric = [&](const char* name) {
    const auto found = e.metrics.find(name);
    return found == e.metrics.end() ? 0.0 : found->second;
  };
  return {e.status != EvalStatus::ok || metric("fell") != 0.0, metric("time_walked"), e.fitness,
          metric("distance_ratio"), metric("ds_fraction")};
}

// The scenarios of the config's distribution under another seed: a validation or held-out set.
std::vector<Trial> drawn_trials(const config::Config& training, std::uint64_t seed, int count,
                                const std::string& group, int links) {
  ScenarioDistribution distribution = compile_scenarios(training);
  distribution.seed = seed;
  std::vector<Trial> trials;
  for (int k = 0; k < count; ++k) {
    trials.push_back({group, 0.0, 0.0, 0.0, draw_scenario(distribution, 0, k, links)});
  }
  return trials;
}

// The edge curves: one disturbance at a time, swept past the training ranges.
std::vector<Trial> edge_trials(int links) {
  std::vector<Trial> trials;
  const auto direction = [](int d) { return 2.0 * std::numbers::pi * d / 8.0; };
  for (int level = 1; level <= 12; ++level) {
    for (int d = 0; d < 8; ++d) {
      for (const double time : {3.0, 3.6}) {
        Trial trial{"push", 0.5 * level, direction(d), time, {}};
        trial.scenario.pushes.push_back(
            sim::Push{time, 0.5 * level, 0.1,
                      Eigen::Vector2d(std::cos(direction(d)), std::sin(direction(d)))});
        trials.push_back(trial);
      }
    }
  }
  for (int degrees = 1; degrees <= 8; ++degrees) {
    for (int d = 0; d < 8; ++d) {
      Trial trial{"slope", degrees * kDegree, direction(d), 0.0, {}};
      trial.scenario.slope = degrees * kDegree;
      trial.scenario.slope_direction = direction(d);
      trials.push_back(trial);
    }
  }
  for (int tenths = 3; tenths <= 10; ++tenths) {
    Trial trial{"friction", tenths / 10.0, 0.0, 0.0, {}};
    trial.scenario.friction = tenths / 10.0;
    trials.push_back(trial);
  }
  for (int percent = 80; percent <= 120; percent += 5) {
    Trial trial{"mass", percent / 100.0, 0.0, 0.0, {}};
    trial.scenario.model.link_mass_scale.assign(static_cast<std::size_t>(links), percent / 100.0);
    trials.push_back(trial);
  }
  return trials;
}

// Walks `controller` through `trials` in `engine`, kept in DIR/robust/walks/ under the key of
// what the walks depend on: an interrupted experiment walks nothing twice, and a controller,
// engine or set that changed since is walked again.
std::vector<Outcome> walk_trials(Experiment& experiment, const Controller& controller,
                                 const std::string& engine, const std::string& set,
                                 const std::vector<Trial>& trials,
                                 const std::vector<std::string>& walk_overrides) {
  std::string stem = fmt::format("{}-{}-{}", controller.name, engine, set);
  std::replace(stem.begin(), stem.end(), ' ', '-');
  const std::filesystem::path cache = experiment.file("walks/" + stem + ".json");
  std::vector<std::string> overrides = controller.overrides;
  overrides.push_back("sim.engine=" + engine);
  overrides.insert(overrides.end(), walk_overrides.begin(), walk_overrides.end());
  const config::Config config = experiment.load(controller.config_file, overrides);
  // A hand-set gait walks at its config's own values of the parameters it declares.
  std::vector<double> values = controller.values;
  if (values.empty()) {
    for (const auto& parameter : config.parameters())
      values.push_back(config.real(parameter.spec.name));
  }
  std::vector<Scenario> scenarios;
  for (const Trial& trial : trials) scenarios.push_back(trial.scenario);
  const std::string key = walk_key(config, values, scenarios);
  std::vector<Outcome> outcomes(trials.size());
  if (const auto saved = read_cached_walks(cache, key, trials.size())) {
    for (std::size_t i = 0; i < trials.size(); ++i) {
      const nlohmann::json& o = saved->at(i);
      outcomes[i] = {o.at("fell").get<bool>(), o.at("time_walked").get<double>(),
                     o.at("f2").get<double>(), o.at("distance_ratio").get<double>(),
                     o.at("ds_fraction").get<double>()};
    }
    return outcomes;
  }
  const F2Objective objective(config);
  experiment.parallel(trials.size(), [&](std::size_t i) {
    outcomes[i] = outcome_of(objective.evaluate_under(values, trials[i].scenario));
  });
  nlohmann::json saved = nlohmann::json::array();
  for (const Outcome& o : outcomes) {
    saved.push_back({{"fell", o.fell},
                     {"time_walked", o.time_walked},
                     {"f2", o.f2},
                     {"distance_ratio", o.distance_ratio},
                     {"ds_fraction", o.ds_fraction}});
  }
  write_cached_walks(cache, key, saved);
  return outcomes;
}

// Wilson's 95 % interval of a survival rate: honest at small counts and at 0 or 1.
std::pair<double, double> wilson(int survived, int trials) {
  if (trials == 0) return {0.0, 1.0};
  const double z = 1.959963984540054;
  const double n = trials;
  const double p = survived / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

struct Curve {
  std::vector<double> levels;
  std::vector<int> survived;
  std::vector<int> trials;
  double rate(std::size_t i) const {
    return trials[i] == 0 ? 0.0 : double(survived[i]) / trials[i];
  }
};

Curve curve_of(const std::vector<Trial>& trials, const std::vector<Outcome>& outcomes,
               const std::string& group) {
  std::map<double, std::pair<int, int>> by_level;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].group != group) continue;
    auto& [survived, count] = by_level[trials[i].level];
    survived += outcomes[i].fell ? 0 : 1;
    ++count;
  }
  Curve curve;
  for (const auto& [level, counts] : by_level) {
    curve.levels.push_back(level);
    curve.survived.push_back(counts.first);
    curve.trials.push_back(counts.second);
  }
  return curve;
}

// The impulse at which survival first falls to one half, interpolated between levels (the
// survival of no push at all is 1); null when it never does within the curve.
nlohmann::json half_survival_impulse(const Curve& push) {
  double level = 0.0;
  double rate = 1.0;
  for (std::size_t i = 0; i < push.levels.size(); ++i) {
    const double next = push.rate(i);
    if (next <= 0.5) {
      return level + (rate - 0.5) / (rate - next) * (push.levels[i] - level);
    }
    level = push.levels[i];
    rate = next;
  }
  return nullptr;
}

// The steepest slope below which every slope is survived in at least 90 % of directions.
double slope_at_90(const Curve& slope) {
  double steepest = 0.0;
  for (std::size_t i = 0; i < slope.levels.size() && slope.rate(i) >= 0.9; ++i) {
    steepest = slope.levels[i];
  }
  return steepest;
}

// The run's best few distinct candidates by training fitness: the shortlist validated.
std::vector<std::vector<double>> shortlist(const std::vector<store::GenerationRecord>& history) {
  std::vector<std::pair<double, std::vector<double>>> all;
  for (const store::GenerationRecord& generation : history) {
    for (const store::EvaluationRecord& evaluation : generation.evaluations) {
      all.emplace_back(evaluation.result.evaluation.fitness, evaluation.values);
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<double>> best;
  std::set<std::vector<double>> seen;
  for (const auto& [fitness, values] : all) {
    if (best.size() == kShortlist) break;
    if (seen.insert(values).second) best.push_back(values);
  }
  return best;
}

double mean_f2(const std::vector<Outcome>& outcomes) {
  double sum = 0.0;
  for (const Outcome& o : outcomes) sum += o.f2;
  return outcomes.empty() ? 0.0 : sum / static_cast<double>(outcomes.size());
}

int survivors(const std::vector<Outcome>& outcomes) {
  return static_cast<int>(
      std::count_if(outcomes.begin(), outcomes.end(), [](const Outcome& o) { return !o.fell; }));
}

// Every training run of every way and seed: its config, its store's name and what it is.
struct TrainingRuns {
  std::vector<config::Config> configs;
  std::vector<std::string> names;
  std::vector<std::pair<const Training*, int>> of_run;  // way and seed
};

TrainingRuns training_runs(Experiment& experiment, const std::vector<Training>& ways,
                           const std::string& config_file) {
  TrainingRuns runs;
  for (const Training& training : ways) {
    const int seeds = training.main ? experiment.options().seeds
                                    : std::min(kCrnSeeds, experiment.options().seeds);
    for (int seed = 1; seed <= seeds; ++seed) {
      std::vector<std::string> overrides = training.overrides;
      overrides.push_back(fmt::format("seed={}", seed));
      runs.configs.push_back(experiment.load(config_file, overrides));
      runs.names.push_back(run_name(training, seed));
      runs.of_run.emplace_back(&training, seed);
    }
  }
  return runs;
}

// Each run's best and mean training score against generations and walks, as
// robust_training.csv.
void write_training_curves(Experiment& experiment, const TrainingRuns& runs,
                           int walks_per_candidate) {
  CsvWriter curves(experiment.file("robust_training.csv"));
  curves.row({"training", "seed", "generation", "walks", "best", "mean"});
  for (std::size_t r = 0; r < runs.names.size(); ++r) {
    long walks = 0;
    for (const store::GenerationRecord& g : experiment.history(runs.names[r])) {
      walks += static_cast<long>(g.evaluations.size()) * walks_per_candidate;
      curves.row({runs.of_run[r].first->name, std::to_string(runs.of_run[r].second),
                  std::to_string(g.generation), std::to_string(walks),
                  CsvWriter::number(g.best_fitness), CsvWriter::number(g.mean_fitness)});
    }
  }
  curves.close();
}

// Each run's shortlist walked on the validation set, as robust_validation.csv; the lowest mean
// f2 of a way's runs is its controller, keyed by the way's name.
std::map<std::string, Controller> validated_controllers(Experiment& experiment,
                                                        const TrainingRuns& runs,
                                                        const std::vector<Trial>& validation,
                                                        const std::string& config_file,
                                                        const std::string& engine) {
  CsvWriter validated(experiment.file("robust_validation.csv"));
  validated.row({"training", "seed", "rank", "validation_mean_f2", "validation_survival"});
  std::map<std::string, std::pair<double, Controller>> chosen;
  for (std::size_t r = 0; r < runs.names.size(); ++r) {
    const std::string& way = runs.of_run[r].first->name;
    const int seed = runs.of_run[r].second;
    const std::vector<std::vector<double>> candidates =
        shortlist(experiment.history(runs.names[r]));
    for (std::size_t rank = 0; rank < candidates.size(); ++rank) {
      const Controller controller{fmt::format("{} seed {} rank {}", way, seed, rank),
                                  config_file,
                                  {},
                                  candidates[rank],
                                  engine};
      const std::vector<Outcome> outcomes =
          walk_trials(experiment, controller, engine, "validation", validation, {});
      const double score = mean_f2(outcomes);
      validated.row({way, std::to_string(seed), std::to_string(rank), CsvWriter::number(score),
                     CsvWriter::number(double(survivors(outcomes)) / double(outcomes.size()))});
      auto& [best_score, best] = chosen[way];
      if (best.values.empty() || score < best_score) {
        best_score = score;
        best = controller;
        best.name = way;
      }
    }
  }
  validated.close();
  std::map<std::string, Controller> controllers;
  for (const auto& [way, scored] : chosen) controllers.emplace(way, scored.second);
  return controllers;
}

// Each way's controller, then the paper's gait without feedback and with the Fig. 8 gains,
// the latter two at the training's walk duration.
std::vector<Controller> measured_controllers(Experiment& experiment,
                                             const std::vector<Training>& ways,
                                             const std::map<std::string, Controller>& chosen,
                                             const std::string& walk_duration) {
  std::vector<Controller> controllers;
  for (const Training& training : ways) controllers.push_back(chosen.at(training.name));
  const auto gains = tuned_gains(experiment);
  controllers.push_back(
      {"paper gait", kFig8Config, {"feedback.enabled=false", walk_duration}, {}, ""});
  std::vector<std::string> fig8 = feedback_overrides(gains);
  fig8.push_back(walk_duration);
  controllers.push_back({"fig8 gains", kFig8Config, fig8, {}, ""});
  return controllers;
}

// The disturbance sets every controller is measured on.
struct MeasurementSets {
  std::vector<Trial> held_out;
  std::vector<Trial> edges;
  // The nominal walk: flat ground, nothing wrong, long enough to read its distance.
  std::vector<Trial> nominal = {{"nominal", 0.0, 0.0, 0.0, {}}};
  std::vector<std::string> nominal_walk = {"walk.duration=" + std::to_string(kNominalWalk)};
};

// The summary's numbers of the held-out set: its survival and mean f2, with the survival as a
// row of robust_survival.csv.
nlohmann::json held_out_numbers(const std::vector<Outcome>& held, const std::string& name,
                                const std::string& walked_in, CsvWriter& survival) {
  const nlohmann::json numbers = {
      {"heldout_survival", double(survivors(held)) / double(held.size())},
      {"heldout_mean_f2", mean_f2(held)}};
  const auto [low, high] = wilson(survivors(held), static_cast<int>(held.size()));
  survival.row({name, walked_in, "heldout", "", std::to_string(survivors(held)),
                std::to_string(held.size()),
                CsvWriter::number(double(survivors(held)) / double(held.size())),
                CsvWriter::number(low), CsvWriter::number(high)});
  return numbers;
}

// Adds to `numbers` each edge curve's points, the push survived by half and the slope
// survived at 90 %, with every point as a row of robust_survival.csv.
void add_edge_curves(nlohmann::json& numbers, const std::vector<Trial>& edges,
                     const std::vector<Outcome>& edge, const std::string& name,
                     const std::string& walked_in, CsvWriter& survival) {
  for (const std::string group : {"push", "slope", "friction", "mass"}) {
    const Curve curve = curve_of(edges, edge, group);
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t i = 0; i < curve.levels.size(); ++i) {
      const auto [lo, hi] = wilson(curve.survived[i], curve.trials[i]);
      survival.row({name, walked_in, group, CsvWriter::number(curve.levels[i]),
                    std::to_string(curve.survived[i]), std::to_string(curve.trials[i]),
                    CsvWriter::number(curve.rate(i)), CsvWriter::number(lo),
                    CsvWriter::number(hi)});
      points.push_back({curve.levels[i], curve.rate(i)});
    }
    numbers[group] = points;
    if (group == "push") numbers["push_impulse_at_50"] = half_survival_impulse(curve);
    if (group == "slope") numbers["slope_deg_at_90"] = slope_at_90(curve) / kDegree;
  }
}

void print_measurement(const std::string& name, const std::string& walked_in,
                       const nlohmann::json& numbers) {
  fmt::print("robust: {:<16} in {:<6} held-out survival {:.3f}", name, walked_in,
             numbers["heldout_survival"].get<double>());
  if (numbers.contains("push_impulse_at_50")) {
    fmt::print("  push at 50 % {}  slope at 90 % {:.0f} deg",
               numbers["push_impulse_at_50"].is_null()
                   ? std::string("> 6 N s")
                   : fmt::format("{:.2f} N s", numbers["push_impulse_at_50"].get<double>()),
               numbers["slope_deg_at_90"].get<double>());
  }
  fmt::print("\n");
}

// One controller walked in one engine: the held-out set, and with `edges` also the edge
// curves and the nominal walk.
nlohmann::json measure(Experiment& experiment, const Controller& controller,
                       const std::string& walked_in, const MeasurementSets& sets, bool edges,
                       CsvWriter& survival) {
  const std::vector<Outcome> held =
      walk_trials(experiment, controller, walked_in, "heldout", sets.held_out, {});
  const std::vector<Outcome> edge =
      edges ? walk_trials(experiment, controller, walked_in, "edges", sets.edges, {})
            : std::vector<Outcome>{};
  nlohmann::json numbers = held_out_numbers(held, controller.name, walked_in, survival);
  if (!edge.empty()) {
    add_edge_curves(numbers, sets.edges, edge, controller.name, walked_in, survival);
    const Outcome flat =
        walk_trials(experiment, controller, walked_in, "nominal", sets.nominal, sets.nominal_walk)
            .front();
    numbers["nominal"] = {{"fell", flat.fell},
                          {"distance_ratio", flat.distance_ratio},
                          {"ds_fraction", flat.ds_fraction},
                          {"f2", flat.f2}};
  }
  print_measurement(controller.name, walked_in, numbers);
  return numbers;
}

// A trained controller's values under its parameters' names.
nlohmann::json parameters_json(Experiment& experiment, const std::string& config_file,
                               const Controller& controller) {
  const config::Config config = experiment.load(config_file);
  nlohmann::json parameters = nlohmann::json::object();
  for (std::size_t i = 0; i < config.parameters().size(); ++i) {
    parameters[config.parameters()[i].spec.name] = controller.values[i];
  }
  return parameters;
}

// Every controller in its own engine and the other one, as robust_survival.csv and the
// summary's "controllers" of `section`. The redraw variants are compared in their own
// engine only and on the held-out set only.
void measure_controllers(Experiment& experiment, const std::vector<Training>& ways,
                         const std::vector<Controller>& controllers, const MeasurementSets& sets,
                         const std::string& engine, const std::string& config_file,
                         nlohmann::json& section) {
  CsvWriter survival(experiment.file("robust_survival.csv"));
  survival.row({"controller", "engine", "disturbance", "level", "survived", "trials", "rate",
                "ci_low", "ci_high"});
  for (const Controller& controller : controllers) {
    const bool main_way = std::any_of(ways.begin(), ways.end(), [&](const Training& t) {
      return t.name == controller.name && t.main;
    });
    const bool baseline = controller.trained_in.empty();
    nlohmann::json result = nlohmann::json::object();
    for (const std::string& walked_in : {engine, std::string(other_engine(engine))}) {
      if (!main_way && !baseline && walked_in != engine) continue;
      result[walked_in] =
          measure(experiment, controller, walked_in, sets, main_way || baseline, survival);
    }
    if (!controller.values.empty()) {
      result["parameters"] = parameters_json(experiment, config_file, controller);
    }
    section["controllers"][controller.name] = result;
  }
  survival.close();
}

}  // namespace

void robust(Experiment& experiment) {
  // MuJoCo unless --engine says otherwise (the command line makes it the default).
  const std::string engine =
      experiment.options().engine.empty() ? "mujoco" : experiment.options().engine;
  const std::string config_file = "configs/robust/" + engine + ".yaml";
  const config::Config base = experiment.load(config_file);
  const int links = F2Objective(base).robot().link_count();
  const std::string walk_duration = "walk.duration=" + config::to_text(base.value("walk.duration"));
  const int walks_per_candidate = static_cast<int>(base.integer("scenarios.count"));

  // 1. Training: every way of training from every seed, kept in run stores.
  const std::vector<Training> ways = trainings(base);
  const TrainingRuns runs = training_runs(experiment, ways, config_file);
  fmt::print("robust: {} training runs in {} ({} walks a candidate)\n", runs.names.size(), engine,
             walks_per_candidate);
  (void)experiment.optimize(runs.configs, runs.names);
  write_training_curves(experiment, runs, walks_per_candidate);

  // 2. Validation: each run's shortlist on scenarios of another seed.
  const std::vector<Trial> validation =
      drawn_trials(base, kValidationSeed, kValidationScenarios, "validation", links);
  const std::map<std::string, Controller> chosen =
      validated_controllers(experiment, runs, validation, config_file, engine);

  // 3. The held-out set and the edge curves, in both engines, for each way's controller and
  // the paper's gait without feedback and with the Fig. 8 gains.
  const std::vector<Controller> controllers =
      measured_controllers(experiment, ways, chosen, walk_duration);
  MeasurementSets sets;
  sets.held_out = drawn_trials(base, kHeldOutSeed, kHeldOutScenarios, "heldout", links);
  sets.edges = edge_trials(links);
  nlohmann::json section = {
      {"engine", engine},
      {"config", config_file},
      {"seeds", experiment.options().seeds},
      {"walks_per_candidate", walks_per_candidate},
      {"candidates_per_run", base.integer("qea.population") * base.integer("qea.observations") *
                                 (base.integer("qea.generations") + 1)},
      {"validation_scenarios", kValidationScenarios},
      {"heldout_scenarios", kHeldOutScenarios}};
  measure_controllers(experiment, ways, controllers, sets, engine, config_file, section);
  experiment.record(section);
  experiment.plot("plot_robust.py", {experiment.file("robust_training.csv").string(),
                                     experiment.file("robust_survival.csv").string(), engine,
                                     experiment.file("robust_training.png").string(),
                                     experiment.file("robust_survival.png").string()});
}

}  // namespace evocpg::paper
