#include "objectives/scenarios.hpp"

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "core/config/section_table.hpp"
#include "core/eval/random.hpp"
#include "core/eval/seeding.hpp"

namespace evocpg {

namespace {

// The draws of one kind of disturbance, in a stream of their own.
enum class Stream : std::uint64_t { pushes = 1, slope, friction, mass, servo, effort, delay, fsr };

Rng stream(std::uint64_t scenario, Stream kind) {
  return Rng(mix64(scenario ^ mix64(static_cast<std::uint64_t>(kind))));
}

double draw(Rng& rng, const Range& range) {
  return range.min == range.max ? range.min : rng.uniform(range.min, range.max);
}

using Table = config::SectionTable<ScenarioDistribution>;

// Added after runs were stored, every key: at its default a config's hash is as it was.
void declare_what_and_pushes(Table& t) {
  using namespace config::declare;
  t.integer(
       "scenarios.count", [](auto& s) -> auto& { return s.count; }, at_least(0), at_most(1000),
       "Walks an f2 evaluation scores, each under a disturbance drawn from the ranges below; 0 "
       "scores the config's one walk (the paper's f2).")
      .added_later();
  t.integer<std::uint64_t>(
       "scenarios.seed", [](auto& s) -> auto& { return s.seed; }, at_least(0), {},
       "Seed of the scenarios, apart from the run seed (held-out sets use another).")
      .added_later();
  t.integer(
       "scenarios.redraw_every", [](auto& s) -> auto& { return s.redraw_every; }, at_least(0),
       at_most(1e8),
       "Generations between new scenario sets; every candidate of a generation faces the same set "
       "(common random numbers); 0: one set for the whole run.")
      .added_later();
  t.choice<std::vector<sim::Engine>>(
       "scenarios.engine", [](auto& s) -> auto& { return s.engines; },
       {{"config", {}},
        {"bullet", {sim::Engine::bullet}},
        {"mujoco", {sim::Engine::mujoco}},
        {"both", {sim::Engine::bullet, sim::Engine::mujoco}}},
       "Engine of the scenario walks: sim.engine's, one of the two, or both in turn (even "
       "scenarios in Bullet, odd ones in MuJoCo).")
      .added_later();
  t.integer(
       "scenarios.push.count", [](auto& s) -> auto& { return s.pushes; }, at_least(0), at_most(100),
       "Pushes per walk.")
      .added_later();
  t.real(
       "scenarios.push.impulse_min", [](auto& s) -> auto& { return s.push_impulse.min; },
       at_least(0), {}, "N s", "Least impulse of a push (0 to 0: no push).")
      .added_later();
  t.real(
       "scenarios.push.impulse_max", [](auto& s) -> auto& { return s.push_impulse.max; },
       at_least(0), {}, "N s", "Largest impulse of a push.")
      .added_later();
  t.real(
       "scenarios.push.direction_min", [](auto& s) -> auto& { return s.push_direction.min; },
       at_least(-7.0), at_most(7.0), "rad",
       "Push directions, from straight ahead towards the robot's left (pi/2: to its left, pi: from "
       "the front)...")
      .added_later();
  t.real(
       "scenarios.push.direction_max", [](auto& s) -> auto& { return s.push_direction.max; },
       at_least(-7.0), at_most(7.0), "rad",
       "...to this; 0 to 2 pi: any direction in the horizontal plane.")
      .added_later();
  t.real(
       "scenarios.push.time_min", [](auto& s) -> auto& { return s.push_time.min; }, at_least(0),
       at_most(kOneDay), "s", "Earliest start of a push after the CPG starts.")
      .added_later();
  t.real(
       "scenarios.push.time_max", [](auto& s) -> auto& { return s.push_time.max; }, at_least(0),
       at_most(kOneDay), "s", "Latest start of a push.")
      .added_later();
  t.real(
       "scenarios.push.duration", [](auto& s) -> auto& { return s.push_duration; }, above(0),
       at_most(kOneDay), "s", "Time a push's impulse is spread over.")
      .added_later();
  t.real(
       "scenarios.slope.angle_min", [](auto& s) -> auto& { return s.slope.min; }, above(-0.5),
       below(0.5), "rad", "Least slope of the ground (as sim.ground_slope).")
      .added_later();
}

void declare_ground_model_and_sensors(Table& t) {
  using namespace config::declare;
  t.real(
       "scenarios.slope.angle_max", [](auto& s) -> auto& { return s.slope.max; }, above(-0.5),
       below(0.5), "rad", "Largest slope of the ground.")
      .added_later();
  t.real(
       "scenarios.slope.direction_min", [](auto& s) -> auto& { return s.slope_direction.min; },
       at_least(-7.0), at_most(7.0), "rad",
       "Directions the ground rises towards (as sim.ground_slope_direction)...")
      .added_later();
  t.real(
       "scenarios.slope.direction_max", [](auto& s) -> auto& { return s.slope_direction.max; },
       at_least(-7.0), at_most(7.0), "rad", "...to this.")
      .added_later();
  t.declared(
      added_later(nullable_real("scenarios.friction_min", at_least(0), {}, "",
                                "Least ground friction; null (with friction_max): sim.friction.")));
  t.declared(added_later(
      nullable_real("scenarios.friction_max", at_least(0), {}, "", "Largest ground friction.")));
  t.real(
       "scenarios.model.mass_scale_min", [](auto& s) -> auto& { return s.mass_scale.min; },
       above(0), at_most(10), "",
       "Least factor of a link's mass and inertia (each link drawn apart).")
      .added_later();
  t.real(
       "scenarios.model.mass_scale_max", [](auto& s) -> auto& { return s.mass_scale.max; },
       above(0), at_most(10), "", "Largest factor of a link's mass and inertia.")
      .added_later();
  t.real(
       "scenarios.model.servo_gain_scale_min",
       [](auto& s) -> auto& { return s.servo_gain_scale.min; }, above(0), at_most(10), "",
       "Least factor of every servo's bandwidth.")
      .added_later();
  t.real(
       "scenarios.model.servo_gain_scale_max",
       [](auto& s) -> auto& { return s.servo_gain_scale.max; }, above(0), at_most(10), "",
       "Largest factor of every servo's bandwidth.")
      .added_later();
  t.real(
       "scenarios.model.effort_scale_min", [](auto& s) -> auto& { return s.effort_scale.min; },
       above(0), at_most(10), "", "Least factor of every joint's effort limit.")
      .added_later();
  t.real(
       "scenarios.model.effort_scale_max", [](auto& s) -> auto& { return s.effort_scale.max; },
       above(0), at_most(10), "", "Largest factor of every joint's effort limit.")
      .added_later();
  t.integer(
       "scenarios.model.control_delay_min", [](auto& s) -> auto& { return s.control_delay_min; },
       at_least(0), at_most(1000), "Least delay of the joint targets, in control periods (cpg.dt).")
      .added_later();
  t.integer(
       "scenarios.model.control_delay_max", [](auto& s) -> auto& { return s.control_delay_max; },
       at_least(0), at_most(1000), "Largest delay of the joint targets, in control periods.")
      .added_later();
  t.real(
       "scenarios.fsr.noise_min", [](auto& s) -> auto& { return s.fsr_noise.min; }, at_least(0), {},
       "N", "Least standard deviation of the white noise on each FSR pad the feedback reads.")
      .added_later();
  t.real(
       "scenarios.fsr.noise_max", [](auto& s) -> auto& { return s.fsr_noise.max; }, at_least(0), {},
       "N", "Largest standard deviation of the FSR noise.")
      .added_later();
  t.real(
       "scenarios.fsr.bias", [](auto& s) -> auto& { return s.fsr_bias; }, at_least(0), {}, "N",
       "Each FSR pad's bias is uniform in [-bias, bias].")
      .added_later();
  t.real(
       "scenarios.min_speed", [](auto& s) -> auto& { return s.min_speed; }, at_least(0), {}, "m/s",
       "Speed the gait of a scenario walk must command: each metre its commanded advance falls "
       "short of min_speed x time walked adds scenarios.speed_penalty to its eq 24; 0: none.")
      .added_later();
  t.real(
       "scenarios.speed_penalty", [](auto& s) -> auto& { return s.speed_penalty; }, at_least(0), {},
       "1/m", "What a metre of commanded advance short of scenarios.min_speed costs.")
      .added_later();
}

// The keys of the section, bound once to ScenarioDistribution, whose initialisers are their
// defaults; the friction range is two nullable keys that are set together or not at all.
const Table& scenario_table() {
  static const Table table = [] {
    Table t;
    declare_what_and_pushes(t);
    declare_ground_model_and_sensors(t);
    return t;
  }();
  return table;
}

// A range's min above its max is refused at the min's key.
void require_ordered(const config::Config& config, const Range& range, const std::string& min_key,
                     const std::string& max_key) {
  if (range.min > range.max) {
    throw config::ConfigError(config.where(min_key), min_key,
                              "above " + max_key + " (" + config::to_text(config.value(max_key)) +
                                  "): a range's min may not exceed its max");
  }
}

}  // namespace

std::vector<config::FieldSpec> scenario_keys() {
  return scenario_table().keys();
}

ScenarioDistribution compile_scenarios(const config::Config& config) {
  ScenarioDistribution d = scenario_table().decode(config);
  require_ordered(config, d.push_impulse, "scenarios.push.impulse_min",
                  "scenarios.push.impulse_max");
  require_ordered(config, d.push_direction, "scenarios.push.direction_min",
                  "scenarios.push.direction_max");
  require_ordered(config, d.push_time, "scenarios.push.time_min", "scenarios.push.time_max");
  require_ordered(config, d.slope, "scenarios.slope.angle_min", "scenarios.slope.angle_max");
  require_ordered(config, d.slope_direction, "scenarios.slope.direction_min",
                  "scenarios.slope.direction_max");
  const std::optional<double> friction_min = config.optional_real("scenarios.friction_min");
  const std::optional<double> friction_max = config.optional_real("scenarios.friction_max");
  if (friction_min.has_value() != friction_max.has_value()) {
    const std::string unset = friction_min ? "scenarios.friction_max" : "scenarios.friction_min";
    const std::string set = friction_min ? "scenarios.friction_min" : "scenarios.friction_max";
    throw config::ConfigError(config.where(set), set, "needs " + unset + " too");
  }
  if (friction_min) {
    d.friction = Range{*friction_min, *friction_max};
    require_ordered(config, *d.friction, "scenarios.friction_min", "scenarios.friction_max");
  }
  require_ordered(config, d.mass_scale, "scenarios.model.mass_scale_min",
                  "scenarios.model.mass_scale_max");
  require_ordered(config, d.servo_gain_scale, "scenarios.model.servo_gain_scale_min",
                  "scenarios.model.servo_gain_scale_max");
  require_ordered(config, d.effort_scale, "scenarios.model.effort_scale_min",
                  "scenarios.model.effort_scale_max");
  if (d.control_delay_min > d.control_delay_max) {
    throw config::ConfigError(
        config.where("scenarios.model.control_delay_min"), "scenarios.model.control_delay_min",
        "above scenarios.model.control_delay_max (" + std::to_string(d.control_delay_max) +
            "): a range's min may not exceed its max");
  }
  require_ordered(config, d.fsr_noise, "scenarios.fsr.noise_min", "scenarios.fsr.noise_max");
  return d;
}

std::uint64_t scenario_set(const ScenarioDistribution& distribution, int generation) {
  if (distribution.redraw_every <= 0) return 0;
  return static_cast<std::uint64_t>(generation / distribution.redraw_every);
}

Scenario draw_scenario(const ScenarioDistribution& d, std::uint64_t set, int index, int links) {
  const std::uint64_t key = derive_seed(d.seed, set, static_cast<std::uint64_t>(index));
  Scenario scenario;
  if (!d.engines.empty()) {
    scenario.engine = d.engines[static_cast<std::size_t>(index) % d.engines.size()];
  }
  if (d.push_impulse.max > 0.0) {
    Rng rng = stream(key, Stream::pushes);
    for (int i = 0; i < d.pushes; ++i) {
      sim::Push push;
      push.impulse = draw(rng, d.push_impulse);
      const double direction = draw(rng, d.push_direction);
      push.direction = Eigen::Vector2d(std::cos(direction), std::sin(direction));
      push.time = draw(rng, d.push_time);
      push.duration = d.push_duration;
      scenario.pushes.push_back(push);
    }
  }
  {
    Rng rng = stream(key, Stream::slope);
    scenario.slope = draw(rng, d.slope);
    scenario.slope_direction = draw(rng, d.slope_direction);
  }
  if (d.friction) {
    Rng rng = stream(key, Stream::friction);
    scenario.friction = draw(rng, *d.friction);
  }
  if (d.mass_scale.min != 1.0 || d.mass_scale.max != 1.0) {
    Rng rng = stream(key, Stream::mass);
    for (int link = 0; link < links; ++link) {
      scenario.model.link_mass_scale.push_back(draw(rng, d.mass_scale));
    }
  }
  {
    Rng rng = stream(key, Stream::servo);
    scenario.servo_gain_scale = draw(rng, d.servo_gain_scale);
  }
  {
    Rng rng = stream(key, Stream::effort);
    scenario.model.effort_scale = draw(rng, d.effort_scale);
  }
  if (d.control_delay_max > d.control_delay_min) {
    Rng rng = stream(key, Stream::delay);
    scenario.control_delay =
        d.control_delay_min + static_cast<int>(rng.below(static_cast<std::uint64_t>(
                                  d.control_delay_max - d.control_delay_min + 1)));
  } else {
    scenario.control_delay = d.control_delay_min;
  }
  {
    Rng rng = stream(key, Stream::fsr);
    scenario.fsr.noise = draw(rng, d.fsr_noise);
    if (d.fsr_bias > 0.0) {
      for (auto& side : scenario.fsr.bias) {
        for (double& bias : side) bias = rng.uniform(-d.fsr_bias, d.fsr_bias);
      }
    }
    scenario.fsr.seed = rng.next_u64();
  }
  return scenario;
}

void Scenario::apply(sim::WalkSettings& settings) const {
  if (engine) settings.world.engine = *engine;
  settings.pushes.insert(settings.pushes.end(), pushes.begin(), pushes.end());
  if (slope != 0.0) {
    settings.world.ground_slope = slope;
    settings.world.ground_slope_direction = slope_direction;
  }
  if (friction) settings.world.ground_friction = *friction;
  if (servo_gain_scale != 1.0) {
    settings.world.leg_servo.bandwidth *= servo_gain_scale;
    settings.world.upper_body_servo.bandwidth *= servo_gain_scale;
  }
  settings.control_delay += control_delay;
  settings.fsr_error = fsr;
}

bool Scenario::changes_model() const {
  return !model.link_mass_scale.empty() || model.effort_scale != 1.0;
}

}  // namespace evocpg
