#include "core/dds/dds_pool.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "core/dds/batch_accounting.hpp"
#include "core/dds/discovery_report.hpp"
#include "core/dds/protocol.hpp"
#include "core/dds/referee.hpp"
#include "core/dds/samples.hpp"
#include "core/dds/task_scheduler.hpp"
#include "core/dds/verification.hpp"
#include "core/dds/waitset.hpp"

namespace evocpg::dds {

namespace {

using Clock = std::chrono::steady_clock;

// A cancellation comes from a signal handler, which cannot wake a DDS waitset: the loops that
// wait look at it at least this often.
constexpr std::chrono::milliseconds cancellation_poll(100);

std::string random_id() {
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

// The transport side of a worker in the pool: where its tasks are written, and which runs
// it has joined. What it owes each run and may be sent is that run's scheduler's.
struct RemoteWorker {
  Entity publisher;  // in the worker's own partition; owns `writer`
  Entity writer;
  std::uint32_t slots = 1;
  bool matched = false;
  std::set<std::string> runs;
  // The participant that announced the worker. With DDS Security, whose participants are
  // authenticated, a start notice or result naming the worker counts only from it: another
  // worker of the CA cannot answer in its name.
  std::optional<dds_guid_t> participant;
};

bool same_guid(const dds_guid_t& a, const dds_guid_t& b) {
  return std::equal(std::begin(a.v), std::end(a.v), std::begin(b.v));
}

}  // namespace

class DdsPool::Impl {
 public:
  using OpenRun = DdsPool::OpenRun;

  explicit Impl(const DdsEvaluatorOptions& options)
      : options_(options),
        id_(random_id()),
        build_(build_id()),
        participant_(
            create_participant(options_.domain, options_.dds_config,
                               security_identity(options_.security, SecurityRole::master))),
        topics_(create_topics(participant_.participant.get())),
        announcement_publisher_(
            create_publisher(participant_.participant.get(), discovery_partition())),
        pool_writer_(create_state_writer(announcement_publisher_.get(), topics_.pool.get(),
                                         std::chrono::nanoseconds(0), true)),
        run_writer_(create_state_writer(announcement_publisher_.get(), topics_.announcement.get(),
                                        std::chrono::nanoseconds(0), true)),
        pool_subscriber_(create_subscriber(participant_.participant.get(), pool_partition(id_))),
        state_reader_(create_state_reader(pool_subscriber_.get(), topics_.worker_state.get())),
        started_reader_(create_queue_reader(pool_subscriber_.get(), topics_.task_started.get())),
        result_reader_(create_queue_reader(pool_subscriber_.get(), topics_.result.get())),
        state_condition_(dds_create_readcondition(state_reader_.get(), DDS_ANY_STATE),
                         "dds_create_readcondition"),
        wake_(participant_.participant.get()),
        waitset_(participant_.participant.get()) {
    // Start notices do not wake the master: each is taken before anything it can decide
    // (the result that follows it, the loss or the timeout of its worker) is handled, so
    // waking for it would only cost a second wake-up per task. Results come through the
    // listener below.
    waitset_.attach(state_condition_.get());
    waitset_.attach(wake_.get());
    // Results are taken on Cyclone's receive thread when it can (take_arrivals): through the
    // driving thread each would cost one more thread wake-up, on the path of every task.
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(
        listener, [](dds_entity_t, void* pool) { static_cast<Impl*>(pool)->take_arrivals(); });
    const dds_return_t listening = dds_set_listener(result_reader_.get(), listener);
    dds_delete_listener(listener);
    check(listening, "dds_set_listener");
    announcement_.pool_id = borrow(id_);
    announcement_.protocol_version = protocol_version;
    announcement_.build_id = borrow(build_);
    announcement_.lease_s = options_.lease_s;
    check(dds_write(pool_writer_.get(), &announcement_), "dds_write PoolAnnouncement");
    spdlog::info(
        "pool {}: announced on DDS domain {}{}", id_, options_.domain,
        options_.security.empty() ? "" : ", DDS Security of " + options_.security.string());
  }

  ~Impl() {
    {
      const std::lock_guard lock(mutex_);
      closing_ = true;
    }
    // Deleting the reader waits for a listener call in progress, after which none comes.
    result_reader_.reset();
    // Disposing tells every worker at once that the pool is gone; deleting the participant
    // (and the domain, if ours) then removes everything else.
    dds_dispose(pool_writer_.get(), &announcement_);
  }

  const std::string& id() const { return id_; }

  bool serves(const DdsEvaluatorOptions& options) const {
    return options.domain == options_.domain && options.dds_config == options_.dds_config &&
           options.security == options_.security && options.lease_s == options_.lease_s;
  }

  OpenRun open_run(const config::Config& config, double failure_fitness,
                   const DdsEvaluatorOptions& options) {
    if (options.verify > 0.0 && options.verifier == nullptr) {
      throw std::invalid_argument("evaluator.verify needs the run's objective in the master");
    }
    auto run = std::make_unique<Run>(*this, random_id(), failure_fitness, options);
    if (options.verify > 0.0) {
      run->referee = std::make_unique<Referee>(
          *options.verifier, [this, id = run->id](std::uint64_t task_id, TaskResult result) {
            take_master_result(id, task_id, std::move(result));
          });
    }
    run->yaml = config.to_yaml();
    run->hash = config.hash();
    run->announcement.run_id = borrow(run->id);
    run->announcement.pool_id = borrow(id_);
    run->announcement.config_yaml = borrow(run->yaml);
    run->announcement.config_hash = borrow(run->hash);
    OpenRun opened{run->id, run->live_workers};
    const std::lock_guard lock(mutex_);
    // In the table before any worker can answer the announcement.
    Run& added = *runs_.emplace(run->id, std::move(run)).first->second;
    check(dds_write(run_writer_.get(), &added.announcement), "dds_write RunAnnouncement");
    spdlog::info("run {}: announced in pool {} (config {})", added.id, id_, added.hash);
    return opened;
  }

  void close_run(const std::string& run_id) {
    std::unique_ptr<Run> closed;
    {
      const std::lock_guard lock(mutex_);
      const auto found = runs_.find(run_id);
      if (found == runs_.end()) return;
      dds_dispose(run_writer_.get(), &found->second->announcement);
      closed = std::move(found->second);
      runs_.erase(found);
    }
    // Outside the lock: its referee's thread may be waiting for it to deliver a result.
    closed.reset();
  }

  std::vector<TaskResult> evaluate(const std::string& run_id, const std::vector<Task>& tasks,
                                   const Cancellation& cancellation) {
    std::unique_lock lock(mutex_);
    Run& run = *runs_.at(run_id);
    run.batch = &tasks;
    run.accounting.start();
    std::vector<bool> verify(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      verify[i] = chosen_for_verification(tasks[i].seed, run.options.verify);
    }
    run.scheduler.start_batch(tasks.size(), std::move(verify));
    run.batch_number = ++batches_begun_;
    run.idle_since = Clock::now();
    if (!run.ready && !run.discovery_began) run.discovery_began = run.idle_since;
    // A run already driving the pool is woken to dispatch this batch too.
    if (driver_ != nullptr) wake_.trigger();
    while (run.scheduler.remaining() > 0) {
      deliver_events(run, lock);
      if (failure_) std::rethrow_exception(failure_);
      if (no_worker_found(run)) {
        // Nothing was sent: the run fails as it stands, every generation stored kept.
        run.scheduler.abandon_batch();
        run.batch = nullptr;
        deliver_events(run, lock);
        throw std::runtime_error(discovery_failure_message(discovery_facts(run)));
      }
      if (cancellation.cancelled()) {
        // Nothing more is sent. What the workers still compute for this batch is dropped as
        // late if it ever arrives, so a later batch starts clean; the workers themselves stop
        // once the run's announcement is disposed.
        run.scheduler.abandon_batch();
        if (run.referee) run.referee->abandon();
        run.batch = nullptr;
        deliver_events(run, lock);
        throw Cancelled();
      }
      if (driver_ == nullptr) {
        drive(run, lock, cancellation);
      } else {
        batch_done_.wait_for(lock, cancellation_poll);
      }
    }
    const auto collecting = Clock::now();
    std::vector<TaskResult> results = run.scheduler.take_results();
    run.batch = nullptr;
    run.accounting.add_collection(Clock::now() - collecting);
    run.last_stats = run.accounting.finish(results, run.scheduler.batch_counts());
    run.last_stats.quarantines = run.scheduler.batch_quarantines();
    deliver_events(run, lock);
    return results;
  }

  BatchStats last_batch_stats(const std::string& run_id) const {
    const std::lock_guard lock(mutex_);
    return runs_.at(run_id)->last_stats;
  }

 private:
  struct Run {
    Run(Impl& pool, std::string run_id, double failure_fitness, const DdsEvaluatorOptions& o)
        : id(std::move(run_id)),
          options(o),
          scheduler({.max_attempts = o.max_attempts,
                     .timeout_factor = o.timeout_factor,
                     .timeout_min_s = o.timeout_min_s,
                     .initial_timeout_s = o.initial_timeout_s,
                     .failure_fitness = failure_fitness,
                     .backups = o.backups,
                     .backup_after = o.backup_after,
                     // A crashed worker is known lost after its lease (and the next check).
                     .stall_min_s = 2.0 * pool.options_.lease_s},
                    id, [this, &pool](const DdsEvent& event) {
                      accounting.record(event);
                      pool.emit(*this, event);
                    }) {
      // A worker's slots are its own, whichever of the pool's runs holds them.
      scheduler.set_occupancy([&pool](const std::string& worker) {
        std::size_t taken = 0;
        for (const auto& [id, other] : pool.runs_) taken += other->scheduler.held_by(worker);
        return taken;
      });
    }

    std::string id;
    DdsEvaluatorOptions options;
    BatchAccounting accounting;  // before the scheduler, which reports to it
    TaskScheduler scheduler;
    std::string yaml;
    std::string hash;
    evocpg_dds_RunAnnouncement announcement{};
    const std::vector<Task>* batch = nullptr;
    std::uint64_t batch_number = 0;                    // when its batch began, over the pool's runs
    bool ready = false;                                // min_workers have been matched once
    std::optional<Clock::time_point> discovery_began;  // its first batch began, not ready
    Clock::time_point last_wait_report = Clock::now() - std::chrono::seconds(10);
    Clock::time_point idle_since;
    std::vector<DdsEvent> pending_events;  // for its own thread, which was not driving
    BatchStats last_stats;
    std::shared_ptr<std::atomic<int>> live_workers = std::make_shared<std::atomic<int>>(0);
    std::unique_ptr<Referee> referee;  // with evaluator.verify; last, so it stops first
  };

  // --- driving -------------------------------------------------------------------------

  // Until `run`'s batch is done, or cancelled (its caller handles that); then another
  // waiting run takes over.
  void drive(Run& run, std::unique_lock<std::mutex>& lock, const Cancellation& cancellation) {
    driver_ = &run;
    struct HandOver {
      Impl& pool;
      ~HandOver() {
        pool.driver_ = nullptr;
        pool.batch_done_.notify_all();
      }
    } hand_over{*this};
    try {
      int triggered = -1;  // nothing waited for yet: every worker's match is looked at
      while (run.scheduler.remaining() > 0 && !cancellation.cancelled() && !no_worker_found(run)) {
        const bool others_done = handle_everything(triggered);
        if (others_done) batch_done_.notify_all();
        if (run.scheduler.remaining() == 0) break;
        std::chrono::nanoseconds wait = cancellation_poll;
        const auto now = Clock::now();
        for (const auto& [id, each] : runs_) {
          if (each->scheduler.remaining() > 0) {
            wait = std::min(wait, each->scheduler.time_to_next_deadline(now));
          }
        }
        triggered_.resize(workers_.size() + 3);
        lock.unlock();
        triggered = waitset_.wait(wait, triggered_);
        if (woken(triggered)) wake_.reset();
        lock.lock();
      }
    } catch (...) {
      // A DDS call failed: every run of the pool fails with it.
      if (!lock.owns_lock()) lock.lock();
      failure_ = std::current_exception();
      throw;
    }
  }

  // Whether the run's first batch has waited its discovery timeout without a worker.
  bool no_worker_found(const Run& run) const {
    if (run.ready || !run.discovery_began || run.options.discovery_timeout_s <= 0.0) return false;
    if (run.scheduler.matched_workers() > 0) return false;
    return Clock::now() - *run.discovery_began >=
           std::chrono::duration<double>(run.options.discovery_timeout_s);
  }

  DiscoveryFacts discovery_facts(const Run& run) const {
    DiscoveryFacts facts;
    facts.domain = options_.domain;
    facts.dds_config = options_.dds_config;
    facts.security = options_.security;
    facts.timeout_s = run.options.discovery_timeout_s;
    for (const auto& [id, why] : refused_) facts.refused.push_back(why);
    for (const auto& [id, worker] : workers_) {
      if (!worker.runs.contains(run.id)) ++facts.in_pool_not_joined;
    }
    return facts;
  }

  // Whether the wake-up condition is among what the last wait returned (when more triggered
  // than were returned, it may be).
  bool woken(int triggered) const {
    if (static_cast<std::size_t>(triggered) > triggered_.size()) return true;
    const auto wake = static_cast<dds_attach_t>(wake_.get());
    return std::find(triggered_.begin(), triggered_.begin() + triggered, wake) !=
           triggered_.begin() + triggered;
  }

  // Takes what arrived, expires and dispatches for every run. `triggered`: what the last
  // wait returned, -1 when there was none. Returns whether a batch finished whose run is
  // not driving.
  bool handle_everything(int triggered) {
    // Start notices and results before worker losses: what a lost worker said before it
    // went decides which of its tasks it had started.
    handle_master_results();
    handle_unverified();
    handle_start_notices(Thread::driving);
    handle_results(Thread::driving);
    handle_states();
    if (triggered < 0 || static_cast<std::size_t>(triggered) > triggered_.size()) {
      refresh_matches();
    } else {
      refresh_triggered_matches(static_cast<std::size_t>(triggered));
    }
    const auto now = Clock::now();
    for (auto& [id, run] : runs_) run->scheduler.expire(now);
    return dispatch_batches(now);
  }

  // On Cyclone's receive thread, when results arrive: what the driving thread would do with
  // them. When it is at work already, or a run wants events (which belong on the run's own
  // thread), the driver is woken to do it instead: the listener never waits for it, nor it
  // for the listener. Between batches the results wait in the reader for the next driver.
  void take_arrivals() noexcept {
    try {
      std::unique_lock lock(mutex_, std::try_to_lock);
      if (!lock.owns_lock()) {
        wake_.trigger();  // someone is at work: the driver looks once more
        return;
      }
      if (closing_ || driver_ == nullptr || failure_) return;
      for (const auto& [id, run] : runs_) {
        if (run->options.on_event) {
          wake_.trigger();
          return;
        }
      }
      handle_start_notices(Thread::receiving);
      handle_results(Thread::receiving);
      // What came from writers not seen before waits for the driver, which can look them up.
      if (!unverified_.empty()) wake_.trigger();
      const bool others_done = dispatch_batches(Clock::now());
      if (driver_->scheduler.remaining() == 0) wake_.trigger();
      lock.unlock();
      if (others_done) batch_done_.notify_all();
    } catch (...) {
      // The driving thread meets the same failure at its next DDS call.
      spdlog::warn("pool {}: taking results on the receive thread failed", id_);
    }
  }

  // Dispatches the runs' batches and returns whether a batch finished whose run is not
  // driving.
  bool dispatch_batches(Clock::time_point now) {
    std::vector<Run*> batches;
    for (auto& [id, run] : runs_) {
      if (run->scheduler.remaining() > 0 && admit(*run, now)) batches.push_back(run.get());
    }
    // The oldest batch first: generations finish in the order they began.
    std::sort(batches.begin(), batches.end(),
              [](const Run* a, const Run* b) { return a->batch_number < b->batch_number; });
    for (Run* run : batches) {
      dispatch(*run, [&](auto send, auto at) { run->scheduler.dispatch_queued(send, at); });
    }
    for (Run* run : batches) {
      dispatch(*run, [&](auto send, auto at) { run->scheduler.dispatch_backups(send, at); });
    }
    for (Run* run : batches) {
      for (const MasterCheck& check : run->scheduler.take_master_checks()) {
        run->referee->submit(check.task_id, (*run->batch)[check.task]);
      }
    }
    bool others_done = false;
    for (auto& [id, run] : runs_) {
      run->live_workers->store(run->scheduler.workers());
      others_done |=
          run.get() != driver_ && run->batch != nullptr && run->scheduler.remaining() == 0;
    }
    return others_done;
  }

  // Whether the run's batch may be dispatched: its first waits for min_workers.
  bool admit(Run& run, Clock::time_point now) {
    if (!run.ready) {
      const int matched = run.scheduler.matched_workers();
      run.ready = matched >= run.options.min_workers;
      if (!run.ready && now - run.last_wait_report > std::chrono::seconds(5)) {
        spdlog::info("run {}: waiting for {} DDS workers on domain {} ({} ready)", run.id,
                     run.options.min_workers, options_.domain, matched);
        run.last_wait_report = now;
      }
      if (!run.ready) return false;
    }
    if (run.scheduler.workers() == 0 && now - run.idle_since > std::chrono::seconds(5)) {
      spdlog::warn("run {}: no workers; {} tasks of the generation are waiting", run.id,
                   run.scheduler.remaining());
      run.idle_since = now;
    }
    return true;
  }

  // Events of the driving run are delivered at once (tests react to them); the others wait
  // for their own thread.
  void emit(Run& run, const DdsEvent& event) {
    if (!run.options.on_event) return;
    if (&run == driver_) {
      run.options.on_event(event);
    } else {
      run.pending_events.push_back(event);
    }
  }

  void deliver_events(Run& run, std::unique_lock<std::mutex>& lock) {
    if (run.pending_events.empty()) return;
    std::vector<DdsEvent> events = std::move(run.pending_events);
    run.pending_events.clear();
    lock.unlock();
    for (const DdsEvent& event : events) run.options.on_event(event);
    lock.lock();
  }

  // Events of the transport (joins and refusals); the schedulers report the rest.
  void emit_transport(Run& run, DdsEventKind kind, const std::string& worker,
                      const std::string& detail) {
    emit(run, {kind, worker, 0, 0, detail, Clock::now()});
  }

  // On the referee's thread: what the master computed to verify a result. The driver takes
  // it, so that what it causes (a quarantine, tasks re-queued) happens on a run's own thread
  // like everything else the schedulers do.
  void take_master_result(const std::string& run_id, std::uint64_t task_id, TaskResult result) {
    {
      const std::lock_guard lock(mutex_);
      if (closing_) return;
      master_results_.push_back({run_id, task_id, std::move(result)});
    }
    wake_.trigger();
  }

  void handle_master_results() {
    for (MasterResult& computed : std::exchange(master_results_, {})) {
      if (Run* run = run_named(computed.run_id)) {
        run->scheduler.master_result(computed.task_id, std::move(computed.result), Clock::now());
      }
    }
  }

  // --- workers joining and leaving -------------------------------------------------------

  void handle_states() {
    take_all<evocpg_dds_WorkerState>(state_reader_.get(), [&](const evocpg_dds_WorkerState& state,
                                                              const dds_sample_info_t& info) {
      if (info.instance_state == DDS_IST_ALIVE) {
        if (info.valid_data) update(state, info.instance_handle, info.publication_handle);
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

  void update(const evocpg_dds_WorkerState& state, dds_instance_handle_t instance,
              dds_instance_handle_t publication) {
    const std::string id = state.worker_id;
    auto found = workers_.find(id);
    if (found == workers_.end()) {
      if (!admit_worker(state, instance, publication)) return;
      found = workers_.find(id);
    } else if (!sent_by(found->second, state_reader_.get(), publication)) {
      spdlog::warn("pool {}: ignoring a state of worker {} written by another participant", id_,
                   id);
      return;
    }
    RemoteWorker& worker = found->second;
    std::set<std::string> listed;
    for (std::uint32_t i = 0; i < state.runs._length; ++i) listed.insert(state.runs._buffer[i]);
    for (auto& [run_id, run] : runs_) {
      const bool joined = run->scheduler.has_worker(id);
      if (run->scheduler.quarantined(id)) continue;
      if (listed.contains(run_id) && !joined) {
        spdlog::info("run {}: worker {} joined ({}, pid {}, {} slots)", run_id, id, state.host,
                     state.pid, worker.slots);
        run->scheduler.join(id, worker.slots, Clock::now());
        run->scheduler.set_matched(id, worker.matched, Clock::now());
        emit_transport(*run, DdsEventKind::worker_joined, id, state.host);
      } else if (!listed.contains(run_id) && joined) {
        run->scheduler.remove(id, DdsEventKind::worker_left, "left the run", Clock::now());
      }
    }
    worker.runs = std::move(listed);
  }

  // A worker new to the pool: its task writer, once it is known to compute as we do.
  bool admit_worker(const evocpg_dds_WorkerState& state, dds_instance_handle_t instance,
                    dds_instance_handle_t publication) {
    const std::string id = state.worker_id;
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
      const std::string described =
          fmt::format("{} ({}, pid {}): {}", id, state.host, state.pid, refusal);
      if (refused_.emplace(id, described).second) {
        spdlog::warn("pool {}: refusing worker {} ({}, pid {}): {}", id_, id, state.host, state.pid,
                     refusal);
        for (auto& [run_id, run] : runs_) {
          emit_transport(*run, DdsEventKind::worker_refused, id, refusal);
        }
      }
      return false;
    }
    RemoteWorker worker;
    worker.slots = state.slots;
    if (!options_.security.empty())
      worker.participant = participant_of(state_reader_.get(), publication);
    worker.publisher = create_publisher(participant_.participant.get(), worker_partition(id_, id));
    worker.writer = create_queue_writer(worker.publisher.get(), topics_.task.get());
    check(dds_set_status_mask(worker.writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
          "dds_set_status_mask");
    waitset_.attach(worker.writer.get());
    worker_of_instance_[instance] = id;
    const dds_entity_t writer = worker.writer.get();
    workers_.emplace(id, std::move(worker));
    // A match made before the writer was attached may not wake the waitset again.
    refresh_match(id, writer);
    return true;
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
    RemoteWorker& worker = workers_.at(id);
    worker.matched = status.current_count > 0 && matched_by_its_participant(worker, status);
    for (auto& [run_id, run] : runs_) {
      if (run->scheduler.has_worker(id))
        run->scheduler.set_matched(id, worker.matched, Clock::now());
    }
  }

  // Whether the worker's own task reader is among those the writer matched. Another worker of
  // the CA may read its partition too (its permissions allow every worker's), and tasks
  // sent once that one matched would reach it and not the worker.
  bool matched_by_its_participant(const RemoteWorker& worker,
                                  const dds_publication_matched_status_t& status) {
    if (!worker.participant) return true;
    std::vector<dds_instance_handle_t> readers(status.current_count + 8);
    const dds_return_t count =
        check(dds_get_matched_subscriptions(worker.writer.get(), readers.data(), readers.size()),
              "dds_get_matched_subscriptions");
    const auto listed = std::min(static_cast<std::size_t>(count), readers.size());
    for (std::size_t i = 0; i < listed; ++i) {
      dds_builtintopic_endpoint_t* reader =
          dds_get_matched_subscription_data(worker.writer.get(), readers[i]);
      if (reader == nullptr) continue;
      const bool its_own = same_guid(reader->participant_key, *worker.participant);
      dds_builtintopic_free_endpoint(reader);
      if (its_own) return true;
    }
    return false;
  }

  // The participant of a writer `reader` has matched, once per writer.
  std::optional<dds_guid_t> participant_of(dds_entity_t reader, dds_instance_handle_t writer) {
    if (const auto known = participant_of_writer_.find(writer);
        known != participant_of_writer_.end()) {
      return known->second;
    }
    dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, writer);
    if (endpoint == nullptr) return std::nullopt;
    const dds_guid_t participant = endpoint->participant_key;
    dds_builtintopic_free_endpoint(endpoint);
    participant_of_writer_.emplace(writer, participant);
    return participant;
  }

  // Whether a sample `reader` took from `writer` comes from the participant that announced
  // `worker`; always without DDS Security, where nobody is authenticated. Only a driving
  // thread may ask Cyclone for a writer it has not seen: its receive thread, delivering the
  // sample, holds locks that the lookup would take in another order.
  enum class Thread { driving, receiving };
  enum class Authorship { genuine, forged, unknown };
  Authorship authorship(const RemoteWorker& worker, dds_entity_t reader,
                        dds_instance_handle_t writer, Thread thread) {
    if (!worker.participant) return Authorship::genuine;
    std::optional<dds_guid_t> participant;
    if (const auto known = participant_of_writer_.find(writer);
        known != participant_of_writer_.end()) {
      participant = known->second;
    } else if (thread == Thread::receiving) {
      return Authorship::unknown;
    } else {
      participant = participant_of(reader, writer);
    }
    return participant && same_guid(*participant, *worker.participant) ? Authorship::genuine
                                                                       : Authorship::forged;
  }

  bool sent_by(const RemoteWorker& worker, dds_entity_t reader, dds_instance_handle_t writer) {
    return authorship(worker, reader, writer, Thread::driving) == Authorship::genuine;
  }

  // Of a start notice or result naming `worker_id`, from `writer`: a worker of the CA posing
  // as another is dropped. A name the pool does not know is left to the schedulers.
  Authorship authorship_of(const char* worker_id, dds_entity_t reader, dds_instance_handle_t writer,
                           Thread thread) {
    const auto worker = workers_.find(worker_id);
    if (worker == workers_.end()) return Authorship::genuine;
    const Authorship verdict = authorship(worker->second, reader, writer, thread);
    if (verdict == Authorship::forged) {
      spdlog::warn(
          "pool {}: dropping a sample in the name of worker {} written by another participant", id_,
          worker_id);
    }
    return verdict;
  }

  void remove_worker(const std::string& id, DdsEventKind why, const std::string& detail) {
    const auto found = workers_.find(id);
    if (found == workers_.end()) return;
    for (auto& [run_id, run] : runs_) {
      if (run->scheduler.has_worker(id)) run->scheduler.remove(id, why, detail, Clock::now());
    }
    waitset_.detach(found->second.writer.get());
    workers_.erase(found);
    std::erase_if(worker_of_instance_, [&](const auto& entry) { return entry.second == id; });
  }

  // --- tasks ---------------------------------------------------------------------------

  template <class Dispatcher>
  void dispatch(Run& run, Dispatcher&& dispatcher) {
    const auto start = Clock::now();
    dispatcher([&](const Dispatch& sending) { return send(run, sending); }, start);
    run.accounting.add_dispatch(Clock::now() - start);
  }

  bool send(const Run& run, const Dispatch& sending) {
    const Task& source = (*run.batch)[sending.task];
    RemoteWorker& worker = workers_.at(sending.worker);
    evocpg_dds_Task sample{};
    sample.worker_id = borrow(sending.worker);
    sample.run_id = borrow(run.id);
    sample.task_id = sending.task_id;
    sample.attempt = sending.attempt;
    sample.values._maximum = static_cast<std::uint32_t>(source.values.size());
    sample.values._length = static_cast<std::uint32_t>(source.values.size());
    sample.values._buffer = const_cast<double*>(source.values.data());
    sample.values._release = false;
    sample.seed = source.seed;
    sample.generation = source.generation;
    sample.part = source.part;
    const dds_return_t written = dds_write(worker.writer.get(), &sample);
    if (written != DDS_RETCODE_OK) {
      spdlog::warn("run {}: sending task {} to worker {} failed: {}", run.id, sample.task_id,
                   sending.worker, dds_strretcode(written));
      return false;
    }
    return true;
  }

  // --- start notices and results ---------------------------------------------------------

  // Of a run this pool still has; what comes for a closed run is only late.
  Run* run_named(std::string_view run_id) {
    const auto found = runs_.find(run_id);
    return found == runs_.end() ? nullptr : found->second.get();
  }

  // A start notice or result as the master acts on it, decoded from its sample.
  struct Arrival {
    bool is_result = false;
    std::string worker_id;
    std::string run_id;
    std::uint64_t task_id = 0;
    std::uint32_t attempt = 0;
    TaskResult result;
    std::string unreadable;  // why the result could not be decoded
    dds_entity_t reader = 0;
    dds_instance_handle_t writer = 0;
    Clock::time_point taken;  // since when the master is at it
  };

  template <class Sample>
  static Arrival arrival_of(const Sample& sample, dds_entity_t reader,
                            const dds_sample_info_t& info) {
    Arrival arrival;
    arrival.worker_id = sample.worker_id;
    arrival.run_id = sample.run_id;
    arrival.task_id = sample.task_id;
    arrival.attempt = sample.attempt;
    arrival.reader = reader;
    arrival.writer = info.publication_handle;
    arrival.taken = Clock::now();
    return arrival;
  }

  void handle_start_notices(Thread thread) {
    take_all<evocpg_dds_TaskStarted>(
        started_reader_.get(),
        [&](const evocpg_dds_TaskStarted& sample, const dds_sample_info_t& info) {
          if (!info.valid_data) return;
          Arrival arrival = arrival_of(sample, started_reader_.get(), info);
          arrive(std::move(arrival), thread);
        });
  }

  void handle_results(Thread thread) {
    take_all<evocpg_dds_Result>(
        result_reader_.get(), [&](const evocpg_dds_Result& sample, const dds_sample_info_t& info) {
          if (!info.valid_data) return;
          Arrival arrival = arrival_of(sample, result_reader_.get(), info);
          arrival.is_result = true;
          try {
            arrival.result = to_task_result(sample);
          } catch (const std::invalid_argument& e) {
            arrival.unreadable = e.what();
          }
          arrive(std::move(arrival), thread);
        });
  }

  // Those the receive thread took from writers it could not look up, in arrival order.
  void handle_unverified() {
    std::vector<Arrival> arrivals = std::exchange(unverified_, {});
    for (Arrival& arrival : arrivals) {
      arrival.taken = Clock::now();
      arrive(std::move(arrival), Thread::driving);
    }
  }

  void arrive(Arrival arrival, Thread thread) {
    switch (authorship_of(arrival.worker_id.c_str(), arrival.reader, arrival.writer, thread)) {
      case Authorship::forged:
        return;
      case Authorship::unknown:
        unverified_.push_back(std::move(arrival));
        return;
      case Authorship::genuine:
        break;
    }
    Run* run = run_named(arrival.run_id);
    if (run == nullptr) return;
    const auto now = Clock::now();
    if (!arrival.is_result) {
      run->scheduler.started(arrival.worker_id, arrival.task_id, arrival.attempt, now);
    } else if (!arrival.unreadable.empty()) {
      run->scheduler.unreadable_result(arrival.worker_id, arrival.task_id, arrival.attempt,
                                       arrival.unreadable, now);
    } else {
      run->scheduler.result(arrival.worker_id, arrival.task_id, arrival.attempt,
                            std::move(arrival.result), now);
      run->accounting.add_collection(Clock::now() - arrival.taken);
    }
  }

  DdsEvaluatorOptions options_;
  std::string id_;
  std::string build_;
  evocpg_dds_PoolAnnouncement announcement_{};

  DomainParticipant participant_;
  Topics topics_;
  Entity announcement_publisher_;
  Entity pool_writer_;
  Entity run_writer_;
  Entity pool_subscriber_;
  Entity state_reader_;
  Entity started_reader_;
  Entity result_reader_;
  Entity state_condition_;
  GuardCondition wake_;
  WaitSet waitset_;

  mutable std::mutex mutex_;
  std::condition_variable batch_done_;  // a batch finished, or the driver handed over
  const Run* driver_ = nullptr;
  bool closing_ = false;
  std::exception_ptr failure_;
  std::map<std::string, std::unique_ptr<Run>, std::less<>> runs_;  // by run id
  std::uint64_t batches_begun_ = 0;
  std::map<std::string, RemoteWorker> workers_;
  std::vector<dds_attach_t> triggered_;  // what the last wait woke for
  std::map<dds_instance_handle_t, std::string> worker_of_instance_;
  std::map<dds_instance_handle_t, dds_guid_t> participant_of_writer_;
  std::vector<Arrival> unverified_;
  struct MasterResult {
    std::string run_id;
    std::uint64_t task_id = 0;
    TaskResult result;
  };
  std::vector<MasterResult> master_results_;    // from the referees, for the driver
  std::map<std::string, std::string> refused_;  // worker id -> who it is and why
};

DdsPool::DdsPool(const DdsEvaluatorOptions& options) : impl_(std::make_unique<Impl>(options)) {}

DdsPool::~DdsPool() = default;

const std::string& DdsPool::id() const {
  return impl_->id();
}

bool DdsPool::serves(const DdsEvaluatorOptions& options) const {
  return impl_->serves(options);
}

DdsPool::OpenRun DdsPool::open_run(const config::Config& config, double failure_fitness,
                                   const DdsEvaluatorOptions& options) {
  return impl_->open_run(config, failure_fitness, options);
}

void DdsPool::close_run(const std::string& run_id) {
  impl_->close_run(run_id);
}

std::vector<TaskResult> DdsPool::evaluate(const std::string& run_id, const std::vector<Task>& tasks,
                                          const Cancellation& cancellation) {
  return impl_->evaluate(run_id, tasks, cancellation);
}

BatchStats DdsPool::last_batch_stats(const std::string& run_id) const {
  return impl_->last_batch_stats(run_id);
}

}  // namespace evocpg::dds
