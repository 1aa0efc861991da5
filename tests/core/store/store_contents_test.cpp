// What a store holds of its committed generations, as the readers give it back: one row per
// evaluation, the run record's counts and best, the optimiser's state once, and refusals that
// name the generation.
#include "core/store/store_contents.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/store/bad_store_error.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/committed_run.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr std::size_t kCandidates = 4;

class StoreContents : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_directory("evocpg-contents"); }
  void TearDown() override { fs::remove_all(dir_); }

  store::StoreContents contents(store::FileCheck check = store::FileCheck::full) const {
    store::StoreContents read;
    store::read_run_snapshot(dir_, [&](const store::sqlite::Database& database) {
      read = store::load_store_contents(database, check);
    });
    return read;
  }

  // The message load_store_contents refuses the store with.
  std::string refusal() const {
    try {
      contents();
    } catch (const store::BadStoreError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(StoreContents, HoldsEveryEvaluationOfEachCommittedGenerationAsCommitted) {
  commit_run(dir_, 3, kCandidates);
  const store::StoreContents read = contents();
  ASSERT_EQ(read.generations.size(), 3u);
  for (int g = 0; g < 3; ++g) {
    const store::GenerationRecord expected = committed_generation(g, kCandidates);
    const store::GenerationRecord& got = read.generations[static_cast<std::size_t>(g)];
    EXPECT_EQ(got.generation, g);
    EXPECT_EQ(got.best_fitness, expected.best_fitness);
    EXPECT_EQ(got.best_values, expected.best_values);
    EXPECT_EQ(got.mean_fitness, expected.mean_fitness);
    EXPECT_EQ(got.wall_time_s, expected.wall_time_s);
    ASSERT_EQ(got.evaluations.size(), kCandidates) << "generation " << g;
    for (std::size_t i = 0; i < kCandidates; ++i) {
      const store::EvaluationRecord& e = got.evaluations[i];
      const store::EvaluationRecord& x = expected.evaluations[i];
      EXPECT_EQ(e.generation, g);
      EXPECT_EQ(e.index, i);
      EXPECT_EQ(e.values, x.values);
      EXPECT_EQ(e.bits, x.bits);
      EXPECT_EQ(e.result.evaluation.fitness, x.result.evaluation.fitness);
      EXPECT_EQ(e.result.evaluation.status, x.result.evaluation.status);
      EXPECT_EQ(e.result.evaluation.reason, x.result.evaluation.reason);
      EXPECT_EQ(e.result.evaluation.metrics, x.result.evaluation.metrics);
      EXPECT_EQ(e.result.worker, x.result.worker);
      EXPECT_EQ(e.result.wall_time_s, x.result.wall_time_s);
    }
  }
  EXPECT_TRUE(read.quarantines.empty());
}

TEST_F(StoreContents, ItsHeadCountsWhatWasCommittedAndNamesTheRun) {
  commit_run(dir_, 3, kCandidates);
  const store::StoreHead head = contents().head;
  EXPECT_EQ(head.schema_version, store::store_schema_version);
  EXPECT_TRUE(head.checksums);
  EXPECT_EQ(head.summary.status, "finished");
  EXPECT_EQ(head.summary.generations, 3);
  EXPECT_EQ(head.summary.evaluations, 3 * kCandidates);
  EXPECT_TRUE(head.summary.has_best);
  EXPECT_EQ(head.summary.best_fitness, 1.0 / 3.0);
  EXPECT_EQ(head.summary.best_parameters, (std::vector<std::pair<std::string, double>>{
                                              {"x1", 0.5}, {"x2", -1.0}, {"x3", 1.0 / 3.0}}));
  EXPECT_EQ(head.summary.termination, "generation limit");
  EXPECT_EQ(head.summary.planned_generations, 10);
  EXPECT_EQ(head.wall_time_s, (0.125 + 0.25) + 0.375) << "not the wall times summed in order";
  const config::Config config = committed_config();
  EXPECT_EQ(head.run.objective, "dejong1");
  EXPECT_EQ(head.run.config_hash, config.hash());
  EXPECT_EQ(head.run.config_yaml, config.to_yaml());
  EXPECT_EQ(head.run.config_source, "sphere.yaml");
  EXPECT_TRUE(head.run.parameter_names.empty()) << "De Jong's sphere optimises no config key";
}

TEST_F(StoreContents, KeepsTheOptimisersStateOfTheLastGenerationOnly) {
  commit_run(dir_, 3, kCandidates);
  const store::StoreContents read = contents();
  ASSERT_EQ(read.generations.size(), 3u);
  EXPECT_TRUE(read.generations[0].optimizer_state.is_null());
  EXPECT_TRUE(read.generations[1].optimizer_state.is_null());
  EXPECT_EQ(read.generations[2].optimizer_state, (nlohmann::json{{"after", 2}}));
}

TEST_F(StoreContents, ARunWithoutACommittedGenerationHasNoneAndNoBest) {
  commit_run(dir_, 0, kCandidates, false);
  const store::StoreContents read = contents();
  EXPECT_TRUE(read.generations.empty());
  EXPECT_EQ(read.head.summary.status, "running");
  EXPECT_EQ(read.head.summary.generations, 0);
  EXPECT_EQ(read.head.summary.evaluations, 0u);
  EXPECT_FALSE(read.head.summary.has_best);
  EXPECT_EQ(read.head.wall_time_s, 0.0);
}

TEST_F(StoreContents, VerifyingVisitsEachGenerationOnceInOrder) {
  commit_run(dir_, 4, kCandidates);
  std::vector<int> visited;
  std::vector<std::size_t> evaluations;
  store::StoreHead head;
  store::read_run_snapshot(dir_, [&](const store::sqlite::Database& database) {
    visited.clear();
    evaluations.clear();
    head = store::verify_store(database, store::FileCheck::quick,
                               [&](const store::GenerationRecord& generation) {
                                 visited.push_back(generation.generation);
                                 evaluations.push_back(generation.evaluations.size());
                               });
  });
  EXPECT_THAT(visited, ::testing::ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(evaluations, ::testing::Each(kCandidates));
  EXPECT_EQ(head.summary.generations, 4);
}

TEST_F(StoreContents, RecentContentsAreTheLastGenerationsAndTheLastState) {
  commit_run(dir_, 5, kCandidates);
  store::RecentContents recent;
  store::read_run_snapshot(dir_, [&](const store::sqlite::Database& database) {
    recent = store::read_recent_contents(database, 2);
  });
  ASSERT_EQ(recent.recent.size(), 2u);
  EXPECT_EQ(recent.recent[0].generation, 3);
  EXPECT_EQ(recent.recent[1].generation, 4);
  EXPECT_EQ(recent.recent[1].evaluations.size(), kCandidates);
  EXPECT_EQ(recent.recent[1].evaluations[1].result.evaluation.fitness, 4.25);
  EXPECT_EQ(recent.recent[1].optimizer_state, (nlohmann::json{{"after", 4}}));
  EXPECT_EQ(recent.head.summary.generations, 5);
  EXPECT_EQ(recent.head.summary.evaluations, 5 * kCandidates);

  // More than the run has: all of them.
  EXPECT_EQ(store::read_recent_generations(dir_, 100).recent.size(), 5u);
}

TEST_F(StoreContents, RecentContentsVerifiedByChecksumKeepNeitherEvaluationsNorState) {
  commit_run(dir_, 3, kCandidates);
  const store::RecentContents recent =
      store::read_recent_generations(dir_, 2, store::StoredValues::checksummed);
  ASSERT_EQ(recent.recent.size(), 2u);
  EXPECT_EQ(recent.recent[1].generation, 2);
  EXPECT_EQ(recent.recent[1].best_fitness, 1.0 / 3.0);
  EXPECT_TRUE(recent.recent[1].evaluations.empty());
  EXPECT_TRUE(recent.recent[1].optimizer_state.is_null());
}

TEST_F(StoreContents, AMissingEvaluationIsRefusedNamingItsGeneration) {
  commit_run(dir_, 3, kCandidates);
  run_sql(store::store_file(dir_),
          "DELETE FROM evaluations WHERE generation = 1 AND candidate = 3");
  const std::string message = refusal();
  EXPECT_THAT(message, HasSubstr("generation 1"));
  EXPECT_THAT(message, HasSubstr("candidate 3 is missing"));
}

TEST_F(StoreContents, AnEditedFitnessIsRefusedByTheGenerationsChecksum) {
  commit_run(dir_, 3, kCandidates);
  run_sql(store::store_file(dir_),
          "UPDATE evaluations SET fitness = 0.0 WHERE generation = 2 AND candidate = 0");
  const std::string message = refusal();
  EXPECT_THAT(message, HasSubstr("table generations, generation 2"));
  EXPECT_THAT(message, HasSubstr("checksum mismatch"));
}

TEST_F(StoreContents, ARunRecordCountingOtherGenerationsIsRefused) {
  commit_run(dir_, 3, kCandidates);
  run_sql(store::store_file(dir_),
          "DELETE FROM evaluations WHERE generation = 2; "
          "DELETE FROM generations WHERE generation = 2");
  EXPECT_THAT(refusal(), ::testing::Not(::testing::IsEmpty()))
      << "a store missing its last committed generation was read";
}

}  // namespace
}  // namespace evocpg::testing
