#include "tests/core/dds/churn.hpp"

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

}  // namespace

milliseconds ChurnSchedule::length() const {
  milliseconds end{0};
  for (const ChurnEvent& event : events) {
    end = std::max(
        end, event.at + (event.kind == ChurnEvent::Kind::stop ? stop_length : milliseconds(0)));
  }
  return end;
}

std::string ChurnSchedule::describe() const {
  std::ostringstream out;
  out << "churn schedule of seed " << seed << ", " << events.size() << " events over "
      << length().count() << " ms:\n";
  for (const ChurnEvent& event : events) {
    out << "  " << event.at.count() << " ms: "
        << (event.kind == ChurnEvent::Kind::kill
                ? "SIGKILL worker "
                : "SIGSTOP for " + std::to_string(stop_length.count()) + " ms worker ")
        << event.worker << "\n";
  }
  return out.str();
}

ChurnShape paced_to(ChurnShape shape, milliseconds evaluation_time, double max_catch_chance) {
  const double mean_gap = static_cast<double>((shape.min_gap + shape.max_gap).count()) / 2.0;
  // Kills fall on the workers in turn, so each worker is killed once per `workers` gaps.
  const double between_kills_of_a_worker = mean_gap * static_cast<double>(shape.workers);
  const double needed = static_cast<double>(evaluation_time.count()) / max_catch_chance;
  const double stretch = std::max(1.0, needed / between_kills_of_a_worker);
  const auto stretched = [&](milliseconds gap) {
    return milliseconds(static_cast<long>(std::ceil(static_cast<double>(gap.count()) * stretch)));
  };
  shape.min_gap = stretched(shape.min_gap);
  shape.max_gap = stretched(shape.max_gap);
  return shape;
}

milliseconds evaluation_time(milliseconds between_generations, long generations_apart,
                             long candidates, std::size_t workers) {
  const long rounds = (candidates + static_cast<long>(workers) - 1) / static_cast<long>(workers);
  return milliseconds((between_generations.count() + generations_apart * rounds - 1) /
                      (generations_apart * rounds));
}

ChurnSchedule make_churn_schedule(unsigned seed, const ChurnShape& shape) {
  if (shape.workers < 2) throw std::invalid_argument("churn needs at least two workers");
  std::mt19937 random(seed);
  std::uniform_int_distribution<long> gap(shape.min_gap.count(), shape.max_gap.count());
  // The stops fall in the first half, so a run that outlasts half the schedule has them.
  std::vector<std::size_t> order(std::max<std::size_t>(shape.events / 2, shape.stops));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), random);
  order.resize(std::min(shape.stops, order.size()));

  ChurnSchedule schedule;
  schedule.seed = seed;
  schedule.stop_length = shape.stop_length;
  milliseconds at{0};
  for (std::size_t i = 0; i < shape.events; ++i) {
    at += milliseconds(gap(random));
    std::vector<std::size_t> running;
    for (std::size_t w = 0; w < shape.workers; ++w) {
      const bool stopped =
          std::any_of(schedule.events.begin(), schedule.events.end(), [&](const ChurnEvent& e) {
            return e.kind == ChurnEvent::Kind::stop && e.worker == w &&
                   at < e.at + shape.stop_length;
          });
      if (!stopped) running.push_back(w);
    }
    std::uniform_int_distribution<std::size_t> pick(0, running.size() - 1);
    const bool stop = std::find(order.begin(), order.end(), i) != order.end();
    schedule.events.push_back(
        {at, stop ? ChurnEvent::Kind::stop : ChurnEvent::Kind::kill, running[pick(random)]});
  }
  return schedule;
}

std::string differences_from_reference(const nlohmann::json& actual, ChildProcess& reference,
                                       const std::filesystem::path& reference_log,
                                       const std::filesystem::path& reference_directory,
                                       long generations, std::chrono::milliseconds timeout) {
  if (actual.empty()) return "no generation was committed";
  const bool reached =
      wait_for_text(reference_log, progress_line(actual.size() - 1, generations), timeout);
  reference.signal(SIGKILL);
  reference.wait();
  if (!reached) {
    return "the local run did not reach generation " + std::to_string(actual.size() - 1);
  }
  const nlohmann::json expected = run_history(reference_directory);
  if (expected.size() < actual.size()) return "the local run holds fewer generations";
  for (std::size_t g = 0; g < actual.size(); ++g) {
    if (actual[g] != expected[g]) {
      return "generation " + std::to_string(g) + " differs from the local run's:\n" +
             generation_differences(expected[g], actual[g]);
    }
  }
  return "";
}

long environment_integer(const char* name, long fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0') throw std::invalid_argument(std::string(name) + " is not an integer: " + text);
  return value;
}

unsigned churn_seed() {
  const long seed = environment_integer("EVOCPG_CHURN_SEED", -1);
  if (seed >= 0) return static_cast<unsigned>(seed);
  std::random_device entropy;
  return entropy();
}

WorkerPool::WorkerPool(int domain, std::filesystem::path logs, std::size_t size)
    : domain_(domain), logs_(std::move(logs)), workers_(size), stopped_(size, false) {
  for (std::size_t slot = 0; slot < size; ++slot) workers_[slot].emplace(start(slot));
}

ChildProcess WorkerPool::start(std::size_t slot) {
  const std::string name = "worker" + std::to_string(slot) + "-" + std::to_string(started_++);
  return start_worker(domain_, logs_ / (name + ".log"));
}

void WorkerPool::kill_and_replace(std::size_t slot) {
  workers_[slot]->signal(SIGKILL);
  workers_[slot]->wait();
  stopped_[slot] = false;
  workers_[slot].emplace(start(slot));
}

void WorkerPool::stop(std::size_t slot) {
  workers_[slot]->signal(SIGSTOP);
  stopped_[slot] = true;
}

void WorkerPool::resume(std::size_t slot) {
  workers_[slot]->signal(SIGCONT);
  stopped_[slot] = false;
}

void WorkerPool::resume_all() {
  for (std::size_t slot = 0; slot < workers_.size(); ++slot) {
    if (stopped_[slot]) resume(slot);
  }
}

ChurnPlayed play_churn(const ChurnSchedule& schedule, WorkerPool& pool, ChildProcess& process) {
  struct Action {
    milliseconds at;
    const ChurnEvent* event;  // null: the end of a stop
    std::size_t worker;
  };
  std::vector<Action> actions;
  for (const ChurnEvent& event : schedule.events) {
    actions.push_back({event.at, &event, event.worker});
    if (event.kind == ChurnEvent::Kind::stop) {
      actions.push_back({event.at + schedule.stop_length, nullptr, event.worker});
    }
  }
  std::stable_sort(actions.begin(), actions.end(),
                   [](const Action& a, const Action& b) { return a.at < b.at; });
  ChurnPlayed played;
  const auto start = Clock::now();
  for (const Action& action : actions) {
    const auto wait = std::chrono::duration_cast<milliseconds>(start + action.at - Clock::now());
    // Waiting on the process, not sleeping: its exit ends the churn at once.
    played.exit_status = process.wait_for(std::max(wait, milliseconds(0)));
    if (played.exit_status) break;
    if (action.event == nullptr) {
      pool.resume(action.worker);
      continue;
    }
    if (action.event->kind == ChurnEvent::Kind::kill) {
      pool.kill_and_replace(action.worker);
    } else {
      pool.stop(action.worker);
    }
    ++played.events;
  }
  pool.resume_all();
  return played;
}

}  // namespace evocpg::testing
