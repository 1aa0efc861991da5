// Figs 6 and 7: the open-loop walk of A_x = 1.5 cm, A_y = 3 cm, A_z = 1 cm, A_tau = 1, and
// what the double-support band u_z (eqs 13-16) does to it.
#include <fmt/format.h>

#include <algorithm>

#include "experiments/paper/paper_experiment.hpp"
#include "experiments/paper/walk_summary.hpp"
#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

constexpr const char* kFig7Config = "configs/paper/fig7-uz04.yaml";
const std::vector<double> kBands = {0.0, 0.2, 0.4, 0.6};

// Peak-to-peak excursion of one pelvis coordinate over the walk after its first `skip` s.
double excursion(const std::vector<sim::WalkSample>& trace, int axis, double skip) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const sim::WalkSample& s : trace) {
    if (s.t < skip) continue;
    lo = std::min(lo, s.pelvis[axis]);
    hi = std::max(hi, s.pelvis[axis]);
  }
  return hi - lo;
}

}  // namespace

void fig6(Experiment& experiment) {
  const config::Config config = experiment.load(kFig7Config, {"walk.duration=6"});
  const sim::WalkResult walk = experiment.walk(config, true);
  experiment.write_trace(walk, "fig6_walk.csv", 5);
  nlohmann::json section = walk_numbers(walk.evaluation);
  section["uz"] = config.real("gait.uz");
  // After the first gait cycle, so the start from rest does not count.
  section["pelvis_vertical_excursion"] = excursion(walk.trace, 2, 1.5);
  section["pelvis_lateral_excursion"] = excursion(walk.trace, 1, 1.5);
  experiment.record(section);
  experiment.plot("plot_walk.py", {"fig6", experiment.file("fig6_walk.csv").string(),
                                   experiment.file("fig6.png").string()});
  fmt::print("fig6: double support {:.3f} of the walk, pelvis dips {:.1f} mm, sways {:.1f} mm\n",
             section["ds_fraction"].get<double>(),
             1000 * section["pelvis_vertical_excursion"].get<double>(),
             1000 * section["pelvis_lateral_excursion"].get<double>());
}

void fig7(Experiment& experiment) {
  std::vector<sim::WalkResult> walks(kBands.size());
  experiment.parallel(kBands.size(), [&](std::size_t i) {
    const config::Config config =
        experiment.load(kFig7Config, {fmt::format("gait.uz={}", kBands[i])});
    walks[i] = experiment.walk(config, true);
  });

  CsvWriter table(experiment.file("fig7_uz_sweep.csv"));
  std::vector<std::string> header{"uz"};
  header.insert(header.end(), walk_columns().begin(), walk_columns().end());
  table.row(header);
  nlohmann::json sweep = nlohmann::json::array();
  std::vector<std::string> plotted{"fig7", experiment.file("fig7.png").string(),
                                   "--title=Fig. 7: pelvis pitch and roll, A_x = 1.5 cm, "
                                   "A_y = 3 cm, A_z = 1 cm, A_tau = 1"};
  for (std::size_t i = 0; i < kBands.size(); ++i) {
    std::vector<std::string> row{CsvWriter::number(kBands[i])};
    const std::vector<std::string> cells = walk_cells(walks[i].evaluation);
    row.insert(row.end(), cells.begin(), cells.end());
    table.row(row);
    nlohmann::json numbers = walk_numbers(walks[i].evaluation);
    numbers["uz"] = kBands[i];
    sweep.push_back(numbers);
    const std::string trace = fmt::format("fig7_uz{}.csv", kBands[i]);
    experiment.write_trace(walks[i], trace, 10);
    // The paper's two walks.
    if (kBands[i] == 0.0 || kBands[i] == 0.4) {
      const bool fell = numbers.value("fell", false);
      plotted.push_back(fmt::format("u_z = {}{}={}", kBands[i], fell ? " (falls)" : "",
                                    experiment.file(trace).string()));
    }
  }
  table.close();
  experiment.record({{"uz_sweep", sweep}});
  experiment.plot("plot_walk.py", plotted);
  for (const auto& numbers : sweep) {
    fmt::print(
        "fig7: u_z = {}: fell {}, double support {:.3f}, mean |pitch| {:.2f} deg, mean "
        "|roll| {:.2f} deg, {:.3f} m forward\n",
        numbers["uz"].get<double>(), numbers.value("fell", false),
        numbers.value("ds_fraction", 0.0), numbers.value("pitch_abs_mean", 0.0),
        numbers.value("roll_abs_mean", 0.0), numbers.value("distance_forward", 0.0));
  }
}

}  // namespace evocpg::paper
