// pagmo2's algorithms behind ask/tell: each runs inside its bounds, gives the same run from
// the same seed, resumes bit for bit from a saved state, computes what pagmo computes with
// the fitness function itself, and asks a whole generation at once where it can.
#include "optimizers/pagmo_optimizer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <memory>
#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <set>

#include "baseline_test_support.hpp"
#include "core/config/key_declarations.hpp"
#include "objectives/dejong.hpp"
#include "objectives/knapsack.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "optimizers/pagmo_algorithm_makers.hpp"
#include "optimizers/pagmo_algorithms.hpp"

namespace evocpg::qea {
namespace {

// Every key the optimisers declare, and the run's own: enough for the optimisers' configs.
const config::Schema& optimizer_schema() {
  static const config::Schema schema = [] {
    using namespace config::declare;
    std::vector<config::FieldSpec> fields = {text("objective", "sphere", ""),
                                             integer("seed", 1, at_least(0), {}, "")};
    fields.push_back(optimizer_kind_key(optimizer_registry()));
    for (const OptimizerType& type : optimizer_registry().types()) {
      for (const config::FieldSpec& key : type.keys) {
        const bool known =
            std::any_of(fields.begin(), fields.end(),
                        [&](const config::FieldSpec& f) { return f.path == key.path; });
        if (!known) fields.push_back(key);
      }
    }
    return config::Schema(std::move(fields));
  }();
  return schema;
}

config::Config pagmo_config(const std::string& algorithm, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), {"optimizer.kind=pagmo", "pagmo.algorithm=" + algorithm});
  return config::Config::parse("seed: 3\n", "test.yaml", overrides, optimizer_schema());
}

// Small enough that every algorithm, gaco's kernel included, runs on the same population.
std::vector<std::string> small_run(int budget = 240) {
  return {"pagmo.population=10", "pagmo.gaco.ker=5",
          "optimizer.evaluations=" + std::to_string(budget)};
}

const testing::Objective sphere = [](const Candidate& candidate) {
  return dejong_sphere(candidate.values);
};

Problem sphere_problem() {
  Problem problem;
  problem.space = dejong_search_space(DeJongFunction::kSphere);
  return problem;
}

auto maker(const std::string& algorithm, std::vector<std::string> overrides = small_run()) {
  return [=] { return make_optimizer(pagmo_config(algorithm, overrides), sphere_problem()); };
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) names.push_back(algorithm.name);
  return names;
}

class EveryPagmoAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPagmoAlgorithm, StaysInsideTheBoundsAndSpendsNoMoreThanTheBudget) {
  auto optimizer = maker(GetParam())();
  const SearchSpace space = sphere_problem().space;
  int evaluations = 0;
  double lowest = HUGE_VAL;
  while (!optimizer->done()) {
    std::vector<double> fitness;
    for (const Candidate& candidate : optimizer->ask()) {
      ASSERT_EQ(candidate.values.size(), space.parameters.size());
      for (std::size_t i = 0; i < candidate.values.size(); ++i) {
        EXPECT_GE(candidate.values[i], space.parameters[i].min);
        EXPECT_LE(candidate.values[i], space.parameters[i].max);
      }
      fitness.push_back(sphere(candidate));
      lowest = std::min(lowest, fitness.back());
    }
    evaluations += static_cast<int>(fitness.size());
    optimizer->tell(fitness);
  }
  EXPECT_LE(evaluations, 240);
  EXPECT_EQ(optimizer->best().fitness, lowest);
  EXPECT_EQ(dejong_sphere(optimizer->best().values), lowest);
  // Every algorithm does better than its initial population's best on the sphere.
  EXPECT_LT(lowest, 1.0) << optimizer->termination_reason();
}

TEST_P(EveryPagmoAlgorithm, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  EXPECT_EQ(testing::uninterrupted(maker(GetParam()), sphere),
            testing::uninterrupted(maker(GetParam()), sphere));
  std::vector<std::string> other = small_run();
  other.push_back("seed=4");
  EXPECT_NE(testing::uninterrupted(maker(GetParam(), other), sphere).asked,
            testing::uninterrupted(maker(GetParam()), sphere).asked);
}

TEST_P(EveryPagmoAlgorithm, ResumesBitIdenticallyFromAnyGeneration) {
  const auto whole = testing::uninterrupted(maker(GetParam()), sphere);
  for (const int stop_after : {0, 1, 2, 5, 11}) {
    EXPECT_EQ(testing::resumed(maker(GetParam()), sphere, stop_after), whole)
        << "stopped after " << stop_after;
  }
}

INSTANTIATE_TEST_SUITE_P(Pagmo, EveryPagmoAlgorithm, ::testing::ValuesIn(algorithm_names()),
                         [](const auto& info) { return info.param; });

// What pagmo computes on its own, with the sphere as its problem's fitness: every point its
// algorithm evaluates, in order, up to a budget.
struct BudgetSpent {};
struct LoggedSphere {
  static constexpr std::ptrdiff_t kDimension = 3;
  std::vector<std::vector<double>>* log = nullptr;
  std::size_t budget = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (log->size() == budget) throw BudgetSpent{};
    log->push_back(x);
    return {dejong_sphere(x)};
  }
  // In order on this thread, as our problem's batch_fitness does: without it pagmo's default
  // batch evaluator would call fitness from several threads at once, onto one log.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& points) const {
    pagmo::vector_double values;
    for (auto first = points.begin(); first != points.end(); first += kDimension) {
      values.push_back(fitness(pagmo::vector_double(first, first + kDimension))[0]);
    }
    return values;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {std::vector<double>(kDimension, -5.12), std::vector<double>(kDimension, 5.12)};
  }
};

std::vector<std::vector<double>> pagmo_on_its_own(const std::string& name, int budget) {
  const config::Config config = pagmo_config(name, small_run(budget));
  std::vector<std::vector<double>> log;
  pagmo::algorithm algorithm = make_pagmo_algorithm(config);
  algorithm.set_seed(PagmoOptimizer::algorithm_seed(3));
  const LoggedSphere logged{&log, static_cast<std::size_t>(budget)};
  pagmo::population population(pagmo::problem(logged), 10, PagmoOptimizer::population_seed(3));
  try {
    while (true) {
      const std::size_t before = log.size();
      population = algorithm.evolve(population);
      if (log.size() == before) break;
    }
  } catch (const BudgetSpent&) {
  }
  return log;
}

// Points in the order they first appear.
std::vector<std::vector<std::uint64_t>> first_appearances(
    const std::vector<std::vector<std::uint64_t>>& points) {
  std::vector<std::vector<std::uint64_t>> distinct;
  std::set<std::vector<std::uint64_t>> seen;
  for (const auto& point : points) {
    if (seen.insert(point).second) distinct.push_back(point);
  }
  return distinct;
}

TEST(PagmoOptimizer, AsksThePointsPagmoItselfEvaluatesInTheSameOrder) {
  // Generational ones ask a generation at a time, the others one point at a time: either way
  // the points asked are those pagmo evaluates when it calls the fitness itself (a point it
  // evaluates twice in one generation is asked once).
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) {
    testing::History ours;
    auto optimizer = maker(algorithm.name, small_run(150))();
    testing::run(*optimizer, sphere, ours);
    std::vector<std::vector<std::uint64_t>> theirs;
    for (const auto& x : pagmo_on_its_own(algorithm.name, 2000)) {
      std::vector<std::uint64_t> point;
      for (const double v : x) point.push_back(std::bit_cast<std::uint64_t>(v));
      theirs.push_back(point);
    }
    auto ours_distinct = first_appearances(ours.asked);
    auto theirs_distinct = first_appearances(theirs);
    const std::size_t common = std::min(ours_distinct.size(), theirs_distinct.size());
    EXPECT_GE(common, 50u) << algorithm.name;
    ours_distinct.resize(common);
    theirs_distinct.resize(common);
    EXPECT_EQ(ours_distinct, theirs_distinct) << algorithm.name;
  }
}

TEST(PagmoOptimizer, AGenerationalAlgorithmAsksAWholeGenerationAtOnce) {
  for (const PagmoAlgorithm& algorithm : pagmo_algorithms()) {
    if (!algorithm.generational) continue;
    auto optimizer = maker(algorithm.name, small_run(200))();
    auto& pagmo = dynamic_cast<PagmoOptimizer&>(*optimizer);
    while (!optimizer->done()) {
      std::vector<double> fitness;
      for (const Candidate& candidate : optimizer->ask()) fitness.push_back(sphere(candidate));
      // A generation's distinct points; sga and de may draw the same point twice, asked once.
      const int left = 200 - pagmo.evaluations();
      if (algorithm.name == "sga" || algorithm.name == "de") {
        EXPECT_LE(fitness.size(), 10u);
      } else {
        EXPECT_EQ(fitness.size(), std::min<std::size_t>(10, static_cast<std::size_t>(left)))
            << algorithm.name;
      }
      optimizer->tell(fitness);
      // One batch, one pagmo step: nothing was asked that the step did not use.
      if (!optimizer->done()) {
        EXPECT_EQ(pagmo.steps(), optimizer->generation()) << algorithm.name;
      }
    }
  }
}

TEST(PagmoOptimizer, SpeculatingAsksAheadAndStillComputesWhatPagmoComputes) {
  for (const std::string name : {"simulated_annealing", "bee_colony"}) {
    std::vector<std::string> overrides = small_run(150);
    overrides.push_back("pagmo.speculate=true");
    auto optimizer = maker(name, overrides)();
    std::size_t largest = 0;
    std::set<std::vector<std::uint64_t>> asked;
    while (!optimizer->done()) {
      std::vector<double> fitness;
      for (const Candidate& candidate : optimizer->ask()) {
        std::vector<std::uint64_t> point;
        for (const double v : candidate.values) point.push_back(std::bit_cast<std::uint64_t>(v));
        asked.insert(point);
        fitness.push_back(sphere(candidate));
      }
      largest = std::max(largest, fitness.size());
      optimizer->tell(fitness);
    }
    EXPECT_GT(largest, 1u) << name;
    // pagmo's own run, as far as the guesses that came true took it: a prefix of it was asked.
    std::size_t reached = 0;
    for (const auto& x : pagmo_on_its_own(name, 150)) {
      std::vector<std::uint64_t> point;
      for (const double v : x) point.push_back(std::bit_cast<std::uint64_t>(v));
      if (!asked.contains(point)) break;
      ++reached;
    }
    std::printf("%s: %zu of pagmo's own evaluations in 150 asked, batches up to %zu\n",
                name.c_str(), reached, largest);
    EXPECT_GE(reached, 15u) << name;
  }
}

TEST(PagmoOptimizer, AFlatPopulationEndsTheSearchWithTheReason) {
  auto optimizer = maker("cmaes")();
  int batches = 0;
  while (!optimizer->done()) {
    optimizer->tell(std::vector<double>(optimizer->ask().size(), 7.0));
    ++batches;
  }
  EXPECT_EQ(batches, 1);  // the initial population: every candidate the same, within ftol
  EXPECT_THAT(optimizer->termination_reason(), ::testing::HasSubstr("cmaes stopped"));
}

TEST(PagmoOptimizer, AFailedEvaluationIsWorstAndNeverBest) {
  auto optimizer = maker("de")();
  int batch = 0;
  while (!optimizer->done()) {
    std::vector<double> fitness;
    for (const Candidate& candidate : optimizer->ask()) {
      fitness.push_back(batch % 2 == 0 && candidate.index == 0 ? std::nan("") : sphere(candidate));
    }
    optimizer->tell(fitness);
    ++batch;
  }
  EXPECT_FALSE(std::isnan(optimizer->best().fitness));
}

TEST(PagmoOptimizer, ItsStateHoldsOneNumberAnEvaluationBesideOneGeneration) {
  auto optimizer = maker("cmaes", small_run(2000))();
  std::size_t early = 0;
  int early_evaluations = 0;
  int evaluations = 0;
  for (int generation = 0; !optimizer->done(); ++generation) {
    std::vector<double> fitness;
    for (const Candidate& candidate : optimizer->ask()) fitness.push_back(sphere(candidate) + 1.0);
    optimizer->tell(fitness);
    evaluations += static_cast<int>(fitness.size());
    if (generation == 5) {
      early = optimizer->save().dump().size();
      early_evaluations = evaluations;
    }
  }
  const double bytes_per_evaluation = static_cast<double>(optimizer->save().dump().size() - early) /
                                      (evaluations - early_evaluations);
  EXPECT_LT(bytes_per_evaluation, 25.0);
}

TEST(PagmoOptimizer, BinaryProblemsSearchRepairedBitStrings) {
  const KnapsackInstance instance = generate_knapsack(100, 1);
  Problem problem;
  problem.space = knapsack_search_space(instance);
  problem.repair = knapsack_repair(instance);
  problem.minimize = false;
  for (const std::string name : {"sga", "gaco"}) {
    auto optimizer = make_optimizer(pagmo_config(name, small_run(400)), problem);
    double best = -HUGE_VAL;
    while (!optimizer->done()) {
      std::vector<double> profit;
      for (const Candidate& candidate : optimizer->ask()) {
        EXPECT_TRUE(is_feasible(instance, candidate.bits)) << name;
        EXPECT_EQ(problem.space.decode(candidate.bits), candidate.values);
        profit.push_back(total_profit(instance, candidate.bits));
        best = std::max(best, profit.back());
      }
      optimizer->tell(profit);
    }
    EXPECT_EQ(optimizer->best().fitness, best) << name;
    EXPECT_EQ(total_profit(instance, optimizer->best().bits), best) << name;
  }
}

TEST(PagmoOptimizer, RefusesAStateOfOtherSettingsOrOneItsReplayDoesNotReproduce) {
  auto first = maker("cmaes")();
  for (int i = 0; i < 3; ++i) {
    std::vector<double> fitness;
    for (const Candidate& candidate : first->ask()) fitness.push_back(sphere(candidate));
    first->tell(fitness);
  }
  const nlohmann::json state = first->save();
  std::vector<std::string> other = small_run();
  other.push_back("pagmo.cmaes.sigma0=0.3");
  EXPECT_THROW(maker("cmaes", other)()->load(state), std::invalid_argument);

  nlohmann::json altered = state;
  altered["used"][12] = 0.5;  // another fitness: the replay asks other points
  EXPECT_THROW(maker("cmaes")()->load(altered), std::runtime_error);
  altered = state;
  altered["points_hash"] = state.at("points_hash").get<std::uint64_t>() + 1;
  EXPECT_THROW(maker("cmaes")()->load(altered), std::runtime_error);
  auto loaded = maker("cmaes")();
  loaded->load(state);
  EXPECT_EQ(loaded->save(), state);
}

}  // namespace
}  // namespace evocpg::qea
