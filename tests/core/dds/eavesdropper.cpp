// dds_eavesdropper --domain D [--security DIR [--forge 1]]: a DDS participant outside the
// pool that reads the protocol's topics in every partition of evocpg (tasks, the runs'
// announcements with their configs, results), as anyone on the network would try to.
// Without --security it has no certificate. With the worker identity of DIR it is a worker
// of the CA that never joins; with --forge it answers every task it sees, addressed to
// other workers, with a wrong result in their name. On SIGTERM it prints what it received
// and forged ("received T tasks, A announcements, R results; forged F") and exits.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "core/dds/protocol.hpp"
#include "core/dds/samples.hpp"
#include "tests/core/dds/sigterm.hpp"

namespace {

namespace dds = evocpg::dds;

// What a forger writes: a result for `task` in the name of the worker it was sent to.
void forge(dds_entity_t writer, const evocpg_dds_Task& task) {
  evocpg_dds_Result result{};
  result.worker_id = task.worker_id;
  result.run_id = task.run_id;
  result.task_id = task.task_id;
  result.attempt = task.attempt;
  result.fitness = 12345.0;
  std::string ok = "ok";
  std::string empty;
  result.status = ok.data();
  result.reason = empty.data();
  dds::check(dds_write(writer, &result), "dds_write Result");
}

}  // namespace

int main(int argc, char** argv) {
  const sigset_t stop_signals = evocpg::testing::block_sigterm();
  int domain = 0;
  std::filesystem::path security;
  bool forging = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain") domain = std::stoi(argv[i + 1]);
    if (flag == "--security") security = argv[i + 1];
    if (flag == "--forge") forging = std::string(argv[i + 1]) == "1";
  }
  const dds::DomainParticipant participant = dds::create_participant(
      domain, "", dds::security_identity(security, dds::SecurityRole::worker));
  const dds_entity_t me = participant.participant.get();
  const dds::Topics topics = dds::create_topics(me);
  // Wildcards: whatever pool and worker the partitions name.
  const dds::Entity announcements = dds::create_subscriber(me, dds::discovery_partition());
  const dds::Entity workers = dds::create_subscriber(me, dds::worker_partition("*", "*"));
  const dds::Entity task_reader = dds::create_queue_reader(workers.get(), topics.task.get());
  const dds::Entity run_reader =
      dds::create_state_reader(announcements.get(), topics.announcement.get());
  const dds::Entity pool_reader = dds::create_state_reader(announcements.get(), topics.pool.get());
  // A worker's permissions do not let it read results; without a certificate it may try.
  dds::Entity pools;
  dds::Entity result_reader;
  if (security.empty()) {
    pools = dds::create_subscriber(me, dds::pool_partition("*"));
    result_reader = dds::create_queue_reader(pools.get(), topics.result.get());
  }
  dds::Entity forged_publisher;
  dds::Entity forged_writer;
  std::atomic<bool> stopping = false;
  std::jthread waiter([&] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    stopping = true;
  });
  long tasks = 0;
  long runs = 0;
  long results = 0;
  long forged = 0;
  std::printf("reading\n");
  std::fflush(stdout);
  while (!stopping) {
    dds::take_all<evocpg_dds_PoolAnnouncement>(
        pool_reader.get(),
        [&](const evocpg_dds_PoolAnnouncement& pool, const dds_sample_info_t& info) {
          if (!info.valid_data || !forging || forged_writer) return;
          forged_publisher = dds::create_publisher(me, dds::pool_partition(pool.pool_id));
          forged_writer = dds::create_queue_writer(forged_publisher.get(), topics.result.get());
        });
    dds::take_all<evocpg_dds_Task>(task_reader.get(),
                                   [&](const evocpg_dds_Task& task, const dds_sample_info_t& info) {
                                     if (!info.valid_data) return;
                                     ++tasks;
                                     if (forged_writer) {
                                       forge(forged_writer.get(), task);
                                       ++forged;
                                     }
                                   });
    dds::take_all<evocpg_dds_RunAnnouncement>(run_reader.get(),
                                              [&](const auto&, const dds_sample_info_t& info) {
                                                if (info.valid_data) ++runs;
                                              });
    if (result_reader) {
      dds::take_all<evocpg_dds_Result>(result_reader.get(),
                                       [&](const auto&, const dds_sample_info_t& info) {
                                         if (info.valid_data) ++results;
                                       });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::printf("received %ld tasks, %ld announcements, %ld results; forged %ld\n", tasks, runs,
              results, forged);
  return 0;
}
