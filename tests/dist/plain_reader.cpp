// dist_plain_reader --domain D: a DDS participant without a certificate that reads the
// protocol's topics in every partition of evocpg (tasks, announcements with the runs'
// configs, results), as an eavesdropper on the network would. On SIGTERM it prints what it
// received ("received T tasks, A announcements, R results") and exits; the security tests
// expect nothing once DDS Security is on, and everything without it.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "core/dist/protocol.hpp"
#include "core/dist/samples.hpp"

int main(int argc, char** argv) {
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  int domain = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--domain") domain = std::stoi(argv[i + 1]);
  }
  namespace dist = evocpg::dist;
  const dist::DomainParticipant participant = dist::create_participant(domain, "");
  const dist::Topics topics = dist::create_topics(participant.participant.get());
  // Wildcards: whatever pool and worker the partitions name.
  const dist::Entity announcements =
      dist::create_subscriber(participant.participant.get(), dist::discovery_partition());
  const dist::Entity pools =
      dist::create_subscriber(participant.participant.get(), dist::pool_partition("*"));
  const dist::Entity workers =
      dist::create_subscriber(participant.participant.get(), dist::worker_partition("*", "*"));
  const dist::Entity task_reader = dist::create_queue_reader(workers.get(), topics.task.get());
  const dist::Entity result_reader = dist::create_queue_reader(pools.get(), topics.result.get());
  const dist::Entity run_reader =
      dist::create_state_reader(announcements.get(), topics.announcement.get());
  std::atomic<bool> stopping = false;
  std::jthread waiter([&] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    stopping = true;
  });
  long tasks = 0;
  long runs = 0;
  long results = 0;
  const auto count = [](long& counter) {
    return [&counter](const auto&, const dds_sample_info_t& info) {
      if (info.valid_data) ++counter;
    };
  };
  std::printf("reading\n");
  std::fflush(stdout);
  while (!stopping) {
    dist::take_all<evocpg_dds_Task>(task_reader.get(), count(tasks));
    dist::take_all<evocpg_dds_RunAnnouncement>(run_reader.get(), count(runs));
    dist::take_all<evocpg_dds_Result>(result_reader.get(), count(results));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::printf("received %ld tasks, %ld announcements, %ld results\n", tasks, runs, results);
  return 0;
}
