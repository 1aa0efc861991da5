// libFuzzer harness of the run-store reader: the input becomes a run directory's run.sqlite,
// then everything `status`, `show`, `export`, `check` and `resume` read from it is read: the
// last generations, the whole history one generation at a time, the stored config, and the
// optimiser state of the last generation, from which one more generation is committed (a
// store of an older layout is brought to the current one by that commit) and read back.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"
#include "tests/fuzz/scratch_directory.hpp"

namespace {

// A previous input's journal files would be replayed into this one's database.
std::filesystem::path fresh_run_directory(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path directory = evocpg::fuzz::scratch_directory() / "run";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  evocpg::fuzz::write_bytes(evocpg::store::store_file(directory), data, size);
  return directory;
}

// One more generation after the resume point, as the run loop commits it: the optimiser's
// next batch, with fitnesses of 0.
void commit_next_generation(evocpg::store::RunStore& store, evocpg::Optimizer& optimizer,
                            const evocpg::Problem& problem,
                            const evocpg::store::ResumePoint& resume) {
  evocpg::store::GenerationRecord record;
  record.generation = resume.generations;
  const std::vector<evocpg::Candidate> batch = optimizer.ask();
  for (const auto& candidate : batch) {
    evocpg::store::EvaluationRecord e;
    e.generation = record.generation;
    e.index = candidate.index;
    e.values = candidate.values;
    e.bits = evocpg::to_bit_text(candidate.bits);
    record.evaluations.push_back(std::move(e));
  }
  optimizer.tell(std::vector<double>(batch.size(), 0.0));
  record.optimizer_state = optimizer.save();
  evocpg::store::RunSummary summary;
  summary.status = "running";
  summary.generations = resume.generations + 1;
  summary.evaluations = resume.evaluations + batch.size();
  if (optimizer.has_best()) {
    const evocpg::Solution best = optimizer.best();
    record.best_fitness = best.fitness;
    record.best_values = best.values;
    summary.has_best = true;
    summary.best_fitness = best.fitness;
    for (std::size_t i = 0; i < best.values.size() && i < problem.space.parameters.size(); ++i) {
      summary.best_parameters.emplace_back(problem.space.parameters[i].name, best.values[i]);
    }
  }
  store.commit(record, summary);
}

void read_like_status_show_export_resume(const std::filesystem::path& directory) {
  const evocpg::store::RecentContents recent =
      evocpg::store::read_recent_generations(directory, 10);
  evocpg::store::to_json(recent.head.summary).dump();
  evocpg::store::read_run_snapshot(directory, [](const evocpg::store::sqlite::Database& database) {
    evocpg::store::verify_store(database, evocpg::store::FileCheck::full, [](const auto&) {});
  });
  const evocpg::config::Config config = evocpg::config::Config::parse(
      recent.head.run.config_yaml, recent.head.run.config_source, {}, evocpg::evocpg_schema());
  const auto store = evocpg::store::SqliteRunStore::open(directory);
  if (const auto resume = store->begin(config)) {
    const evocpg::Problem problem = evocpg::make_problem(config);
    const auto optimizer = evocpg::make_optimizer(config, problem);
    optimizer->load(resume->optimizer_state);
    commit_next_generation(*store, *optimizer, problem, *resume);
    evocpg::store::RunReader{directory};
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path directory = fresh_run_directory(data, size);
  try {
    read_like_status_show_export_resume(directory);
  } catch (const std::exception&) {
    // A refused store (exit status 2) or an unexpected failure (1): neither is a crash.
  }
  return 0;
}
