#include "experiments/compare/comparison_plan.hpp"

#include <algorithm>
#include <numeric>

#include "objectives/knapsack.hpp"
#include "optimizers/pagmo_algorithms.hpp"

namespace evocpg::compare {

namespace {

const std::vector<std::string> kNloptAlgorithms = {
    "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX"};

// QEA with `per_generation` evaluations per generation and `generations` after the initial
// one, and every other optimiser at the same number of evaluations. The hybrid gives a tenth
// of the budget (rounded to whole QEA generations) to its polish. pagmo's algorithms evolve a
// population of `per_generation` (gaco's kernel as large), those that search integers only on
// a binary problem.
std::vector<ComparedOptimizer> contestants(int per_generation, int generations, bool continuous) {
  const int budget = per_generation * (generations + 1);
  std::vector<ComparedOptimizer> list;
  list.push_back({"qea", {"qea.generations=" + std::to_string(generations)}});
  if (continuous) {
    const int polish_generations = std::max(1, (generations + 1) / 10);
    const int polish = polish_generations * per_generation;
    list.push_back(
        {"qea+LN_BOBYQA",
         {"qea.generations=" + std::to_string(generations - polish_generations),
          "optimizer.polish=LN_BOBYQA", "optimizer.polish_evaluations=" + std::to_string(polish)}});
  }
  list.push_back(
      {"random", {"optimizer.kind=random", "optimizer.evaluations=" + std::to_string(budget)}});
  if (continuous) {
    for (const std::string& algorithm : kNloptAlgorithms) {
      list.push_back({algorithm,
                      {"optimizer.kind=nlopt", "optimizer.algorithm=" + algorithm,
                       "optimizer.evaluations=" + std::to_string(budget)}});
    }
  }
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) {
    if (!continuous && !algorithm.integers) continue;
    list.push_back({algorithm.name,
                    {"optimizer.kind=pagmo", "pagmo.algorithm=" + algorithm.name,
                     "optimizer.evaluations=" + std::to_string(budget),
                     "pagmo.gaco.ker=" + std::to_string(per_generation)}});
  }
  return list;
}

// The classic greedy bound: items by falling profit/weight, each taken while it fits.
double greedy_knapsack_profit(const KnapsackInstance& instance) {
  std::vector<std::size_t> order(instance.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return instance.profits[a] * instance.weights[b] > instance.profits[b] * instance.weights[a];
  });
  double weight = 0.0;
  double profit = 0.0;
  for (const std::size_t item : order) {
    if (weight + instance.weights[item] <= instance.capacity) {
      weight += instance.weights[item];
      profit += instance.profits[item];
    }
  }
  return profit;
}

}  // namespace

std::vector<ComparedProblem> default_comparison(const std::filesystem::path& source_dir) {
  std::vector<ComparedProblem> problems;

  ComparedProblem f1;
  f1.name = "f1";
  f1.title = "f1 (eq 23): w1, w2 of Table I";
  f1.config = source_dir / "configs/paper/f1.yaml";
  f1.budget = 20 * 101;  // the paper's QEA: 10 individuals x 2 observations, 100 generations
  f1.target = 1e-4;
  f1.target_text = "f1 <= 1e-4";
  f1.fitness_label = "best f1 (dimensionless)";
  f1.optimizers = contestants(20, 100, true);
  problems.push_back(f1);

  // Two gait cycles (2.5 s each at A_tau = 1.7) instead of Fig. 8's 30 s keep a walk near 1 s
  // of wall time; the no-feedback walk scores f2 = 10.60 over them.
  ComparedProblem f2;
  f2.name = "f2";
  f2.title = "f2 (eq 24): feedback gains k1..k5 on 5 s Fig. 8 walks";
  f2.config = source_dir / "configs/paper/fig8.yaml";
  f2.overrides = {"walk.duration=5", "qea.population=5", "qea.observations=2"};
  f2.budget = 10 * 10;
  f2.target = 10.0;
  f2.target_text = "f2 <= 10 (the walk without feedback: 10.60)";
  f2.fitness_label = "best f2 over a 5 s walk (rad)";
  f2.optimizers = contestants(10, 9, true);
  problems.push_back(f2);

  ComparedProblem dejong2;
  dejong2.name = "dejong2";
  dejong2.title = "De Jong F2 (Rosenbrock, 2-D)";
  dejong2.config = source_dir / "configs/benchmarks/dejong_f2.yaml";
  dejong2.budget = 30 * 100;  // Han's 15 x 2 per generation, 99 generations after the first
  dejong2.target = 1e-4;
  dejong2.target_text = "F2 <= 1e-4";
  dejong2.fitness_label = "best F2 (dimensionless)";
  dejong2.optimizers = contestants(30, 99, true);
  problems.push_back(dejong2);

  ComparedProblem knapsack;
  knapsack.name = "knapsack";
  knapsack.title = "0/1 knapsack, 100 items (maximised)";
  knapsack.config = source_dir / "configs/benchmarks/knapsack.yaml";
  knapsack.budget = 10 * 1001;  // Han & Kim: 10 individuals x 1 observation, 1000 generations
  knapsack.minimize = false;
  knapsack.target = greedy_knapsack_profit(generate_knapsack(100, 1));
  knapsack.target_text = "the greedy profit/weight fill";
  knapsack.fitness_label = "best total profit";
  knapsack.optimizers = contestants(10, 1000, false);
  problems.push_back(knapsack);
  return problems;
}

}  // namespace evocpg::compare
