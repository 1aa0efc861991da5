// DDS Security (README, Security): who may join, what an outsider sees, and the files of
// `evocpg security` refused with their name when they cannot be used.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <set>

#include "core/dds/dds_evaluator.hpp"
#include "core/dds/security_authority.hpp"
#include "core/dds/security_check.hpp"
#include "core/dds/security_error.hpp"
#include "objectives/problem.hpp"
#include "tests/core/dds/dds_test_support.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

using dds::DdsEvent;
using dds::DdsEventKind;
using dds::SecurityRole;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string output;
};

class Security : public DdsTest {
 protected:
  // A set of `evocpg security init` for `domain` (its own CA).
  fs::path make_set(const std::string& name, int domain) const {
    const fs::path directory = logs_ / name;
    dds::create_security_directory(directory, domain, dds::valid_for(std::chrono::days(1)));
    return directory;
  }

  // `evocpg ARGUMENTS`, which must end within `limit`.
  Outcome evocpg(const std::vector<std::string>& arguments, const std::string& name,
                 std::chrono::seconds limit = std::chrono::seconds(60)) const {
    ChildProcess process(evocpg_executable(), arguments, log(name));
    const std::optional<int> status = process.wait_for(limit);
    Outcome outcome;
    outcome.output = read_text(log(name));
    if (status && WIFEXITED(*status)) outcome.exit_code = WEXITSTATUS(*status);
    return outcome;
  }

  std::string loopback() const {
    return std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  }
};

// Evaluates generations on `evaluator` until `margin` has passed since `since`, each equal to
// the local results.
void evaluate_until(dds::DdsEvaluator& evaluator, const config::Config& config,
                    Clock::time_point since, Clock::duration margin) {
  std::uint64_t generation = 0;
  do {
    const std::vector<Task> tasks = spread_tasks(config, 20, generation++);
    EXPECT_EQ(
        differences(local_results(config, tasks), evaluator.evaluate(tasks, Cancellation::never())),
        "");
  } while (Clock::now() - since < margin);
}

// How long a worker of the CA took from its start to joining the run: discovery and the
// handshake of DDS Security on this machine now. A worker that could join would have within
// a few times that.
Clock::duration join_latency(const std::vector<DdsEvent>& events, Clock::time_point started) {
  for (const DdsEvent& event : events) {
    if (event.kind == DdsEventKind::worker_joined) return event.time - started;
  }
  ADD_FAILURE() << "the worker of the CA never joined";
  return std::chrono::seconds(0);
}

// What a master of `security` (none when empty) on `domain` heard while it computed
// generations of f1, each equal to the local one, with the one worker `start_member` starts:
// until that worker has joined, then until `outsiders_up` is five times its join latency
// ago, so that whatever was up since then had every chance the worker had, five times over.
struct Served {
  std::vector<DdsEvent> events;
  pid_t member = 0;
};
Served serve(int domain, const fs::path& security,
             const std::function<ChildProcess()>& start_member, Clock::time_point outsiders_up) {
  const config::Config config = paper_f1();
  Served served;
  dds::DdsEvaluatorOptions options;
  options.domain = domain;
  options.security = security;
  options.on_event = [&](const DdsEvent& e) { served.events.push_back(e); };
  dds::DdsEvaluator evaluator(config, make_problem(config).objective->failure_fitness(), options);
  const auto started = Clock::now();
  ChildProcess member = start_member();
  served.member = member.pid();
  evaluate_until(evaluator, config, started, std::chrono::seconds(0));
  evaluate_until(evaluator, config, outsiders_up, 5 * join_latency(served.events, started));
  return served;
}

TEST_F(Security, SecureDdsRunEqualsTheLocalRunBitForBit) {
  const fs::path set = logs_ / "set";
  const Outcome init =
      evocpg({"security", "init", set.string(), "--domain", std::to_string(domain_)}, "init");
  ASSERT_EQ(init.exit_code, 0) << init.output;
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  const auto run = [&](const std::string& name, const std::vector<std::string>& overrides) {
    std::vector<std::string> arguments{"run", config, "qea.generations=6", "--out",
                                       (logs_ / name).string()};
    arguments.insert(arguments.end(), overrides.begin(), overrides.end());
    const Outcome outcome = evocpg(arguments, name, std::chrono::seconds(300));
    EXPECT_EQ(outcome.exit_code, 0) << name << ":\n" << outcome.output;
    return outcome.output;
  };
  run("local", {});
  const std::string log =
      run("secure", {"evaluator.kind=dds", "evaluator.spawn=2", "evaluator.min_workers=2",
                     "evaluator.domain=" + std::to_string(domain_),
                     "evaluator.dds_config=" + loopback(), "evaluator.security=" + set.string()});
  const nlohmann::json local = run_history(logs_ / "local");
  ASSERT_EQ(local.size(), 7u);
  EXPECT_EQ(run_history(logs_ / "secure"), local);
  EXPECT_NE(log.find("DDS Security of " + set.string()), std::string::npos) << log;
  EXPECT_NE(log.find("workers 2"), std::string::npos) << log;
}

TEST_F(Security, WorkersWithoutACertificateOrOfAnotherCaAreNeverAdmitted) {
  const fs::path set = make_set("set", domain_);
  const fs::path other_ca = make_set("other", domain_);
  ChildProcess plain = start_worker(domain_, log("plain"));
  ChildProcess foreign = start_worker(domain_, log("foreign"), 2, other_ca);
  ASSERT_TRUE(wait_for_text(log("plain"), "on DDS domain", std::chrono::seconds(30)));
  ASSERT_TRUE(wait_for_text(log("foreign"), "on DDS domain", std::chrono::seconds(30)));
  const Served served = serve(
      domain_, set, [&] { return start_worker(domain_, log("member"), 2, set); }, Clock::now());

  std::set<pid_t> heard;
  for (const DdsEvent& event : served.events) {
    if (!event.worker_id.empty()) heard.insert(pid_of_worker(event.worker_id));
  }
  EXPECT_EQ(heard, std::set<pid_t>{served.member});
  for (const char* outsider : {"plain", "foreign"}) {
    const std::string text = read_text(log(outsider));
    EXPECT_EQ(text.find("joining pool"), std::string::npos) << outsider << ":\n" << text;
    EXPECT_EQ(text.find("joining run"), std::string::npos) << outsider << ":\n" << text;
  }
}

// What `dds_eavesdropper ARGUMENTS` received while a master of `security` (none when
// empty) and its worker computed runs, each generation equal to the local one.
std::string eavesdrop(int domain, const fs::path& security,
                      const std::vector<std::string>& arguments, const fs::path& logs,
                      const std::string& name) {
  const fs::path reader_log = logs / (name + "-eavesdropper.log");
  std::vector<std::string> words{"--domain", std::to_string(domain)};
  words.insert(words.end(), arguments.begin(), arguments.end());
  ChildProcess reader(eavesdropper_executable(), words, reader_log);
  EXPECT_TRUE(wait_for_text(reader_log, "reading", std::chrono::seconds(30)));
  serve(
      domain, security,
      [&] { return start_worker(domain, logs / (name + "-worker.log"), 2, security); },
      Clock::now());
  reader.signal(SIGTERM);
  reader.wait();
  return read_text(reader_log);
}

TEST_F(Security, AReaderWithoutACertificateReceivesNothing) {
  // Without security the same reader receives the run's announcement, its tasks and its
  // results: it would see them if DDS Security let it.
  const std::string open = eavesdrop(domain_, {}, {}, logs_, "open");
  EXPECT_EQ(open.find("received 0 tasks"), std::string::npos) << open;
  EXPECT_EQ(open.find(" 0 announcements"), std::string::npos) << open;
  EXPECT_EQ(open.find(" 0 results"), std::string::npos) << open;

  const int secure_domain = domain_ % 229 + 1;
  const std::string secure =
      eavesdrop(secure_domain, make_set("set", secure_domain), {}, logs_, "secure");
  EXPECT_NE(secure.find("received 0 tasks, 0 announcements, 0 results"), std::string::npos)
      << secure;
}

// A worker of the CA may read the tasks sent to others (its permissions allow every
// worker's partition), but what it answers in their name is dropped: every generation still
// equals the local one.
TEST_F(Security, AWorkerOfTheCaCannotAnswerInAnothersName) {
  const fs::path set = make_set("set", domain_);
  const std::string forger =
      eavesdrop(domain_, set, {"--security", set.string(), "--forge", "1"}, logs_, "forger");
  EXPECT_EQ(forger.find("forged 0"), std::string::npos)
      << "the forger never answered a task, so the test proves nothing:\n"
      << forger;
}

TEST_F(Security, AHostIssuedFromAFreshDirectoryServesRuns) {
  const fs::path set = logs_ / "fresh" / "set";
  ASSERT_FALSE(fs::exists(set.parent_path()));
  const Outcome init =
      evocpg({"security", "init", set.string(), "--domain", std::to_string(domain_)}, "init");
  ASSERT_EQ(init.exit_code, 0) << init.output;
  const fs::path host = logs_ / "host7";
  const Outcome issue = evocpg({"security", "issue", set.string(), "--role", "worker", "--name",
                                "host7", "--out", host.string()},
                               "issue");
  ASSERT_EQ(issue.exit_code, 0) << issue.output;
  for (const char* file : {"ca.pem", "governance.p7s", "worker/cert.pem", "worker/key.pem",
                           "worker/permissions.p7s"}) {
    EXPECT_TRUE(fs::is_regular_file(host / file)) << file;
  }
  EXPECT_FALSE(fs::exists(host / "ca.key")) << "the CA's key stays where it was made";
  EXPECT_EQ(fs::status(host / "worker/key.pem").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  const Outcome check = evocpg({"security", "check", host.string()}, "check");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("CN=host7,OU=worker,O=evocpg"), std::string::npos) << check.output;

  // Nobody else to wait for.
  const Served served = serve(
      domain_, set, [&] { return start_worker(domain_, log("host7-worker"), 2, host); },
      Clock::time_point{});
  EXPECT_EQ(count_events(served.events, DdsEventKind::worker_joined), 1u);
}

// Copies `set` to a directory of its own and breaks it with `damage`.
fs::path broken_copy(const fs::path& set, const fs::path& where,
                     const std::function<void(const fs::path&)>& damage) {
  fs::copy(set, where, fs::copy_options::recursive);
  damage(where);
  return where;
}

TEST_F(Security, UnusableFilesAreNamedAndRefusedWithExit2) {
  const fs::path set = make_set("set", domain_);
  const fs::path other_ca = make_set("other", domain_);
  const auto replace = [](const fs::path& target, const fs::path& source) {
    fs::copy_file(source, target, fs::copy_options::overwrite_existing);
  };
  struct Case {
    std::string name;
    std::function<void(const fs::path&)> damage;
    std::string file;     // relative to the broken copy
    std::string problem;  // what the message says about it
    int domain;
  };
  const std::vector<Case> cases{
      {"expired",
       [&](const fs::path& copy) {
         for (const char* issued : {"worker", "ca.pem", "governance.p7s"}) {
           fs::remove_all(copy / issued);
         }
         const auto now = std::chrono::system_clock::now();
         dds::issue_identity(set, SecurityRole::worker, "late", copy,
                             {now - std::chrono::hours(72), now - std::chrono::hours(48)});
       },
       "worker/cert.pem", "expired", domain_},
      {"key-of-another-certificate",
       [&](const fs::path& copy) { replace(copy / "worker/key.pem", copy / "master/key.pem"); },
       "worker/key.pem", "is not the key of the certificate", domain_},
      {"certificate-of-another-ca",
       [&](const fs::path& copy) {
         replace(copy / "worker/cert.pem", other_ca / "worker/cert.pem");
         replace(copy / "worker/key.pem", other_ca / "worker/key.pem");
       },
       "worker/cert.pem", "was not issued by the CA of", domain_},
      {"governance-of-another-ca",
       [&](const fs::path& copy) { replace(copy / "governance.p7s", other_ca / "governance.p7s"); },
       "governance.p7s", "is not signed by the CA of", domain_},
      {"permissions-of-another-identity",
       [&](const fs::path& copy) {
         replace(copy / "worker/permissions.p7s", copy / "master/permissions.p7s");
       },
       "worker/permissions.p7s", "grants nothing to CN=worker", domain_},
      {"missing-key", [&](const fs::path& copy) { fs::remove(copy / "worker/key.pem"); },
       "worker/key.pem", "cannot be read", domain_},
      {"another-domain", [](const fs::path&) {}, "governance.p7s",
       "covers DDS domain " + std::to_string(domain_) + ", not domain", domain_ % 229 + 1},
  };
  for (const Case& c : cases) {
    const fs::path copy = broken_copy(set, logs_ / c.name, c.damage);
    const std::string file = (copy / c.file).string();
    // What the API says, and what a worker and `security check` say and exit with.
    try {
      dds::check_security_files(dds::security_files(copy, SecurityRole::worker), c.domain);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const dds::SecurityError& e) {
      EXPECT_EQ(e.file(), copy / c.file) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.problem), std::string::npos) << e.what();
    }
    const Outcome worker =
        evocpg({"worker", "--domain", std::to_string(c.domain), "--security", copy.string()},
               c.name + "-worker", std::chrono::seconds(30));
    EXPECT_EQ(worker.exit_code, 2) << c.name << ":\n" << worker.output;
    EXPECT_NE(worker.output.find("error: " + file + ": "), std::string::npos) << c.name << ":\n"
                                                                              << worker.output;
    const Outcome check =
        evocpg({"security", "check", copy.string(), "--domain", std::to_string(c.domain)},
               c.name + "-check");
    EXPECT_EQ(check.exit_code, 2) << c.name << ":\n" << check.output;
    EXPECT_NE(check.output.find(file), std::string::npos) << c.name << ":\n" << check.output;
  }

  // A master's files are checked alike, before it starts any worker.
  const fs::path master = broken_copy(set, logs_ / "master-key", [&](const fs::path& copy) {
    replace(copy / "master/key.pem", copy / "worker/key.pem");
  });
  const Outcome run =
      evocpg({"run", std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml", "--out",
              (logs_ / "run").string(), "evaluator.kind=dds", "evaluator.spawn=1",
              "evaluator.domain=" + std::to_string(domain_), "evaluator.dds_config=" + loopback(),
              "evaluator.security=" + master.string()},
             "run");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("error: " + (master / "master/key.pem").string() + ": "),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("worker "), std::string::npos) << "a worker was started:\n"
                                                           << run.output;
}

}  // namespace
}  // namespace evocpg::testing
