// libFuzzer harness of the run-store reader: the input becomes a run directory's run.sqlite,
// then everything `show`, `export` and `resume` read from it is read: the summary, the whole
// history, the stored config, and the optimiser state of the last generation.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "core/store/run_reader.hpp"
#include "core/store/sqlite_run_store.hpp"
#include "core/store/store_schema.hpp"
#include "experiments/evocpg_schema.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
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

void read_like_show_export_resume(const std::filesystem::path& directory) {
  const evocpg::store::RunReader reader(directory);
  evocpg::store::to_json(reader.summary()).dump();
  reader.history();
  const evocpg::config::Config config = evocpg::config::Config::parse(
      reader.run().config_yaml, reader.run().config_source, {}, evocpg::evocpg_schema());
  const auto store = evocpg::store::SqliteRunStore::open(directory);
  if (const auto resume = store->begin(config)) {
    const evocpg::Problem problem = evocpg::make_problem(config);
    evocpg::make_optimizer(config, problem)->load(resume->optimizer_state);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path directory = fresh_run_directory(data, size);
  try {
    read_like_show_export_resume(directory);
  } catch (const std::exception&) {
    // A refused store (exit status 2) or an unexpected failure (1): neither is a crash.
  }
  return 0;
}
