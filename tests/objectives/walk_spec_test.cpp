// The walk spec an f1 or f2 objective compiles from its config once, and the setters its
// `parameters:` are bound to at load.
#include "objectives/walk_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config/config_error.hpp"
#include "cpg/f1.hpp"
#include "objectives/f1_objective.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

using ::testing::HasSubstr;

bool walk_section(const std::string& path) {
  for (const char* section : {"cpg.", "gait.", "feedback.", "f1.", "sim.", "walk.", "f2."}) {
    if (path.rfind(section, 0) == 0) return true;
  }
  return false;
}

// A real key added to the schema but not to the spec would be silently ignored when optimised.
TEST(WalkSpec, EveryRealKeyOfTheWalkSectionsHasASetter) {
  int keys = 0;
  for (const config::FieldSpec& field :
       config::Config::defaults(evocpg::evocpg_schema()).schema().fields()) {
    if (field.kind != config::Kind::real || !walk_section(field.path)) continue;
    EXPECT_NE(walk_spec_setter(field.path), nullptr) << field.path;
    ++keys;
  }
  EXPECT_GE(keys, 40);
  EXPECT_EQ(walk_spec_setter("qea.gamma"), nullptr);
  EXPECT_EQ(walk_spec_setter("cpg.tau_typo"), nullptr);
}

// A candidate through the bound setters evaluates as the config holding its values would.
TEST(WalkSpec, AValueSetThroughItsSetterEqualsTheSameValueInTheConfig) {
  const config::Config config = config::Config::parse(
      "objective: f1\n"
      "parameters:\n"
      "  cpg.w1: {min: 2, max: 8, bits: 8}\n"
      "  cpg.w2: {min: -8, max: -2, bits: 8}\n"
      "  cpg.beta: {min: 2, max: 3, bits: 8}\n"
      "  gait.uz: {min: 0, max: 1, bits: 8}\n",
      "t.yaml", {}, evocpg::evocpg_schema());
  const F1Objective objective(config);
  const std::vector<double> values{5.1, -3.3, 2.7, 0.4};
  const config::Config written = config.with_value("cpg.w1", values[0])
                                     .with_value("cpg.w2", values[1])
                                     .with_value("cpg.beta", values[2])
                                     .with_value("gait.uz", values[3]);
  const WalkSpec spec = compile_walk_spec(written);
  const Evaluation direct = cpg::evaluate_f1(spec.cpg, spec.gait.uz, spec.f1);
  const Evaluation bound = objective.evaluate(values, 0, Cancellation::never());
  EXPECT_EQ(bound.fitness, direct.fitness);
  EXPECT_EQ(bound.metrics, direct.metrics);
  EXPECT_NE(bound.fitness,
            objective.evaluate({{4.7, -3.9, 2.5, 0.0}}, 0, Cancellation::never()).fitness);
}

TEST(WalkSpec, PushAndSoftContactAreAddedOnlyWhenTheConfigAsksForThem) {
  const WalkSpec plain = compile_walk_spec(config::Config::defaults(evocpg::evocpg_schema()));
  EXPECT_TRUE(plain.settings().pushes.empty());
  ASSERT_TRUE(plain.settings().world.bullet.foot_contact.has_value());
  const WalkSpec pushed = compile_walk_spec(
      config::Config::parse("walk: {push_impulse: 0.5, push_time: 2}\nsim: {soft_contact: false}\n",
                            "t.yaml", {}, evocpg::evocpg_schema()));
  ASSERT_EQ(pushed.settings().pushes.size(), 1u);
  EXPECT_EQ(pushed.settings().pushes[0].impulse, 0.5);
  EXPECT_EQ(pushed.settings().pushes[0].time, 2.0);
  EXPECT_EQ(pushed.settings().pushes[0].direction, Eigen::Vector2d(0.0, 1.0));  // lateral
  EXPECT_FALSE(pushed.settings().world.bullet.foot_contact.has_value());
}

// Optimising a key the objective never reads would be a run that changes nothing: refused
// when the problem is built, at the parameter's line, not once per candidate.
TEST(WalkSpec, AParameterTheObjectiveDoesNotReadIsAConfigErrorAtItsLine) {
  const config::Config config = config::Config::parse(
      "objective: f2\nparameters:\n  feedback.k1: {min: 0, max: 1}\n  qea.gamma: {min: 0, max: "
      "0.5}\n",
      "gains.yaml", {}, evocpg::evocpg_schema());
  try {
    make_problem(config);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gains.yaml:4:3: parameters.qea.gamma: objective f2 does "
                                    "not read qea.gamma"));
  }
}

}  // namespace
}  // namespace evocpg
