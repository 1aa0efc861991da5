#include "qea/qea.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/eval/seeding.hpp"
#include "core/json/json_number.hpp"
#include "qea/qbit.hpp"
#include "qea/rotation_gate.hpp"

namespace evocpg::qea {

namespace {

constexpr const char* kStateFormat = "evocpg.qea.v1";

nlohmann::json settings_to_json(const QeaSettings& settings) {
  return {{"population", settings.population},
          {"observations", settings.observations},
          {"max_generations", settings.max_generations},
          {"rotation_table", settings.rotation_table},
          {"local_group_size", settings.local_group_size},
          {"local_period", settings.local_period},
          {"global_period", settings.global_period},
          {"gamma", settings.gamma},
          {"h_epsilon", settings.h_epsilon},
          {"minimize", settings.minimize},
          {"seed", settings.seed}};
}

}  // namespace

Qea::Qea(SearchSpace space, QeaSettings settings, Repair repair)
    : IncumbentOptimizer("Qea", kStateFormat, std::move(space)),
      settings_(settings),
      repair_(std::move(repair)),
      rng_(settings.seed) {
  settings_.validate();
  bits_per_individual_ = space_.total_bits();
  // Han & Kim 2002, initialise Q(0): every Q-bit at alpha = beta = 1/sqrt(2).
  theta_.assign(static_cast<std::size_t>(settings_.population) * bits_per_individual_,
                kInitialQbitAngle);
  observe_batch();
}

const std::vector<Candidate>& Qea::ask() {
  if (done()) throw std::logic_error("Qea::ask() after termination: " + termination_reason());
  return batch_;
}

void Qea::tell(const std::vector<double>& fitness) {
  if (done()) throw std::logic_error("Qea::tell() after termination: " + termination_reason());
  if (fitness.size() != batch_.size()) {
    throw std::invalid_argument("Qea::tell: " + std::to_string(fitness.size()) +
                                " fitness values for a batch of " + std::to_string(batch_.size()));
  }
  std::vector<double> sanitized = fitness;
  for (double& value : sanitized) {
    if (std::isnan(value)) value = worst_fitness();
  }

  if (generation_ == 0) {
    store_initial_bests(sanitized);
  } else {
    rotate_towards_stored_bests(sanitized);
    store_bests(sanitized);
    migrate();
  }
  check_termination();
  ++generation_;
  if (done()) {
    batch_.clear();
  } else {
    observe_batch();
  }
}

std::span<const double> Qea::q_angles(int individual) const {
  if (individual < 0 || individual >= settings_.population) {
    throw std::out_of_range("Qea::q_angles: no individual " + std::to_string(individual));
  }
  return std::span<const double>(theta_).subspan(
      static_cast<std::size_t>(individual) * bits_per_individual_, bits_per_individual_);
}

double Qea::best_observation_probability() const {
  if (!has_best()) return 0.0;
  const Solution& best = incumbent_.best("Qea");
  double total = 0.0;
  for (int i = 0; i < settings_.population; ++i) {
    const std::span<const double> angles = q_angles(i);
    double probability = 1.0;
    for (int k = 0; k < bits_per_individual_; ++k) {
      probability *= probability_of(best.bits[k] != 0, angles[k]);
    }
    total += probability;
  }
  return total / settings_.population;
}

// Han & Kim 2002, "make P(t) by observing the states of Q(t-1)", then repair.
void Qea::observe_batch() {
  const int observations = settings_.observations;
  batch_.assign(static_cast<std::size_t>(settings_.population) * observations, Candidate{});
  for (int i = 0; i < settings_.population; ++i) {
    const std::span<const double> angles = q_angles(i);
    for (int j = 0; j < observations; ++j) {
      Candidate& candidate = batch_[static_cast<std::size_t>(i) * observations + j];
      candidate.index = static_cast<std::size_t>(i) * observations + j;
      candidate.bits.resize(bits_per_individual_);
      for (int k = 0; k < bits_per_individual_; ++k) {
        // `<=` as in Han's code, so that a Q-bit at |1> always observes 1.
        candidate.bits[k] = rng_.uniform01() <= probability_of_one(angles[k]) ? 1 : 0;
      }
      if (repair_) {
        repair_(candidate.bits, derive_seed(settings_.seed, static_cast<std::uint64_t>(generation_),
                                            candidate.index));
      }
      candidate.values = space_.decode(candidate.bits);
    }
  }
}

// Han & Kim 2002, t = 0: B_i is the best of individual i's own observations.
void Qea::store_initial_bests(const std::vector<double>& fitness) {
  const int observations = settings_.observations;
  stored_bests_.clear();
  stored_bests_.reserve(settings_.population);
  for (int i = 0; i < settings_.population; ++i) {
    const std::size_t first = static_cast<std::size_t>(i) * observations;
    std::size_t chosen = first;
    for (int j = 1; j < observations; ++j) {
      if (at_least_as_good(fitness[first + j], fitness[chosen])) chosen = first + j;
    }
    stored_bests_.push_back(solution_of(batch_[chosen], fitness[chosen]));
  }
  select_global_best();
}

// Han & Kim 2002, "update Q(t) using Q-gates". Every observation that is worse than its
// individual's B_i(t-1) rotates the individual's Q-bits towards B_i, one rotation per such
// observation, before B(t) is stored. Observations at least as good (c = 1) are skipped as in
// Han's code, so the c = 1 table entries never act.
void Qea::rotate_towards_stored_bests(const std::vector<double>& fitness) {
  const int observations = settings_.observations;
  for (int i = 0; i < settings_.population; ++i) {
    const Solution& attractor = stored_bests_[i];
    double* angles = theta_.data() + static_cast<std::size_t>(i) * bits_per_individual_;
    for (int j = 0; j < observations; ++j) {
      const std::size_t index = static_cast<std::size_t>(i) * observations + j;
      if (at_least_as_good(fitness[index], attractor.fitness)) continue;
      const std::vector<std::uint8_t>& observed = batch_[index].bits;
      for (int k = 0; k < bits_per_individual_; ++k) {
        const double entry = settings_.rotation_table[rotation_table_index(
            observed[k] != 0, attractor.bits[k] != 0, false)];
        if (entry == 0.0) continue;
        angles[k] = apply_rotation_gate(angles[k], entry * std::numbers::pi);
        angles[k] = apply_h_epsilon(angles[k], settings_.h_epsilon);
      }
    }
  }
}

// Han & Kim 2002, "store the best solutions among B(t-1) and P(t) into B(t)"; an observation
// as good as B_i replaces it, which lets the search drift across plateaus.
void Qea::store_bests(const std::vector<double>& fitness) {
  const int observations = settings_.observations;
  for (int i = 0; i < settings_.population; ++i) {
    const std::size_t first = static_cast<std::size_t>(i) * observations;
    double best_fitness = stored_bests_[i].fitness;
    int chosen = -1;
    for (int j = 0; j < observations; ++j) {
      if (at_least_as_good(fitness[first + j], best_fitness)) {
        best_fitness = fitness[first + j];
        chosen = j;
      }
    }
    if (chosen >= 0) stored_bests_[i] = solution_of(batch_[first + chosen], best_fitness);
  }
  select_global_best();
}

// b is the best of B(t); ties go to the later individual, as in Han's storeBest.
void Qea::select_global_best() {
  std::size_t chosen = 0;
  for (std::size_t i = 1; i < stored_bests_.size(); ++i) {
    if (at_least_as_good(stored_bests_[i].fitness, stored_bests_[chosen].fitness)) chosen = i;
  }
  incumbent_.set_best(stored_bests_[chosen]);
}

// Han & Kim 2002 migration: it moves attractors (B), never Q-bits. Global migration replaces
// every B_i by b; local migration copies the best B of each group of consecutive individuals
// over the rest of its group (ties to the later individual). Global takes precedence when both
// periods divide t.
void Qea::migrate() {
  if (generation_ % settings_.global_period == 0) {
    for (Solution& stored : stored_bests_) stored = incumbent_.best("Qea::migrate");
    return;
  }
  if (generation_ % settings_.local_period != 0) return;
  const std::size_t group_size = static_cast<std::size_t>(settings_.local_group_size);
  for (std::size_t first = 0; first < stored_bests_.size(); first += group_size) {
    const std::size_t end = std::min(first + group_size, stored_bests_.size());
    std::size_t chosen = first;
    for (std::size_t i = first + 1; i < end; ++i) {
      if (at_least_as_good(stored_bests_[i].fitness, stored_bests_[chosen].fitness)) chosen = i;
    }
    for (std::size_t i = first; i < end; ++i) {
      if (i != chosen) stored_bests_[i] = stored_bests_[chosen];
    }
  }
}

void Qea::check_termination() {
  if (settings_.gamma > 0.0) {
    const double probability = best_observation_probability();
    if (probability >= settings_.gamma) {
      incumbent_.finish("gamma: mean probability of observing b is " + std::to_string(probability) +
                        " >= " + std::to_string(settings_.gamma) + " at generation " +
                        std::to_string(generation_));
      return;
    }
  }
  if (generation_ >= settings_.max_generations) {
    incumbent_.finish("max_generations: generation " + std::to_string(generation_) + " reached");
  }
}

// Nothing before the end of a search reads max_generations: a search ended by it observes
// the batch it would have observed had its budget been larger. One ended by gamma stays
// ended, as it would have.
void Qea::continue_under_larger_budget() {
  if (!done() || termination_reason().rfind("max_generations:", 0) != 0) return;
  if (generation_ - 1 >= settings_.max_generations) return;
  incumbent_.reopen();
  observe_batch();
}

bool Qea::at_least_as_good(double candidate, double reference) const {
  return settings_.minimize ? candidate <= reference : candidate >= reference;
}

double Qea::worst_fitness() const {
  return settings_.minimize ? std::numeric_limits<double>::infinity()
                            : -std::numeric_limits<double>::infinity();
}

Solution Qea::solution_of(const Candidate& candidate, double fitness) const {
  return Solution{candidate.bits, candidate.values, fitness};
}

nlohmann::json Qea::settings_json() const {
  return settings_to_json(settings_);
}

nlohmann::json Qea::save_fields() const {
  nlohmann::json batch = nlohmann::json::array();
  for (const Candidate& candidate : batch_) batch.push_back(to_bit_text(candidate.bits));
  nlohmann::json stored = nlohmann::json::array();
  for (const Solution& solution : stored_bests_) {
    stored.push_back(
        {{"bits", to_bit_text(solution.bits)}, {"fitness", json_number(solution.fitness)}});
  }
  return {{"bits_per_individual", bits_per_individual_},
          {"generation", generation_},
          {"rng", rng_.save()},
          {"q_angles", theta_},
          {"batch", batch},
          {"stored_bests", stored}};
}

void Qea::load_fields(const nlohmann::json& state) {
  if (state.at("bits_per_individual").get<int>() != bits_per_individual_) {
    throw std::invalid_argument(
        "Qea::load: state has " + std::to_string(state.at("bits_per_individual").get<int>()) +
        " bits per individual, this search space has " + std::to_string(bits_per_individual_));
  }
  // Everything is parsed and checked before any member changes, so a bad state leaves this
  // optimiser as it was.
  auto theta = state.at("q_angles").get<std::vector<double>>();
  if (theta.size() != theta_.size()) {
    throw std::invalid_argument("Qea::load: q_angles has " + std::to_string(theta.size()) +
                                " entries, expected " + std::to_string(theta_.size()));
  }
  const bool done = state.at("done").get<bool>();
  const auto& batch_json = state.at("batch");
  const std::size_t batch_size =
      done ? 0 : static_cast<std::size_t>(settings_.population) * settings_.observations;
  if (batch_json.size() != batch_size) {
    throw std::invalid_argument("Qea::load: batch has " + std::to_string(batch_json.size()) +
                                " candidates, expected " + std::to_string(batch_size));
  }
  const auto bits_of = [this](const nlohmann::json& text) {
    try {
      return bits_from_text(text.get<std::string>(), bits_per_individual_);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("Qea::load: ") + e.what());
    }
  };
  std::vector<Candidate> batch(batch_size);
  for (std::size_t index = 0; index < batch_size; ++index) {
    batch[index].index = index;
    batch[index].bits = bits_of(batch_json[index]);
    batch[index].values = space_.decode(batch[index].bits);
  }
  std::vector<Solution> stored;
  for (const nlohmann::json& json : state.at("stored_bests")) {
    Solution solution;
    solution.bits = bits_of(json.at("bits"));
    solution.values = space_.decode(solution.bits);
    solution.fitness = number_from_json(json.at("fitness"));
    stored.push_back(std::move(solution));
  }
  const bool has_best = !state.at("best").is_null();
  const std::size_t expected_stored = has_best ? settings_.population : 0;
  if (stored.size() != expected_stored) {
    throw std::invalid_argument("Qea::load: " + std::to_string(stored.size()) +
                                " stored bests, expected " + std::to_string(expected_stored));
  }

  const std::string rng_state = state.at("rng").get<std::string>();
  Rng rng;
  rng.load(rng_state);
  // The stream extraction fails silently on a damaged state; re-serialising exposes it.
  if (rng.save() != rng_state) throw std::invalid_argument("Qea::load: damaged rng state");
  generation_ = state.at("generation").get<int>();
  rng_ = rng;
  theta_ = std::move(theta);
  batch_ = std::move(batch);
  stored_bests_ = std::move(stored);
}

}  // namespace evocpg::qea
