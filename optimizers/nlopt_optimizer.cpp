#include "optimizers/nlopt_optimizer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/eval/random.hpp"
#include "core/eval/seeding.hpp"
#include "core/json/json_number.hpp"
#include "optimizers/nlopt_handle.hpp"

namespace evocpg {

namespace {

constexpr const char* kStateFormat = "evocpg.nlopt/1";
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

std::uint64_t fold_point(std::uint64_t hash, const std::vector<double>& point) {
  for (const double x : point) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    for (int byte = 0; byte < 8; ++byte) {
      hash ^= (bits >> (8 * byte)) & 0xffU;
      hash *= 0x100000001b3ULL;
    }
  }
  return hash;
}

}  // namespace

// What the solver thread and the optimiser share: the history to answer from before asking,
// and what NLopt reported when it returned.
struct NloptOptimizer::Replay {
  std::vector<double> fitness;
  std::size_t next = 0;
  std::uint64_t points_hash = kFnvOffset;
  nlopt_result result = NLOPT_SUCCESS;
};

NloptOptimizer::NloptOptimizer(SearchSpace space, NloptSettings settings)
    : IncumbentOptimizer("NloptOptimizer", kStateFormat, std::move(space)),
      settings_(std::move(settings)),
      points_hash_(kFnvOffset) {
  settings_.validate();
  if (space_.parameters.empty()) throw std::invalid_argument("NloptOptimizer: empty space");
  for (const ParameterSpec& parameter : space_.parameters) {
    lower_.push_back(parameter.min);
    upper_.push_back(parameter.max);
  }
  if (settings_.start.empty()) {
    Rng rng(mix64(settings_.seed));
    for (std::size_t i = 0; i < lower_.size(); ++i) {
      start_.push_back(rng.uniform(lower_[i], upper_[i]));
    }
  } else if (settings_.start.size() != lower_.size()) {
    throw std::invalid_argument("NloptOptimizer: start has " +
                                std::to_string(settings_.start.size()) + " values, the space " +
                                std::to_string(lower_.size()) + " parameters");
  } else {
    for (std::size_t i = 0; i < lower_.size(); ++i) {
      start_.push_back(std::clamp(settings_.start[i], lower_[i], upper_[i]));
    }
  }
  solver_ = start_solver(std::make_shared<Replay>());
  if (solver_->finished()) finish("NLopt: stopped before its first evaluation");
}

NloptOptimizer::~NloptOptimizer() = default;

double NloptOptimizer::minimised(double fitness) const {
  if (std::isnan(fitness)) return HUGE_VAL;
  return settings_.minimize ? fitness : -fitness;
}

std::unique_ptr<PointRequestThread> NloptOptimizer::start_solver(std::shared_ptr<Replay> replay) {
  return std::make_unique<PointRequestThread>(
      [this, replay](const PointRequestThread::Objective& objective) {
        NloptHandle opt(nlopt_algorithm_named(settings_.algorithm),
                        static_cast<unsigned>(lower_.size()));
        opt.set_bounds(lower_, upper_);
        opt.set_max_evaluations(settings_.max_evaluations);
        if (settings_.population > 0)
          opt.set_population(static_cast<unsigned>(settings_.population));
        if (settings_.initial_step > 0.0) {
          std::vector<double> step;
          for (std::size_t i = 0; i < lower_.size(); ++i) {
            step.push_back(settings_.initial_step * (upper_[i] - lower_[i]));
          }
          opt.set_initial_step(step);
        }
        struct Context {
          const NloptOptimizer* self;
          const PointRequestThread::Objective* objective;
          Replay* replay;
          nlopt_opt opt;
        } context{this, &objective, replay.get(), opt.get()};
        const nlopt_func callback = [](unsigned n, const double* x, double*, void* data) -> double {
          auto& c = *static_cast<Context*>(data);
          // Every algorithm used keeps to the bounds; clamping only guards against rounding, so
          // the value told is always that of a point inside them.
          std::vector<double> point(x, x + n);
          for (unsigned i = 0; i < n; ++i) {
            point[i] = std::clamp(point[i], c.self->lower_[i], c.self->upper_[i]);
          }
          if (c.replay->next < c.replay->fitness.size()) {
            c.replay->points_hash = fold_point(c.replay->points_hash, point);
            return c.self->minimised(c.replay->fitness[c.replay->next++]);
          }
          const std::optional<double> value = (*c.objective)(point);
          if (!value) {
            nlopt_force_stop(c.opt);
            return HUGE_VAL;
          }
          return c.self->minimised(*value);
        };
        opt.set_min_objective(callback, &context);
        // NLopt's generator is thread-local, so this seeds this run alone.
        nlopt_srand(static_cast<unsigned long>(settings_.seed));
        std::vector<double> x = start_;
        double minimum = 0.0;
        replay->result = nlopt_optimize(opt.get(), x.data(), &minimum);
        if (replay->result == NLOPT_INVALID_ARGS || replay->result == NLOPT_OUT_OF_MEMORY) {
          throw std::runtime_error("nlopt_optimize (" + settings_.algorithm +
                                   "): " + nlopt_result_name(replay->result));
        }
      });
}

const std::vector<Candidate>& NloptOptimizer::ask() {
  if (incumbent_.done()) throw std::logic_error("NloptOptimizer::ask: the optimiser is done");
  if (batch_.empty()) batch_.push_back({0, {}, solver_->request()});
  return batch_;
}

void NloptOptimizer::tell(const std::vector<double>& fitness) {
  if (incumbent_.done()) throw std::logic_error("NloptOptimizer::tell: the optimiser is done");
  if (fitness.size() != 1) {
    throw std::invalid_argument("NloptOptimizer::tell: expected 1 fitness, got " +
                                std::to_string(fitness.size()));
  }
  const std::vector<double> point = ask().front().values;
  const double value = fitness.front();
  told_.push_back(value);
  points_hash_ = fold_point(points_hash_, point);
  batch_.clear();
  if (incumbent_.beaten_by(value, settings_.minimize)) incumbent_.set_best({{}, point, value});
  if (static_cast<int>(told_.size()) >= settings_.max_evaluations) {
    finish(evaluation_budget_reached(settings_.max_evaluations));
    return;
  }
  solver_->answer(value);
  if (solver_->finished()) finish("NLopt returned");
}

void NloptOptimizer::finish(std::string reason) {
  incumbent_.finish(std::move(reason));
  solver_.reset();
}

nlohmann::json NloptOptimizer::settings_json() const {
  return to_json(settings_);
}

nlohmann::json NloptOptimizer::save_fields() const {
  nlohmann::json told = nlohmann::json::array();
  for (const double value : told_) told.push_back(json_number(value));
  return {{"lower", lower_},
          {"upper", upper_},
          {"start", start_},
          {"told", told},
          {"points_hash", points_hash_}};
}

void NloptOptimizer::load_fields(const nlohmann::json& state) {
  if (state.at("lower").get<std::vector<double>>() != lower_ ||
      state.at("upper").get<std::vector<double>>() != upper_ ||
      state.at("start").get<std::vector<double>>() != start_) {
    throw std::invalid_argument(
        "NloptOptimizer::load: state was saved over other bounds or another start");
  }
  auto replay = std::make_shared<Replay>();
  for (const auto& value : state.at("told")) replay->fitness.push_back(number_from_json(value));
  const auto points_hash = state.at("points_hash").get<std::uint64_t>();

  // Everything is checked before any member changes, so a bad state leaves this optimiser as
  // it was.
  std::unique_ptr<PointRequestThread> solver;
  if (!state.at("done").get<bool>()) {
    solver = start_solver(replay);
    if (solver->finished() || replay->next != replay->fitness.size() ||
        replay->points_hash != points_hash) {
      throw std::runtime_error(
          "NloptOptimizer::load: NLopt did not ask for the saved points again (another NLopt "
          "build?); the run cannot be resumed exactly");
    }
  }
  told_ = replay->fitness;
  points_hash_ = points_hash;
  batch_.clear();
  solver_ = std::move(solver);
}

}  // namespace evocpg
