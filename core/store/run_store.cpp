#include "core/store/run_store.hpp"

#include <cmath>

namespace evocpg::store {

namespace {

// JSON has no NaN or infinity; write them as null rather than produce an unreadable file.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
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

}  // namespace evocpg::store
