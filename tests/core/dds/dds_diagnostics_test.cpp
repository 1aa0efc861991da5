// What a user sees when DDS does not work: the Cyclone configuration a worker is given as a
// master is, Cyclone's own log in evocpg's, and a master that finds no worker saying why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kLoopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
const std::string kF1 = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";

class DdsDiagnostics : public DdsTest {
 protected:
  // A Cyclone configuration no participant can be made with: its only interface is none of
  // this host's.
  fs::path unusable_config() const {
    const fs::path file = logs_ / "no-such-interface.xml";
    std::ofstream(file) << "<CycloneDDS><Domain Id=\"any\"><General><Interfaces>"
                           "<NetworkInterface name=\"evocpgnone0\"/>"
                           "</Interfaces></General></Domain></CycloneDDS>\n";
    return file;
  }

  // `evocpg ARGUMENTS`, its exit status once it ended within `limit` (or nullopt).
  std::optional<int> evocpg(const std::vector<std::string>& arguments, const std::string& name,
                            std::chrono::seconds limit = std::chrono::seconds(120)) {
    ChildProcess process(evocpg_executable(), arguments, log(name));
    return process.wait_for(limit);
  }
};

// --dds-config FILE is used instead of CYCLONEDDS_URI, as evaluator.dds_config is by a master:
// with CYCLONEDDS_URI naming a configuration Cyclone cannot start with, both still find each
// other through the file they are given.
TEST_F(DdsDiagnostics, WorkerTakesItsCycloneConfigurationAsTheMasterDoes) {
  setenv("CYCLONEDDS_URI", ("file://" + unusable_config().string()).c_str(), 1);
  ChildProcess worker(evocpg_executable(),
                      {"worker", "--domain", std::to_string(domain_), "--dds-config", kLoopback},
                      log("worker"));
  const std::optional<int> status =
      evocpg({"run", kF1, "qea.generations=1", "evaluator.kind=dds",
              "evaluator.domain=" + std::to_string(domain_), "evaluator.dds_config=" + kLoopback,
              "evaluator.discovery_timeout=60", "--out", (logs_ / "run").string()},
             "master");
  ASSERT_TRUE(status.has_value()) << read_text(log("master")) << read_text(log("worker"));
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0)
      << read_text(log("master")) << read_text(log("worker"));
  EXPECT_THAT(read_text(log("master")), HasSubstr("finished after 2 generations"));
  EXPECT_THAT(read_text(log("worker")), HasSubstr("joining run"));
}

// Cyclone's warnings and errors are lines of evocpg's log, with their level, not Cyclone's
// own timestamped lines on stderr.
TEST_F(DdsDiagnostics, CycloneLogsThroughEvocpgsLogWithItsLevels) {
  // The loopback interface has no multicast: a warning of Cyclone's, and the worker runs on.
  ChildProcess worker(evocpg_executable(), {"worker", "--domain", std::to_string(domain_)},
                      log("warning"));
  EXPECT_TRUE(wait_for_text(log("warning"), "worker ", std::chrono::seconds(30)))
      << read_text(log("warning"));
  worker.signal(SIGTERM);
  ASSERT_TRUE(worker.wait_for(std::chrono::seconds(30)).has_value());
  const std::string warned = read_text(log("warning"));
  EXPECT_THAT(warned, HasSubstr("warning: Cyclone DDS: selected interface \"lo\" is not "
                                "multicast-capable"));
  // Cyclone's own lines begin "<seconds>.<microseconds> [<domain>]".
  std::string cyclones_own = "[";
  cyclones_own.append(std::to_string(domain_)).append("]");
  EXPECT_THAT(warned, Not(HasSubstr(cyclones_own))) << warned;

  // An interface that is not there: an error of Cyclone's, and the worker cannot start.
  setenv("CYCLONEDDS_URI", ("file://" + unusable_config().string()).c_str(), 1);
  const std::optional<int> status =
      evocpg({"worker", "--domain", std::to_string(domain_)}, "error", std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value());
  EXPECT_FALSE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  const std::string refused = read_text(log("error"));
  EXPECT_THAT(refused, HasSubstr("error: Cyclone DDS: evocpgnone0: does not match an available "
                                 "interface"));
  EXPECT_THAT(refused, HasSubstr("Cyclone configuration: CYCLONEDDS_URI=file://"));
  EXPECT_THAT(refused, Not(HasSubstr(cyclones_own))) << refused;
}

// A master that finds no worker in evaluator.discovery_timeout fails, saying where it looked
// and what to check, and keeps what it had stored: resumed with a worker, the run is the one
// that never stopped.
TEST_F(DdsDiagnostics, MasterFindingNoWorkerFailsSayingWhyAndKeepsTheRun) {
  const fs::path run = logs_ / "run";
  const fs::path whole = logs_ / "whole";
  ASSERT_EQ(evocpg({"run", kF1, "qea.generations=2", "--out", run.string()}, "begun"), 0)
      << read_text(log("begun"));
  ASSERT_EQ(evocpg({"run", kF1, "qea.generations=4", "--out", whole.string()}, "whole"), 0)
      << read_text(log("whole"));
  const std::vector<std::string> over_dds{"qea.generations=4", "evaluator.kind=dds",
                                          "evaluator.domain=" + std::to_string(domain_),
                                          "evaluator.dds_config=" + kLoopback};

  constexpr double kTimeout = 2.0;
  std::vector<std::string> waiting{"resume", run.string()};
  waiting.insert(waiting.end(), over_dds.begin(), over_dds.end());
  waiting.push_back("evaluator.discovery_timeout=" + std::to_string(kTimeout));
  const auto start = std::chrono::steady_clock::now();
  const std::optional<int> status = evocpg(waiting, "no-worker", std::chrono::seconds(60));
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(status.has_value()) << "still waiting after 60 s";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 1) << read_text(log("no-worker"));
  // The timeout, and no more than a process start and the pool's polling after it.
  EXPECT_GE(elapsed, kTimeout);
  EXPECT_LE(elapsed, kTimeout + 8.0);
  const std::string message = read_text(log("no-worker"));
  EXPECT_THAT(message, HasSubstr("no DDS worker joined the run within 2 s "
                                 "(evaluator.discovery_timeout) on DDS domain " +
                                 std::to_string(domain_)));
  EXPECT_THAT(message, HasSubstr("Cyclone configuration: file " + kLoopback));
  EXPECT_THAT(message, HasSubstr("network interfaces of this host: "));
  EXPECT_THAT(message, HasSubstr("Cyclone DDS warned: selected interface \"lo\""));
  EXPECT_THAT(message, HasSubstr("evocpg worker --domain " + std::to_string(domain_) +
                                 " --dds-config " + kLoopback));
  EXPECT_THAT(message, HasSubstr("ddsperf -i " + std::to_string(domain_)));
  EXPECT_EQ(committed_generations(run), 3);

  ChildProcess worker(evocpg_executable(),
                      {"worker", "--domain", std::to_string(domain_), "--dds-config", kLoopback},
                      log("worker"));
  std::vector<std::string> resumed{"resume", run.string()};
  resumed.insert(resumed.end(), over_dds.begin(), over_dds.end());
  const std::optional<int> finished = evocpg(resumed, "resumed");
  ASSERT_TRUE(finished.has_value()) << read_text(log("resumed"));
  EXPECT_TRUE(WIFEXITED(*finished) && WEXITSTATUS(*finished) == 0) << read_text(log("resumed"));
  EXPECT_EQ(run_history(run), run_history(whole));
}

}  // namespace
}  // namespace evocpg::testing
