#include "tests/core/store/run_history.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "core/json/json_number.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::testing {

namespace {

// The optimiser of the run `reader` holds, as its program made it; none when this program
// cannot make it: the objective (with its config keys) of a program of one's own is
// registered in that program only.
struct Remade {
  std::optional<Problem> problem;
  std::unique_ptr<Optimizer> optimizer;
};

Remade remade_optimizer(const store::RunReader& reader) {
  Remade remade;
  try {
    const config::Config config = config::Config::parse(
        reader.run().config_yaml, reader.run().config_source, {}, evocpg::evocpg_schema());
    remade.problem.emplace(make_problem(config));
    remade.optimizer = make_optimizer(config, *remade.problem);
  } catch (const config::ConfigError&) {
    remade = {};
  }
  return remade;
}

std::vector<nlohmann::json> replayed_states(const store::RunReader& reader) {
  std::vector<nlohmann::json> states;
  const Remade remade = remade_optimizer(reader);
  if (!remade.optimizer) {
    for (const auto& g : reader.history()) states.push_back(g.optimizer_state);
    return states;
  }
  Optimizer* const optimizer = remade.optimizer.get();
  for (const auto& g : reader.history()) {
    const std::string where = "generation " + std::to_string(g.generation) + ": ";
    const std::vector<Candidate>& batch = optimizer->ask();
    if (batch.size() != g.evaluations.size()) {
      throw std::runtime_error(where + "the optimiser asks for " + std::to_string(batch.size()) +
                               " candidates, the store holds " +
                               std::to_string(g.evaluations.size()));
    }
    std::vector<double> fitness;
    for (const Candidate& candidate : batch) {
      if (candidate.index >= g.evaluations.size() ||
          g.evaluations[candidate.index].values != candidate.values) {
        throw std::runtime_error(where + "candidate " + std::to_string(candidate.index) +
                                 " is not the one the optimiser asks for");
      }
      fitness.push_back(g.evaluations[candidate.index].result.evaluation.fitness);
    }
    optimizer->tell(fitness);
    // As a store writes and reads it back.
    states.push_back(nlohmann::json::parse(optimizer->save().dump()));
    if (!g.optimizer_state.is_null() && g.optimizer_state != states.back()) {
      throw std::runtime_error(where +
                               "the stored optimiser state is not the one the optimiser computes "
                               "from the stored evaluations");
    }
  }
  return states;
}

}  // namespace

std::vector<nlohmann::json> optimizer_states(const std::filesystem::path& directory) {
  return replayed_states(store::RunReader(directory));
}

nlohmann::json run_history(const std::filesystem::path& directory) {
  const store::RunReader reader(directory);
  const std::vector<nlohmann::json> states = replayed_states(reader);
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
                           {"optimizer_state", states[static_cast<std::size_t>(g.generation)]},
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
