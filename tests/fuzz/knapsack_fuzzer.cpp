// libFuzzer harness of the knapsack instance reader: the input is the instance file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <vector>

#include "objectives/knapsack.hpp"
#include "tests/fuzz/scratch_directory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = evocpg::fuzz::scratch_directory() / "instance.txt";
  evocpg::fuzz::write_bytes(file, data, size);
  evocpg::KnapsackInstance instance;
  try {
    instance = evocpg::load_knapsack(file);
  } catch (const std::exception&) {
    return 0;  // rejected with FILE:LINE: not a crash
  }
  // An accepted instance must be one the optimiser can use: repair makes any selection
  // feasible.
  std::vector<std::uint8_t> selected(instance.size(), 1);
  evocpg::repair_knapsack(instance, selected, 1);
  if (!evocpg::is_feasible(instance, selected)) {
    std::cerr << "an accepted instance whose repaired selection is infeasible\n";
    std::abort();
  }
  return 0;
}
