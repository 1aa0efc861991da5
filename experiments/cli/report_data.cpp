#include "experiments/cli/report_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>

#include "core/json/json_number.hpp"
#include "core/store/run_lock.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/history_tables.hpp"
#include "run/run_status.hpp"
#include "run/sweep.hpp"
#include "run/walk_trace_files.hpp"

namespace evocpg::cli {

namespace fs = std::filesystem;

namespace {

const char* const kExperimentSummary = "summary.json";

nlohmann::json read_experiment_summary(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read " + file.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw UsageError(file.string() + ": not a summary written by evocpg experiment (" +
                     error.what() + ")");
  }
}

// A run's best parameters in the search space's order (the summary's JSON object sorts them).
nlohmann::json ordered_parameters(const store::RunSummary& summary) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const auto& [name, value] : summary.best_parameters) {
    parameters.push_back({name, json_number(value)});
  }
  return parameters;
}

// Where an experiment's file or run belongs: the folder holding it, relative to the
// experiment's directory, with a trailing runs/ (where the run stores are) dropped.
std::string group_of(const fs::path& holder, const fs::path& experiment) {
  fs::path group = fs::relative(holder, experiment);
  if (group.filename() == "runs") group = group.parent_path();
  return group.empty() || group == "." ? std::string() : group.string();
}

struct ExperimentGroup {
  std::vector<fs::path> figures;
  std::vector<fs::path> files;
  std::vector<fs::path> runs;
};

}  // namespace

ReportedDirectory reported_directory(const fs::path& directory) {
  std::error_code error;
  if (!fs::exists(directory, error)) {
    throw UsageError(directory.string() + ": no such directory");
  }
  if (!fs::is_directory(directory, error)) {
    throw UsageError(directory.string() +
                     " is not a directory; report shows a run, sweep or experiment directory");
  }
  if (store::holds_run(directory)) return ReportedDirectory::run;
  if (is_sweep_directory(directory)) return ReportedDirectory::sweep;
  if (fs::is_regular_file(directory / kExperimentSummary, error)) {
    return ReportedDirectory::experiment;
  }
  // A run that has not created its store yet.
  if (store::RunLock::held(directory)) return ReportedDirectory::run;
  throw UsageError(fmt::format(
      "{} is not a run directory (no {}), a sweep directory (no summary.csv) nor an experiment "
      "directory (no {})",
      directory.string(), store::store_file(directory).filename().string(), kExperimentSummary));
}

ReportGatherer::ReportGatherer(fs::path directory, ReportedDirectory kind, fs::path scratch)
    : directory_(std::move(directory)), kind_(kind), scratch_(std::move(scratch)) {}

ReportData ReportGatherer::look() {
  switch (kind_) {
    case ReportedDirectory::run:
      return look_at_run();
    case ReportedDirectory::sweep:
      return look_at_sweep();
    case ReportedDirectory::experiment:
      return look_at_experiment();
  }
  return {};
}

ReportData ReportGatherer::look_at_run() {
  const RunStatus status = read_run_status(directory_);
  nlohmann::json json = {{"kind", "run"},
                         {"directory", directory_.string()},
                         {"state", status.state},
                         {"planned_generations", status.planned_generations},
                         {"summary", nullptr}};
  const bool running = status.state == "running";
  if (!store::holds_run(directory_)) return {json, running};  // starting: nothing committed

  const fs::path tables = scratch_ / "run";
  const ExportedRun exported = export_run_tables(directory_, tables, false);
  const store::RunSummary& summary = exported.head.summary;
  json["summary"] = store::to_json(summary);
  json["objective"] = exported.head.run.objective;
  json["config_hash"] = exported.head.run.config_hash;
  json["best_parameters"] = ordered_parameters(summary);
  json["statuses"] = exported.statuses;
  json["generations_csv"] = (tables / "generations.csv").string();
  if (exported.head.run.objective == "f2" && summary.has_best) {
    std::vector<double> values;
    for (const auto& [name, value] : summary.best_parameters) values.push_back(value);
    json["best_walk"] = best_walk(values);
  }
  return {json, running};
}

nlohmann::json ReportGatherer::best_walk(const std::vector<double>& best_values) {
  if (walked_values_ == best_values) return walked_;
  const fs::path csv = scratch_ / "best_walk.csv";
  // The page shows what stopped the walk from being traced in its place, and the rest of the
  // report: a walk the run's stored config no longer describes in this build, say.
  try {
    ConfigArgs run;
    run.config = directory_.string();
    const NamedConfig best = load_named_config(run, CandidateArgs{});
    std::ofstream out(csv);
    const TracedWalk walk = trace_walk(best.config, out, nullptr);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + csv.string());
    walked_ = {{"trace_csv", csv.string()},
               {"status", to_string(walk.evaluation.status)},
               {"reason", walk.evaluation.reason},
               {"fitness", json_number(walk.evaluation.fitness)},
               {"duration_s", best.config.real("walk.duration")}};
    if (best.candidate) {
      walked_["generation"] = best.candidate->generation;
      walked_["candidate"] = best.candidate->index;
    }
  } catch (const std::exception& error) {
    walked_ = {{"error", error.what()}};
  }
  walked_values_ = best_values;
  return walked_;
}

ReportData ReportGatherer::look_at_sweep() {
  const SweepStatus status = read_sweep_status(directory_);
  const fs::path tables = scratch_ / "sweep";
  const std::vector<ExportedPoint> points = export_sweep_tables(directory_, tables);
  nlohmann::json swept = nlohmann::json::array();
  if (!points.empty()) {
    for (const auto& [key, value] : points.front().row.swept_values) swept.push_back(key);
  }
  nlohmann::json listed = nlohmann::json::array();
  for (const ExportedPoint& point : points) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& [key, value] : point.row.swept_values) values.push_back({key, value});
    const auto live =
        std::find_if(status.points.begin(), status.points.end(),
                     [&](const RunStatus& s) { return s.directory == point.row.directory; });
    nlohmann::json json = {
        {"run", point.row.directory},
        {"name", sweep_point_name(point.row.swept_values)},
        {"values", values},
        {"state", live == status.points.end() ? "pending" : live->state},
        {"planned_generations", live == status.points.end() ? 0 : live->planned_generations},
        {"status", "pending"},
        {"generations", 0},
        {"evaluations", 0},
        {"best_fitness", nullptr}};
    if (point.head) {
      const store::RunSummary& summary = point.head->summary;
      json["status"] = summary.status;
      json["generations"] = summary.generations;
      json["evaluations"] = summary.evaluations;
      if (summary.has_best) json["best_fitness"] = json_number(summary.best_fitness);
    }
    listed.push_back(json);
  }
  nlohmann::json json = {
      {"kind", "sweep"},       {"directory", directory_.string()},
      {"state", status.state}, {"swept", swept},
      {"points", listed},      {"generations_csv", (tables / "generations.csv").string()}};
  return {json, status.state == "running"};
}

ReportData ReportGatherer::look_at_experiment() {
  const nlohmann::json summary = read_experiment_summary(directory_ / kExperimentSummary);
  std::map<std::string, ExperimentGroup> groups;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(
           directory_, fs::directory_options::skip_permission_denied, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const fs::path& path = it->path();
    if (it->is_directory(error)) {
      if (store::holds_run(path)) {
        groups[group_of(path.parent_path(), directory_)].runs.push_back(path);
        it.disable_recursion_pending();
      }
      continue;
    }
    if (!it->is_regular_file(error)) continue;
    ExperimentGroup& group = groups[group_of(path.parent_path(), directory_)];
    (path.extension() == ".png" ? group.figures : group.files).push_back(path);
  }
  if (error) {
    throw UsageError(fmt::format("cannot list {}: {}", directory_.string(), error.message()));
  }

  bool running = false;
  nlohmann::json listed = nlohmann::json::array();
  int index = 0;
  for (auto& [name, group] : groups) {
    std::sort(group.figures.begin(), group.figures.end());
    std::sort(group.files.begin(), group.files.end());
    std::sort(group.runs.begin(), group.runs.end());
    nlohmann::json json = {{"name", name},
                           {"figures", nlohmann::json::array()},
                           {"files", nlohmann::json::array()},
                           {"runs", nlohmann::json::array()},
                           {"generations_csv", nullptr}};
    for (const fs::path& figure : group.figures) json["figures"].push_back(figure.string());
    for (const fs::path& file : group.files) json["files"].push_back(file.string());
    if (!group.runs.empty()) {
      std::vector<LabelledRun> runs;
      for (const fs::path& run : group.runs) runs.push_back({run, {run.filename().string()}});
      const fs::path csv = scratch_ / "experiment" / fmt::format("{}.generations.csv", index++);
      const std::vector<std::optional<store::StoreHead>> heads =
          export_generations_of_runs(csv, {"run"}, runs);
      json["generations_csv"] = csv.string();
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const bool locked = store::RunLock::held(group.runs[r]);
        running |= locked;
        nlohmann::json run = {{"name", group.runs[r].filename().string()},
                              {"directory", group.runs[r].string()},
                              {"summary", nullptr},
                              {"state", locked ? "running" : "pending"}};
        if (heads[r]) {
          const std::string& stored = heads[r]->summary.status;
          run["summary"] = store::to_json(heads[r]->summary);
          // Recorded as running, yet nobody writes it: killed, as `status` says.
          if (!locked) run["state"] = stored == "running" ? "stopped" : stored;
        }
        json["runs"].push_back(run);
      }
    }
    listed.push_back(json);
  }
  nlohmann::json json = {{"kind", "experiment"},
                         {"directory", directory_.string()},
                         {"state", running ? "running" : "finished"},
                         {"summary", summary},
                         {"groups", listed}};
  return {json, running};
}

}  // namespace evocpg::cli
