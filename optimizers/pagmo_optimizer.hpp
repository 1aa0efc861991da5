#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/search_space.hpp"
#include "core/optimize/incumbent.hpp"
#include "core/optimize/optimizer.hpp"

namespace pagmo {
class algorithm;
}

namespace evocpg {

struct PagmoSettings {
  std::string algorithm;              // its pagmo name, for messages and the saved state
  nlohmann::json algorithm_settings;  // what the algorithm was made with
  int population = 20;                // individuals of pagmo's population
  int max_evaluations = 1000;         // the evaluation budget; never exceeded
  // Candidates a batch may hold: the points the algorithm waits for, then those it would ask
  // next if every point still unknown were no better than any before (below). 1 evaluates
  // one point at a time.
  int max_batch = 20;
  // Bit strings (each bit a dimension of pagmo's integer part) instead of the parameters'
  // continuous [min, max]: for binary problems, whose candidates a repair keeps feasible.
  bool integers = false;
  bool minimize = true;
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the first field that makes no sense.
  void validate() const;
};

// A pagmo2 algorithm behind ask/tell.
//
// pagmo has no ask/tell: an algorithm's evolve() calls the problem's fitness for each point
// itself, one after another. Each step of the search (the initial population, then one
// evolve, which is one generation: gen = 1 with the algorithm's memory on) is therefore run
// on copies of the algorithm and population, against a problem that answers from the
// fitnesses told so far. At the first point it has not been told, the problem notes it and
// answers as if it were worse than any point (+inf), and goes on noting the points the
// algorithm asks after it, up to max_batch: that is the next batch. Once told, the step is
// run again from the same copies. A step whose every point was told is what pagmo itself
// would have computed, bit for bit, and becomes the state. So an algorithm that draws its
// whole generation before evaluating any of it (cmaes, xnes, de, sga, ...) asks for it in
// one batch, and one whose next point depends on the last fitness asks ahead on the guess
// that it did not improve, and asks again where the guess was wrong; a point asked and not
// used still counts against the budget. A point asked twice in one step is evaluated once.
//
// pagmo's own serialisation cannot be the saved state: it leaves out what some algorithms
// remember (de1220's adapted variants; pso_gen's velocities, and that its memory is on), and
// writes memory cmaes never initialises, so that two equal runs would store different bytes.
// The saved state is instead the fitness of every point the completed steps used, in the
// order asked (8 bytes an evaluation), with a hash of the points, and the current step's
// told points: load() replays the steps from the algorithm as made, as NLopt's state does.
//
// The values asked are clamped to [min, max]: the algorithm learns the fitness of the point
// it proposed as that of its clamp. A NaN fitness (a failed evaluation) is +inf to pagmo
// (worst) and never becomes best().
class PagmoOptimizer final : public IncumbentOptimizer {
 public:
  // Throws std::invalid_argument for an invalid space or settings, and what pagmo throws
  // for a problem the algorithm refuses.
  PagmoOptimizer(SearchSpace space, const pagmo::algorithm& algorithm, PagmoSettings settings,
                 Repair repair = {});
  ~PagmoOptimizer() override;

  int generation() const override { return generation_; }
  // Throws std::logic_error once done().
  const std::vector<Candidate>& ask() override;
  // Throws std::invalid_argument when the count does not match ask(), std::logic_error once
  // done().
  void tell(const std::vector<double>& fitness) override;

  // The seeds of pagmo's generators for a run seed: its algorithm's and its initial
  // population's.
  static unsigned algorithm_seed(std::uint64_t seed);
  static unsigned population_seed(std::uint64_t seed);

  // pagmo steps completed (the initial population is the first), and evaluations spent.
  int steps() const;
  int evaluations() const { return evaluations_; }

 private:
  struct Search;

  nlohmann::json settings_json() const override;
  nlohmann::json save_fields() const override;
  // Throws std::runtime_error when the replay does not ask for the saved points again.
  void load_fields(const nlohmann::json& state) override;

  std::unique_ptr<Search> fresh_search() const;
  void advance();
  void make_batch(const std::vector<std::vector<double>>& points);

  PagmoSettings settings_;
  Repair repair_;
  std::unique_ptr<pagmo::algorithm> origin_;  // as made and seeded: where a replay starts
  std::unique_ptr<Search> search_;
  int generation_ = 0;
  int evaluations_ = 0;
  std::vector<Candidate> batch_;
};

}  // namespace evocpg
