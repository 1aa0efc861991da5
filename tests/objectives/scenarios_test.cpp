// Disturbance scenarios inside f2: each a pure function of (seed, set, index), the same set for
// every candidate of a generation and a new one every redraw_every generations, each walk a
// part that evaluates alike in one place and as a task of its own.
#include "objectives/scenarios.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/eval/part_evaluator.hpp"
#include "objectives/f2_objective.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

using ::testing::HasSubstr;

config::Config config_of(const std::string& yaml, std::vector<std::string> overrides = {}) {
  return config::Config::parse(yaml, "scenarios.yaml", overrides, evocpg_schema());
}

const std::string kEveryDisturbance =
    "scenarios:\n"
    "  count: 6\n"
    "  push: {count: 2, impulse_min: 0.5, impulse_max: 3, time_min: 1, time_max: 2}\n"
    "  slope: {angle_min: -0.05, angle_max: 0.05}\n"
    "  friction_min: 0.4\n"
    "  friction_max: 1.0\n"
    "  model: {mass_scale_min: 0.8, mass_scale_max: 1.2, servo_gain_scale_min: 0.7,\n"
    "          effort_scale_min: 0.6, control_delay_max: 3}\n"
    "  fsr: {noise_max: 2, bias: 1}\n";

bool same(const Scenario& a, const Scenario& b) {
  if (a.pushes.size() != b.pushes.size()) return false;
  for (std::size_t i = 0; i < a.pushes.size(); ++i) {
    if (a.pushes[i].impulse != b.pushes[i].impulse || a.pushes[i].time != b.pushes[i].time ||
        a.pushes[i].direction != b.pushes[i].direction) {
      return false;
    }
  }
  return a.slope == b.slope && a.slope_direction == b.slope_direction && a.friction == b.friction &&
         a.model.link_mass_scale == b.model.link_mass_scale &&
         a.model.effort_scale == b.model.effort_scale && a.servo_gain_scale == b.servo_gain_scale &&
         a.control_delay == b.control_delay && a.fsr.noise == b.fsr.noise &&
         a.fsr.bias == b.fsr.bias && a.fsr.seed == b.fsr.seed;
}

TEST(Scenarios, AScenarioIsAPureFunctionOfSeedSetAndIndexWithinItsRanges) {
  const ScenarioDistribution d = compile_scenarios(config_of(kEveryDisturbance));
  const Scenario first = draw_scenario(d, 0, 3, 30);
  EXPECT_TRUE(same(draw_scenario(d, 0, 3, 30), first));
  EXPECT_FALSE(same(draw_scenario(d, 0, 4, 30), first));
  EXPECT_FALSE(same(draw_scenario(d, 1, 3, 30), first));
  ScenarioDistribution reseeded = d;
  reseeded.seed = 2;
  EXPECT_FALSE(same(draw_scenario(reseeded, 0, 3, 30), first));

  for (int k = 0; k < 50; ++k) {
    const Scenario s = draw_scenario(d, 0, k, 30);
    ASSERT_EQ(s.pushes.size(), 2u);
    for (const sim::Push& push : s.pushes) {
      EXPECT_GE(push.impulse, 0.5);
      EXPECT_LE(push.impulse, 3.0);
      EXPECT_NEAR(push.direction.norm(), 1.0, 1e-12);
      EXPECT_GE(push.time, 1.0);
      EXPECT_LE(push.time, 2.0);
    }
    EXPECT_LE(std::abs(s.slope), 0.05);
    EXPECT_GE(*s.friction, 0.4);
    ASSERT_EQ(s.model.link_mass_scale.size(), 30u);
    for (const double scale : s.model.link_mass_scale) EXPECT_TRUE(scale >= 0.8 && scale <= 1.2);
    EXPECT_TRUE(s.servo_gain_scale >= 0.7 && s.servo_gain_scale <= 1.0);
    EXPECT_TRUE(s.model.effort_scale >= 0.6 && s.model.effort_scale <= 1.0);
    EXPECT_TRUE(s.control_delay >= 0 && s.control_delay <= 3);
    EXPECT_LE(s.fsr.noise, 2.0);
    for (const auto& side : s.fsr.bias) {
      for (const double bias : side) EXPECT_LE(std::abs(bias), 1.0);
    }
  }
}

// Each kind of disturbance has its own stream: a range changed elsewhere moves no push.
TEST(Scenarios, ChangingOneRangeLeavesTheOtherDrawsAlone) {
  const ScenarioDistribution d = compile_scenarios(config_of(kEveryDisturbance));
  ScenarioDistribution steeper = d;
  steeper.slope = {-0.1, 0.1};
  steeper.fsr_noise = {0.0, 5.0};
  for (int k = 0; k < 10; ++k) {
    const Scenario a = draw_scenario(d, 0, k, 30);
    const Scenario b = draw_scenario(steeper, 0, k, 30);
    ASSERT_EQ(a.pushes.size(), b.pushes.size());
    EXPECT_EQ(a.pushes[0].impulse, b.pushes[0].impulse);
    EXPECT_EQ(a.model.link_mass_scale, b.model.link_mass_scale);
    EXPECT_EQ(a.control_delay, b.control_delay);
    EXPECT_NE(a.slope, b.slope);
  }
}

TEST(Scenarios, ASetLastsRedrawEveryGenerationsOrTheWholeRun) {
  ScenarioDistribution d;
  d.redraw_every = 3;
  EXPECT_EQ(scenario_set(d, 0), 0u);
  EXPECT_EQ(scenario_set(d, 2), 0u);
  EXPECT_EQ(scenario_set(d, 3), 1u);
  EXPECT_EQ(scenario_set(d, 7), 2u);
  d.redraw_every = 0;
  EXPECT_EQ(scenario_set(d, 0), 0u);
  EXPECT_EQ(scenario_set(d, 1000), 0u);
  d.redraw_every = 1;
  EXPECT_EQ(scenario_set(d, 5), 5u);
}

TEST(Scenarios, BadRangesAreRefusedAtTheirKey) {
  const auto refused = [](const std::string& yaml) {
    try {
      (void)compile_scenarios(config_of(yaml));
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(refused("scenarios: {push: {impulse_min: 3, impulse_max: 1}}\n"),
              HasSubstr("scenarios.yaml:1:20: scenarios.push.impulse_min: above "
                        "scenarios.push.impulse_max"));
  EXPECT_THAT(refused("scenarios: {model: {control_delay_min: 2}}\n"),
              HasSubstr("scenarios.model.control_delay_min: above"));
  EXPECT_THAT(refused("scenarios: {friction_min: 0.5}\n"),
              HasSubstr("scenarios.friction_min: needs scenarios.friction_max too"));
}

// Fig. 8's walk, shortened, with the feedback gains optimised: enough to score scenarios.
config::Config scenario_walks(const std::string& redraw_every) {
  return config_of(
      "objective: f2\ncpg: {tau: 1.7}\ngait: {ax: 0.03, ay: 0.03, az: 0.01, uz: 0.6}\n"
      "feedback: {enabled: true}\nwalk: {duration: 2}\nsim: {engine: mujoco}\n"
      "parameters:\n  feedback.k2: {min: -0.005, max: 0.005, bits: 8}\n"
      "  feedback.k5: {min: -0.005, max: 0.005, bits: 8}\n"
      "scenarios:\n  count: 3\n  redraw_every: " +
      redraw_every +
      "\n  push: {impulse_min: 0.5, impulse_max: 1.5, time_min: 0.5, time_max: 1.5}\n"
      "  slope: {angle_max: 0.03}\n  model: {control_delay_max: 2}\n");
}

std::map<std::string, double> disturbances(const Evaluation& e) {
  std::map<std::string, double> kept;
  for (const auto& [name, value] : e.metrics) {
    if (name.starts_with("disturbance.")) kept[name] = value;
  }
  return kept;
}

Evaluation without_wall_times(Evaluation e) {
  for (auto it = e.metrics.begin(); it != e.metrics.end();) {
    it = it->first.find("wall_time") != std::string::npos ? e.metrics.erase(it) : std::next(it);
  }
  return e;
}

// Common random numbers: every candidate of a generation meets the same scenarios, which
// change only when the set is redrawn.
TEST(Scenarios, EveryCandidateOfAGenerationFacesTheSameSet) {
  const F2Objective objective(scenario_walks("2"));
  ASSERT_EQ(objective.parts(), 3);
  const std::vector<double> a = {0.001, -0.002};
  const std::vector<double> b = {-0.004, 0.003};
  for (int part = 0; part < 3; ++part) {
    const auto at = [&](const std::vector<double>& values, int generation) {
      return disturbances(
          objective.evaluate_part(values, 99, generation, part, Cancellation::never()));
    };
    EXPECT_EQ(at(a, 0), at(b, 0)) << part;
    EXPECT_EQ(at(a, 1), at(a, 0)) << part;  // generations 0 and 1 share set 0
    EXPECT_NE(at(a, 2), at(a, 0)) << part;  // generation 2 has the next set
    EXPECT_FALSE(at(a, 0).empty());
  }
}

// Walks handed out one a task combine to what the candidate's walks give in one place, and
// f2 itself is their mean eq 24, each scenario's outcome in the metrics.
TEST(Scenarios, AWalkATaskGivesTheBitsOfTheWholeEvaluation) {
  const F2Objective objective(scenario_walks("1"));
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < 3; ++i) {
    tasks.push_back({i, {0.001 * static_cast<double>(i), -0.002}, 7 + i, 4, -1});
  }
  LocalEvaluator whole(objective, 1);
  const std::vector<TaskResult> in_one_place = whole.evaluate(tasks, Cancellation::never());
  PartEvaluator split(std::make_unique<LocalEvaluator>(objective, 2), objective);
  const std::vector<TaskResult> as_walks = split.evaluate(tasks, Cancellation::never());
  ASSERT_EQ(as_walks.size(), tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Evaluation e = without_wall_times(in_one_place[i].evaluation);
    EXPECT_EQ(without_wall_times(as_walks[i].evaluation).metrics, e.metrics);
    EXPECT_EQ(as_walks[i].evaluation.fitness, e.fitness);
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += e.metrics.at("scenario." + std::to_string(k) + ".f2");
    EXPECT_DOUBLE_EQ(e.fitness, sum / 3.0);
    EXPECT_EQ(e.metrics.at("scenarios"), 3.0);
    EXPECT_TRUE(e.metrics.contains("scenario.2.disturbance.push0.impulse"));
  }
}

// Every draw of a scenario is in its walk's metrics, not only a summary of it: each link's mass
// factor and each FSR pad's bias, beside the noise.
TEST(Scenarios, AWalksMetricsHoldEverythingItsScenarioDrew) {
  const config::Config config = config_of(
      "objective: f2\nwalk: {duration: 0.5}\nsim: {engine: mujoco}\n" + kEveryDisturbance);
  const F2Objective objective(config);
  const int links = objective.robot().link_count();
  const Scenario scenario = draw_scenario(compile_scenarios(config), 0, 2, links);
  const Evaluation e = objective.evaluate_under({}, scenario, Cancellation::never());
  for (int i = 0; i < links; ++i) {
    EXPECT_EQ(e.metrics.at("disturbance.link_mass_scale." + objective.robot().link(i).name),
              scenario.model.link_mass_scale.at(static_cast<std::size_t>(i)));
  }
  EXPECT_EQ(e.metrics.at("disturbance.fsr_noise"), scenario.fsr.noise);
  EXPECT_EQ(e.metrics.at("disturbance.fsr_bias.left.front_left"), scenario.fsr.bias[0][0]);
  EXPECT_EQ(e.metrics.at("disturbance.fsr_bias.left.back_right"), scenario.fsr.bias[0][3]);
  EXPECT_EQ(e.metrics.at("disturbance.fsr_bias.right.front_right"), scenario.fsr.bias[1][1]);
  EXPECT_EQ(e.metrics.at("disturbance.fsr_bias.right.back_left"), scenario.fsr.bias[1][2]);
  EXPECT_NE(scenario.fsr.bias[1][2], 0.0);
}

// Without scenarios f2 is one walk, as it always was.
TEST(Scenarios, NoScenariosIsTheOneWalk) {
  const config::Config config = config_of(
      "objective: f2\nwalk: {duration: 1}\nsim: {engine: mujoco}\ngait: {uz: 0.4}\n"
      "parameters:\n  feedback.k1: {min: 0, max: 0.001, bits: 4}\n");
  const F2Objective objective(config);
  EXPECT_EQ(objective.parts(), 1);
  const std::vector<double> k1 = {0.0005};
  const Evaluation e = without_wall_times(objective.evaluate(k1, 1, Cancellation::never()));
  EXPECT_FALSE(e.metrics.contains("scenarios"));
  EXPECT_EQ(without_wall_times(evaluate_whole(objective, k1, 1, 3, Cancellation::never())).metrics,
            e.metrics);
}

}  // namespace
}  // namespace evocpg
