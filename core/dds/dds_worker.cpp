#include "core/dds/dds_worker.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/dds/protocol.hpp"
#include "core/dds/samples.hpp"
#include "core/dds/waitset.hpp"
#include "core/eval/local_evaluator.hpp"

namespace evocpg::dds {

namespace {

char* borrow(const std::string& text) {
  return const_cast<char*>(text.c_str());
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown-host";
  return name;
}

// Unique across hosts and across pid reuse; partition names must not hold DDS wildcards.
std::string new_worker_id(const std::string& host) {
  std::random_device entropy;
  std::string id = fmt::format("{}-{}-{:08x}", host, static_cast<long>(getpid()), entropy());
  for (char& c : id) {
    if (c == '*' || c == '?' || c == '/' || c == '\\') c = '_';
  }
  return id;
}

// A run of a pool this worker has joined: the objective it rebuilt from the run's config.
struct JoinedRun {
  std::string run_id;
  std::shared_ptr<const Objective> objective;
  // Cancelled when the run ends or this worker leaves its pool: its tasks, running or
  // queued, are abandoned, since nobody would take their results.
  Cancellation ended;
};

// Everything this worker holds for one master's pool. Evaluation threads keep it alive while
// they finish a task, so its entities outlive a pool that ends under them.
struct Session {
  std::string pool_id;
  // Called by Cyclone on its receive thread when tasks arrive; declared before the reader so
  // that it outlives it.
  std::function<void()> on_tasks;
  Entity task_subscriber;
  Entity task_reader;
  Entity pool_publisher;
  Entity state_writer;
  Entity started_writer;
  Entity result_writer;
  std::chrono::nanoseconds lease{0};
  // Set once the master has acknowledged a start notice, i.e. has matched the notice writer.
  std::atomic<bool> notices_reach_master = false;
  bool state_written = false;
  bool runs_changed = false;  // since the state was last written
  bool master_matched = false;
  std::uint32_t master_matches = 0;  // the task reader's total_count when last looked at
  // Read by the task listener on Cyclone's thread, changed by the worker's loop.
  std::mutex runs_mutex;
  std::map<std::string, std::shared_ptr<JoinedRun>> runs;

  std::shared_ptr<JoinedRun> run(const std::string& run_id) {
    const std::lock_guard lock(runs_mutex);
    const auto found = runs.find(run_id);
    return found == runs.end() ? nullptr : found->second;
  }
};

// A run announced before its pool was seen (the two topics arrive in any order).
struct AnnouncedRun {
  std::string pool_id;
  std::string config_yaml;
  std::string config_hash;
};

struct Job {
  std::shared_ptr<Session> session;
  std::shared_ptr<JoinedRun> run;
  std::uint64_t task_id;
  std::uint32_t attempt;
  Task task;
};

}  // namespace

class DdsWorker::Impl {
 public:
  Impl(DdsWorkerOptions options, const config::Schema& schema, ObjectiveFactory make_objective)
      : options_(std::move(options)),
        schema_(schema),
        make_objective_(std::move(make_objective)),
        host_(host_name()),
        id_(new_worker_id(host_)),
        build_(build_id()),
        participant_(
            create_participant(options_.domain, options_.dds_config,
                               security_identity(options_.security, SecurityRole::worker))),
        topics_(create_topics(participant_.participant.get())),
        discovery_subscriber_(
            create_subscriber(participant_.participant.get(), discovery_partition())),
        pool_reader_(create_state_reader(discovery_subscriber_.get(), topics_.pool.get())),
        announcement_reader_(
            create_state_reader(discovery_subscriber_.get(), topics_.announcement.get())),
        pool_condition_(dds_create_readcondition(pool_reader_.get(), DDS_ANY_STATE),
                        "dds_create_readcondition"),
        announcement_condition_(dds_create_readcondition(announcement_reader_.get(), DDS_ANY_STATE),
                                "dds_create_readcondition"),
        stop_(participant_.participant.get()),
        waitset_(participant_.participant.get()) {
    waitset_.attach(pool_condition_.get());
    waitset_.attach(announcement_condition_.get());
    waitset_.attach(stop_.get());
  }

  ~Impl() {
    // No task listener may run once the queue it feeds is gone.
    for (auto& [pool_id, session] : sessions_) session->task_reader.reset();
    stop_threads();
  }

  void run() {
    spdlog::info(
        "worker {}: on DDS domain {}, {} slots, {} threads{}", id_, options_.domain, options_.slots,
        options_.threads,
        options_.security.empty() ? "" : ", DDS Security of " + options_.security.string());
    start_threads();
    while (!stop_.triggered()) {
      handle_pools();
      handle_announcements();
      for (auto& [pool_id, session] : sessions_) handle_session(*session);
      waitset_.wait(std::chrono::seconds(10));
    }
    for (auto& [pool_id, session] : sessions_) leave(*session);
    stop_threads();
    sessions_.clear();
    spdlog::info("worker {}: stopped", id_);
  }

  void request_stop() { stop_.trigger(); }
  const std::string& id() const { return id_; }

 private:
  // --- pools ---------------------------------------------------------------------------

  void handle_pools() {
    take_all<evocpg_dds_PoolAnnouncement>(
        pool_reader_.get(),
        [&](const evocpg_dds_PoolAnnouncement& pool, const dds_sample_info_t& info) {
          if (info.instance_state == DDS_IST_ALIVE) {
            if (info.valid_data) consider_pool(pool, info.instance_handle);
            return;
          }
          const auto found = pool_of_instance_.find(info.instance_handle);
          if (found == pool_of_instance_.end()) return;
          const std::string pool_id = found->second;
          pool_of_instance_.erase(found);
          std::erase_if(announced_,
                        [&](const auto& entry) { return entry.second.pool_id == pool_id; });
          const auto session = sessions_.find(pool_id);
          if (session != sessions_.end()) {
            spdlog::info("worker {}: pool {} ended", id_, pool_id);
            leave(*session->second);
            sessions_.erase(session);
          }
        });
  }

  void consider_pool(const evocpg_dds_PoolAnnouncement& pool, dds_instance_handle_t instance) {
    const std::string pool_id = pool.pool_id;
    if (sessions_.contains(pool_id) || refused_pools_.contains(pool_id)) return;
    std::string refusal;
    if (pool.protocol_version != protocol_version) {
      refusal = fmt::format("protocol version {} differs from this worker's {}",
                            pool.protocol_version, protocol_version);
    } else if (build_ != pool.build_id) {
      refusal = fmt::format("build '{}' differs from this worker's '{}'", pool.build_id, build_);
    }
    if (!refusal.empty()) {
      refused_pools_.insert(pool_id);
      spdlog::warn("worker {}: refusing pool {}: {}", id_, pool_id, refusal);
      return;
    }
    sessions_.emplace(pool_id, open_session(pool_id, pool.lease_s));
    pool_of_instance_[instance] = pool_id;
    // Its runs announced before it was seen.
    for (auto& [run_id, run] : announced_) {
      if (run.pool_id == pool_id) join_run(run_id, run);
    }
  }

  // --- runs ----------------------------------------------------------------------------

  void handle_announcements() {
    take_all<evocpg_dds_RunAnnouncement>(
        announcement_reader_.get(),
        [&](const evocpg_dds_RunAnnouncement& announcement, const dds_sample_info_t& info) {
          if (info.instance_state == DDS_IST_ALIVE) {
            if (!info.valid_data) return;
            const std::string run_id = announcement.run_id;
            if (announced_.contains(run_id)) return;
            run_of_instance_[info.instance_handle] = run_id;
            const AnnouncedRun& run =
                announced_
                    .emplace(run_id, AnnouncedRun{announcement.pool_id, announcement.config_yaml,
                                                  announcement.config_hash})
                    .first->second;
            if (sessions_.contains(run.pool_id)) join_run(run_id, run);
            return;
          }
          const auto found = run_of_instance_.find(info.instance_handle);
          if (found == run_of_instance_.end()) return;
          const std::string run_id = found->second;
          run_of_instance_.erase(found);
          const auto announced = announced_.find(run_id);
          if (announced == announced_.end()) return;
          const auto session = sessions_.find(announced->second.pool_id);
          announced_.erase(announced);
          if (session != sessions_.end()) end_run(*session->second, run_id);
        });
  }

  // Rebuilds the run's objective, once the run's pool is joined.
  void join_run(const std::string& run_id, const AnnouncedRun& announced) {
    if (refused_runs_.contains(run_id)) return;
    Session& session = *sessions_.at(announced.pool_id);
    if (session.run(run_id)) return;
    std::shared_ptr<const Objective> objective;
    std::string refusal;
    try {
      const config::Config config = config::Config::parse(
          announced.config_yaml, fmt::format("config announced by run {}", run_id), {}, schema_);
      if (config.hash() != announced.config_hash) {
        refusal = fmt::format("config hash {} announced, but this build computes {}",
                              announced.config_hash, config.hash());
      } else {
        objective = make_objective_(config);
      }
    } catch (const std::exception& e) {
      refusal = fmt::format("cannot build its objective: {}", e.what());
    }
    if (!refusal.empty()) {
      refused_runs_.insert(run_id);
      spdlog::warn("worker {}: refusing run {}: {}", id_, run_id, refusal);
      return;
    }
    auto joined = std::make_shared<JoinedRun>();
    joined->run_id = run_id;
    joined->objective = std::move(objective);
    {
      const std::lock_guard lock(session.runs_mutex);
      session.runs.emplace(run_id, std::move(joined));
    }
    session.runs_changed = true;
    spdlog::info("worker {}: joining run {}", id_, run_id);
  }

  void end_run(Session& session, const std::string& run_id) {
    std::shared_ptr<JoinedRun> ended;
    {
      const std::lock_guard lock(session.runs_mutex);
      const auto found = session.runs.find(run_id);
      if (found == session.runs.end()) return;
      ended = std::move(found->second);
      session.runs.erase(found);
    }
    ended->ended.cancel();
    session.runs_changed = true;
    spdlog::info("worker {}: run {} ended", id_, run_id);
  }

  // --- sessions ------------------------------------------------------------------------

  std::shared_ptr<Session> open_session(const std::string& pool_id, double lease_s) {
    auto session = std::make_shared<Session>();
    const dds_entity_t participant = participant_.participant.get();
    session->pool_id = pool_id;
    session->lease = to_duration(lease_s);
    session->task_subscriber = create_subscriber(participant, worker_partition(pool_id, id_));
    session->task_reader = create_queue_reader(session->task_subscriber.get(), topics_.task.get());
    // Tasks go from Cyclone's receive thread straight to the evaluation threads: through
    // this loop they cost one more thread wake-up each, on the path of every task.
    session->on_tasks = [this, weak = std::weak_ptr<Session>(session)] {
      if (const std::shared_ptr<Session> live = weak.lock()) take_tasks(live);
    };
    dds_listener_t* listener = dds_create_listener(&session->on_tasks);
    dds_lset_data_available(listener, [](dds_entity_t, void* on_tasks) {
      (*static_cast<std::function<void()>*>(on_tasks))();
    });
    const dds_return_t listening = dds_set_listener(session->task_reader.get(), listener);
    dds_delete_listener(listener);
    check(listening, "dds_set_listener");
    session->pool_publisher = create_publisher(participant, pool_partition(pool_id));
    session->state_writer = create_state_writer(
        session->pool_publisher.get(), topics_.worker_state.get(), to_duration(lease_s), false);
    session->started_writer =
        create_queue_writer(session->pool_publisher.get(), topics_.task_started.get());
    session->result_writer =
        create_queue_writer(session->pool_publisher.get(), topics_.result.get());
    check(dds_set_status_mask(session->task_reader.get(), DDS_SUBSCRIPTION_MATCHED_STATUS),
          "dds_set_status_mask");
    check(dds_set_status_mask(session->started_writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
          "dds_set_status_mask");
    check(dds_set_status_mask(session->result_writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
          "dds_set_status_mask");
    waitset_.attach(session->task_reader.get());
    waitset_.attach(session->started_writer.get());
    waitset_.attach(session->result_writer.get());
    spdlog::info("worker {}: joining pool {}", id_, pool_id);
    return session;
  }

  void handle_session(Session& session) {
    dds_publication_matched_status_t results_matched;
    check(dds_get_publication_matched_status(session.result_writer.get(), &results_matched),
          "dds_get_publication_matched_status");
    dds_publication_matched_status_t notices_matched;
    check(dds_get_publication_matched_status(session.started_writer.get(), &notices_matched),
          "dds_get_publication_matched_status");
    dds_subscription_matched_status_t tasks_matched;
    check(dds_get_subscription_matched_status(session.task_reader.get(), &tasks_matched),
          "dds_get_subscription_matched_status");
    // The state goes out only once start notices and results can reach the master; a
    // volatile sample written before matching would be lost. When the master drops its task
    // writer (it took this worker for dead: a long stall or a cut link), writing the state
    // again rejoins; so does a change of the runs it lists.
    // A master that matched and dropped us again between two looks shows only in the count
    // of matches: without it, a worker lost twice in quick succession never rejoined.
    const bool master_dropped_us =
        tasks_matched.current_count == 0 &&
        (session.master_matched || tasks_matched.total_count > session.master_matches);
    const bool master_hears_us =
        results_matched.current_count > 0 && notices_matched.current_count > 0;
    if (master_hears_us && (!session.state_written || master_dropped_us || session.runs_changed)) {
      write_state(session);
      if (session.state_written && master_dropped_us) {
        spdlog::info("worker {}: rejoining pool {}", id_, session.pool_id);
      }
      session.state_written = true;
      session.runs_changed = false;
    }
    session.master_matched = tasks_matched.current_count > 0;
    session.master_matches = tasks_matched.total_count;
    // The listener takes them as they come; this only covers any that came before it was set.
    take_tasks(sessions_.at(session.pool_id));
  }

  // The worker's state in the pool, listing the runs it has joined.
  void write_state(Session& session) {
    std::vector<std::string> run_ids;
    {
      const std::lock_guard lock(session.runs_mutex);
      for (const auto& [run_id, run] : session.runs) run_ids.push_back(run_id);
    }
    std::vector<char*> names;
    for (const std::string& run_id : run_ids) names.push_back(borrow(run_id));
    evocpg_dds_WorkerState state = state_sample();
    state.runs._maximum = static_cast<std::uint32_t>(names.size());
    state.runs._length = static_cast<std::uint32_t>(names.size());
    state.runs._buffer = names.data();
    state.runs._release = false;
    check(dds_write(session.state_writer.get(), &state), "dds_write WorkerState");
  }

  evocpg_dds_WorkerState state_sample() const {
    evocpg_dds_WorkerState state{};
    state.worker_id = borrow(id_);
    state.protocol_version = protocol_version;
    state.build_id = borrow(build_);
    state.slots = static_cast<std::uint32_t>(options_.slots);
    state.pid = static_cast<std::int64_t>(getpid());
    state.host = borrow(host_);
    return state;
  }

  // On this loop's thread or Cyclone's: touches nothing but the session and the job queue.
  void take_tasks(const std::shared_ptr<Session>& session) {
    if (!session->task_reader) return;
    take_all<evocpg_dds_Task>(session->task_reader.get(), [&](const evocpg_dds_Task& sample,
                                                              const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      if (id_ != sample.worker_id) {
        spdlog::warn("worker {}: ignoring task {} addressed to {} in run {}", id_, sample.task_id,
                     sample.worker_id, sample.run_id);
        return;
      }
      std::shared_ptr<JoinedRun> run = session->run(sample.run_id);
      if (!run) {
        // Sent before the master saw the run end; nobody takes its result.
        spdlog::debug("worker {}: dropping task {} of run {}, which is not joined", id_,
                      sample.task_id, sample.run_id);
        return;
      }
      enqueue({session, std::move(run), sample.task_id, sample.attempt, to_task(sample)});
    });
  }

  void leave(Session& session) {
    {
      const std::lock_guard lock(session.runs_mutex);
      for (auto& [run_id, run] : session.runs) run->ended.cancel();
    }
    // Disposing (rather than just deleting) tells the master this is a clean exit.
    if (session.state_written) {
      const evocpg_dds_WorkerState state = state_sample();
      dds_dispose(session.state_writer.get(), &state);
    }
    waitset_.detach(session.task_reader.get());
    // Deleting the reader waits for a listener call in progress, after which none comes: the
    // last reference to the session can then never be dropped inside one (deleting the
    // reader from within its own listener would wait for itself).
    session.task_reader.reset();
    waitset_.detach(session.started_writer.get());
    waitset_.detach(session.result_writer.get());
  }

  // --- evaluation threads --------------------------------------------------------------

  void start_threads() {
    for (int t = 0; t < std::max(1, options_.threads); ++t) {
      threads_.emplace_back([this] { evaluate_jobs(); });
    }
  }

  void stop_threads() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
      jobs_.clear();
    }
    ready_.notify_all();
    threads_.clear();  // joins
  }

  void enqueue(Job job) {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    ready_.notify_one();
  }

  void evaluate_jobs() {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (stopping_) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      const JoinedRun& run = *job.run;
      if (run.ended.cancelled()) continue;
      announce_start(job);
      const TaskResult result = evaluate_task(*run.objective, job.task, run.ended);
      if (result.evaluation.status == EvalStatus::cancelled) {
        spdlog::info("worker {}: abandoned task {} of run {}, which ended", id_, job.task_id,
                     run.run_id);
        continue;
      }
      const ResultMessage message(id_, run.run_id, job.task_id, job.attempt, result);
      const dds_return_t written = dds_write(job.session->result_writer.get(), &message.sample());
      if (written != DDS_RETCODE_OK) {
        spdlog::warn("worker {}: sending the result of task {} of run {} failed: {}", id_,
                     job.task_id, run.run_id, dds_strretcode(written));
      }
    }
  }

  // Only a task the master knows was started counts as an attempt against it when this
  // worker dies, so the notice must be on the wire before the evaluation can crash the
  // process. Cyclone sends a sample from within dds_write (the writer has no latency
  // budget), and the flush covers a Cyclone config that batches writes: once both return,
  // the datagram is the kernel's and outlives this process. But the master drops data of a
  // writer it has not discovered yet, and discovery runs separately in each direction, so
  // the first notice in a pool waits for the master's acknowledgement (one heartbeat period,
  // ~100 ms): from then on the master is known to accept them. The wait is bounded by the
  // pool's lease, so a master that stopped answering cannot stall the worker.
  void announce_start(const Job& job) {
    Session& session = *job.session;
    evocpg_dds_TaskStarted notice{};
    notice.worker_id = borrow(id_);
    notice.run_id = borrow(job.run->run_id);
    notice.task_id = job.task_id;
    notice.attempt = job.attempt;
    const dds_entity_t writer = session.started_writer.get();
    dds_return_t status = dds_write(writer, &notice);
    dds_write_flush(writer);
    if (status == DDS_RETCODE_OK && !session.notices_reach_master) {
      status = dds_wait_for_acks(writer, session.lease.count());
      if (status == DDS_RETCODE_OK) session.notices_reach_master = true;
    }
    if (status != DDS_RETCODE_OK) {
      spdlog::warn("worker {}: announcing the start of task {} of run {} failed: {}", id_,
                   job.task_id, job.run->run_id, dds_strretcode(status));
    }
  }

  DdsWorkerOptions options_;
  const config::Schema& schema_;
  ObjectiveFactory make_objective_;
  std::string host_;
  std::string id_;
  std::string build_;

  DomainParticipant participant_;
  Topics topics_;
  Entity discovery_subscriber_;
  Entity pool_reader_;
  Entity announcement_reader_;
  Entity pool_condition_;
  Entity announcement_condition_;
  GuardCondition stop_;
  WaitSet waitset_;

  std::map<std::string, std::shared_ptr<Session>> sessions_;  // by pool id
  std::map<dds_instance_handle_t, std::string> pool_of_instance_;
  std::set<std::string> refused_pools_;
  std::map<std::string, AnnouncedRun> announced_;  // by run id, whether joined or not
  std::map<dds_instance_handle_t, std::string> run_of_instance_;
  std::set<std::string> refused_runs_;

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Job> jobs_;
  bool stopping_ = false;
  std::vector<std::jthread> threads_;
};

DdsWorker::DdsWorker(DdsWorkerOptions options, const config::Schema& schema,
                     ObjectiveFactory make_objective)
    : impl_(std::make_unique<Impl>(std::move(options), schema, std::move(make_objective))) {}

DdsWorker::~DdsWorker() = default;

void DdsWorker::run() {
  impl_->run();
}

void DdsWorker::request_stop() {
  impl_->request_stop();
}

const std::string& DdsWorker::id() const {
  return impl_->id();
}

}  // namespace evocpg::dds
