// evaluator.verify with real workers (README, Security): a worker whose results are wrong is
// found, quarantined and recorded, and the run is the one a fault-free pool computes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>

#include "core/store/run_reader.hpp"
#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

class Verify : public DdsTest {
 protected:
  // `evocpg ARGUMENTS`; its output.
  std::string evocpg(const std::vector<std::string>& arguments, const std::string& name) {
    ChildProcess process(evocpg_executable(), arguments, log(name));
    const int status = process.wait();
    const std::string output = read_text(log(name));
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name << ":\n" << output;
    return output;
  }
};

TEST_F(Verify, AWorkerReturningWrongResultsIsQuarantinedAndTheRunIsTheLocalOne) {
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  evocpg({"run", config, "qea.generations=6", "--out", (logs_ / "local").string()}, "local");
  ChildProcess honest = start_worker(domain_, log("honest"));
  ChildProcess corrupt = start_corrupt_worker(domain_, log("corrupt"));
  const std::string run_log =
      evocpg({"run", config, "qea.generations=6", "--out", (logs_ / "verified").string(),
              "evaluator.kind=dds", "evaluator.min_workers=2", "evaluator.verify=1",
              "evaluator.domain=" + std::to_string(domain_)},
             "verified");

  const nlohmann::json local = run_history(logs_ / "local");
  ASSERT_EQ(local.size(), 7u);
  EXPECT_EQ(run_history(logs_ / "verified"), local);
  EXPECT_NE(run_log.find("QUARANTINED"), std::string::npos) << run_log;

  // Recorded in the store: the corrupt worker, in the first generation (it took tasks of it
  // once both had joined), and none of its results kept.
  const store::RunReader reader(logs_ / "verified");
  ASSERT_EQ(reader.quarantines().size(), 1u) << run_log;
  const store::QuarantineRecord& quarantine = reader.quarantines()[0];
  EXPECT_EQ(pid_of_worker(quarantine.worker), corrupt.pid());
  EXPECT_EQ(quarantine.generation, 0);
  EXPECT_NE(quarantine.detail.find("fitness"), std::string::npos) << quarantine.detail;
  for (const auto& generation : reader.history()) {
    for (const auto& evaluation : generation.evaluations) {
      EXPECT_NE(evaluation.result.worker, quarantine.worker)
          << "generation " << generation.generation << " candidate " << evaluation.index;
    }
  }

  // And reported.
  const std::string show = evocpg({"show", (logs_ / "verified").string()}, "show");
  EXPECT_NE(show.find("quarantined workers"), std::string::npos) << show;
  EXPECT_NE(show.find(quarantine.worker), std::string::npos) << show;
  const std::string show_json =
      evocpg({"show", (logs_ / "verified").string(), "--json"}, "show-json");
  EXPECT_EQ(nlohmann::json::parse(show_json)["quarantines"][0]["worker"], quarantine.worker);
  const std::string status = evocpg({"status", (logs_ / "verified").string()}, "status");
  EXPECT_NE(status.find("quarantined  " + quarantine.worker + " (generation 0)"), std::string::npos)
      << status;
  // A run without quarantines reads as it always did.
  EXPECT_EQ(
      nlohmann::json::parse(evocpg({"show", (logs_ / "local").string(), "--json"}, "local-json"))
          .contains("quarantines"),
      false);
  const std::string check = evocpg({"check", (logs_ / "verified").string()}, "check");
  EXPECT_NE(check.find("sound"), std::string::npos) << check;
}

}  // namespace
}  // namespace evocpg::testing
