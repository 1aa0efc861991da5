// Worker churn during a DDS run (a SIGKILL every 0.5-2 s on an idle machine, stretched to a
// slower one's pace; each killed worker replaced at once; one 5 s SIGSTOP) leaves the run's history
// bit-identical to the local run's: no task is charged for a worker's death unless that worker had
// started it.
#include "tests/core/dds/churn.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

class WorkerChurn : public DdsTest {};

// The DDS run lasts exactly as long as the churn: it is given more generations than it can
// reach and SIGKILLed when the schedule is over, which loses at most the generation under
// way. Every generation it committed must equal the local run's of the same config.
TEST_F(WorkerChurn, KillsAndAStopDuringAnF1RunLeaveItsHistoryUnchanged) {
  const ChurnShape nominal;
  constexpr long generations = 1000000;
  const std::vector<std::string> run{"run",
                                     std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml",
                                     "qea.generations=" + std::to_string(generations)};
  const auto arguments = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> all = run;
    all.insert(all.end(), extra.begin(), extra.end());
    all.insert(all.end(), {"--out", (logs_ / out).string()});
    return all;
  };

  // The reference runs beside the DDS run: the churn is timed, the reference is not.
  ChildProcess local(evocpg_executable(), arguments({}, "local"), log("local"));
  WorkerPool pool(domain_, logs_, nominal.workers);
  ChildProcess master(
      evocpg_executable(),
      arguments(
          {"evaluator.kind=dds", "evaluator.min_workers=" + std::to_string(nominal.workers),
           "evaluator.domain=" + std::to_string(domain_),
           "evaluator.dds_config=" + std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml"},
          "dds"),
      log("master"));
  // The churn starts with the first committed generation: before that the master waits for
  // its workers, and that wait is not what is tested here.
  ASSERT_TRUE(wait_for_text(log("master"), progress_line(0, generations), std::chrono::minutes(2)))
      << read_text(log("master"));
  // The machine's pace, from the generations the master commits before the churn starts.
  constexpr long paced_generations = 3;
  const auto paced_from = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_for_text(log("master"), progress_line(paced_generations, generations),
                            std::chrono::minutes(2)))
      << read_text(log("master"));
  const auto between = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::steady_clock::now() - paced_from);
  const config::Config config = paper_f1();
  const auto evaluation = evaluation_time(
      between, paced_generations,
      config.integer("qea.population") * config.integer("qea.observations"), nominal.workers);
  const ChurnShape shape = paced_to(nominal, evaluation);
  const ChurnSchedule schedule = make_churn_schedule(churn_seed(), shape);
  std::printf("an evaluation takes at most %lld ms: gaps of %lld-%lld ms\n",
              static_cast<long long>(evaluation.count()),
              static_cast<long long>(shape.min_gap.count()),
              static_cast<long long>(shape.max_gap.count()));
  std::printf("EVOCPG_CHURN_SEED=%u replays this %s", schedule.seed, schedule.describe().c_str());
  RecordProperty("churn_seed", std::to_string(schedule.seed));
  const ChurnPlayed played = play_churn(schedule, pool, master);
  ASSERT_FALSE(played.exit_status.has_value()) << "the DDS run ended during the churn:\n"
                                               << read_text(log("master"));
  master.signal(SIGKILL);
  master.wait();
  ASSERT_EQ(played.events, schedule.events.size());

  const nlohmann::json actual = run_history(logs_ / "dds");
  ASSERT_GE(actual.size(), 2u) << "no generation was committed during the churn";
  ASSERT_EQ(differences_from_reference(actual, local, log("local"), logs_ / "local", generations,
                                       std::chrono::minutes(5)),
            "")
      << schedule.describe();
  std::printf(
      "%zu churn events; the %zu generations committed under churn (%zu evaluations) "
      "equal the local run's\n",
      played.events, actual.size(), actual.size() * actual[0]["evaluations"].size());
}

}  // namespace
}  // namespace evocpg::testing
