// A run directory wherever a config goes: eval, trace and config show read its stored config
// with the values of one of its evaluations.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/core/store/cli_fixture.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

class RunDirectory : public CliFixture {
 protected:
  RunDirectory() : CliFixture("evocpg-run-directory") {}

  static std::string config(const std::string& name) {
    return std::string(EVOCPG_SOURCE_DIR) + "/configs/" + name;
  }
  // What `evocpg ARGS` printed on stdout, the log holding stderr too.
  nlohmann::json json_of(const std::vector<std::string>& arguments) {
    const fs::path out = dir_ / "out.json";
    std::string command = evocpg_executable().string();
    for (const auto& a : arguments) command += " '" + a + "'";
    command += " >" + out.string() + " 2>" + log().string();
    EXPECT_EQ(std::system(command.c_str()), 0) << read_text(log());
    return nlohmann::json::parse(read_text(out));
  }
};

TEST_F(RunDirectory, EvalOfARunGivesItsBestFitnessBitForBit) {
  const fs::path run = dir_ / "f1";
  ASSERT_EQ(evocpg({"run", config("paper/f1.yaml"), "qea.generations=3", "--out", run.string()}),
            0);
  const nlohmann::json best = run_summary(run).at("best");
  const nlohmann::json evaluated = json_of({"eval", run.string(), "--json"});
  // Bit for bit: JSON numbers are written in their shortest round-trip form.
  EXPECT_EQ(evaluated.at("fitness").get<double>(), best.at("fitness").get<double>());

  // config show prints the stored config with the best values in place of the file's.
  ASSERT_EQ(evocpg({"config", "show", run.string()}), 0);
  const std::string shown = read_text(log());
  EXPECT_THAT(shown, HasSubstr("w1: " + best.at("parameters").at("cpg.w1").dump()));

  // Another evaluation of the run, by generation and candidate, gives its stored fitness.
  const nlohmann::json history = run_history(run);
  const nlohmann::json& stored = history.at(1).at("evaluations").at(3);
  const nlohmann::json other =
      json_of({"eval", run.string(), "--generation", "1", "--candidate", "3", "--json"});
  EXPECT_EQ(other.at("fitness").get<double>(), stored.at("fitness").get<double>());

  EXPECT_EQ(evocpg({"eval", run.string(), "--generation", "9"}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("--generation 9: the run has generations 0 to 3"));
  EXPECT_EQ(evocpg({"eval", config("paper/f1.yaml"), "--generation", "1"}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("is not one"));
}

// The walk's randomness is seeded from (run seed, generation, candidate): eval of a run with
// disturbance scenarios gives back the stored fitness only when seeded as the run was.
TEST_F(RunDirectory, EvalAndTraceOfAnF2RunWithScenarios) {
  const fs::path run = dir_ / "f2";
  ASSERT_EQ(evocpg({"run", config("smoke.yaml"), "evaluator.kind=local", "walk.duration=0.5",
                    "qea.population=2", "qea.generations=1", "scenarios.count=2",
                    "scenarios.push.impulse_max=0.4", "scenarios.push.time_max=0.3", "--out",
                    run.string()}),
            0)
      << read_text(log());
  const double best = run_summary(run).at("best").at("fitness").get<double>();
  EXPECT_EQ(json_of({"eval", run.string(), "--json"}).at("fitness").get<double>(), best);

  const fs::path csv = dir_ / "walk.csv";
  const fs::path skeleton = dir_ / "walk.json";
  ASSERT_EQ(evocpg({"trace", run.string(), "--csv", csv.string(), "--skeleton", skeleton.string()}),
            0)
      << read_text(log());
  // What scripts/animate_walk.py reads: a frame per kept sample, each with the links.
  const nlohmann::json frames = nlohmann::json::parse(read_text(skeleton));
  EXPECT_FALSE(frames.empty());
  EXPECT_GT(read_csv(csv).size(), 10u);
}

TEST_F(RunDirectory, ASweepDirectoryIsNotARun) {
  const fs::path sweep = dir_ / "sweep";
  fs::create_directories(sweep);
  std::ofstream(sweep / "summary.csv") << "run,seed,status\n";
  EXPECT_EQ(evocpg({"eval", sweep.string()}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("is a sweep directory"));
  EXPECT_THAT(read_text(log()), Not(HasSubstr("is a directory; a config is a YAML file")));
}

// eval --engine walks the config, or the run's best candidate, in the engine it names: the
// walk `sim.engine=mujoco` gives, and not the config's own.
TEST_F(RunDirectory, EvalEngineWalksInTheEngineItNames) {
  const std::string walk = config("paper/fig7-uz04.yaml");
  const double bullet = json_of({"eval", walk, "walk.duration=1", "--json"}).at("fitness");
  const double mujoco =
      json_of({"eval", walk, "walk.duration=1", "sim.engine=mujoco", "--json"}).at("fitness");
  ASSERT_NE(bullet, mujoco);
  EXPECT_EQ(json_of({"eval", walk, "walk.duration=1", "--engine", "mujoco", "--json"})
                .at("fitness")
                .get<double>(),
            mujoco);
  EXPECT_EQ(evocpg({"eval", walk, "--engine", "ode"}), 2);
}

// An output folder export cannot create is a request it cannot carry out: exit 2 naming it,
// not a raw filesystem error.
TEST_F(RunDirectory, ExportIntoAFolderItCannotCreateExitsWith2NamingIt) {
  const fs::path run = dir_ / "f1";
  ASSERT_EQ(evocpg({"run", config("paper/f1.yaml"), "qea.generations=1", "--out", run.string()}),
            0);
  std::ofstream(dir_ / "a_file") << "not a folder\n";
  const fs::path beneath = dir_ / "a_file" / "csv";
  EXPECT_EQ(evocpg({"export", run.string(), "--csv", beneath.string()}), 2);
  EXPECT_THAT(read_text(log()),
              HasSubstr("cannot create the output directory " + beneath.string()));
  EXPECT_THAT(read_text(log()), Not(HasSubstr("filesystem error")));
}

}  // namespace
}  // namespace evocpg::testing
