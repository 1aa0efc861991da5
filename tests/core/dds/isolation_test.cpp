// Runs sharing a DDS domain stay apart, and work is only done by workers that compute exactly
// what the master would (README, Distributed evaluation).
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "core/dds/dds_evaluator.hpp"
#include "core/dds/dds_pool.hpp"
#include "core/dds/protocol.hpp"
#include "core/dds/samples.hpp"
#include "objectives/problem.hpp"
#include "tests/core/dds/dds_test_support.hpp"

namespace evocpg::testing {
namespace {

using dds::DdsEvent;
using dds::DdsEventKind;
namespace fs = std::filesystem;

class Isolation : public DdsTest {};

int count_of(const std::string& text, const std::string& part) {
  int count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

// Evaluates a generation of each run at once, and expects the local results of each.
void expect_local_results_side_by_side(dds::DdsEvaluator& run_a, const config::Config& a,
                                       dds::DdsEvaluator& run_b, const config::Config& b,
                                       std::size_t tasks, std::uint64_t generation) {
  const std::vector<Task> tasks_a = spread_tasks(a, tasks, generation);
  const std::vector<Task> tasks_b = spread_tasks(b, tasks, generation);
  std::vector<TaskResult> results_a;
  std::vector<TaskResult> results_b;
  {
    std::jthread in_a([&] { results_a = run_a.evaluate(tasks_a, Cancellation::never()); });
    std::jthread in_b([&] { results_b = run_b.evaluate(tasks_b, Cancellation::never()); });
  }
  EXPECT_EQ(differences(local_results(a, tasks_a), results_a), "") << generation;
  EXPECT_EQ(differences(local_results(b, tasks_b), results_b), "") << generation;
}

TEST_F(Isolation, TwoRunsOnOneDomainDoNotSeeEachOthersTasks) {
  // Different objectives: a task or result crossing over would change a fitness.
  const config::Config f1 = paper_f1();
  const config::Config dejong = dejong2();
  dds::DdsEvaluatorOptions options;
  options.domain = domain_;
  options.min_workers = 2;
  dds::DdsEvaluator run_a(f1, make_problem(f1).objective->failure_fitness(), options);
  dds::DdsEvaluator run_b(dejong, make_problem(dejong).objective->failure_fitness(), options);
  ASSERT_NE(run_a.run_id(), run_b.run_id());
  ChildProcess w1 = start_worker(domain_, log("w1"));
  ChildProcess w2 = start_worker(domain_, log("w2"));

  expect_local_results_side_by_side(run_a, f1, run_b, dejong, 60, 0);
  EXPECT_EQ(read_text(log("w1")).find("ignoring task"), std::string::npos);
  EXPECT_EQ(read_text(log("w2")).find("ignoring task"), std::string::npos);
}

TEST_F(Isolation, RunsOfOnePoolShareItsWorkersAndStayApart) {
  // Different objectives: a task or result crossing over between the runs would change a
  // fitness.
  const config::Config f1 = paper_f1();
  const config::Config dejong = dejong2();
  dds::DdsEvaluatorOptions options;
  options.domain = domain_;
  options.min_workers = 2;
  const auto pool = std::make_shared<dds::DdsPool>(options);
  dds::DdsEvaluator run_a(f1, make_problem(f1).objective->failure_fitness(), options, pool);
  dds::DdsEvaluator run_b(dejong, make_problem(dejong).objective->failure_fitness(), options, pool);
  ASSERT_NE(run_a.run_id(), run_b.run_id());
  ASSERT_EQ(run_a.pool_id(), run_b.pool_id());
  ChildProcess w1 = start_worker(domain_, log("w1"));
  ChildProcess w2 = start_worker(domain_, log("w2"));

  for (std::uint64_t generation = 0; generation < 3; ++generation) {
    expect_local_results_side_by_side(run_a, f1, run_b, dejong, 40, generation);
  }
  // Each worker joined the pool once and both runs in it.
  for (const char* name : {"w1", "w2"}) {
    const std::string text = read_text(log(name));
    EXPECT_EQ(count_of(text, "joining pool"), 1) << text;
    EXPECT_EQ(count_of(text, "joining run"), 2) << text;
    EXPECT_EQ(text.find("ignoring task"), std::string::npos) << text;
  }
}

// A process that speaks the protocol on its own, to play a worker or a master of another
// build.
struct Impostor {
  explicit Impostor(int domain)
      : participant(dds::create_participant(domain, "")),
        topics(dds::create_topics(participant.participant.get())) {}
  dds::DomainParticipant participant;
  dds::Topics topics;
};

TEST_F(Isolation, WorkerOfAnotherBuildOrProtocolIsRefusedAndNeverFed) {
  const config::Config config = paper_f1();
  std::vector<DdsEvent> events;
  dds::DdsEvaluatorOptions options;
  options.domain = domain_;
  options.on_event = [&](const DdsEvent& e) { events.push_back(e); };
  dds::DdsEvaluator evaluator(config, make_problem(config).objective->failure_fitness(), options);

  Impostor impostor(domain_);
  dds::Entity publisher = dds::create_publisher(impostor.participant.participant.get(),
                                                dds::pool_partition(evaluator.pool_id()));
  dds::Entity writer = dds::create_state_writer(publisher.get(), impostor.topics.worker_state.get(),
                                                std::chrono::seconds(1), false);
  std::string other_build = "evocpg-0.0.0-another-build";
  std::string host = "impostor-host";
  std::string build_id(dds::build_id());
  std::string wrong_build_id = "impostor-build";
  std::string wrong_protocol_id = "impostor-protocol";
  evocpg_dds_WorkerState state{};
  state.worker_id = wrong_build_id.data();
  state.protocol_version = dds::protocol_version;
  state.build_id = other_build.data();
  state.slots = 2;
  state.pid = 1;
  state.host = host.data();
  dds::check(dds_write(writer.get(), &state), "dds_write");
  state.worker_id = wrong_protocol_id.data();
  state.protocol_version = dds::protocol_version + 1;
  state.build_id = build_id.data();
  dds::check(dds_write(writer.get(), &state), "dds_write");

  ChildProcess worker = start_worker(domain_, log("worker"));
  const auto refused = [&](const std::string& id) {
    for (const auto& e : events) {
      if (e.kind == DdsEventKind::worker_refused && e.worker_id == id) return e.detail;
    }
    return std::string();
  };
  // The impostors' states reach the master at some point while it evaluates.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  for (std::uint64_t generation = 0;
       (refused(wrong_build_id).empty() || refused(wrong_protocol_id).empty()) &&
       std::chrono::steady_clock::now() < deadline;
       ++generation) {
    const std::vector<Task> tasks = spread_tasks(config, 10, generation);
    EXPECT_EQ(
        differences(local_results(config, tasks), evaluator.evaluate(tasks, Cancellation::never())),
        "");
  }
  EXPECT_NE(refused(wrong_build_id).find("build 'evocpg-0.0.0-another-build' differs"),
            std::string::npos)
      << refused(wrong_build_id);
  EXPECT_NE(refused(wrong_protocol_id).find("protocol version"), std::string::npos)
      << refused(wrong_protocol_id);
  for (const auto& e : events) {
    if (e.kind == DdsEventKind::task_sent) {
      EXPECT_NE(e.worker_id, wrong_build_id);
      EXPECT_NE(e.worker_id, wrong_protocol_id);
    }
  }
}

TEST_F(Isolation, WorkerRefusesAPoolOfAnotherBuildAndARunWhoseConfigHashItCannotReproduce) {
  const config::Config config = paper_f1();
  Impostor master(domain_);
  dds::Entity publisher =
      dds::create_publisher(master.participant.participant.get(), dds::discovery_partition());
  dds::Entity writer = dds::create_state_writer(publisher.get(), master.topics.announcement.get(),
                                                std::chrono::nanoseconds(0), true);
  dds::Entity pool_writer = dds::create_state_writer(publisher.get(), master.topics.pool.get(),
                                                     std::chrono::nanoseconds(0), true);
  std::string pool_id = "impostor-pool";
  std::string build_id(dds::build_id());
  evocpg_dds_PoolAnnouncement pool{};
  pool.pool_id = pool_id.data();
  pool.protocol_version = dds::protocol_version;
  pool.build_id = build_id.data();
  pool.lease_s = 1.0;
  dds::check(dds_write(pool_writer.get(), &pool), "dds_write");
  std::string other_pool_id = "impostor-pool-of-another-build";
  std::string other_build = "evocpg-0.0.0-another-build";
  evocpg_dds_PoolAnnouncement other_pool = pool;
  other_pool.pool_id = other_pool_id.data();
  other_pool.build_id = other_build.data();
  dds::check(dds_write(pool_writer.get(), &other_pool), "dds_write");
  std::string run_id = "impostor-run";
  std::string yaml = config.to_yaml();
  std::string hash = "0123456789abcdef";
  evocpg_dds_RunAnnouncement announcement{};
  announcement.run_id = run_id.data();
  announcement.pool_id = pool_id.data();
  announcement.config_yaml = yaml.data();
  announcement.config_hash = hash.data();
  dds::check(dds_write(writer.get(), &announcement), "dds_write");

  ChildProcess worker = start_worker(domain_, log("worker"));
  const std::string expected =
      "refusing run impostor-run: config hash 0123456789abcdef "
      "announced, but this build computes " +
      config.hash();
  EXPECT_TRUE(wait_for_text(log("worker"), expected, std::chrono::seconds(10)))
      << read_text(log("worker"));
  EXPECT_EQ(read_text(log("worker")).find("joining run impostor-run"), std::string::npos);
  EXPECT_TRUE(wait_for_text(log("worker"),
                            "refusing pool impostor-pool-of-another-build: build "
                            "'evocpg-0.0.0-another-build' differs",
                            std::chrono::seconds(10)))
      << read_text(log("worker"));
  EXPECT_EQ(read_text(log("worker")).find("joining pool impostor-pool-of-another-build"),
            std::string::npos);
}

}  // namespace
}  // namespace evocpg::testing
