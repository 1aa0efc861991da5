#include "core/store/run_reader.hpp"

#include "core/store/bad_store_error.hpp"
#include "core/store/sqlite_statement.hpp"
#include "core/store/store_schema.hpp"

namespace evocpg::store {

namespace {

std::vector<double> numbers(const std::string& json_text) {
  std::vector<double> values;
  const nlohmann::json list = nlohmann::json::parse(json_text);
  for (const auto& v : list) values.push_back(number_from_json(v));
  return values;
}

}  // namespace

RunReader::RunReader(const std::filesystem::path& directory)
    : database_(open_existing_store(directory)) {
  sqlite::Statement statement(database_,
                              "SELECT config_hash, config_yaml, config_source, objective, "
                              "parameter_names FROM run");
  statement.step();
  run_.config_hash = statement.text(0);
  run_.config_yaml = statement.text(1);
  run_.config_source = statement.text(2);
  run_.objective = statement.text(3);
  try {
    run_.parameter_names = nlohmann::json::parse(statement.text(4)).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw BadStoreError(store_file(directory).string() + ": damaged run record: " + e.what());
  }
}

RunSummary RunReader::summary() const {
  RunSummary summary;
  sqlite::Statement run(database_,
                        "SELECT status, termination, best_fitness, best_parameters, "
                        "(SELECT count(*) FROM generations), (SELECT count(*) FROM evaluations) "
                        "FROM run");
  run.step();
  summary.status = run.text(0);
  summary.termination = run.text(1);
  summary.generations = static_cast<int>(run.integer(4));
  summary.evaluations = static_cast<std::size_t>(run.integer(5));
  if (!run.is_null(3)) {
    summary.has_best = true;
    summary.best_fitness = run.real(2);
    const nlohmann::json parameters = nlohmann::json::parse(run.text(3));
    for (const auto& [name, value] : parameters.items()) {
      summary.best_parameters.emplace_back(name, number_from_json(value));
    }
  }
  return summary;
}

std::vector<GenerationRecord> RunReader::history() const {
  std::vector<GenerationRecord> generations;
  sqlite::Statement generation(database_,
                               "SELECT generation, best_fitness, best_values, mean_fitness, "
                               "wall_time_s, optimizer_state FROM generations ORDER BY generation");
  while (generation.step()) {
    GenerationRecord record;
    record.generation = static_cast<int>(generation.integer(0));
    record.best_fitness = generation.real(1);
    record.best_values = numbers(generation.text(2));
    record.mean_fitness = generation.real(3);
    record.wall_time_s = generation.real(4);
    record.optimizer_state = nlohmann::json::parse(generation.text(5));
    generations.push_back(std::move(record));
  }
  sqlite::Statement evaluation(database_,
                               "SELECT generation, candidate, parameter_values, bits, fitness, "
                               "status, reason, metrics, worker, wall_time_s FROM evaluations "
                               "ORDER BY generation, candidate");
  std::size_t g = 0;
  while (evaluation.step()) {
    EvaluationRecord record;
    record.generation = static_cast<int>(evaluation.integer(0));
    record.index = static_cast<std::size_t>(evaluation.integer(1));
    record.values = numbers(evaluation.text(2));
    record.bits = evaluation.text(3);
    record.result.evaluation.fitness = evaluation.real(4);
    record.result.evaluation.status = eval_status_from_string(evaluation.text(5));
    record.result.evaluation.reason = evaluation.text(6);
    const nlohmann::json metrics = nlohmann::json::parse(evaluation.text(7));
    for (const auto& [name, value] : metrics.items()) {
      record.result.evaluation.metrics[name] = number_from_json(value);
    }
    record.result.worker = evaluation.text(8);
    record.result.wall_time_s = evaluation.real(9);
    while (g < generations.size() && generations[g].generation < record.generation) ++g;
    if (g == generations.size() || generations[g].generation != record.generation) {
      throw BadStoreError("an evaluation of generation " + std::to_string(record.generation) +
                          " has no generation row");
    }
    generations[g].evaluations.push_back(std::move(record));
  }
  return generations;
}

}  // namespace evocpg::store
