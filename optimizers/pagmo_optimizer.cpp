#include "optimizers/pagmo_optimizer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/eval/random.hpp"
#include "core/eval/seeding.hpp"
#include "core/json/json_number.hpp"

namespace evocpg {

namespace {

constexpr const char* kStateFormat = "evocpg.pagmo/1";
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

using Point = std::vector<double>;
using PointKey = std::vector<std::uint64_t>;

PointKey key_of(const Point& point) {
  PointKey key(point.size());
  std::transform(point.begin(), point.end(), key.begin(),
                 [](double x) { return std::bit_cast<std::uint64_t>(x); });
  return key;
}

Point point_of(const PointKey& key) {
  Point point(key.size());
  std::transform(key.begin(), key.end(), point.begin(),
                 [](std::uint64_t bits) { return std::bit_cast<double>(bits); });
  return point;
}

std::uint64_t fold_point(std::uint64_t hash, const PointKey& point) {
  for (const std::uint64_t bits : point) {
    for (int byte = 0; byte < 8; ++byte) {
      hash ^= (bits >> (8 * byte)) & 0xffU;
      hash *= 0x100000001b3ULL;
    }
  }
  return hash;
}

// Thrown by the problem once the batch it collects is full: the step is cut short there.
struct BatchFull {};

// What the problem pagmo evolves knows of the current step and what it still wants.
struct Oracle {
  std::map<PointKey, double> told;  // minimised fitness of each point told in this step
  std::vector<Point> wanted;        // points asked and not told, in the order first asked
  std::set<PointKey> wanted_keys;
  std::vector<PointKey> asked;  // distinct points the current attempt asked, in order
  std::set<PointKey> asked_keys;
  std::size_t max_batch = 1;
  // A replay answers each point not yet told in this step with the next of these.
  const std::vector<double>* replayed = nullptr;
  std::size_t next_replayed = 0;

  void begin_attempt() {
    wanted.clear();
    wanted_keys.clear();
    asked.clear();
    asked_keys.clear();
  }

  // A point told gets its fitness; any other is wanted, and until it is told it is taken to
  // be worse than everything (+inf): the guess under which the points after it are asked.
  double answer(const Point& point) {
    PointKey key = key_of(point);
    if (asked_keys.insert(key).second) asked.push_back(key);
    if (const auto found = told.find(key); found != told.end()) return found->second;
    if (replayed && next_replayed < replayed->size()) {
      const double fitness = (*replayed)[next_replayed++];
      told.emplace(std::move(key), fitness);
      return fitness;
    }
    if (wanted_keys.insert(key).second) {
      wanted.push_back(point);
      if (wanted.size() >= max_batch) throw BatchFull{};
    }
    return std::numeric_limits<double>::infinity();
  }
};

// The user-defined problem pagmo evolves: bounds and integer part of the search space, with
// fitnesses from the oracle. batch_fitness makes pagmo's default batch evaluator hand a
// whole batch over at once (gaco, pso_gen) in order on this thread; being not thread-safe
// keeps pagmo from evaluating it on threads of its own.
class SpeculativeProblem {
 public:
  SpeculativeProblem() = default;
  SpeculativeProblem(std::shared_ptr<Oracle> oracle, Point lower, Point upper,
                     std::size_t integer_dimensions)
      : oracle_(std::move(oracle)),
        lower_(std::move(lower)),
        upper_(std::move(upper)),
        integer_dimensions_(integer_dimensions) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {oracle_->answer(x)}; }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& points) const {
    const auto n = static_cast<std::ptrdiff_t>(lower_.size());
    pagmo::vector_double fitness;
    for (auto first = points.begin(); first != points.end(); first += n) {
      fitness.push_back(oracle_->answer(Point(first, first + n)));
    }
    return fitness;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower_, upper_};
  }
  pagmo::vector_double::size_type get_nix() const { return integer_dimensions_; }
  std::string get_name() const { return "evocpg objective"; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }

 private:
  std::shared_ptr<Oracle> oracle_;
  Point lower_;
  Point upper_;
  std::size_t integer_dimensions_ = 0;
};

double minimised(double fitness, bool minimize) {
  if (std::isnan(fitness)) return std::numeric_limits<double>::infinity();
  return minimize ? fitness : -fitness;
}

// pagmo's seeds are 32 bits; two streams of the run seed, one for the algorithm and one for
// the initial population.
unsigned pagmo_seed(std::uint64_t seed, std::uint64_t stream) {
  return static_cast<unsigned>(mix64(seed ^ mix64(stream)) >> 32);
}

}  // namespace

void PagmoSettings::validate() const {
  if (population < 1) throw std::invalid_argument("PagmoSettings.population must be at least 1");
  if (max_evaluations < 1) {
    throw std::invalid_argument("PagmoSettings.max_evaluations must be at least 1");
  }
  if (max_batch < 1) throw std::invalid_argument("PagmoSettings.max_batch must be at least 1");
}

// The search: the algorithm and population at the start of the current step, the oracle
// answering for it, and what the completed steps used.
struct PagmoOptimizer::Search {
  std::shared_ptr<Oracle> oracle = std::make_shared<Oracle>();
  pagmo::problem problem;
  pagmo::algorithm algorithm;
  pagmo::population population;  // empty until the initial population is complete
  bool initialized = false;
  int steps = 0;
  unsigned population_seed = 0;
  pagmo::population::size_type population_size = 0;
  std::vector<double> used;  // fitness of each point a completed step asked, in order
  std::uint64_t points_hash = kFnvOffset;

  // Runs the current step on copies. True when it needed only told points: the copies are
  // the state now. False with the oracle's `wanted` holding what to evaluate first.
  bool attempt() {
    oracle->begin_attempt();
    pagmo::algorithm next_algorithm = algorithm;
    pagmo::population next_population;
    try {
      if (initialized) {
        next_population = next_algorithm.evolve(population);
      } else {
        next_population = pagmo::population(problem, population_size, population_seed);
      }
    } catch (const BatchFull&) {
    } catch (...) {
      // Past a point not told, pagmo computes on guesses; whatever it then throws is theirs.
      if (oracle->wanted.empty()) throw;
    }
    if (!oracle->wanted.empty()) return false;
    algorithm = std::move(next_algorithm);
    population = std::move(next_population);
    initialized = true;
    ++steps;
    for (const PointKey& point : oracle->asked) {
      used.push_back(oracle->told.at(point));
      points_hash = fold_point(points_hash, point);
    }
    oracle->told.clear();
    return true;
  }
};

PagmoOptimizer::PagmoOptimizer(SearchSpace space, const pagmo::algorithm& algorithm,
                               PagmoSettings settings, Repair repair)
    : IncumbentOptimizer("PagmoOptimizer", kStateFormat, std::move(space)),
      settings_(std::move(settings)),
      repair_(std::move(repair)),
      origin_(std::make_unique<pagmo::algorithm>(algorithm)) {
  settings_.validate();
  origin_->set_seed(algorithm_seed(settings_.seed));
  search_ = fresh_search();
  advance();
}

PagmoOptimizer::~PagmoOptimizer() = default;

unsigned PagmoOptimizer::algorithm_seed(std::uint64_t seed) {
  return pagmo_seed(seed, 1);
}

unsigned PagmoOptimizer::population_seed(std::uint64_t seed) {
  return pagmo_seed(seed, 2);
}

int PagmoOptimizer::steps() const {
  return search_->steps;
}

std::unique_ptr<PagmoOptimizer::Search> PagmoOptimizer::fresh_search() const {
  Point lower;
  Point upper;
  std::size_t integer_dimensions = 0;
  if (settings_.integers) {
    lower.assign(static_cast<std::size_t>(space_.total_bits()), 0.0);
    upper.assign(lower.size(), 1.0);
    integer_dimensions = lower.size();
  } else {
    for (const ParameterSpec& parameter : space_.parameters) {
      lower.push_back(parameter.min);
      upper.push_back(parameter.max);
    }
  }
  auto search = std::make_unique<Search>();
  search->problem = pagmo::problem(
      SpeculativeProblem(search->oracle, std::move(lower), std::move(upper), integer_dimensions));
  search->algorithm = *origin_;
  search->population_seed = population_seed(settings_.seed);
  search->population_size = static_cast<pagmo::population::size_type>(settings_.population);
  search->oracle->max_batch = static_cast<std::size_t>(settings_.max_batch);
  return search;
}

const std::vector<Candidate>& PagmoOptimizer::ask() {
  if (done()) throw std::logic_error("PagmoOptimizer::ask: the optimiser is done");
  return batch_;
}

void PagmoOptimizer::tell(const std::vector<double>& fitness) {
  if (done()) throw std::logic_error("PagmoOptimizer::tell: the optimiser is done");
  if (fitness.size() != batch_.size()) {
    throw std::invalid_argument("PagmoOptimizer::tell: expected " + std::to_string(batch_.size()) +
                                " fitnesses, got " + std::to_string(fitness.size()));
  }
  const std::vector<Point>& points = search_->oracle->wanted;
  for (std::size_t i = 0; i < batch_.size(); ++i) {
    search_->oracle->told[key_of(points[i])] = minimised(fitness[i], settings_.minimize);
    if (incumbent_.beaten_by(fitness[i], settings_.minimize)) {
      incumbent_.set_best({batch_[i].bits, batch_[i].values, fitness[i]});
    }
  }
  evaluations_ += static_cast<int>(batch_.size());
  ++generation_;
  advance();
}

// Runs steps until one waits for points not told (the next batch), or the search ends.
void PagmoOptimizer::advance() {
  batch_.clear();
  while (evaluations_ < settings_.max_evaluations) {
    if (!search_->attempt()) {
      std::vector<Point>& wanted = search_->oracle->wanted;
      wanted.resize(std::min(wanted.size(),
                             static_cast<std::size_t>(settings_.max_evaluations - evaluations_)));
      make_batch(wanted);
      return;
    }
    if (search_->oracle->asked.empty()) {
      incumbent_.finish(settings_.algorithm +
                        " stopped: a generation asked for no point (its tolerances, such as "
                        "ftol and xtol, were reached)");
      return;
    }
  }
  incumbent_.finish(evaluation_budget_reached(settings_.max_evaluations));
}

void PagmoOptimizer::make_batch(const std::vector<Point>& points) {
  batch_.assign(points.size(), Candidate{});
  for (std::size_t index = 0; index < points.size(); ++index) {
    Candidate& candidate = batch_[index];
    candidate.index = index;
    if (settings_.integers) {
      candidate.bits.resize(points[index].size());
      std::transform(points[index].begin(), points[index].end(), candidate.bits.begin(),
                     [](double x) { return static_cast<std::uint8_t>(x >= 0.5 ? 1 : 0); });
      if (repair_) {
        repair_(candidate.bits,
                derive_seed(settings_.seed, static_cast<std::uint64_t>(generation_), index));
      }
      candidate.values = space_.decode(candidate.bits);
    } else {
      candidate.values = points[index];
      for (std::size_t i = 0; i < candidate.values.size(); ++i) {
        candidate.values[i] =
            std::clamp(candidate.values[i], space_.parameters[i].min, space_.parameters[i].max);
      }
    }
  }
}

nlohmann::json PagmoOptimizer::settings_json() const {
  return {
      {"algorithm", settings_.algorithm},   {"algorithm_settings", settings_.algorithm_settings},
      {"population", settings_.population}, {"max_evaluations", settings_.max_evaluations},
      {"max_batch", settings_.max_batch},   {"integers", settings_.integers},
      {"minimize", settings_.minimize},     {"seed", settings_.seed}};
}

nlohmann::json PagmoOptimizer::save_fields() const {
  nlohmann::json used = nlohmann::json::array();
  for (const double fitness : search_->used) used.push_back(json_number(fitness));
  nlohmann::json told = nlohmann::json::array();
  for (const auto& [point, fitness] : search_->oracle->told) {
    told.push_back({{"x", point_of(point)}, {"f", json_number(fitness)}});
  }
  return {{"used", used},
          {"points_hash", search_->points_hash},
          {"steps", search_->steps},
          {"told", told},
          {"batch", search_->oracle->wanted},
          {"generation", generation_},
          {"evaluations", evaluations_}};
}

void PagmoOptimizer::load_fields(const nlohmann::json& state) {
  // A fresh search replayed from the algorithm as made; this optimiser changes only once it
  // has asked for exactly the saved points again.
  std::vector<double> used;
  for (const auto& fitness : state.at("used")) used.push_back(number_from_json(fitness));
  std::map<PointKey, double> told;
  for (const auto& point : state.at("told")) {
    told[key_of(point.at("x").get<Point>())] = number_from_json(point.at("f"));
  }
  const auto saved_batch = state.at("batch").get<std::vector<Point>>();
  const bool done = state.at("done").get<bool>();
  const auto cannot_resume = [this] {
    return std::runtime_error("PagmoOptimizer::load: " + settings_.algorithm +
                              " did not ask for the saved points again (another pagmo "
                              "build?); the run cannot be resumed exactly");
  };

  std::unique_ptr<Search> search = fresh_search();
  Oracle& oracle = *search->oracle;
  oracle.replayed = &used;
  while (oracle.next_replayed < used.size()) {
    if (!search->attempt()) throw cannot_resume();
  }
  oracle.replayed = nullptr;
  if (search->used != used || search->points_hash != state.at("points_hash").get<std::uint64_t>() ||
      search->steps != state.at("steps").get<int>()) {
    throw cannot_resume();
  }
  oracle.told = std::move(told);
  if (!done) {
    if (search->attempt() || oracle.wanted.size() < saved_batch.size() ||
        !std::equal(saved_batch.begin(), saved_batch.end(), oracle.wanted.begin())) {
      throw cannot_resume();
    }
    oracle.wanted.resize(saved_batch.size());
  }
  search_ = std::move(search);
  generation_ = state.at("generation").get<int>();
  evaluations_ = state.at("evaluations").get<int>();
  if (done) {
    batch_.clear();
  } else {
    make_batch(search_->oracle->wanted);
  }
}

}  // namespace evocpg
