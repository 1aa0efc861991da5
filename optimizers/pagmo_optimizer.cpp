#include "optimizers/pagmo_optimizer.hpp"

#include <algorithm>
#include <bit>
#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/threading.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/eval/random.hpp"
#include "core/eval/seeding.hpp"
#include "core/json/json_number.hpp"

namespace evocpg::pagmo_detail {

using Point = std::vector<double>;
using PointKey = std::vector<std::uint64_t>;

PointKey key_of(const Point& point) {
  PointKey key(point.size());
  std::transform(point.begin(), point.end(), key.begin(),
                 [](double x) { return std::bit_cast<std::uint64_t>(x); });
  return key;
}

// Thrown by the problem once the batch it collects is full: the step is cut short there.
struct BatchFull {};

// What the problem pagmo evolves knows of the current step and what it still wants.
struct Oracle {
  std::map<PointKey, double> told;  // minimised fitness of each point told in this step
  std::vector<Point> wanted;        // points asked and not told, in the order first asked
  std::set<PointKey> wanted_keys;
  std::size_t asked = 0;  // fitness calls of the current attempt
  std::size_t max_batch = 1;

  // A point told gets its fitness; any other is wanted, and until it is told it is taken to
  // be worse than everything (+inf): the guess under which the points after it are asked.
  double answer(const Point& point) {
    ++asked;
    const PointKey key = key_of(point);
    if (const auto found = told.find(key); found != told.end()) return found->second;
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
  SpeculativeProblem(Point lower, Point upper, std::size_t integer_dimensions)
      : lower_(std::move(lower)),
        upper_(std::move(upper)),
        integer_dimensions_(integer_dimensions) {}

  void attach(std::shared_ptr<Oracle> oracle) { oracle_ = std::move(oracle); }

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {oracle_->answer(x)}; }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& points) const {
    const std::size_t n = lower_.size();
    pagmo::vector_double fitness;
    fitness.reserve(points.size() / n);
    for (std::size_t first = 0; first < points.size(); first += n) {
      fitness.push_back(
          oracle_->answer(Point(points.begin() + static_cast<std::ptrdiff_t>(first),
                                points.begin() + static_cast<std::ptrdiff_t>(first + n))));
    }
    return fitness;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower_, upper_};
  }
  pagmo::vector_double::size_type get_nix() const { return integer_dimensions_; }
  std::string get_name() const { return "evocpg objective"; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }

  // The oracle is not state: a loaded problem is attached to its optimiser's.
  template <typename Archive>
  void serialize(Archive& archive, unsigned) {
    archive& lower_& upper_& integer_dimensions_;
  }

 private:
  Point lower_;
  Point upper_;
  std::size_t integer_dimensions_ = 0;
  std::shared_ptr<Oracle> oracle_;
};

}  // namespace evocpg::pagmo_detail

PAGMO_S11N_PROBLEM_EXPORT(evocpg::pagmo_detail::SpeculativeProblem)

namespace evocpg {

namespace {

constexpr const char* kStateFormat = "evocpg.pagmo/1";

using pagmo_detail::Oracle;
using pagmo_detail::Point;
using pagmo_detail::SpeculativeProblem;

std::string to_base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string text(Encoder(bytes.begin()), Encoder(bytes.end()));
  text.append((4 - text.size() % 4) % 4, '=');
  return text;
}

std::string from_base64(std::string text) {
  using namespace boost::archive::iterators;
  using Decoder = transform_width<binary_from_base64<std::string::const_iterator>, 8, 6>;
  const std::size_t padding = text.size() - std::min(text.size(), text.find_last_not_of('=') + 1);
  if (text.size() % 4 != 0 || padding > 2 ||
      text.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/") <
          text.size() - padding) {
    throw std::invalid_argument("PagmoOptimizer::load: the pagmo state is not base64");
  }
  text.resize(text.size() - padding);
  std::string bytes(Decoder(text.begin()), Decoder(text.end()));
  return bytes;
}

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

// The search between steps: the algorithm and the population at the start of the current
// step, and the oracle answering for it.
struct PagmoOptimizer::Search {
  using Told = std::map<pagmo_detail::PointKey, double>;

  std::shared_ptr<Oracle> oracle = std::make_shared<Oracle>();
  pagmo::problem problem;
  pagmo::algorithm algorithm;
  pagmo::population population;  // empty until the initial population is complete
  bool initialized = false;
  int steps = 0;
  unsigned population_seed = 0;
  pagmo::population::size_type population_size = 0;
  // For an algorithm whose archive is not complete (pagmo's archive of pso does not even
  // hold that its memory is on): the algorithm as made, and the fitnesses told in each step
  // since, in order.
  bool replays = false;
  pagmo::algorithm origin;
  std::vector<Told> completed;

  void attach_population() {
    population.get_problem().extract<SpeculativeProblem>()->attach(oracle);
  }

  // Runs the current step on copies. True when it needed only told points: the copies are
  // the state now. False with the oracle's `wanted` holding what to evaluate first. `asked`
  // tells whether the step called the problem at all.
  bool attempt() {
    oracle->wanted.clear();
    oracle->wanted_keys.clear();
    oracle->asked = 0;
    pagmo::algorithm next_algorithm = algorithm;
    pagmo::population next_population;
    try {
      if (initialized) {
        next_population = next_algorithm.evolve(population);
      } else {
        next_population = pagmo::population(problem, population_size, population_seed);
      }
    } catch (const pagmo_detail::BatchFull&) {
    } catch (...) {
      // Past a point not told, pagmo computes on guesses; whatever it then throws is theirs.
      if (oracle->wanted.empty()) throw;
    }
    if (!oracle->wanted.empty()) return false;
    algorithm = std::move(next_algorithm);
    population = std::move(next_population);
    initialized = true;
    ++steps;
    if (replays) completed.push_back(std::move(oracle->told));
    oracle->told.clear();
    return true;
  }

  std::string archive() const {
    std::ostringstream bytes;
    {
      boost::archive::binary_oarchive out(bytes);
      out << algorithm << population;
    }
    return bytes.str();
  }
  void restore(const std::string& bytes) {
    std::istringstream in(bytes);
    boost::archive::binary_iarchive archive(in);
    archive >> algorithm >> population;
  }

  // Runs the completed steps again from the start, each on the fitnesses it was told; false
  // when one of them asks for a point it was not told.
  bool replay(std::vector<Told> steps_told) {
    for (Told& told : steps_told) {
      oracle->told = std::move(told);
      if (!attempt()) return false;
    }
    return true;
  }
};

PagmoOptimizer::PagmoOptimizer(SearchSpace space, const pagmo::algorithm& algorithm,
                               PagmoSettings settings, Repair repair)
    : IncumbentOptimizer("PagmoOptimizer", kStateFormat, std::move(space)),
      settings_(std::move(settings)),
      repair_(std::move(repair)),
      search_(std::make_unique<Search>()) {
  settings_.validate();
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
  SpeculativeProblem udp(std::move(lower), std::move(upper), integer_dimensions);
  udp.attach(search_->oracle);
  search_->problem = pagmo::problem(std::move(udp));
  search_->algorithm = algorithm;
  search_->algorithm.set_seed(algorithm_seed(settings_.seed));
  search_->population_seed = population_seed(settings_.seed);
  search_->population_size = static_cast<pagmo::population::size_type>(settings_.population);
  search_->oracle->max_batch = static_cast<std::size_t>(settings_.max_batch);
  search_->replays = !settings_.archive_complete;
  if (search_->replays) search_->origin = search_->algorithm;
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
    search_->oracle->told[pagmo_detail::key_of(points[i])] =
        minimised(fitness[i], settings_.minimize);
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
    if (search_->oracle->asked == 0 && search_->steps > 1) {
      incumbent_.finish(settings_.algorithm +
                        " stopped: a generation asked for no point (its tolerances, such as "
                        "ftol and xtol, were reached)");
      return;
    }
  }
  incumbent_.finish("evaluation budget of " + std::to_string(settings_.max_evaluations) +
                    " reached");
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

namespace {

nlohmann::json told_to_json(const std::map<pagmo_detail::PointKey, double>& told) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& [key, fitness] : told) {
    Point point(key.size());
    std::transform(key.begin(), key.end(), point.begin(),
                   [](std::uint64_t bits) { return std::bit_cast<double>(bits); });
    points.push_back({{"x", point}, {"f", json_number(fitness)}});
  }
  return points;
}

std::map<pagmo_detail::PointKey, double> told_from_json(const nlohmann::json& points) {
  std::map<pagmo_detail::PointKey, double> told;
  for (const auto& point : points) {
    told[pagmo_detail::key_of(point.at("x").get<Point>())] = number_from_json(point.at("f"));
  }
  return told;
}

}  // namespace

nlohmann::json PagmoOptimizer::save_fields() const {
  nlohmann::json fields = {{"told", told_to_json(search_->oracle->told)},
                           {"batch", search_->oracle->wanted},
                           {"steps", search_->steps},
                           {"generation", generation_},
                           {"evaluations", evaluations_}};
  if (search_->replays) {
    nlohmann::json completed = nlohmann::json::array();
    for (const auto& told : search_->completed) completed.push_back(told_to_json(told));
    fields["completed"] = completed;
  } else {
    fields["pagmo"] = to_base64(search_->archive());
    fields["initialized"] = search_->initialized;
  }
  return fields;
}

void PagmoOptimizer::load_fields(const nlohmann::json& state) {
  // A fresh search from the saved one; this optimiser changes only once it has asked for
  // exactly the saved batch again.
  auto search = std::make_unique<Search>();
  search->oracle->max_batch = search_->oracle->max_batch;
  search->problem = search_->problem;
  search->problem.extract<SpeculativeProblem>()->attach(search->oracle);
  search->population_seed = search_->population_seed;
  search->population_size = search_->population_size;
  search->replays = search_->replays;
  const auto cannot_resume = [this] {
    return std::runtime_error("PagmoOptimizer::load: " + settings_.algorithm +
                              " did not ask for the saved points again (another pagmo "
                              "build?); the run cannot be resumed exactly");
  };
  if (search->replays) {
    search->origin = search_->origin;
    search->algorithm = search_->origin;
    std::vector<Search::Told> completed;
    for (const auto& told : state.at("completed")) completed.push_back(told_from_json(told));
    if (!search->replay(std::move(completed))) throw cannot_resume();
  } else {
    try {
      search->restore(from_base64(state.at("pagmo").get<std::string>()));
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("PagmoOptimizer::load: damaged pagmo state (") +
                                  e.what() + ")");
    }
    search->initialized = state.at("initialized").get<bool>();
    if (search->initialized) search->attach_population();
  }
  search->steps = state.at("steps").get<int>();
  search->oracle->told = told_from_json(state.at("told"));
  const auto saved_batch = state.at("batch").get<std::vector<Point>>();
  const bool done = state.at("done").get<bool>();
  if (!done) {
    std::vector<Point>& wanted = search->oracle->wanted;
    if (search->attempt() || wanted.size() < saved_batch.size() ||
        !std::equal(saved_batch.begin(), saved_batch.end(), wanted.begin())) {
      throw cannot_resume();
    }
    wanted.resize(saved_batch.size());
  }
  search_ = std::move(search);
  generation_ = state.at("generation").get<int>();
  evaluations_ = state.at("evaluations").get<int>();
  make_batch(search_->oracle->wanted);
  if (done) batch_.clear();
}

}  // namespace evocpg
