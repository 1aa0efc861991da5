#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/json/json_number.hpp"
#include "experiments/cli/commands.hpp"
#include "run/progress.hpp"
#include "run/run_status.hpp"
#include "run/stop_signal.hpp"
#include "run/sweep.hpp"

namespace evocpg::cli {

namespace {

nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? json_number(*value) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const RunStatus& run) {
  nlohmann::json json = {{"directory", run.directory.string()},
                         {"state", run.state},
                         {"generations", run.generations},
                         {"planned_generations", run.planned_generations},
                         {"best_fitness", optional_number(run.best_fitness)},
                         {"evaluations", run.evaluations},
                         {"evaluations_per_s", json_number(run.evaluations_per_s)},
                         {"eta_s", json_number(run.eta_s)},
                         {"workers_seen", run.workers_seen ? nlohmann::json(*run.workers_seen)
                                                           : nlohmann::json(nullptr)}};
  // Only when there are any, like `show --json`.
  if (!run.quarantined.empty()) json["quarantined"] = run.quarantined;
  return json;
}

nlohmann::json to_json(const SweepStatus& sweep) {
  nlohmann::json points = nlohmann::json::array();
  for (const RunStatus& point : sweep.points) {
    nlohmann::json json = to_json(point);
    json["name"] = sweep_point_name(point.swept_values);
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [path, value] : point.swept_values) values[path] = value;
    json["values"] = values;
    points.push_back(json);
  }
  return {{"kind", "sweep"},
          {"directory", sweep.directory.string()},
          {"state", sweep.state},
          {"eta_s", json_number(sweep.eta_s)},
          {"points", points}};
}

std::string of_total(const RunStatus& run) {
  return run.planned_generations > 0
             ? fmt::format("{} of {}", run.generations, run.planned_generations)
             : fmt::format("{} of ?", run.generations);
}

// No time left is shown for what no longer runs.
std::string eta_text(const std::string& state, double eta_s) {
  return state == "running" || state == "finished" ? format_duration(eta_s) : "-";
}

std::string best_text(const RunStatus& run) {
  return run.best_fitness ? fmt::format("{:.10g}", *run.best_fitness) : "-";
}

std::string text_of(const RunStatus& run) {
  std::string text = fmt::format("run          {}\nstate        {}\ngenerations  {}\n",
                                 run.directory.string(), run.state, of_total(run));
  text += fmt::format("best         {}\n", best_text(run));
  text += fmt::format("evaluations  {}", run.evaluations);
  if (std::isfinite(run.evaluations_per_s))
    text += fmt::format(" ({:.1f}/s)", run.evaluations_per_s);
  text += fmt::format("\nETA          {}\n", eta_text(run.state, run.eta_s));
  if (run.workers_seen) {
    text += fmt::format("workers      {} in the last generation\n", *run.workers_seen);
  }
  for (const std::string& worker : run.quarantined) {
    text += fmt::format("quarantined  {}\n", worker);
  }
  return text;
}

std::string text_of(const SweepStatus& sweep) {
  std::string text =
      fmt::format("sweep        {}\nstate        {}\nETA          {}\n", sweep.directory.string(),
                  sweep.state, eta_text(sweep.state, sweep.eta_s));
  std::size_t width = 5;
  for (const RunStatus& point : sweep.points) {
    width = std::max(width, sweep_point_name(point.swept_values).size());
  }
  text += fmt::format("{:<{}}  {:<12} {:<14} {:<18} {}\n", "point", width, "state", "generations",
                      "best", "run");
  for (const RunStatus& point : sweep.points) {
    text += fmt::format("{:<{}}  {:<12} {:<14} {:<18} {}\n", sweep_point_name(point.swept_values),
                        width, point.state, point.state == "pending" ? "-" : of_total(point),
                        best_text(point), point.directory.string());
  }
  return text;
}

// One look at the directory: what to print, and whether something still runs there.
struct Snapshot {
  std::string text;
  bool running = false;
};

Snapshot look_at(const StatusArgs& args) {
  if (is_sweep_directory(args.directory)) {
    const SweepStatus sweep = read_sweep_status(args.directory);
    return {args.json ? to_json(sweep).dump() + "\n" : text_of(sweep), sweep.state == "running"};
  }
  const RunStatus run = read_run_status(args.directory);
  nlohmann::json json = to_json(run);
  json["kind"] = "run";
  return {args.json ? json.dump() + "\n" : text_of(run), run.state == "running"};
}

}  // namespace

void add_status(CLI::App& app, StatusArgs& args) {
  CLI::App* command = app.add_subcommand(
      "status", "Progress of a run or sweep directory: state, generations, best, rate, ETA");
  command->add_option("directory", args.directory, "Run or sweep directory")->required();
  command->add_flag("--json", args.json, "Print one JSON object (one per line with --watch)");
  command->add_flag("--watch", args.watch,
                    "Refresh until the run or sweep no longer runs, or Ctrl-C");
  command->add_option("--interval", args.interval_s, "Seconds between refreshes of --watch")
      ->check(CLI::Range(0.05, 3600.0));
}

int status_command(const StatusArgs& args) {
  if (args.watch) install_stop_handlers();
  // In place only on a terminal; a pipe gets each look after the previous one.
  const bool in_place = args.watch && !args.json && ::isatty(STDOUT_FILENO) == 1;
  int shown_lines = 0;
  for (;;) {
    const Snapshot snapshot = look_at(args);
    if (in_place && shown_lines > 0) fmt::print("\x1b[{}F\x1b[J", shown_lines);
    fmt::print("{}", snapshot.text);
    std::fflush(stdout);
    shown_lines = static_cast<int>(std::count(snapshot.text.begin(), snapshot.text.end(), '\n'));
    if (!args.watch || !snapshot.running || !wait_unless_stopped(args.interval_s)) return 0;
  }
}

}  // namespace evocpg::cli
