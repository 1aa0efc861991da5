// `evocpg experiment table1|fig6|fig7|fig8|robustness|animation|engines|all`: the paper's
// Table I and Figs 6-8, the robustness trials and the two-engine comparison, each into its own
// directory under --out.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "core/data/data_directory.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/paper/paper_experiment.hpp"
#include "run/stop_signal.hpp"

namespace evocpg::cli {

namespace {

using ExperimentFunction = void (*)(paper::Experiment&);

// robust trains 5 ways from every seed: 2 seeds are what its measured run (102 min on 2
// cores, experiments/README.md) took.
constexpr int kRobustSeeds = 2;

struct NamedExperiment {
  const char* name;
  const char* description;
  ExperimentFunction run;
  // Part of `all`. The engine comparison is not: it runs Figs 7 and 8 and the robustness
  // trials again in each engine, which would double `all`'s time.
  bool in_all = true;
};

// In the order `all` runs them: robustness and animation use Fig. 8's gains.
const std::vector<NamedExperiment>& experiments() {
  static const std::vector<NamedExperiment> list = {
      {"table1",
       "Table I: w1, w2 by QEA against f1 (eq 23) from several seeds, and the f1 "
       "landscape",
       &paper::table1},
      {"fig6", "Fig. 6: pelvis trajectories of the u_z = 0.4 walk, single and double support",
       &paper::fig6},
      {"fig7", "Fig. 7: pelvis pitch and roll for u_z = 0 and 0.4, and a u_z sweep table",
       &paper::fig7},
      {"fig8", "Fig. 8: QEA-tuned FSR feedback gains (eq 24) from several seeds, convergence",
       &paper::fig8},
      {"robustness",
       "Survival under lateral pushes and on 2 degree slopes, with and without "
       "the tuned feedback",
       &paper::robustness},
      {"animation", "An animated GIF of the best walk, side and front views", &paper::animation},
      {"engines",
       "Figs 7 and 8 and the robustness trials in Bullet and in MuJoCo, the same gaits side "
       "by side, and gains tuned in one engine walked in the other",
       &paper::engines, false},
      {"robust",
       "Gaits and feedback evolved against disturbance scenarios by QEA, random search and "
       "CMA-ES (in MuJoCo unless --engine), measured on held-out scenarios and edge curves in "
       "both engines",
       &paper::robust, false},
  };
  return list;
}

}  // namespace

void add_paper_experiments(CLI::App& experiment, PaperExperimentArgs& args) {
  std::vector<std::pair<std::string, std::string>> commands;
  for (const NamedExperiment& named : experiments()) {
    commands.emplace_back(named.name, named.description);
  }
  commands.emplace_back("all",
                        "Every one of them but engines and robust, in this order, into one --out");
  for (const auto& [name, description] : commands) {
    CLI::App* command = experiment.add_subcommand(name, description);
    command->add_option("--out", args.out, "Directory of the results (CSV, PNG, summary.json)")
        ->required();
    command
        ->add_option("--workers", args.workers,
                     "Local threads, or with --dds the DDS workers to spawn (0: every core; "
                     "with --dds, only workers started elsewhere)")
        ->check(CLI::NonNegativeNumber);
    command->add_flag("--dds", args.dds,
                      "Optimise over Cyclone DDS workers (evaluator.kind=dds) instead of local "
                      "threads");
    command
        ->add_option("--seeds", args.seeds,
                     fmt::format("QEA seeds 1..N of Table I and Fig. 8; training seeds of "
                                 "robust ({} if not given)",
                                 kRobustSeeds))
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    command
        ->add_option("--concurrent", args.concurrent,
                     "Seeds optimised at once on the shared pool (0: enough to keep it busy)")
        ->check(CLI::Range(0, 1024));
    command->add_flag("--full", args.full,
                      "Fig. 8's QEA at the config's budget (620 walks of 30 s a seed) instead of "
                      "100 walks of 10 s");
    command
        ->add_option("--evaluator", args.evaluator_settings,
                     "evaluator.KEY=VALUE for every run, e.g. evaluator.domain=3 or "
                     "evaluator.dds_config=FILE (repeatable)")
        ->check([](const std::string& setting) {
          return setting.starts_with("evaluator.") && setting.find('=') != std::string::npos
                     ? std::string()
                     : "expected evaluator.KEY=VALUE, got " + setting;
        });
    command
        ->add_option("--engine", args.engine,
                     "Physics engine of every walk (sim.engine), instead of the configs' own")
        ->check(CLI::IsMember({"bullet", "mujoco"}));
    command->add_option("--source", args.source,
                        "Directory whose configs/ and scripts/ are used (default: evocpg's own, "
                        "the repository or <prefix>/share/evocpg)");
    command->callback([&args, name = name, command] {
      args.name = name;
      // robust runs in MuJoCo, and the Fig. 8 gains it compares with are tuned there too,
      // unless --engine says otherwise.
      if (name == "robust" && command->count("--seeds") == 0) args.seeds = kRobustSeeds;
      if (name == "robust" && args.engine.empty()) args.engine = "mujoco";
    });
  }
}

int paper_experiment_command(const PaperExperimentArgs& args) {
  const std::filesystem::path source =
      args.source.empty() ? data_directory() : std::filesystem::path(args.source);
  const paper::ExperimentOptions options{
      args.out,   source,          args.workers, args.dds,
      args.seeds, args.concurrent, args.full,    args.evaluator_settings,
      args.engine};
  install_stop_handlers();
  const auto started = std::chrono::steady_clock::now();
  bool plots_failed = false;
  try {
    for (const NamedExperiment& named : experiments()) {
      if (args.name == "all" ? !named.in_all : args.name != named.name) continue;
      const auto begun = std::chrono::steady_clock::now();
      paper::Experiment experiment(options, named.name);
      named.run(experiment);
      plots_failed = plots_failed || experiment.plots_failed();
      fmt::print("{}: {:.0f} s -> {}\n", named.name,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count(),
                 experiment.file("").string());
    }
  } catch (const paper::Interrupted& stopped) {
    fmt::print(stderr, "evocpg experiment {}: {}\n", args.name, stopped.what());
    return 130;
  }
  fmt::print("experiment {}: {:.0f} s wall, summary in {}/summary.json\n", args.name,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
             args.out);
  return plots_failed ? 1 : 0;
}

}  // namespace evocpg::cli
