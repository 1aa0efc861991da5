// Beyond the paper: how robust the evolved gait is. Lateral pushes of increasing impulse at
// random phases of the gait, and 2 degree slopes rising in random directions, each walked by
// the Fig. 8 gait with and without its QEA-tuned feedback, over the same random trials.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/eval/random.hpp"
#include "core/eval/seeding.hpp"
#include "experiments/paper/paper_experiment.hpp"
#include "run/csv_writer.hpp"

namespace evocpg::paper {

namespace {

constexpr int kTrials = 20;
constexpr double kWalkDuration = 10.0;  // s: the push lands in its first half
constexpr double kPushStart = 3.0;      // s: after the start from rest has settled
constexpr double kGaitPeriod = 2.5;     // s: 1.4704 s of Table I's network x A_tau = 1.7
constexpr double kPushDuration = 0.1;   // s
constexpr double kSlope = 2.0 * std::numbers::pi / 180.0;
const std::vector<double> kImpulses = {1.0, 1.5, 2.0, 2.5, 3.0, 3.5};  // N s
constexpr std::uint64_t kTrialSeed = 1;

struct Controller {
  std::string name;
  std::vector<std::string> overrides;
};

struct Trial {
  std::string condition;  // "push" or "slope"
  double impulse = 0.0;   // N s, signed: positive pushes towards the robot's left
  double push_time = 0.0;
  double slope_direction = 0.0;  // rad
  std::vector<std::string> overrides() const {
    if (condition == "push") {
      return {fmt::format("walk.push_time={}", push_time),
              fmt::format("walk.push_impulse={}", impulse),
              fmt::format("walk.push_duration={}", kPushDuration)};
    }
    return {fmt::format("sim.ground_slope={}", kSlope),
            fmt::format("sim.ground_slope_direction={}", slope_direction)};
  }
};

// The same trials for both controllers, each drawn from its own stream so that adding a
// level or a trial changes no other trial.
std::vector<Trial> draw_trials() {
  std::vector<Trial> trials;
  for (std::size_t level = 0; level < kImpulses.size(); ++level) {
    for (int trial = 0; trial < kTrials; ++trial) {
      Rng rng(derive_seed(kTrialSeed, level, static_cast<std::uint64_t>(trial)));
      Trial t;
      t.condition = "push";
      t.push_time = kPushStart + rng.uniform(0.0, kGaitPeriod);
      t.impulse = (rng.below(2) == 0 ? 1.0 : -1.0) * kImpulses[level];
      trials.push_back(t);
    }
  }
  for (int trial = 0; trial < kTrials; ++trial) {
    Rng rng(derive_seed(kTrialSeed, kImpulses.size(), static_cast<std::uint64_t>(trial)));
    Trial t;
    t.condition = "slope";
    t.slope_direction = rng.uniform(0.0, 2.0 * std::numbers::pi);
    trials.push_back(t);
  }
  return trials;
}

}  // namespace

void robustness(Experiment& experiment) {
  const auto gains = tuned_gains(experiment);
  const std::vector<Controller> controllers = {{"no feedback", {"feedback.enabled=false"}},
                                               {"QEA feedback", feedback_overrides(gains)}};
  const std::vector<Trial> trials = draw_trials();

  std::vector<Evaluation> outcomes(controllers.size() * trials.size());
  experiment.parallel(outcomes.size(), [&](std::size_t i) {
    const Controller& controller = controllers[i / trials.size()];
    std::vector<std::string> overrides = controller.overrides;
    overrides.push_back(fmt::format("walk.duration={}", kWalkDuration));
    const std::vector<std::string> trial = trials[i % trials.size()].overrides();
    overrides.insert(overrides.end(), trial.begin(), trial.end());
    outcomes[i] = experiment.walk(experiment.load(kFig8Config, overrides), false).evaluation;
  });

  CsvWriter table(experiment.file("robustness_trials.csv"));
  table.row({"controller", "condition", "impulse_Ns", "push_time_s", "slope_direction_rad",
             "status", "fell", "time_walked_s", "f2"});
  // survived[controller][condition]: condition 0..levels-1 the push levels, then the slopes.
  std::vector<std::vector<int>> survived(controllers.size(),
                                         std::vector<int>(kImpulses.size() + 1, 0));
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const std::size_t c = i / trials.size();
    const std::size_t t = i % trials.size();
    const Trial& trial = trials[t];
    const Evaluation& e = outcomes[i];
    const bool fell = e.status != EvalStatus::ok || e.metrics.at("fell") != 0.0;
    if (!fell) ++survived[c][t / kTrials];
    table.row(
        {controllers[c].name, trial.condition, CsvWriter::number(trial.impulse),
         CsvWriter::number(trial.push_time), CsvWriter::number(trial.slope_direction),
         std::string(to_string(e.status)), std::string(fell ? "1" : "0"),
         CsvWriter::number(e.metrics.count("time_walked") != 0 ? e.metrics.at("time_walked") : 0.0),
         CsvWriter::number(e.fitness)});
  }
  table.close();

  CsvWriter rates(experiment.file("robustness_survival.csv"));
  rates.row({"controller", "condition", "impulse_Ns", "survived", "trials", "survival_rate"});
  nlohmann::json section = {
      {"trials", kTrials},
      {"walk_duration", kWalkDuration},
      {"push_window", {kPushStart, kPushStart + kGaitPeriod}},
      {"push_duration", kPushDuration},
      {"slope_deg", 2.0},
      {"gains", nlohmann::json(std::map<std::string, double>(gains.begin(), gains.end()))}};
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    nlohmann::json pushes = nlohmann::json::array();
    for (std::size_t level = 0; level <= kImpulses.size(); ++level) {
      const bool slope = level == kImpulses.size();
      const int alive = survived[c][level];
      const double rate = static_cast<double>(alive) / kTrials;
      rates.row({controllers[c].name, slope ? "slope" : "push",
                 slope ? "" : CsvWriter::number(kImpulses[level]), std::to_string(alive),
                 std::to_string(kTrials), CsvWriter::number(rate)});
      if (slope) {
        section[controllers[c].name]["slope_survival"] = rate;
      } else {
        pushes.push_back({{"impulse", kImpulses[level]}, {"survival", rate}});
      }
      fmt::print("robustness: {:<12} {:<18} survived {:>2}/{}\n", controllers[c].name,
                 slope ? "2 deg slope" : fmt::format("push {} N s", kImpulses[level]), alive,
                 kTrials);
    }
    section[controllers[c].name]["push_survival"] = pushes;
  }
  rates.close();
  experiment.record(section);
  experiment.plot("plot_robustness.py", {experiment.file("robustness_survival.csv").string(),
                                         experiment.file("robustness.png").string()});
}

}  // namespace evocpg::paper
