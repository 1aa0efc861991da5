#include "core/dist/dds_evaluator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "core/dist/protocol.hpp"
#include "core/dist/samples.hpp"
#include "core/dist/task_losses.hpp"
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

// One sending of a task to a worker. An abandoned assignment (the worker timed out) still
// holds the worker's slot: the worker will work through it before taking anything new.
struct Assignment {
  std::uint64_t task_id = 0;  // not a batch index: abandoned ones outlive their batch
  std::uint32_t attempt = 0;
  bool abandoned = false;
  bool started = false;  // the worker announced it began evaluating this one
};

struct RemoteWorker {
  std::string id;
  std::string host;
  std::int64_t pid = 0;
  std::uint32_t slots = 1;
  Entity publisher;  // in the worker's own partition; owns `writer`
  Entity writer;
  bool matched = false;    // tasks written before the worker's reader matched would be lost
  bool suspended = false;  // timed out; fed again once it returns anything
  std::vector<Assignment> inflight;
  Clock::time_point last_progress;

  bool owes_progress() const {
    return std::any_of(inflight.begin(), inflight.end(),
                       [](const Assignment& a) { return !a.abandoned; });
  }
};

struct TaskProgress {
  std::uint32_t sendings = 0;  // the wire's attempt number of the latest sending
  TaskLosses losses;
  bool done = false;
};

}  // namespace

class DdsEvaluator::Impl {
 public:
  Impl(const config::Config& config, double failure_fitness, DdsEvaluatorOptions options)
      : options_(std::move(options)),
        failure_fitness_(failure_fitness),
        run_id_(random_run_id()),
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
        started_condition_(dds_create_readcondition(started_reader_.get(), DDS_ANY_STATE),
                           "dds_create_readcondition"),
        result_condition_(dds_create_readcondition(result_reader_.get(), DDS_ANY_STATE),
                          "dds_create_readcondition"),
        waitset_(participant_.participant.get()) {
    waitset_.attach(state_condition_.get());
    waitset_.attach(started_condition_.get());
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
    start_batch(tasks);
    if (!waited_for_min_workers_) {
      wait_for_min_workers(cancellation);
      waited_for_min_workers_ = true;
    }
    auto last_report = Clock::now();
    while (remaining_ > 0) {
      if (cancellation.cancelled()) {
        // Nothing more is sent. What the workers still compute for this batch is dropped as
        // late if it ever arrives, so a later batch starts clean; the workers themselves stop
        // once the run's announcement is disposed.
        for (auto& [id, worker] : workers_) {
          for (Assignment& assignment : worker.inflight) assignment.abandoned = true;
        }
        queue_.clear();
        throw Cancelled();
      }
      handle_everything();
      if (remaining_ == 0) break;
      const auto now = Clock::now();
      if (workers_.empty() && now - last_report > std::chrono::seconds(5)) {
        spdlog::warn("run {}: no workers; {} tasks of the generation are waiting", run_id_,
                     remaining_);
        last_report = now;
      }
      waitset_.wait(
          std::min<std::chrono::nanoseconds>(time_to_next_deadline(now), cancellation_poll));
    }
    return std::move(results_);
  }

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

  void start_batch(const std::vector<Task>& tasks) {
    batch_ = &tasks;
    // Task ids never repeat within a run, so a result of an earlier batch is recognised as
    // late whatever its index.
    first_task_id_ = next_task_id_;
    next_task_id_ += tasks.size();
    progress_.assign(tasks.size(), {});
    results_.assign(tasks.size(), {});
    queue_.clear();
    for (std::size_t i = 0; i < tasks.size(); ++i) queue_.push_back(i);
    remaining_ = tasks.size();
  }

  void wait_for_min_workers(const Cancellation& cancellation) {
    auto last_report = Clock::now() - std::chrono::seconds(10);
    for (;;) {
      if (cancellation.cancelled()) throw Cancelled();
      handle_states();
      refresh_matches();
      const auto ready = std::count_if(workers_.begin(), workers_.end(),
                                       [](const auto& entry) { return entry.second.matched; });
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

  void handle_everything() {
    // Start notices and results before worker losses: what a lost worker said before it
    // went decides which of its tasks it had started.
    handle_start_notices();
    handle_results();
    handle_states();
    refresh_matches();
    handle_timeouts();
    dispatch();
    live_workers_.store(static_cast<int>(workers_.size()));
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
    if (workers_.contains(id)) return;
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
        emit(DdsEventKind::worker_refused, id, 0, 0, refusal);
      }
      return;
    }
    RemoteWorker worker;
    worker.id = id;
    worker.host = state.host;
    worker.pid = state.pid;
    worker.slots = state.slots;
    worker.publisher =
        create_publisher(participant_.participant.get(), worker_partition(run_id_, id));
    worker.writer = create_queue_writer(worker.publisher.get(), topics_.task.get());
    check(dds_set_status_mask(worker.writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
          "dds_set_status_mask");
    waitset_.attach(worker.writer.get());
    worker.last_progress = Clock::now();
    worker_of_instance_[instance] = id;
    spdlog::info("run {}: worker {} joined ({}, pid {}, {} slots)", run_id_, id, worker.host,
                 worker.pid, worker.slots);
    workers_.emplace(id, std::move(worker));
    emit(DdsEventKind::worker_joined, id, 0, 0, state.host);
  }

  void refresh_matches() {
    for (auto& [id, worker] : workers_) {
      dds_publication_matched_status_t status;
      check(dds_get_publication_matched_status(worker.writer.get(), &status),
            "dds_get_publication_matched_status");
      const bool matched = status.current_count > 0;
      if (matched && !worker.matched) worker.last_progress = Clock::now();
      worker.matched = matched;
    }
  }

  void remove_worker(const std::string& id, DdsEventKind why, const std::string& detail) {
    const auto found = workers_.find(id);
    if (found == workers_.end()) return;
    RemoteWorker& worker = found->second;
    std::size_t requeued = 0;
    for (const Assignment& assignment : worker.inflight) {
      if (assignment.abandoned) continue;
      requeue(index_of(assignment.task_id), id, assignment.started, detail);
      ++requeued;
    }
    spdlog::log(why == DdsEventKind::worker_left ? spdlog::level::info : spdlog::level::warn,
                "run {}: worker {} {}; {} of its tasks re-queued", run_id_, id,
                why == DdsEventKind::worker_left ? "left" : "lost (" + detail + ")", requeued);
    waitset_.detach(worker.writer.get());
    workers_.erase(found);
    std::erase_if(worker_of_instance_, [&](const auto& entry) { return entry.second == id; });
    emit(why, id, 0, 0, detail);
  }

  // --- tasks ---------------------------------------------------------------------------

  // `started`: whether the worker had announced it began the task; only then is the loss
  // an attempt against the task.
  void requeue(std::size_t task, const std::string& worker_id, bool started,
               const std::string& why) {
    TaskProgress& progress = progress_[task];
    if (progress.done) return;
    const bool attempt_lost = progress.losses.record(worker_id, started, why);
    const std::uint64_t task_id = first_task_id_ + task;
    if (attempt_lost && progress.losses.exhausted(options_.max_attempts)) {
      TaskResult& result = results_[task];
      result.evaluation = {
          failure_fitness_, EvalStatus::failed, progress.losses.failure_reason(), {}};
      result.worker = "";
      progress.done = true;
      --remaining_;
      spdlog::warn("run {}: task {} FAILED: {}", run_id_, task_id, result.evaluation.reason);
      emit(DdsEventKind::task_failed, worker_id, task_id, progress.sendings,
           result.evaluation.reason);
      return;
    }
    // To the front: a generation ends with its slowest task, so retries go first.
    queue_.push_front(task);
    emit(attempt_lost ? DdsEventKind::task_requeued : DdsEventKind::task_returned, worker_id,
         task_id, progress.sendings, why);
  }

  void dispatch() {
    bool sent = true;
    while (!queue_.empty() && sent) {
      sent = false;
      for (auto& [id, worker] : workers_) {
        if (queue_.empty()) break;
        if (!worker.matched || worker.suspended || worker.inflight.size() >= worker.slots) {
          continue;
        }
        if (send(worker, queue_.front())) {
          queue_.pop_front();
          sent = true;
        }
      }
    }
  }

  bool send(RemoteWorker& worker, std::size_t task) {
    const Task& source = (*batch_)[task];
    TaskProgress& progress = progress_[task];
    const std::uint32_t attempt = progress.sendings + 1;
    evocpg_dds_Task sample{};
    sample.worker_id = borrow(worker.id);
    sample.run_id = borrow(run_id_);
    sample.task_id = first_task_id_ + task;
    sample.attempt = attempt;
    sample.values._maximum = static_cast<std::uint32_t>(source.values.size());
    sample.values._length = static_cast<std::uint32_t>(source.values.size());
    sample.values._buffer = const_cast<double*>(source.values.data());
    sample.values._release = false;
    sample.seed = source.seed;
    const dds_return_t written = dds_write(worker.writer.get(), &sample);
    if (written != DDS_RETCODE_OK) {
      // A writer blocks only when the worker stopped acknowledging; its lease or the
      // timeout will settle what happened to it.
      spdlog::warn("run {}: sending task {} to worker {} failed: {}", run_id_, sample.task_id,
                   worker.id, dds_strretcode(written));
      worker.suspended = true;
      return false;
    }
    progress.sendings = attempt;
    if (!worker.owes_progress()) worker.last_progress = Clock::now();
    worker.inflight.push_back({sample.task_id, attempt, false});
    emit(DdsEventKind::task_sent, worker.id, sample.task_id, attempt, "");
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

  // A notice of an assignment no longer in flight (answered, abandoned, of a worker that
  // left) changes nothing: that assignment has been settled already.
  void handle_start_notice(const evocpg_dds_TaskStarted& sample) {
    const auto found = workers_.find(sample.worker_id);
    if (found == workers_.end()) return;
    for (Assignment& assignment : found->second.inflight) {
      if (assignment.task_id != sample.task_id || assignment.attempt != sample.attempt) continue;
      if (assignment.abandoned || assignment.started) return;
      assignment.started = true;
      emit(DdsEventKind::task_started, found->first, sample.task_id, sample.attempt, "");
      return;
    }
  }

  void handle_results() {
    take_all<evocpg_dds_Result>(
        result_reader_.get(), [&](const evocpg_dds_Result& sample, const dds_sample_info_t& info) {
          if (info.valid_data) handle_result(sample);
        });
  }

  void handle_result(const evocpg_dds_Result& sample) {
    const std::string worker_id = sample.worker_id;
    const auto drop = [&](const std::string& why) {
      spdlog::debug("run {}: dropped result of task {} attempt {} from {}: {}", run_id_,
                    sample.task_id, sample.attempt, worker_id, why);
      emit(DdsEventKind::result_dropped, worker_id, sample.task_id, sample.attempt, why);
    };
    const auto found = workers_.find(worker_id);
    if (found == workers_.end()) return drop("from a worker no longer in the run");
    RemoteWorker& worker = found->second;
    const auto assignment =
        std::find_if(worker.inflight.begin(), worker.inflight.end(), [&](const Assignment& a) {
          return a.task_id == sample.task_id && a.attempt == sample.attempt;
        });
    if (assignment == worker.inflight.end()) return drop("not an assignment in flight");
    const Assignment answered = *assignment;
    worker.inflight.erase(assignment);
    worker.last_progress = Clock::now();
    worker.suspended = false;
    if (answered.abandoned) return drop("late: the task was re-queued after a timeout");
    const std::size_t task = index_of(answered.task_id);
    TaskProgress& progress = progress_[task];
    if (progress.done) return drop("duplicate");
    try {
      results_[task] = to_task_result(sample);
    } catch (const std::invalid_argument& e) {
      requeue(task, worker_id, true, std::string("unreadable result: ") + e.what());
      return;
    }
    longest_evaluation_s_ = std::max(longest_evaluation_s_, sample.wall_time_s);
    evaluations_seen_ = true;
    progress.done = true;
    --remaining_;
    emit(DdsEventKind::result_accepted, worker_id, sample.task_id, sample.attempt, "");
  }

  // Only for assignments that are not abandoned: those always belong to the current batch.
  std::size_t index_of(std::uint64_t task_id) const {
    return static_cast<std::size_t>(task_id - first_task_id_);
  }

  // --- hung workers --------------------------------------------------------------------

  std::chrono::nanoseconds task_timeout() const {
    const double seconds =
        evaluations_seen_
            ? std::max(options_.timeout_min_s, options_.timeout_factor * longest_evaluation_s_)
            : options_.initial_timeout_s;
    return to_duration(seconds);
  }

  void handle_timeouts() {
    const auto now = Clock::now();
    const auto timeout = task_timeout();
    for (auto& [id, worker] : workers_) {
      if (!worker.owes_progress() || now - worker.last_progress < timeout) continue;
      const std::string why =
          fmt::format("no result for {:.3g} s (timeout {:.3g} s)",
                      std::chrono::duration<double>(now - worker.last_progress).count(),
                      std::chrono::duration<double>(timeout).count());
      spdlog::warn("run {}: worker {} looks hung: {}; re-queueing its tasks", run_id_, id, why);
      worker.suspended = true;
      emit(DdsEventKind::worker_timed_out, id, 0, 0, why);
      for (Assignment& assignment : worker.inflight) {
        if (assignment.abandoned) continue;
        assignment.abandoned = true;
        requeue(index_of(assignment.task_id), id, assignment.started, why);
      }
    }
  }

  std::chrono::nanoseconds time_to_next_deadline(Clock::time_point now) const {
    std::chrono::nanoseconds wait = std::chrono::seconds(1);
    const auto timeout = task_timeout();
    for (const auto& [id, worker] : workers_) {
      if (!worker.owes_progress()) continue;
      wait = std::min(wait, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                worker.last_progress + timeout - now));
    }
    return std::max(wait, std::chrono::nanoseconds(0));
  }

  void emit(DdsEventKind kind, const std::string& worker, std::uint64_t task_id,
            std::uint32_t attempt, const std::string& detail) const {
    if (options_.on_event)
      options_.on_event({kind, worker, task_id, attempt, detail, Clock::now()});
  }

  DdsEvaluatorOptions options_;
  double failure_fitness_;
  std::string run_id_;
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
  Entity started_condition_;
  Entity result_condition_;
  WaitSet waitset_;

  std::map<std::string, RemoteWorker> workers_;
  std::map<dds_instance_handle_t, std::string> worker_of_instance_;
  std::set<std::string> refused_;
  std::atomic<int> live_workers_{0};
  bool waited_for_min_workers_ = false;

  const std::vector<Task>* batch_ = nullptr;
  std::uint64_t first_task_id_ = 0;
  std::uint64_t next_task_id_ = 1;
  std::vector<TaskProgress> progress_;
  std::vector<TaskResult> results_;
  std::deque<std::size_t> queue_;
  std::size_t remaining_ = 0;
  double longest_evaluation_s_ = 0.0;
  bool evaluations_seen_ = false;
};

DdsEvaluator::DdsEvaluator(const config::Config& config, double failure_fitness,
                           DdsEvaluatorOptions options)
    : impl_(std::make_unique<Impl>(config, failure_fitness, std::move(options))) {}

DdsEvaluator::~DdsEvaluator() = default;

std::vector<TaskResult> DdsEvaluator::evaluate(const std::vector<Task>& tasks,
                                               const Cancellation& cancellation) {
  return impl_->evaluate(tasks, cancellation);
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
