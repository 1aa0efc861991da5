// What a worker relies on to compute exactly what the master would, without DDS traffic.
#include "core/dds/protocol.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/config/config.hpp"
#include "core/dds/samples.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::dds {
namespace {

config::Config load(const std::string& relative, const std::vector<std::string>& overrides = {}) {
  return config::Config::load(std::string(EVOCPG_SOURCE_DIR) + "/" + relative, overrides,
                              evocpg::evocpg_schema());
}

TEST(Protocol, AnnouncedConfigReproducesItsHash) {
  for (const std::string file : {"configs/paper/f1.yaml", "configs/benchmarks/dejong_f2.yaml",
                                 "configs/benchmarks/knapsack.yaml"}) {
    const config::Config config = load(file, {"seed=7", "cpg.beta=2.25"});
    const config::Config announced =
        config::Config::parse(config.to_yaml(), "announced", {}, evocpg::evocpg_schema());
    EXPECT_EQ(announced.hash(), config.hash()) << file;
    EXPECT_EQ(announced.parameters().size(), config.parameters().size()) << file;
  }
}

TEST(Protocol, EvaluatorKeysDoNotChangeTheConfigHash) {
  EXPECT_EQ(load("configs/paper/f1.yaml").hash(),
            load("configs/paper/f1.yaml", {"evaluator.kind=dds", "evaluator.spawn=3",
                                           "evaluator.lease=0.5", "evaluator.domain=9"})
                .hash());
}

TEST(Protocol, PartitionsSeparatePoolsAndWorkers) {
  EXPECT_NE(pool_partition("a"), pool_partition("b"));
  EXPECT_NE(worker_partition("a", "w1"), worker_partition("b", "w1"));
  EXPECT_NE(worker_partition("a", "w1"), worker_partition("a", "w2"));
  EXPECT_EQ(worker_partition("a", "w1").rfind(pool_partition("a"), 0), 0u);
  EXPECT_NE(pool_partition("a"), discovery_partition());
}

TEST(Protocol, BuildIdNamesRevisionCompilerAndArchitecture) {
  const std::string id(build_id());
  EXPECT_EQ(id.rfind("evocpg-", 0), 0u) << id;
  EXPECT_GE(std::count(id.begin(), id.end(), '-'), 4) << id;
}

TEST(Protocol, ResultSamplesCarryEvaluationsBitForBit) {
  TaskResult result;
  result.evaluation = {0.1 + 0.2,
                       EvalStatus::no_oscillation,
                       "settles",
                       {{"period", 1.0 / 3.0}, {"amplitude", -0.0}}};
  result.wall_time_s = 0.25;
  const ResultMessage message("w-1", "run-1", 42, 3, result);
  const TaskResult back = to_task_result(message.sample());
  EXPECT_EQ(back.evaluation.fitness, result.evaluation.fitness);
  EXPECT_EQ(back.evaluation.status, result.evaluation.status);
  EXPECT_EQ(back.evaluation.reason, result.evaluation.reason);
  EXPECT_EQ(back.evaluation.metrics, result.evaluation.metrics);
  EXPECT_TRUE(std::signbit(back.evaluation.metrics.at("amplitude")));
  EXPECT_EQ(back.worker, "w-1");
  EXPECT_EQ(message.sample().task_id, 42u);
  EXPECT_EQ(message.sample().attempt, 3u);
}

}  // namespace
}  // namespace evocpg::dds
