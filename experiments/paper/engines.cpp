// The paper's claims in two physics engines. Figs 7 and 8 and the robustness trials are run
// in Bullet and in MuJoCo, each into its own directory; then the paper's gaits are walked in
// both side by side, and the feedback gains QEA tuned in one engine are walked in the other.
#include <fmt/format.h>

#include <array>

#include "experiments/paper/paper_experiment.hpp"
#include "experiments/paper/walk_summary.hpp"
#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

constexpr std::array<const char*, 2> kEngines = {"bullet", "mujoco"};

struct Gait {
  const char* name;
  const char* config;
  std::vector<std::string> overrides;
};

const std::vector<Gait>& gaits() {
  static const std::vector<Gait> list = {
      {"fig7 u_z=0.4", "configs/paper/fig7-uz04.yaml", {}},
      {"fig7 u_z=0", "configs/paper/fig7-uz0.yaml", {}},
      {"fig8 no feedback", kFig8Config, {"feedback.enabled=false"}},
  };
  return list;
}

// The engine's own experiments, in DIR/engines/<engine>/ with their own summary.json.
nlohmann::json run_in_engine(const Experiment& parent, const std::string& engine) {
  ExperimentOptions options = parent.options();
  options.out = parent.file(engine);
  options.engine = engine;
  for (const auto& [name, run] :
       {std::pair{"fig7", &fig7}, std::pair{"fig8", &fig8}, std::pair{"robustness", &robustness}}) {
    Experiment experiment(options, name);
    if (!experiment.recorded(name).is_null()) continue;  // done by an earlier call
    fmt::print("engines: {} {}\n", engine, name);
    run(experiment);
  }
  Experiment reader(options, "fig8");
  return {{"fig8", reader.recorded("fig8")}, {"robustness", reader.recorded("robustness")}};
}

// A metric of the walk, 0 when it has none (a walk that could not be built).
double metric(const Evaluation& e, const char* name) {
  const auto found = e.metrics.find(name);
  return found == e.metrics.end() ? 0.0 : found->second;
}

nlohmann::json walk_json(const Evaluation& e) {
  nlohmann::json numbers = walk_numbers(e);
  numbers["wall_time"] = metric(e, "wall_time");
  return numbers;
}

}  // namespace

void engines(Experiment& experiment) {
  std::array<nlohmann::json, kEngines.size()> own;
  for (std::size_t e = 0; e < kEngines.size(); ++e) {
    own[e] = run_in_engine(experiment, kEngines[e]);
  }

  // Every gait, and each engine's tuned gains, walked for 30 s in every engine.
  struct Walked {
    std::string gait;
    std::string tuned_in;  // empty: not a tuned-gains walk
    std::string engine;
    std::string config;
    std::vector<std::string> overrides;
    Evaluation evaluation;
  };
  std::vector<Walked> walks;
  for (const Gait& gait : gaits()) {
    for (const char* engine : kEngines) {
      walks.push_back({gait.name, "", engine, gait.config, gait.overrides, {}});
    }
  }
  for (std::size_t from = 0; from < kEngines.size(); ++from) {
    const std::vector<std::string> gains = feedback_overrides(best_gains(own[from].at("fig8")));
    for (const char* engine : kEngines) {
      walks.push_back({"fig8 QEA feedback", kEngines[from], engine, kFig8Config, gains, {}});
    }
  }
  experiment.parallel(walks.size(), [&](std::size_t i) {
    Walked& walked = walks[i];
    std::vector<std::string> overrides{"sim.engine=" + walked.engine};
    overrides.insert(overrides.end(), walked.overrides.begin(), walked.overrides.end());
    walked.evaluation =
        experiment.walk(experiment.load(walked.config, overrides), false).evaluation;
  });

  CsvWriter table(experiment.file("engines_walks.csv"));
  std::vector<std::string> header{"gait", "gains_tuned_in", "engine"};
  header.insert(header.end(), walk_columns().begin(), walk_columns().end());
  header.push_back("wall_time_s");
  table.row(header);
  nlohmann::json rows = nlohmann::json::array();
  for (const Walked& walked : walks) {
    std::vector<std::string> row{walked.gait, walked.tuned_in, walked.engine};
    const std::vector<std::string> cells = walk_cells(walked.evaluation);
    row.insert(row.end(), cells.begin(), cells.end());
    row.push_back(CsvWriter::number(metric(walked.evaluation, "wall_time")));
    table.row(row);
    nlohmann::json numbers = walk_json(walked.evaluation);
    numbers["gait"] = walked.gait;
    numbers["engine"] = walked.engine;
    if (!walked.tuned_in.empty()) numbers["gains_tuned_in"] = walked.tuned_in;
    rows.push_back(numbers);
    const Evaluation& e = walked.evaluation;
    fmt::print(
        "engines: {:<18} {:<7} in {:<6}: f2 {:>8.2f}, fell {}, ds {:.3f}, {:.3f} m, {:.2f} s\n",
        walked.gait, walked.tuned_in, walked.engine, e.fitness, metric(e, "fell") != 0.0,
        metric(e, "ds_fraction"), metric(e, "distance_forward"), metric(e, "wall_time"));
  }
  table.close();

  nlohmann::json section = {{"walks", rows}};
  for (std::size_t e = 0; e < kEngines.size(); ++e) {
    const nlohmann::json& fig8_section = own[e].at("fig8");
    section[kEngines[e]] = {
        {"fig8_no_feedback_f2", fig8_section.at("no_feedback").at("f2")},
        {"fig8_best_gains", fig8_section.at("best").at("gains")},
        {"fig8_best_walk_30s", fig8_section.at("best").at("walk_30s")},
        {"fig8_f2_30s_mean", fig8_section.at("f2_30s_mean")},
        {"robustness", own[e].at("robustness")},
    };
  }
  experiment.record(section);
}

}  // namespace evocpg::paper
