#include "core/store/run_store.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace evocpg::store {

namespace {

// JSON has no NaN or infinity; write them as null rather than produce an unreadable file.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// Readers never see a half-written file: write beside it, then rename over it.
void write_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace

nlohmann::json to_json(const Evaluation& evaluation) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : evaluation.metrics) metrics[name] = number(value);
  nlohmann::json out;
  out["fitness"] = number(evaluation.fitness);
  out["status"] = std::string(to_string(evaluation.status));
  out["reason"] = evaluation.reason;
  out["metrics"] = metrics;
  return out;
}

nlohmann::json to_json(const RunSummary& summary) {
  nlohmann::json out;
  out["status"] = summary.status;
  out["generations"] = summary.generations;
  out["evaluations"] = summary.evaluations;
  if (summary.has_best) {
    nlohmann::json parameters = nlohmann::json::object();
    for (const auto& [name, value] : summary.best_parameters) parameters[name] = number(value);
    out["best"] = {{"fitness", number(summary.best_fitness)}, {"parameters", parameters}};
  } else {
    out["best"] = nullptr;
  }
  out["termination"] = summary.termination;
  return out;
}

RunSummary read_run_summary(const std::filesystem::path& directory) {
  const auto file = directory / "summary.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": no run here (summary.json not found)");
  nlohmann::json j;
  try {
    in >> j;
    RunSummary s;
    s.status = j.at("status").get<std::string>();
    s.generations = j.at("generations").get<int>();
    s.evaluations = j.at("evaluations").get<std::size_t>();
    s.termination = j.value("termination", "");
    if (!j.at("best").is_null()) {
      s.has_best = true;
      const auto& fitness = j["best"].at("fitness");
      s.best_fitness = fitness.is_null() ? NAN : fitness.get<double>();
      for (const auto& [name, value] : j["best"].at("parameters").items()) {
        s.best_parameters.emplace_back(name, value.is_null() ? NAN : value.get<double>());
      }
    }
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not a run summary: " + e.what());
  }
}

DirectoryRunStore::DirectoryRunStore(std::filesystem::path directory)
    : directory_(std::move(directory)) {}

void DirectoryRunStore::begin(const config::Config& config) {
  std::filesystem::create_directories(directory_);
  write_atomically(directory_ / "config.yaml", config.to_yaml());
  write_atomically(directory_ / "config.hash", config.hash() + "\n");
  std::ofstream(directory_ / "generations.jsonl", std::ios::trunc);
}

void DirectoryRunStore::commit(const GenerationRecord& generation, const RunSummary& summary) {
  nlohmann::json evaluations = nlohmann::json::array();
  for (const auto& e : generation.evaluations) {
    nlohmann::json record = to_json(e.result.evaluation);
    record["index"] = e.index;
    record["values"] = e.values;
    record["bits"] = e.bits;
    record["worker"] = e.result.worker;
    record["wall_time_s"] = e.result.wall_time_s;
    evaluations.push_back(std::move(record));
  }
  nlohmann::json line;
  line["generation"] = generation.generation;
  line["best_fitness"] = number(generation.best_fitness);
  line["best_values"] = generation.best_values;
  line["mean_fitness"] = number(generation.mean_fitness);
  line["wall_time_s"] = generation.wall_time_s;
  line["evaluations"] = std::move(evaluations);
  {
    std::ofstream out(directory_ / "generations.jsonl", std::ios::app);
    out << line.dump() << '\n';
    out.flush();
    if (!out)
      throw std::runtime_error("cannot append to " + (directory_ / "generations.jsonl").string());
  }
  write_atomically(directory_ / "state.json", generation.optimizer_state.dump());
  write_atomically(directory_ / "summary.json", to_json(summary).dump(2) + "\n");
}

void DirectoryRunStore::finish(const RunSummary& summary) {
  write_atomically(directory_ / "summary.json", to_json(summary).dump(2) + "\n");
}

}  // namespace evocpg::store
