// The soak test (label slow): a long DDS run under worker churn (SIGKILLs, each killed worker
// replaced at once, and SIGSTOPs) whose master is itself SIGKILLed every 20-90 s and resumed
// each time. When the time is up the master is killed once more, and every generation the
// run committed must equal the fault-free local run's, bit for bit.
//
//   EVOCPG_SOAK_SECONDS  how long the churn lasts (1200); e.g. 180 to check the test works
//   EVOCPG_CHURN_SEED    replays a printed schedule
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "tests/core/dds/churn.hpp"
#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class Soak : public DdsTest {};

TEST_F(Soak, WorkerChurnAndMasterKillsLeaveTheHistoryUnchanged) {
  const auto duration = std::chrono::seconds(environment_integer("EVOCPG_SOAK_SECONDS", 1200));
  const unsigned seed = churn_seed();
  std::printf("soak of %lld s, seed %u (EVOCPG_CHURN_SEED=%u replays the schedules)\n",
              static_cast<long long>(duration.count()), seed, seed);
  RecordProperty("churn_seed", std::to_string(seed));
  std::mt19937 random(seed);
  std::uniform_int_distribution<long> master_lifetime(20000, 90000);

  // More generations than the soak can reach: the run is cut by the last kill, so its
  // length is the soak's, whatever the machine's speed.
  constexpr long generations = 1000000;
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  const std::string dds = (logs_ / "dds").string();
  const std::vector<std::string> master_arguments{
      "run",
      config,
      "qea.generations=" + std::to_string(generations),
      "evaluator.kind=dds",
      "evaluator.min_workers=3",
      "evaluator.domain=" + std::to_string(domain_),
      "evaluator.dds_config=" + std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml",
      "--out",
      dds,
      "--resume"};

  // The reference runs beside the soak, at its own pace: by the end it is ahead of the DDS
  // run, and waiting for it after the soak would take nearly as long again.
  ChildProcess local(evocpg_executable(),
                     {"run", config, "qea.generations=" + std::to_string(generations), "--out",
                      (logs_ / "local").string()},
                     log("local"));
  ChurnShape shape;
  shape.min_gap = milliseconds(1000);
  shape.max_gap = milliseconds(4000);
  shape.stop_length = milliseconds(5000);
  WorkerPool pool(domain_, logs_, shape.workers);
  const auto start = Clock::now();
  std::size_t master_kills = 0;
  std::size_t worker_events = 0;
  for (std::size_t segment = 0; Clock::now() - start < duration; ++segment) {
    const auto left = std::chrono::duration_cast<milliseconds>(duration - (Clock::now() - start));
    const milliseconds lifetime = std::min(milliseconds(master_lifetime(random)), left);
    // One SIGSTOP and worker kills filling the master's lifetime.
    shape.events = std::max<std::size_t>(
        2, static_cast<std::size_t>(lifetime / ((shape.min_gap + shape.max_gap) / 2)));
    ChurnSchedule schedule = make_churn_schedule(random(), shape);
    std::erase_if(schedule.events, [&](const ChurnEvent& e) { return e.at > lifetime; });
    std::printf("master %zu, SIGKILLed after %lld ms, under the %s", segment,
                static_cast<long long>(lifetime.count()), schedule.describe().c_str());
    std::fflush(stdout);

    const auto born = Clock::now();
    ChildProcess master(evocpg_executable(), master_arguments, log("master"));
    const ChurnPlayed played = play_churn(schedule, pool, master);
    worker_events += played.events;
    ASSERT_FALSE(played.exit_status.has_value()) << "the master exited:\n"
                                                 << read_text(log("master"));
    // The schedule may end before the lifetime does.
    const auto until_kill =
        std::chrono::duration_cast<milliseconds>(born + lifetime - Clock::now());
    const std::optional<int> exited = master.wait_for(std::max(until_kill, milliseconds(0)));
    ASSERT_FALSE(exited.has_value()) << "the master exited:\n" << read_text(log("master"));
    master.signal(SIGKILL);
    master.wait();
    ++master_kills;
  }

  const auto soaked = std::chrono::duration_cast<std::chrono::seconds>(Clock::now() - start);
  const nlohmann::json actual = run_history(logs_ / "dds");
  ASSERT_GE(actual.size(), 2u) << read_text(log("master"));
  ASSERT_EQ(differences_from_reference(actual, local, log("local"), logs_ / "local", generations,
                                       duration + std::chrono::minutes(5)),
            "")
      << "seed " << seed;
  EXPECT_GE(master_kills, 1u);
  std::printf(
      "soak: %lld s, %zu master kills and resumes, %zu worker events; the %zu generations "
      "committed (%zu evaluations) equal the local run's\n",
      static_cast<long long>(soaked.count()), master_kills, worker_events, actual.size(),
      actual.size() * actual[0]["evaluations"].size());
}

}  // namespace
}  // namespace evocpg::testing
