// Across hosts: the master and two workers each in a network namespace of their own, joined
// by veth pairs to a bridge in the master's namespace, with discovery by unicast to listed
// peers and no multicast (configs/dds/peers.xml): what machines on a network without
// multicast see, on one machine. Cutting one worker's link mid-run must get its tasks
// re-queued and leave the results unchanged. Needs root and iproute2's `ip`.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "core/dds/dds_evaluator.hpp"
#include "objectives/problem.hpp"
#include "tests/core/dds/dds_test_support.hpp"

namespace evocpg::testing {
namespace {

using dds::DdsEvent;
using dds::DdsEventKind;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// This test's namespaces are named evocpg-t<pid>-<role>: the pid tells whether the process
// that made them still exists.
constexpr std::string_view namespace_prefix = "evocpg-t";

// A private subnet that exists only on the links between these namespaces.
std::string address(int host) {
  return "10.213.7." + std::to_string(host);
}

std::optional<fs::path> find_ip() {
  // `ip` lives in sbin, which a non-login root shell may not have on its PATH.
  std::vector<fs::path> directories{"/usr/sbin", "/sbin", "/usr/bin", "/bin"};
  if (const char* path = std::getenv("PATH")) {
    std::istringstream parts(path);
    for (std::string directory; std::getline(parts, directory, ':');) {
      if (!directory.empty()) directories.emplace_back(directory);
    }
  }
  for (const fs::path& directory : directories) {
    const fs::path candidate = directory / "ip";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

// The calling thread (only it) and every thread and socket it creates from now on: the
// master's DDS participant then lives in that namespace, as on a host of its own.
void enter_network_namespace(const std::string& name) {
  const std::string file = "/var/run/netns/" + name;
  const int descriptor = open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) throw std::runtime_error("open " + file + ": " + strerror(errno));
  const int entered = setns(descriptor, CLONE_NEWNET);
  const int error = errno;
  close(descriptor);
  if (entered != 0) throw std::runtime_error("setns " + file + ": " + strerror(error));
}

// Network namespaces made by this test, removed (with any process still inside) when this
// goes away, however the test ends.
class NetworkNamespaces {
 public:
  NetworkNamespaces(fs::path ip, fs::path scratch)
      : ip_(std::move(ip)), scratch_(std::move(scratch)) {}
  ~NetworkNamespaces() { remove_all(); }
  NetworkNamespaces(const NetworkNamespaces&) = delete;
  NetworkNamespaces& operator=(const NetworkNamespaces&) = delete;

  // Creates evocpg-t<pid>-<role> with its loopback up; returns its name.
  std::string add(const std::string& role) {
    const std::string name = std::string(namespace_prefix) + std::to_string(getpid()) + "-" + role;
    ip({"netns", "add", name});
    names_.push_back(name);
    ip({"-n", name, "link", "set", "lo", "up"});
    return name;
  }

  // Runs `ip ARGUMENTS...` and returns what it printed; throws when it fails.
  std::string ip(const std::vector<std::string>& arguments) const {
    const fs::path output = scratch_ / ("ip-" + std::to_string(++calls_) + ".out");
    ChildProcess process(ip_, arguments, output);
    const std::optional<int> status = process.wait_for(std::chrono::seconds(10));
    std::string command = "ip";
    for (const std::string& argument : arguments) command += " " + argument;
    if (!status) throw std::runtime_error(command + ": no exit within 10 s");
    if (!WIFEXITED(*status) || WEXITSTATUS(*status) != 0) {
      throw std::runtime_error(command + " failed: " + read_text(output));
    }
    return read_text(output);
  }

  // Namespaces of an earlier test process that was killed (a ctest timeout) before it
  // could remove them.
  void remove_stale() {
    std::istringstream lines(ip({"netns", "list"}));
    for (std::string line; std::getline(lines, line);) {
      const std::string name = line.substr(0, line.find(' '));
      if (!name.starts_with(namespace_prefix)) continue;
      const auto dash = name.find('-', namespace_prefix.size());
      const std::string owner =
          name.substr(namespace_prefix.size(), dash - namespace_prefix.size());
      char* end = nullptr;
      const long pid = std::strtol(owner.c_str(), &end, 10);
      if (end == owner.c_str() || pid <= 0) continue;
      if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) remove(name);
    }
  }

  void remove_all() noexcept {
    while (!names_.empty()) {
      remove(names_.back());
      names_.pop_back();
    }
  }

 private:
  // A process left inside would keep the namespace alive after `ip netns delete`.
  void remove(const std::string& name) const noexcept {
    try {
      std::istringstream pids(ip({"netns", "pids", name}));
      for (pid_t pid = 0; pids >> pid;) {
        if (pid != getpid()) kill(pid, SIGKILL);
      }
      ip({"netns", "delete", name});
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cannot remove network namespace " << name << ": " << e.what();
    }
  }

  fs::path ip_;
  fs::path scratch_;
  std::vector<std::string> names_;
  mutable int calls_ = 0;
};

// configs/dds/peers.xml with its example peers replaced by `addresses`.
std::string peers_config(const std::vector<std::string>& addresses) {
  std::string xml = read_text(fs::path(EVOCPG_SOURCE_DIR) / "configs" / "dds" / "peers.xml");
  const std::string open = "<Peers>";
  const std::string close = "</Peers>";
  const auto begin = xml.rfind(open);  // the header comment names the section too
  const auto end = xml.find(close);
  if (begin == std::string::npos || end == std::string::npos) {
    throw std::runtime_error("configs/dds/peers.xml has no <Peers> section");
  }
  std::string peers = "\n";
  for (const std::string& a : addresses) peers += "        <Peer Address=\"" + a + "\"/>\n";
  xml.replace(begin + open.size(), end - begin - open.size(), peers + "      ");
  return xml;
}

class AcrossHosts : public DdsTest {};

TEST_F(AcrossHosts, CuttingAWorkersLinkRequeuesItsTasksAndLeavesTheResultUnchanged) {
  if (geteuid() != 0) {
    GTEST_SKIP() << "needs root: it puts the master and the workers in network namespaces "
                    "of their own (ip netns, veth); run the integration tests as root";
  }
  const std::optional<fs::path> ip = find_ip();
  if (!ip) GTEST_SKIP() << "needs iproute2's `ip` (not found in sbin or on PATH)";

  NetworkNamespaces net(*ip, logs_);
  net.remove_stale();
  std::string master;
  try {
    master = net.add("master");
  } catch (const std::exception& e) {
    GTEST_SKIP() << "root, but cannot create a network namespace (a container without "
                    "CAP_SYS_ADMIN?): "
                 << e.what();
  }
  // The master's namespace holds the bridge, as a switch with the master on it; each
  // worker's namespace has one end of a veth pair, the other end a port of the bridge.
  net.ip({"-n", master, "link", "add", "br0", "type", "bridge"});
  net.ip({"-n", master, "addr", "add", address(1) + "/24", "dev", "br0"});
  net.ip({"-n", master, "link", "set", "br0", "up"});
  std::vector<std::string> hosts;
  for (int i = 1; i <= 2; ++i) {
    const std::string host = net.add("w" + std::to_string(i));
    const std::string port = "to-w" + std::to_string(i);
    net.ip(
        {"-n", host, "link", "add", "eth0", "type", "veth", "peer", "name", port, "netns", master});
    net.ip({"-n", master, "link", "set", port, "master", "br0", "up"});
    net.ip({"-n", host, "addr", "add", address(1 + i) + "/24", "dev", "eth0"});
    net.ip({"-n", host, "link", "set", "eth0", "up"});
    hosts.push_back(host);
  }
  const fs::path xml = logs_ / "peers.xml";
  std::ofstream(xml) << peers_config({address(1), address(2), address(3)});
  setenv("CYCLONEDDS_URI", ("file://" + xml.string()).c_str(), 1);

  std::vector<ChildProcess> workers;
  for (const std::string& host : hosts) {
    workers.emplace_back(*ip,
                         std::vector<std::string>{
                             "netns", "exec", host, evocpg_executable().string(), "worker",
                             "--domain", std::to_string(domain_), "--slots", "2", "--threads", "1"},
                         log(host));
  }
  const pid_t victim_pid = workers[0].pid();  // `ip netns exec` execs the worker in place

  const config::Config config = paper_f1();
  std::vector<std::vector<Task>> batches;
  for (std::uint64_t generation = 0; generation < 4; ++generation) {
    batches.push_back(spread_tasks(config, 100, generation));
  }
  // The reference results, computed first: how long they take on one thread is the machine's
  // pace, which bounds how long two one-thread workers may take over DDS.
  const auto reference_start = Clock::now();
  std::vector<std::vector<TaskResult>> expected;
  for (const std::vector<Task>& batch : batches) expected.push_back(local_results(config, batch));
  const auto reference_time = Clock::now() - reference_start;
  std::vector<std::vector<TaskResult>> results;
  std::vector<DdsEvent> events;
  std::optional<Clock::time_point> cut;
  std::string error;
  std::promise<void> finished;
  std::future<void> master_done = finished.get_future();
  std::jthread master_thread([&] {
    try {
      enter_network_namespace(master);
      dds::DdsEvaluatorOptions options;
      options.domain = domain_;
      options.dds_config = "file://" + xml.string();
      options.min_workers = 2;
      // What is tested is the loss of the cut worker and the re-queueing of its tasks: a
      // backup copy on the other worker can finish the run before the lease expires.
      options.backups = false;
      std::size_t accepted = 0;
      options.on_event = [&](const DdsEvent& event) {
        events.push_back(event);
        if (event.kind == DdsEventKind::result_accepted) ++accepted;
        // Mid-run (the second batch) and right after a task was sent to it, so the worker
        // certainly holds one when its link goes.
        if (event.kind == DdsEventKind::task_sent && !cut && accepted >= 150 &&
            pid_of_worker(event.worker_id) == victim_pid) {
          net.ip({"-n", hosts[0], "link", "set", "eth0", "down"});
          cut = Clock::now();
        }
      };
      dds::DdsEvaluator evaluator(config, make_problem(config).objective->failure_fitness(),
                                  options);
      for (const std::vector<Task>& batch : batches)
        results.push_back(evaluator.evaluate(batch, Cancellation::never()));
    } catch (const std::exception& e) {
      error = e.what();
    }
    finished.set_value();
  });
  // A master that never sees its workers waits for them forever, and a thread cannot be
  // cancelled: past the limit, report, remove the namespaces (and the workers in them) and
  // end the process rather than leave anything behind. The limit: discovery and the lost
  // lease, then the whole work on the one worker left, ten times over for DDS and the load.
  const auto limit = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::seconds(40) +
                                                                      10 * reference_time);
  if (master_done.wait_for(limit) != std::future_status::ready) {
    std::fprintf(stderr,
                 "AcrossHosts: the run did not finish within %lld s (discovery across the "
                 "namespaces failed?)\n--- %s:\n%s\n--- %s:\n%s\n",
                 static_cast<long long>(limit.count()), hosts[0].c_str(),
                 read_text(log(hosts[0])).c_str(), hosts[1].c_str(),
                 read_text(log(hosts[1])).c_str());
    net.remove_all();
    std::abort();
  }
  master_thread.join();
  ASSERT_EQ(error, "");

  for (std::size_t g = 0; g < batches.size(); ++g) {
    EXPECT_EQ(differences(expected[g], results[g]), "") << "batch " << g;
  }
  ASSERT_TRUE(cut.has_value()) << "the worker in " << hosts[0] << " was never sent a task";
  std::set<std::string> joined;
  std::optional<DdsEvent> lost;
  std::size_t requeued = 0;
  std::size_t accepted_after_loss = 0;
  for (const DdsEvent& event : events) {
    const bool of_victim = pid_of_worker(event.worker_id) == victim_pid;
    if (event.kind == DdsEventKind::worker_joined) joined.insert(event.worker_id);
    if (event.kind == DdsEventKind::worker_lost) {
      EXPECT_TRUE(of_victim) << "the worker whose link stayed up was lost: " << event.detail;
      if (of_victim && !lost) lost = event;
    }
    if (event.kind == DdsEventKind::worker_left) ADD_FAILURE() << event.worker_id << " left";
    const bool back_in_queue =
        event.kind == DdsEventKind::task_requeued || event.kind == DdsEventKind::task_returned;
    if (back_in_queue && of_victim) ++requeued;
    if (event.kind == DdsEventKind::result_accepted && of_victim && lost) ++accepted_after_loss;
  }
  EXPECT_EQ(joined.size(), 2u);
  ASSERT_TRUE(lost.has_value()) << "cutting the link of " << hosts[0] << " went unnoticed";
  EXPECT_GE(requeued, 1u) << "the cut worker's tasks were not re-queued";
  EXPECT_EQ(accepted_after_loss, 0u);
  EXPECT_EQ(count_events(events, DdsEventKind::task_failed), 0u);
  const double noticed = std::chrono::duration<double>(lost->time - *cut).count();
  // Liveliness is lost one lease (1 s) after the last heartbeat that got through, which can
  // be up to another lease earlier; a loaded machine adds scheduling delay on top.
  EXPECT_LT(noticed, 5.0) << "a 1 s lease should notice the cut within a few seconds";
  RecordProperty("cut_to_lost_s", std::to_string(noticed));
  std::printf("link cut noticed after %.3f s; %zu task(s) re-queued\n", noticed, requeued);
}

}  // namespace
}  // namespace evocpg::testing
