#include "tests/store/run_history.hpp"

#include <thread>

#include "core/json/json_number.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"

namespace evocpg::testing {

nlohmann::json run_history(const std::filesystem::path& directory) {
  const store::RunReader reader(directory);
  nlohmann::json generations = nlohmann::json::array();
  for (const auto& g : reader.history()) {
    nlohmann::json evaluations = nlohmann::json::array();
    for (const auto& e : g.evaluations) {
      nlohmann::json metrics = nlohmann::json::object();
      for (const auto& [name, value] : e.result.evaluation.metrics) {
        if (name.rfind("wall_time", 0) != 0) metrics[name] = json_number(value);
      }
      nlohmann::json values = nlohmann::json::array();
      for (const double v : e.values) values.push_back(json_number(v));
      evaluations.push_back({{"candidate", e.index},
                             {"values", values},
                             {"bits", e.bits},
                             {"fitness", json_number(e.result.evaluation.fitness)},
                             {"status", std::string(to_string(e.result.evaluation.status))},
                             {"reason", e.result.evaluation.reason},
                             {"metrics", metrics}});
    }
    nlohmann::json best_values = nlohmann::json::array();
    for (const double v : g.best_values) best_values.push_back(json_number(v));
    generations.push_back({{"generation", g.generation},
                           {"best_fitness", json_number(g.best_fitness)},
                           {"best_values", best_values},
                           {"mean_fitness", json_number(g.mean_fitness)},
                           {"optimizer_state", g.optimizer_state},
                           {"evaluations", evaluations}});
  }
  return generations;
}

int committed_generations(const std::filesystem::path& directory) {
  try {
    return store::holds_run(directory) ? store::RunReader(directory).summary().generations : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

nlohmann::json run_summary(const std::filesystem::path& directory) {
  return store::to_json(store::RunReader(directory).summary());
}

}  // namespace evocpg::testing
