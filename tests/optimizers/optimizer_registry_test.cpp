// An optimiser of one's own is one registration: optimizer.kind lists it, configs name it,
// the dispatch makes it and plans with it, and the built-in types are untouched.
#include "optimizers/optimizer_registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config/key_declarations.hpp"
#include "core/optimize/incumbent.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

// Asks one fixed point, once.
class Fixed final : public IncumbentOptimizer {
 public:
  Fixed(SearchSpace space, double at)
      : IncumbentOptimizer("Fixed", "test.fixed/1", std::move(space)) {
    batch_.push_back({0, {}, std::vector<double>(space_.parameters.size(), at)});
  }
  int generation() const override { return done() ? 1 : 0; }
  const std::vector<Candidate>& ask() override { return batch_; }
  void tell(const std::vector<double>& fitness) override {
    incumbent_.set_best({{}, batch_.front().values, fitness.front()});
    incumbent_.finish("asked its point");
  }

 private:
  nlohmann::json settings_json() const override { return nlohmann::json::object(); }
  nlohmann::json save_fields() const override { return nlohmann::json::object(); }
  void load_fields(const nlohmann::json&) override {}
  std::vector<Candidate> batch_;
};

OptimizerType fixed_type() {
  using namespace config::declare;
  return {.name = "fixed",
          .summary = "one fixed point",
          .keys = {real("fixed.at", 0.5, {}, {}, "", "Where.")},
          .count_limits = {},
          .make = [](const config::Config& config,
                     const Problem& problem) -> std::unique_ptr<Optimizer> {
            return std::make_unique<Fixed>(problem.space, config.real("fixed.at"));
          },
          .plan =
              [](const config::Config&) {
                return OptimizerPlan{1, 1, 1};
              }};
}

// Registered before the schema is first built, as a program's main() does.
const bool registered = [] {
  optimizer_registry().add(fixed_type());
  return true;
}();

TEST(OptimizerRegistry, AnOptimiserOfOnesOwnIsOneRegistration) {
  ASSERT_TRUE(registered);
  const config::Config config =
      config::Config::parse("objective: dejong1\noptimizer:\n  kind: fixed\nfixed:\n  at: 0.25\n",
                            "fixed.yaml", {}, evocpg_schema());
  EXPECT_THAT(evocpg_schema().find("optimizer.kind")->choices,
              ::testing::ElementsAre("qea", "nlopt", "random", "pagmo", "fixed"));
  Problem problem;
  problem.space.parameters = {{"x", 0.0, 1.0, 8}, {"y", 0.0, 1.0, 8}};
  const auto optimizer = make_optimizer(config, problem);
  ASSERT_NE(dynamic_cast<Fixed*>(optimizer.get()), nullptr);
  EXPECT_EQ(optimizer->ask().front().values, (std::vector<double>{0.25, 0.25}));
  EXPECT_EQ(planned(config).evaluations, 1);
  // The built-in kinds are dispatched as before.
  const config::Config qea =
      config::Config::parse("objective: dejong1\n", "qea.yaml", {}, evocpg_schema());
  EXPECT_EQ(planned(qea).batch_size, 20);
  EXPECT_EQ(planned(qea).generations, 101);
}

TEST(OptimizerRegistry, ANameTakenOrARegistrationAfterTheSchemaIsRefused) {
  (void)evocpg_schema();
  OptimizerType again = fixed_type();
  EXPECT_THROW(optimizer_registry().add(again), std::logic_error);
  again.name = "later";
  try {
    optimizer_registry().add(again);
    FAIL() << "added after the schema was built";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("optimizer later added after the config schema"));
  }
}

}  // namespace
}  // namespace evocpg
