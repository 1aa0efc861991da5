// `evocpg run CONFIG evaluator.kind=dds` as a user runs it, against the same run with the
// local evaluator.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>

#include "core/store/run_reader.hpp"
#include "tests/dist/dds_test_support.hpp"
#include "tests/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

TEST(DdsRun, GivesTheLocalRunsResultBitForBit) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dist-cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  auto run = [&](const std::string& name, const std::vector<std::string>& overrides) {
    std::vector<std::string> arguments{"run", config, "qea.generations=6"};
    arguments.insert(arguments.end(), overrides.begin(), overrides.end());
    arguments.insert(arguments.end(), {"--out", (dir / name).string()});
    ChildProcess process(evocpg_executable(), arguments, dir / (name + ".log"));
    const int status = process.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n"
                                                               << read_text(dir / (name + ".log"));
  };
  run("local", {});
  run("dds", {"evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
              "evaluator.domain=" + std::to_string(domain), "evaluator.dds_config=" + loopback});
  const nlohmann::json local = run_history(dir / "local");
  ASSERT_EQ(local.size(), 7u);
  EXPECT_EQ(run_history(dir / "dds"), local);
  EXPECT_EQ(store::RunReader(dir / "dds").run().config_hash,
            store::RunReader(dir / "local").run().config_hash);
  const std::string log = read_text(dir / "dds.log");
  EXPECT_NE(log.find("workers 2"), std::string::npos) << log;
  EXPECT_NE(log.find(": stopped"), std::string::npos) << "spawned workers were not stopped cleanly";
  fs::remove_all(dir);
}

// `evocpg experiment --dds`: the same numbers as the local experiment.
TEST(DdsExperiment, Table1EqualsTheLocalOne) {
  const int domain = use_loopback_domain();
  const fs::path dir = fs::temp_directory_path() / "evocpg-dist-experiment";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  auto experiment = [&](const std::string& name, const std::vector<std::string>& options) {
    std::vector<std::string> arguments{"experiment", "table1", "--seeds",
                                       "1",          "--out",  (dir / name).string()};
    arguments.insert(arguments.end(), options.begin(), options.end());
    ChildProcess process(evocpg_executable(), arguments, dir / (name + ".log"));
    const int status = process.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n"
                                                               << read_text(dir / (name + ".log"));
  };
  experiment("local", {});
  experiment("dds", {"--dds", "--workers", "2", "--evaluator",
                     "evaluator.domain=" + std::to_string(domain), "--evaluator",
                     "evaluator.dds_config=" + loopback});
  const nlohmann::json local = nlohmann::json::parse(read_text(dir / "local" / "summary.json"));
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "dds" / "summary.json")), local);
  EXPECT_EQ(run_history(dir / "dds" / "table1" / "runs" / "seed-1"),
            run_history(dir / "local" / "table1" / "runs" / "seed-1"));
  EXPECT_NE(read_text(dir / "dds.log").find("workers 2"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evocpg::testing
