// The objectives a config may name: the built-in ones, an unknown name refused where it is
// written, one of one's own added by one registration, and no addition once the schema is made.
#include "objectives/objective_registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// (x - centre)^2 of one value.
class Parabola final : public Objective {
 public:
  explicit Parabola(double centre) : centre_(centre) {}
  Evaluation evaluate(std::span<const double> values, std::uint64_t,
                      const Cancellation&) const override {
    const double d = values[0] - centre_;
    return {d * d, EvalStatus::ok, "", {}};
  }
  double failure_fitness() const override { return 1e300; }

 private:
  double centre_;
};

ObjectiveType parabola_type() {
  using namespace config::declare;
  return {.name = "parabola",
          .summary = "a parabola of one value",
          .keys = {real("parabola.centre", 0.0, {}, {}, "", "Where its minimum is."),
                   real("parabola.unused", 0.0, {}, {}, "", "Read by nothing.")},
          .count_limits = {},
          .make =
              [](const config::Config& config) {
                Problem problem;
                problem.objective = std::make_unique<Parabola>(config.real("parabola.centre"));
                problem.space.parameters = {{"x", -10.0, 10.0, 16}};
                return problem;
              },
          .ignores = [](std::string_view key, const config::Config&) -> std::string {
            return key == "parabola.unused" ? "the parabola never reads it" : "";
          }};
}

// Registered before the schema is first built, as a program's main() does.
const bool registered = [] {
  objective_registry().add(parabola_type());
  return true;
}();

config::Config parse(const std::string& yaml) {
  return config::Config::parse(yaml, "objective.yaml", {}, evocpg_schema());
}

TEST(ObjectiveRegistry, HoldsTheBuiltInObjectivesThenTheProgramsOwn) {
  ASSERT_TRUE(registered);
  std::vector<std::string> names;
  for (const ObjectiveType& type : objective_registry().types()) names.push_back(type.name);
  EXPECT_THAT(names, ElementsAre("f1", "f2", "dejong1", "dejong2", "dejong3", "dejong4", "knapsack",
                                 "sleep", "parabola"));
  // The `objective` key offers exactly those, the first the default.
  const config::FieldSpec* objective = evocpg_schema().find("objective");
  ASSERT_NE(objective, nullptr);
  EXPECT_EQ(objective->choices, names);
  EXPECT_EQ(parse("seed: 3\n").text("objective"), "f1");
  for (const std::string& name : names) {
    EXPECT_NE(objective_registry().find(name), nullptr) << name;
  }
}

TEST(ObjectiveRegistry, AnUnknownNameIsFoundNowhereAndRefusedWhereTheConfigSaysIt) {
  EXPECT_EQ(objective_registry().find("walk3"), nullptr);
  EXPECT_EQ(objective_registry().find("F1"), nullptr) << "names are matched exactly";
  try {
    parse("seed: 2\nobjective: walk3\n");
    FAIL() << "objective walk3 was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "objective");
    EXPECT_EQ(e.where().source, "objective.yaml");
    EXPECT_EQ(e.where().line, 2);
    EXPECT_THAT(e.what(), HasSubstr("walk3"));
    EXPECT_THAT(e.what(), HasSubstr("parabola")) << "the message lists what may be named";
  }
}

TEST(ObjectiveRegistry, AnObjectiveOfOnesOwnIsOneRegistration) {
  const config::Config config = parse("objective: parabola\nparabola:\n  centre: 2\n");
  EXPECT_NE(evocpg_schema().find("parabola.centre"), nullptr) << "its keys are not in the schema";
  const Problem problem = make_problem(config);
  ASSERT_NE(dynamic_cast<const Parabola*>(problem.objective.get()), nullptr);
  ASSERT_EQ(problem.space.parameters.size(), 1u);
  const double at[] = {5.0};
  EXPECT_EQ(problem.objective->evaluate(at, 0, Cancellation::never()).fitness, 9.0);
  EXPECT_EQ(objective_description(config), "parabola") << "it walks in no engine";
}

TEST(ObjectiveRegistry, SaysWhichKeysCannotChangeAnObjectivesResult) {
  const config::Config config = parse("objective: parabola\n");
  EXPECT_EQ(objective_ignores("parabola.centre", config), "");
  EXPECT_EQ(objective_ignores("parabola.unused", config), "the parabola never reads it");
  EXPECT_EQ(objective_ignores("dejong.noise", config), "objective parabola has no such setting");
  // A built-in objective without an `ignores` reads every key it declares.
  EXPECT_EQ(objective_ignores("dejong.noise", parse("objective: dejong4\n")), "");
}

TEST(ObjectiveRegistry, AnObjectiveThatWalksNamesItsEngines) {
  EXPECT_THAT(objective_description(parse("objective: f2\n")), HasSubstr("f2, walks in "));
  EXPECT_EQ(objective_description(parse("objective: dejong1\n")), "dejong1");
}

TEST(ObjectiveRegistry, RefusesANameTakenAndAnyAdditionOnceSealed) {
  ObjectiveRegistry registry("objective");
  registry.add(parabola_type());
  ASSERT_NE(registry.find("parabola"), nullptr);
  try {
    registry.add(parabola_type());
    FAIL() << "a name was taken twice";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "objective parabola added twice");
  }
  registry.seal();
  ObjectiveType later = parabola_type();
  later.name = "later";
  try {
    registry.add(later);
    FAIL() << "added to a sealed registry";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "objective later added after the config schema was built; add objectives first");
  }
  EXPECT_EQ(registry.find("later"), nullptr);
  EXPECT_EQ(registry.types().size(), 1u);

  // The program's registry is sealed by the schema made of it.
  (void)evocpg_schema();
  EXPECT_THROW(objective_registry().add(later), std::logic_error);
  EXPECT_EQ(objective_registry().find("later"), nullptr);
}

}  // namespace
}  // namespace evocpg
