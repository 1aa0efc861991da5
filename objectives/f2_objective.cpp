#include "objectives/f2_objective.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <string>

#include "core/config/config_error.hpp"
#include "core/data/data_directory.hpp"

namespace evocpg {

namespace {

// Whether a `parameters:` setter writes into the network or the gait, whose model is then
// built for each candidate rather than once for the run. Probed with two values, one of which
// differs from what the spec holds, so the rule is where the setter writes, not its key's name.
bool changes_cpg(const SpecSetter& set, const WalkSpec& spec) {
  for (const double value : {0.0, 1.0}) {
    WalkSpec probe = spec;
    set(probe, value);
    if (probe.cpg != spec.cpg || probe.gait != spec.gait) return true;
  }
  return false;
}

// "disturbance.fsr_bias.left.front_left": a pad's bias under its side and its place on the
// foot, in the order of sim::Side and sim::Pad.
std::string fsr_bias_metric(sim::Side side, int pad) {
  static constexpr std::array<const char*, 2> kSideNames = {"left", "right"};
  static constexpr std::array<const char*, sim::kPadCount> kPadNames = {"front_left", "front_right",
                                                                        "back_left", "back_right"};
  return std::string("disturbance.fsr_bias.") + kSideNames[static_cast<std::size_t>(side)] + "." +
         kPadNames[static_cast<std::size_t>(pad)];
}

}  // namespace

std::shared_ptr<const sim::RobotModel> load_robot(const config::Config& config) {
  const bool built_in = config.text("sim.model").empty();
  const std::filesystem::path file =
      built_in ? builtin_robot_model() : config.existing_file("sim.model");
  try {
    return std::make_shared<const sim::RobotModel>(sim::RobotModel::from_file(file));
  } catch (const std::exception& e) {
    throw config::ConfigError(config.where("sim.model"), "sim.model", e.what());
  }
}

F2Objective::F2Objective(const config::Config& config)
    : spec_(compile_walk_spec(config)),
      scenarios_(compile_scenarios(config)),
      setters_(bind_walk_parameters(config)),
      robot_(load_robot(config)) {
  if (std::none_of(setters_.begin(), setters_.end(),
                   [this](const SpecSetter& set) { return changes_cpg(set, spec_); })) {
    shared_cpg_ = cpg::make_cpg_model(spec_.cpg, spec_.gait);
  }
}

sim::WalkResult F2Objective::walk(const WalkSpec& spec, bool record_trace,
                                  const Cancellation& cancellation,
                                  const Scenario* scenario) const {
  const cpg::CpgModelResult own =
      shared_cpg_ ? cpg::CpgModelResult{} : cpg::make_cpg_model(spec.cpg, spec.gait);
  const cpg::CpgModelResult& built = shared_cpg_ ? *shared_cpg_ : own;
  if (!built.model) {
    return {{failure_fitness(), built.status, built.reason, {}}, {}};
  }
  sim::WalkSettings settings = spec.settings();
  settings.record_trace = record_trace;
  if (scenario == nullptr) return sim::walk(robot_, *built.model, settings, cancellation);
  scenario->apply(settings);
  const std::shared_ptr<const sim::RobotModel> robot =
      scenario->changes_model()
          ? std::make_shared<const sim::RobotModel>(robot_->with_error(scenario->model))
          : robot_;
  return sim::walk(robot, *built.model, settings, cancellation);
}

sim::WalkResult F2Objective::walk(bool record_trace, const Cancellation& cancellation) const {
  return walk(spec_, record_trace, cancellation);
}

Evaluation F2Objective::evaluate(std::span<const double> values, std::uint64_t seed,
                                 const Cancellation& cancellation) const {
  if (scenarios_.count > 0) return evaluate_whole(*this, values, seed, 0, cancellation);
  return walk(with_values(spec_, setters_, values), false, cancellation).evaluation;
}

Evaluation F2Objective::evaluate_under(std::span<const double> values, const Scenario& scenario,
                                       const Cancellation& cancellation) const {
  Evaluation e =
      walk(with_values(spec_, setters_, values), false, cancellation, &scenario).evaluation;
  if (scenarios_.min_speed > 0.0 && e.status == EvalStatus::ok) {
    const double shortfall = std::max(0.0, scenarios_.min_speed * e.metrics.at("time_walked") -
                                               e.metrics.at("distance_commanded"));
    e.metrics["distance_shortfall"] = shortfall;
    e.fitness += scenarios_.speed_penalty * shortfall;
  }
  // What the walk faced, for a user to see which disturbances a candidate fails.
  for (std::size_t i = 0; i < scenario.pushes.size(); ++i) {
    const sim::Push& push = scenario.pushes[i];
    const std::string name = "disturbance.push" + std::to_string(i) + ".";
    e.metrics[name + "impulse"] = push.impulse;
    e.metrics[name + "direction"] = std::atan2(push.direction.y(), push.direction.x());
    e.metrics[name + "time"] = push.time;
  }
  e.metrics["disturbance.slope"] = scenario.slope;
  e.metrics["disturbance.slope_direction"] = scenario.slope_direction;
  if (scenario.friction) e.metrics["disturbance.friction"] = *scenario.friction;
  if (!scenario.model.link_mass_scale.empty()) {
    double total = 0.0;
    for (const sim::Link& link : robot_->links()) total += link.inertial.mass;
    double scaled = 0.0;
    for (int i = 0; i < robot_->link_count(); ++i) {
      const double scale = scenario.model.link_mass_scale[static_cast<std::size_t>(i)];
      scaled += robot_->link(i).inertial.mass * scale;
      e.metrics["disturbance.link_mass_scale." + robot_->link(i).name] = scale;
    }
    e.metrics["disturbance.mass_scale"] = scaled / total;
  }
  e.metrics["disturbance.servo_gain_scale"] = scenario.servo_gain_scale;
  e.metrics["disturbance.effort_scale"] = scenario.model.effort_scale;
  e.metrics["disturbance.control_delay"] = scenario.control_delay;
  e.metrics["disturbance.fsr_noise"] = scenario.fsr.noise;
  // A distribution without bias draws none: eight zeros a scenario would only crowd the record.
  const bool biased =
      std::any_of(scenario.fsr.bias.begin(), scenario.fsr.bias.end(), [](const auto& side) {
        return std::any_of(side.begin(), side.end(), [](double bias) { return bias != 0.0; });
      });
  for (const sim::Side side : sim::kSides) {
    for (int pad = 0; biased && pad < sim::kPadCount; ++pad) {
      e.metrics[fsr_bias_metric(side, pad)] =
          scenario.fsr.bias[static_cast<std::size_t>(side)][static_cast<std::size_t>(pad)];
    }
  }
  if (scenario.engine) {
    e.metrics["disturbance.mujoco"] = *scenario.engine == sim::Engine::mujoco ? 1.0 : 0.0;
  }
  return e;
}

Evaluation F2Objective::evaluate_part(std::span<const double> values, std::uint64_t seed,
                                      int generation, int part,
                                      const Cancellation& cancellation) const {
  if (scenarios_.count == 0)
    return Objective::evaluate_part(values, seed, generation, part, cancellation);
  const Scenario scenario =
      draw_scenario(scenarios_, scenario_set(scenarios_, generation), part, robot_->link_count());
  return evaluate_under(values, scenario, cancellation);
}

namespace {

// Of every scenario walk, what the record shows of it: its outcome and its disturbance.
bool kept_per_scenario(const std::string& metric) {
  static const std::set<std::string> outcome = {
      "fell", "time_walked", "distance_forward", "distance_ratio", "ds_fraction", "f_p", "f_r"};
  return outcome.contains(metric) || metric.starts_with("disturbance.");
}

}  // namespace

// Eq 24 already ranks falls first: a fall costs P >= f2.fall_penalty, more than the angle
// sums of any walk that stands, so the mean over the scenarios counts the falls, then how
// late they came, then how steady the walks were.
Evaluation F2Objective::combine(std::span<const Evaluation> parts, int generation) const {
  if (scenarios_.count == 0) return Objective::combine(parts, generation);
  Evaluation combined;
  const double count = static_cast<double>(parts.size());
  double fitness = 0.0;
  std::map<std::string, double> sums;
  int diverged = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Evaluation& part = parts[k];
    const std::string prefix = "scenario." + std::to_string(k) + ".";
    if (part.status == EvalStatus::failed || part.status == EvalStatus::cancelled) {
      return {
          failure_fitness(), part.status, "scenario " + std::to_string(k) + ": " + part.reason, {}};
    }
    // What no scenario changes (a CPG that does not oscillate, settings that cannot run) is
    // the candidate's.
    if (part.status == EvalStatus::no_oscillation || part.status == EvalStatus::invalid) {
      return {failure_fitness(), part.status, part.reason, {}};
    }
    if (part.status == EvalStatus::physics_diverged) {
      ++diverged;
      if (combined.reason.empty())
        combined.reason = "scenario " + std::to_string(k) + ": " + part.reason;
    }
    fitness += part.fitness;
    combined.metrics[prefix + "f2"] = part.fitness;
    combined.metrics[prefix + "diverged"] = part.status == EvalStatus::physics_diverged ? 1.0 : 0.0;
    for (const auto& [name, value] : part.metrics) {
      if (kept_per_scenario(name)) combined.metrics[prefix + name] = value;
      if (!name.starts_with("disturbance.")) sums[name] += value;
    }
  }
  combined.fitness = fitness / count;
  for (const auto& [name, sum] : sums) {
    const bool summed = name == "wall_time" || name == "wall_time_physics" || name == "ik_clamped";
    combined.metrics[name] = summed ? sum : sum / count;
  }
  combined.metrics["scenarios"] = count;
  combined.metrics["diverged"] = diverged;
  return combined;
}

double F2Objective::failure_fitness() const {
  return sim::failed_walk_fitness(spec_.walk);
}

}  // namespace evocpg
