// The evaluator each run of a command gets: local unless the config says otherwise, on the
// threads asked for, parts split as evaluator.split_parts says, and refusals before anything
// starts.
#include "run/evaluator_provider.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/eval/local_evaluator.hpp"
#include "core/eval/part_evaluator.hpp"
#include "core/eval/seeding.hpp"
#include "objectives/problem.hpp"
#include "run/evocpg_schema.hpp"
#include "run/usage_error.hpp"

namespace evocpg {
namespace {

using ::testing::HasSubstr;

config::Config sphere(const std::vector<std::string>& overrides = {}) {
  return config::Config::parse("objective: dejong1\n", "sphere.yaml", overrides, evocpg_schema());
}

int cores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

TEST(EvaluatorProvider, IsLocalByDefaultWithOneThreadPerCore) {
  const config::Config config = sphere();
  const EvaluatorProvider provider(config, -1);
  EXPECT_EQ(provider.capacity(), cores());
  const Problem problem = make_problem(config);
  const std::unique_ptr<Evaluator> evaluator = provider.make(config, problem);
  ASSERT_NE(dynamic_cast<LocalEvaluator*>(evaluator.get()), nullptr) << evaluator->description();
  EXPECT_EQ(evaluator->workers(), cores());
}

TEST(EvaluatorProvider, TakesItsWorkerCountFromTheCallerOrElseTheConfig) {
  const config::Config config = sphere({"evaluator.jobs=2"});
  const Problem problem = make_problem(config);
  {
    const EvaluatorProvider provider(config, -1);
    EXPECT_EQ(provider.capacity(), 2);
    EXPECT_EQ(provider.make(config, problem)->workers(), 2);
  }
  {
    const EvaluatorProvider provider(config, 3);  // `--jobs 3` over the config's 2
    EXPECT_EQ(provider.capacity(), 3);
    EXPECT_EQ(provider.make(config, problem)->workers(), 3);
    EXPECT_EQ(provider.make(config, problem)->description(), "local (3 threads)");
  }
}

TEST(EvaluatorProvider, ItsEvaluatorsGiveTheObjectivesOwnResults) {
  const config::Config config = sphere();
  const Problem problem = make_problem(config);
  const EvaluatorProvider provider(config, 2);
  const std::unique_ptr<Evaluator> evaluator = provider.make(config, problem);
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < 5; ++i) {
    const double x = 0.5 * static_cast<double>(i);
    tasks.push_back({i, {x, -x, 1.0}, derive_seed(1, 0, i), 0, -1});
  }
  const std::vector<TaskResult> results = evaluator->evaluate(tasks, Cancellation::never());
  ASSERT_EQ(results.size(), tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const double x = tasks[i].values[0];
    EXPECT_EQ(results[i].evaluation.fitness, x * x + x * x + 1.0) << "task " << i;
  }
}

TEST(EvaluatorProvider, SplitsTheEvaluationsOfAnObjectiveOfSeveralPartsUnlessToldNot) {
  const std::vector<std::string> sleep = {"objective=sleep", "sleep.parts=3", "sleep.min_ms=0",
                                          "sleep.max_ms=0"};
  const config::Config split = sphere(sleep);
  const Problem problem = make_problem(split);
  ASSERT_EQ(problem.objective->parts(), 3);
  const EvaluatorProvider provider(split, 1);
  EXPECT_NE(dynamic_cast<PartEvaluator*>(provider.make(split, problem).get()), nullptr);

  std::vector<std::string> whole_overrides = sleep;
  whole_overrides.push_back("evaluator.split_parts=false");
  const config::Config whole = sphere(whole_overrides);
  EXPECT_NE(dynamic_cast<LocalEvaluator*>(provider.make(whole, make_problem(whole)).get()),
            nullptr);

  // An objective of one part is never split.
  const config::Config one = sphere();
  EXPECT_NE(dynamic_cast<LocalEvaluator*>(provider.make(one, make_problem(one)).get()), nullptr);
}

TEST(EvaluatorProvider, AnEvaluatorKindItDoesNotKnowIsAConfigErrorNamingTheKey) {
  try {
    sphere({"evaluator.kind=cluster"});
    FAIL() << "evaluator.kind=cluster was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.key(), "evaluator.kind");
    EXPECT_THAT(e.what(), HasSubstr("cluster"));
  }
  EXPECT_THROW(sphere({"evaluator.jobs=-1"}), config::ConfigError);
}

TEST(EvaluatorProvider, ALocalConfigPassesTheCheck) {
  EXPECT_NO_THROW(EvaluatorProvider::check(sphere()));
  // The local evaluator reads no security directory, so a missing one is no concern of it.
  EXPECT_NO_THROW(EvaluatorProvider::check(sphere({"evaluator.security=/nonexistent/security"})));
}

#ifdef EVOCPG_TEST_WITH_DDS
TEST(EvaluatorProvider, RefusesAMissingSecurityDirectoryNamingItsFileBeforeStartingAnything) {
  const std::filesystem::path missing =
      std::filesystem::temp_directory_path() / "evocpg-provider-no-security";
  std::filesystem::remove_all(missing);
  const config::Config config =
      sphere({"evaluator.kind=dds", "evaluator.security=" + missing.string()});
  try {
    EvaluatorProvider::check(config);
    FAIL() << "a security directory that does not exist passed the check";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
  }
  // The constructor refuses it too, before it joins any domain.
  EXPECT_THROW(EvaluatorProvider(config, -1), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(missing)) << "the refusal made the directory";
}
#else
TEST(EvaluatorProvider, RefusesDdsInABuildWithoutIt) {
  const config::Config config = sphere({"evaluator.kind=dds"});
  try {
    EvaluatorProvider::check(config);
    FAIL() << "evaluator.kind=dds passed the check of a build without DDS";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("evaluator.kind=dds: this evocpg was built without Cyclone DDS"));
  }
  EXPECT_THROW(EvaluatorProvider(config, -1), UsageError);
}
#endif

}  // namespace
}  // namespace evocpg
