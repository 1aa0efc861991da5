#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/eval/objective.hpp"
#include "core/eval/search_space.hpp"

namespace evocpg {

// 0/1 knapsack, the combinatorial benchmark of Han & Kim 2002: maximise the total profit of
// the selected items without their total weight exceeding the capacity.
struct KnapsackInstance {
  std::vector<double> weights;
  std::vector<double> profits;
  double capacity = 0.0;

  std::size_t size() const { return weights.size(); }
};

// Reads `weight profit` lines; `#` starts a comment, blank lines are ignored. The capacity is
// `capacity` when given (it must be > 0), else half the total weight as in Han & Kim 2002.
// Throws std::runtime_error "FILE:LINE: ..." for an unreadable file (line 0), a line that is
// not two numbers, a weight <= 0, a negative profit, or a file without items.
KnapsackInstance load_knapsack(const std::filesystem::path& path,
                               std::optional<double> capacity = std::nullopt);

// Han & Kim 2002 instance: w_i ~ U[1, 10), p_i = w_i + 5, capacity = half the total weight.
KnapsackInstance generate_knapsack(std::size_t items, std::uint64_t seed);

double total_weight(const KnapsackInstance& instance, const std::vector<std::uint8_t>& selected);
double total_profit(const KnapsackInstance& instance, const std::vector<std::uint8_t>& selected);
bool is_feasible(const KnapsackInstance& instance, const std::vector<std::uint8_t>& selected);

// Han & Kim 2002 repair: while overfilled, drop a randomly chosen selected item; then, while
// not overfilled, add a randomly chosen unselected item; finally take the last addition out
// again. The result is feasible and cannot take another item without choosing which one.
// Randomness comes only from Rng(seed).
void repair_knapsack(const KnapsackInstance& instance, std::vector<std::uint8_t>& selected,
                     std::uint64_t seed);

// repair_knapsack bound to a copy of `instance`, ready to hand to Qea.
Repair knapsack_repair(KnapsackInstance instance);

// One 1-bit parameter per item, named "item1".."itemN".
SearchSpace knapsack_search_space(const KnapsackInstance& instance);

// The profit of a selection (values >= 0.5 select their item), maximised; a selection over
// the capacity is `invalid` with fitness 0. The repair keeps QEA's candidates feasible.
class KnapsackObjective final : public Objective {
 public:
  explicit KnapsackObjective(KnapsackInstance instance) : instance_(std::move(instance)) {}

  Evaluation evaluate(std::span<const double> values, std::uint64_t seed,
                      const Cancellation& cancellation) const override;
  double failure_fitness() const override { return 0.0; }

 private:
  KnapsackInstance instance_;
};

}  // namespace evocpg
