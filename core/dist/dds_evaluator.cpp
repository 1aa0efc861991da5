#include "core/dist/dds_evaluator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/dist/protocol.hpp"
#include "core/dist/samples.hpp"
#include "core/dist/task_scheduler.hpp"
#include "core/dist/waitset.hpp"

namespace evocpg::dist {

namespace {

using Clock = std::chrono::steady_clock;

// A cancellation comes from a signal handler, which cannot wake a DDS waitset: the loops that
// wait look at it at least this often.
constexpr std::chrono::milliseconds cancellation_poll(100);

std::string random_run_id() {
  std::random_device entropy;
  const std::uint64_t high = entropy();
  const std::uint64_t low = entropy();
  return fmt::format(
      "{:016x}",
      (high << 32) ^ low ^ static_cast<std::uint64_t>(Clock::now().time_since_epoch().count()));
}

char* borrow(const std::string& text) {
  return const_cast<char*>(text.c_str());
}

double seconds(Clock::duration duration) {
  return std::chrono::duration<double>(duration).count();
}

// Where a batch's time went, from the scheduler's events (when each sending left, began and
// was answered), its counts of re-sendings and backups, and the master's own time in sending
// and collecting.
class BatchAccounting {
 public:
  void start() { *this = BatchAccounting(); }
  void record(const DdsEvent& event) {
    const std::pair key{event.task_id, event.attempt};
    switch (event.kind) {
      case DdsEventKind::task_sent:
      case DdsEventKind::backup_sent:
        sent_[key] = event.time;
        break;
      case DdsEventKind::task_started:
        if (const auto sent = sent_.find(key); sent != sent_.end()) {
          stats_.queueing_s += seconds(event.time - sent->second);
        }
        break;
      case DdsEventKind::result_accepted:
        workers_.insert(event.worker_id);
        break;
      default:
        break;
    }
  }
  void add_dispatch(Clock::duration spent) { stats_.dispatch_s += seconds(spent); }
  void add_collection(Clock::duration spent) { stats_.collection_s += seconds(spent); }
  BatchStats finish(const std::vector<TaskResult>& results, const BatchCounts& counts) {
    for (const TaskResult& result : results) stats_.evaluation_s += result.wall_time_s;
    stats_.workers_seen = static_cast<int>(workers_.size());
    stats_.tasks_resent = counts.resent;
    stats_.backups_sent = counts.backups_sent;
    stats_.backups_won = counts.backups_won;
    return stats_;
  }

 private:
  std::map<std::pair<std::uint64_t, std::uint32_t>, Clock::time_point> sent_;
  std::set<std::string> workers_;
  BatchStats stats_;
};

// The transport side of a worker in the run: where its tasks are written. What it owes and
// may be sent is the scheduler's.
struct RemoteWorker {
  Entity publisher;  // in the worker's own partition; owns `writer`
  Entity writer;
};

}  // namespace

class DdsEvaluator::Impl {
 public:
  Impl(const config::Config& config, double failure_fitness, DdsEvaluatorOptions options)
      : options_(std::move(options)),
        run_id_(random_run_id()),
        scheduler_({.max_attempts = options_.max_attempts,
                    .timeout_factor = options_.timeout_factor,
                    .timeout_min_s = options_.timeout_min_s,
                    .initial_timeout_s = options_.initial_timeout_s,
                    .failure_fitness = failure_fitness,
                    .backups = options_.backups,
                    .backup_after = options_.backup_after,
                    // A crashed worker is known lost after its lease (and the next check).
                    .stall_min_s = 2.0 * options_.lease_s},
                   run_id_,
                   [this](const DdsEvent& event) {
                     accounting_.record(event);
                     if (options_.on_event) options_.on_event(event);
                   }),
        participant_(create_participant(options_.domain, options_.dds_config)),
        topics_(create_topics(participant_.participant.get())),
        announcement_publisher_(
            create_publisher(participant_.participant.get(), discovery_partition())),
        announcement_writer_(create_state_writer(announcement_publisher_.get(),
                                                 topics_.announcement.get(),
                                                 std::chrono::nanoseconds(0), true)),
        run_subscriber_(create_subscriber(participant_.participant.get(), run_partition(run_id_))),
        state_reader_(create_state_reader(run_subscriber_.get(), topics_.worker_state.get())),
        started_reader_(create_queue_reader(run_subscriber_.get(), topics_.task_started.get())),
        result_reader_(create_queue_reader(run_subscriber_.get(), topics_.result.get())),
        state_condition_(dds_create_readcondition(state_reader_.get(), DDS_ANY_STATE),
                         "dds_create_readcondition"),
        result_condition_(dds_create_readcondition(result_reader_.get(), DDS_ANY_STATE),
                          "dds_create_readcondition"),
        waitset_(participant_.participant.get()) {
    // Start notices do not wake the master: each is taken before anything it can decide
    // (the result that follows it, the loss or the timeout of its worker) is handled, so
    // waking for it would only cost a second wake-up per task.
    waitset_.attach(state_condition_.get());
    waitset_.attach(result_condition_.get());
    announce(config);
  }

  ~Impl() {
    // Disposing tells every worker at once that the run is over; deleting the participant
    // (and the domain, if ours) then removes everything else.
    dds_dispose(announcement_writer_.get(), &announcement_);
  }

  std::vector<TaskResult> evaluate(const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) {
    batch_ = &tasks;
    accounting_.start();
    scheduler_.start_batch(tasks.size());
    if (!waited_for_min_workers_) {
      wait_for_min_workers(cancellation);
      waited_for_min_workers_ = true;
    }
    auto last_report = Clock::now();
    int triggered = -1;  // nothing waited for yet: every worker's match is looked at
    while (scheduler_.remaining() > 0) {
      if (cancellation.cancelled()) {
        // Nothing more is sent. What the workers still compute for this batch is dropped as
        // late if it ever arrives, so a later batch starts clean; the workers themselves stop
        // once the run's announcement is disposed.
        scheduler_.abandon_batch();
        throw Cancelled();
      }
      handle_everything(triggered);
      if (scheduler_.remaining() == 0) break;
      const auto now = Clock::now();
      if (workers_.empty() && now - last_report > std::chrono::seconds(5)) {
        spdlog::warn("run {}: no workers; {} tasks of the generation are waiting", run_id_,
                     scheduler_.remaining());
        last_report = now;
      }
      triggered_.resize(workers_.size() + 2);
      triggered = waitset_.wait(std::min<std::chrono::nanoseconds>(
                                    scheduler_.time_to_next_deadline(now), cancellation_poll),
                                triggered_);
    }
    const auto collecting = Clock::now();
    std::vector<TaskResult> results = scheduler_.take_results();
    accounting_.add_collection(Clock::now() - collecting);
    last_stats_ = accounting_.finish(results, scheduler_.batch_counts());
    return results;
  }

  BatchStats last_batch_stats() const { return last_stats_; }

  std::string description() const {
    return fmt::format("dds (domain {}, run {})", options_.domain, run_id_);
  }

  int workers() const { return live_workers_.load(); }
  const std::string& run_id() const { return run_id_; }

 private:
  void announce(const config::Config& config) {
    yaml_ = config.to_yaml();
    hash_ = config.hash();
    build_ = std::string(build_id());
    announcement_.run_id = borrow(run_id_);
    announcement_.protocol_version = protocol_version;
    announcement_.build_id = borrow(build_);
    announcement_.config_yaml = borrow(yaml_);
    announcement_.config_hash = borrow(hash_);
    announcement_.lease_s = options_.lease_s;
    check(dds_write(announcement_writer_.get(), &announcement_), "dds_write RunAnnouncement");
    spdlog::info("run {}: announced on DDS domain {} (config {})", run_id_, options_.domain, hash_);
  }

  void wait_for_min_workers(const Cancellation& cancellation) {
    auto last_report = Clock::now() - std::chrono::seconds(10);
    for (;;) {
      if (cancellation.cancelled()) throw Cancelled();
      handle_states();
      refresh_matches();
      const int ready = scheduler_.matched_workers();
      if (ready >= options_.min_workers) return;
      const auto now = Clock::now();
      if (now - last_report > std::chrono::seconds(5)) {
        spdlog::info("run {}: waiting for {} DDS workers on domain {} ({} ready)", run_id_,
                     options_.min_workers, options_.domain, ready);
        last_report = now;
      }
      waitset_.wait(cancellation_poll);
    }
  }

  // `triggered`: what the last wait returned, -1 when there was none.
  void handle_everything(int triggered) {
    // Start notices and results before worker losses: what a lost worker said before it
    // went decides which of its tasks it had started.
    handle_start_notices();
    handle_results();
    handle_states();
    if (triggered < 0 || static_cast<std::size_t>(triggered) > triggered_.size()) {
      refresh_matches();
    } else {
      refresh_triggered_matches(static_cast<std::size_t>(triggered));
    }
    scheduler_.expire(Clock::now());
    dispatch();
    live_workers_.store(scheduler_.workers());
  }

  // --- workers joining and leaving -------------------------------------------------------

  void handle_states() {
    take_all<evocpg_dds_WorkerState>(state_reader_.get(), [&](const evocpg_dds_WorkerState& state,
                                                              const dds_sample_info_t& info) {
      if (info.instance_state == DDS_IST_ALIVE) {
        if (info.valid_data) join(state, info.instance_handle);
        return;
      }
      const auto found = worker_of_instance_.find(info.instance_handle);
      if (found == worker_of_instance_.end()) return;
      const std::string id = found->second;
      if (info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) {
        remove_worker(id, DdsEventKind::worker_left, "left the run");
      } else {
        remove_worker(id, DdsEventKind::worker_lost,
                      fmt::format("silent for its {} s liveliness lease", options_.lease_s));
      }
    });
  }

  void join(const evocpg_dds_WorkerState& state, dds_instance_handle_t instance) {
    const std::string id = state.worker_id;
    if (scheduler_.has_worker(id)) return;
    std::string refusal;
    if (state.protocol_version != protocol_version) {
      refusal = fmt::format("protocol version {} differs from the master's {}",
                            state.protocol_version, protocol_version);
    } else if (build_ != state.build_id) {
      refusal = fmt::format("build '{}' differs from the master's '{}'", state.build_id, build_);
    } else if (state.slots == 0) {
      refusal = "it offers no slots";
    }
    if (!refusal.empty()) {
      if (refused_.insert(id).second) {
        spdlog::warn("run {}: refusing worker {} ({}, pid {}): {}", run_id_, id, state.host,
                     state.pid, refusal);
        emit(DdsEventKind::worker_refused, id, refusal);
      }
      return;
    }
    RemoteWorker worker;
    worker.publisher =
        create_publisher(participant_.participant.get(), worker_partition(run_id_, id));
    worker.writer = create_queue_writer(worker.publisher.get(), topics_.task.get());
    check(dds_set_status_mask(worker.writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
          "dds_set_status_mask");
    waitset_.attach(worker.writer.get());
    worker_of_instance_[instance] = id;
    spdlog::info("run {}: worker {} joined ({}, pid {}, {} slots)", run_id_, id, state.host,
                 state.pid, state.slots);
    const dds_entity_t writer = worker.writer.get();
    workers_.emplace(id, std::move(worker));
    scheduler_.join(id, state.slots, Clock::now());
    // A match made before the writer was attached may not wake the waitset again.
    refresh_match(id, writer);
    emit(DdsEventKind::worker_joined, id, state.host);
  }

  void refresh_matches() {
    for (auto& [id, worker] : workers_) refresh_match(id, worker.writer.get());
  }

  // Only the task writers whose match changed: looking at every worker's at each wake-up
  // made the master's cost per task grow with the number of workers.
  void refresh_triggered_matches(std::size_t triggered) {
    for (std::size_t i = 0; i < triggered; ++i) {
      const auto entity = static_cast<dds_entity_t>(triggered_[i]);
      for (auto& [id, worker] : workers_) {
        if (worker.writer.get() == entity) {
          refresh_match(id, entity);
          break;
        }
      }
    }
  }

  void refresh_match(const std::string& id, dds_entity_t writer) {
    dds_publication_matched_status_t status;
    check(dds_get_publication_matched_status(writer, &status),
          "dds_get_publication_matched_status");
    scheduler_.set_matched(id, status.current_count > 0, Clock::now());
  }

  void remove_worker(const std::string& id, DdsEventKind why, const std::string& detail) {
    const auto found = workers_.find(id);
    if (found == workers_.end()) return;
    scheduler_.remove(id, why, detail, Clock::now());
    waitset_.detach(found->second.writer.get());
    workers_.erase(found);
    std::erase_if(worker_of_instance_, [&](const auto& entry) { return entry.second == id; });
  }

  // --- tasks ---------------------------------------------------------------------------

  void dispatch() {
    const auto start = Clock::now();
    scheduler_.dispatch([this](const Dispatch& sending) { return send(sending); }, start);
    accounting_.add_dispatch(Clock::now() - start);
  }

  bool send(const Dispatch& sending) {
    const Task& source = (*batch_)[sending.task];
    RemoteWorker& worker = workers_.at(sending.worker);
    evocpg_dds_Task sample{};
    sample.worker_id = borrow(sending.worker);
    sample.run_id = borrow(run_id_);
    sample.task_id = sending.task_id;
    sample.attempt = sending.attempt;
    sample.values._maximum = static_cast<std::uint32_t>(source.values.size());
    sample.values._length = static_cast<std::uint32_t>(source.values.size());
    sample.values._buffer = const_cast<double*>(source.values.data());
    sample.values._release = false;
    sample.seed = source.seed;
    const dds_return_t written = dds_write(worker.writer.get(), &sample);
    if (written != DDS_RETCODE_OK) {
      spdlog::warn("run {}: sending task {} to worker {} failed: {}", run_id_, sample.task_id,
                   sending.worker, dds_strretcode(written));
      return false;
    }
    return true;
  }

  // --- start notices and results ---------------------------------------------------------

  void handle_start_notices() {
    take_all<evocpg_dds_TaskStarted>(
        started_reader_.get(),
        [&](const evocpg_dds_TaskStarted& sample, const dds_sample_info_t& info) {
          if (info.valid_data) handle_start_notice(sample);
        });
  }

  void handle_start_notice(const evocpg_dds_TaskStarted& sample) {
    scheduler_.started(sample.worker_id, sample.task_id, sample.attempt, Clock::now());
  }

  void handle_results() {
    const auto start = Clock::now();
    take_all<evocpg_dds_Result>(
        result_reader_.get(), [&](const evocpg_dds_Result& sample, const dds_sample_info_t& info) {
          if (info.valid_data) handle_result(sample);
        });
    accounting_.add_collection(Clock::now() - start);
  }

  void handle_result(const evocpg_dds_Result& sample) {
    const auto now = Clock::now();
    TaskResult result;
    try {
      result = to_task_result(sample);
    } catch (const std::invalid_argument& e) {
      scheduler_.unreadable_result(sample.worker_id, sample.task_id, sample.attempt, e.what(), now);
      return;
    }
    scheduler_.result(sample.worker_id, sample.task_id, sample.attempt, std::move(result), now);
  }

  // Events of the transport (joins and refusals); the scheduler reports the rest.
  void emit(DdsEventKind kind, const std::string& worker, const std::string& detail) const {
    if (options_.on_event) options_.on_event({kind, worker, 0, 0, detail, Clock::now()});
  }

  DdsEvaluatorOptions options_;
  std::string run_id_;
  BatchAccounting accounting_;  // before the scheduler, which reports to it
  BatchStats last_stats_;
  TaskScheduler scheduler_;
  std::string yaml_;
  std::string hash_;
  std::string build_;
  evocpg_dds_RunAnnouncement announcement_{};

  DomainParticipant participant_;
  Topics topics_;
  Entity announcement_publisher_;
  Entity announcement_writer_;
  Entity run_subscriber_;
  Entity state_reader_;
  Entity started_reader_;
  Entity result_reader_;
  Entity state_condition_;
  Entity result_condition_;
  WaitSet waitset_;

  std::map<std::string, RemoteWorker> workers_;
  std::vector<dds_attach_t> triggered_;  // what the last wait woke for
  std::map<dds_instance_handle_t, std::string> worker_of_instance_;
  std::set<std::string> refused_;
  std::atomic<int> live_workers_{0};
  bool waited_for_min_workers_ = false;

  const std::vector<Task>* batch_ = nullptr;
};

DdsEvaluator::DdsEvaluator(const config::Config& config, double failure_fitness,
                           DdsEvaluatorOptions options)
    : impl_(std::make_unique<Impl>(config, failure_fitness, std::move(options))) {}

DdsEvaluator::~DdsEvaluator() = default;

std::vector<TaskResult> DdsEvaluator::evaluate(const std::vector<Task>& tasks,
                                               const Cancellation& cancellation) {
  return impl_->evaluate(tasks, cancellation);
}

BatchStats DdsEvaluator::last_batch_stats() const {
  return impl_->last_batch_stats();
}

std::string DdsEvaluator::description() const {
  return impl_->description();
}

int DdsEvaluator::workers() const {
  return impl_->workers();
}

const std::string& DdsEvaluator::run_id() const {
  return impl_->run_id();
}

}  // namespace evocpg::dist
