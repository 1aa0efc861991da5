// resume with a larger budget: a finished run continued to it equals a run given it from the
// start; any other change refused, every key that differs named with both values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/core/store/cli_fixture.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ExtendRun : public CliFixture {
 protected:
  ExtendRun() : CliFixture("evocpg-extend-run") {}

  static std::string dejong_f1() {
    return std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f1.yaml";
  }
  int run(const std::string& generations, const fs::path& out) {
    return evocpg({"run", dejong_f1(), "qea.generations=" + generations, "--jobs", "1", "--out",
                   out.string()});
  }
};

TEST_F(ExtendRun, AFinishedRunGivenMoreGenerationsEqualsARunGivenThemFromTheStart) {
  const fs::path extended = dir_ / "extended";
  ASSERT_EQ(run("3", extended), 0) << read_text(log());
  ASSERT_EQ(evocpg({"resume", extended.string(), "qea.generations=6", "--jobs", "1"}), 0)
      << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("finished after 7 generations"));

  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(run("6", whole), 0) << read_text(log());
  EXPECT_EQ(run_history(extended), run_history(whole));
  EXPECT_EQ(run_summary(extended), run_summary(whole));
  // The stored config is the larger budget's: its optimiser, made again, gives every state.
  EXPECT_EQ(optimizer_states(extended), optimizer_states(whole));
  ASSERT_EQ(evocpg({"check", extended.string()}), 0) << read_text(log());

  // Extended once, it is finished again.
  ASSERT_EQ(evocpg({"resume", extended.string(), "qea.generations=6"}), 0);
  EXPECT_THAT(read_text(log()), HasSubstr("nothing to resume"));
}

TEST_F(ExtendRun, ARefusedResumeNamesEveryKeyThatDiffersWithBothValues) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(run("2", out), 0) << read_text(log());
  const auto before = directory_contents(out);

  EXPECT_EQ(evocpg({"resume", out.string(), "qea.population=12", "seed=5", "qea.generations=4"}),
            2);
  const std::string refused = read_text(log());
  EXPECT_THAT(refused, HasSubstr("qea.population: 15 in the run, 12 in the overrides"));
  EXPECT_THAT(refused, HasSubstr("seed: 1 in the run, 5 in the overrides"));
  EXPECT_THAT(refused, HasSubstr("qea.generations: 2 in the run, 4 in the overrides"));

  // A budget only grows.
  EXPECT_EQ(evocpg({"resume", out.string(), "qea.generations=1"}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("a resume may only raise qea.generations"));
  // Random search is not extended (README, Resume).
  const fs::path random = dir_ / "random";
  ASSERT_EQ(evocpg({"run", dejong_f1(), "optimizer.kind=random", "optimizer.evaluations=20",
                    "--out", random.string()}),
            0)
      << read_text(log());
  EXPECT_EQ(evocpg({"resume", random.string(), "optimizer.evaluations=40"}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("optimizer random cannot extend a run"));
  EXPECT_THAT(read_text(log()),
              HasSubstr("optimizer.evaluations: 20 in the run, 40 in the overrides"));

  // run --resume with another config names the keys too.
  EXPECT_NE(evocpg({"run", dejong_f1(), "qea.generations=2", "qea.population=12", "--resume",
                    "--out", out.string()}),
            0);
  EXPECT_THAT(read_text(log()), HasSubstr("qea.population: 15 in the run, 12 in this config"));
  EXPECT_EQ(directory_contents(out), before) << "a refused resume changed the run";
}

// A polished QEA run stores the polish's points without bit strings beside QEA's: the store
// reads back, and a finished one is said to be so.
TEST_F(ExtendRun, AFinishedPolishedRunReadsBackAndIsNotExtended) {
  const fs::path out = dir_ / "polished";
  ASSERT_EQ(evocpg({"run", dejong_f1(), "qea.generations=3", "optimizer.polish=LN_BOBYQA", "--out",
                    out.string()}),
            0)
      << read_text(log());
  ASSERT_EQ(evocpg({"check", out.string()}), 0) << read_text(log());
  ASSERT_EQ(evocpg({"resume", out.string()}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr("nothing to resume"));
  EXPECT_EQ(evocpg({"resume", out.string(), "qea.generations=6"}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("cannot extend a run"));
}

}  // namespace
}  // namespace evocpg::testing
