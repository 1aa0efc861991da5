#pragma once

#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/schema.hpp"
#include "sim/robot_model.hpp"
#include "sim/walk.hpp"
#include "sim/world.hpp"

namespace evocpg {

// A range of one disturbance, drawn uniformly; min == max is a fixed value.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

// The distributions the disturbance scenarios of an f2 evaluation are drawn from (the
// config's `scenarios:` section, experiments/README.md, "Evolving robustness").
struct ScenarioDistribution {
  int count = 0;           // walks a candidate is scored on; 0: one walk, no scenario
  std::uint64_t seed = 1;  // of the scenarios, apart from the run seed
  // Generations between new scenario sets (common random numbers: every candidate of a
  // generation faces the same set); 0: one set for the whole run.
  int redraw_every = 1;

  int pushes = 1;      // per walk
  Range push_impulse;  // N s; 0 to 0: no push
  // rad in the start frame, from ahead towards the robot's left: any direction.
  Range push_direction{0.0, 2.0 * std::numbers::pi};
  Range push_time;  // s after the CPG starts
  double push_duration = 0.1;
  Range slope;  // rad; positive rises along the slope direction
  Range slope_direction{0.0, 2.0 * std::numbers::pi};  // rad, as sim.ground_slope_direction
  std::optional<Range> friction;                       // nullopt: the config's sim.friction
  Range mass_scale{1.0, 1.0};  // each link's mass (and inertia), independently
  Range servo_gain_scale{1.0, 1.0};
  Range effort_scale{1.0, 1.0};
  int control_delay_min = 0;  // control periods, uniform over the integers between
  int control_delay_max = 0;
  Range fsr_noise;        // N, the standard deviation of each pad's noise
  double fsr_bias = 0.0;  // N: each pad's bias uniform in [-fsr_bias, fsr_bias]
  // Which engine walks each scenario: nullopt: the config's sim.engine; otherwise the
  // engines listed, in turn (scenario k walks in engines[k % size]).
  std::vector<sim::Engine> engines;
  // The gait a scenario scores must walk: each metre its commanded advance falls short of
  // min_speed times the time it walked adds speed_penalty to its eq 24 (a gait that marks
  // time survives everything). The commanded advance, not the distance covered, so that a
  // push that holds the robot back costs nothing here.
  double min_speed = 0.0;         // m/s; 0: no such term
  double speed_penalty = 2000.0;  // per m
};

// One disturbance scenario: everything a walk meets that the controller does not choose.
struct Scenario {
  std::optional<sim::Engine> engine;  // nullopt: the config's
  std::vector<sim::Push> pushes;
  double slope = 0.0;
  double slope_direction = 0.0;
  std::optional<double> friction;
  sim::ModelError model;
  double servo_gain_scale = 1.0;
  int control_delay = 0;
  sim::FsrError fsr;

  // The walk settings and robot model of a walk under this scenario.
  void apply(sim::WalkSettings& settings) const;
  bool changes_model() const;
};

// Scenario `index` of scenario set `set`: a pure function of (distribution, seed, set,
// index), each kind of disturbance drawn from a stream of its own so that changing one range
// moves no other draw. `links` is the model's link count (one mass scale each).
Scenario draw_scenario(const ScenarioDistribution& distribution, std::uint64_t set, int index,
                       int links);

// The scenario set a generation faces under `redraw_every`.
std::uint64_t scenario_set(const ScenarioDistribution& distribution, int generation);

// The `scenarios:` section; every key leaves a stored config's hash alone at its default.
std::vector<config::FieldSpec> scenario_keys();
// Throws config::ConfigError naming the key of an inverted range.
ScenarioDistribution compile_scenarios(const config::Config& config);

}  // namespace evocpg
