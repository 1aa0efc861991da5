#include "optimizers/random_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/eval/seeding.hpp"

namespace evocpg {

namespace {

constexpr const char* kStateFormat = "evocpg.random_search/1";

nlohmann::json settings_to_json(const RandomSearchSettings& settings) {
  return {{"max_evaluations", settings.max_evaluations},
          {"batch", settings.batch},
          {"minimize", settings.minimize},
          {"seed", settings.seed}};
}

}  // namespace

void RandomSearchSettings::validate() const {
  if (max_evaluations < 1) {
    throw std::invalid_argument("RandomSearchSettings.max_evaluations must be at least 1");
  }
  if (batch < 1) throw std::invalid_argument("RandomSearchSettings.batch must be at least 1");
}

RandomSearch::RandomSearch(SearchSpace space, RandomSearchSettings settings, Repair repair)
    : IncumbentOptimizer("RandomSearch", kStateFormat, std::move(space)),
      settings_(settings),
      repair_(std::move(repair)),
      rng_(mix64(settings.seed)) {
  settings_.validate();
  total_bits_ = space_.total_bits();
  draw_batch();
}

void RandomSearch::draw_batch() {
  const int size = std::min(settings_.batch, settings_.max_evaluations - evaluations_);
  batch_.assign(static_cast<std::size_t>(size), {});
  for (std::size_t index = 0; index < batch_.size(); ++index) {
    Candidate& candidate = batch_[index];
    candidate.index = index;
    candidate.bits.resize(static_cast<std::size_t>(total_bits_));
    for (auto& bit : candidate.bits) bit = static_cast<std::uint8_t>(rng_.next_u64() >> 63);
    if (repair_) {
      repair_(candidate.bits,
              derive_seed(settings_.seed, static_cast<std::uint64_t>(generation_), index));
    }
    candidate.values = space_.decode(candidate.bits);
  }
}

const std::vector<Candidate>& RandomSearch::ask() {
  if (incumbent_.done()) throw std::logic_error("RandomSearch::ask: the optimiser is done");
  return batch_;
}

void RandomSearch::tell(const std::vector<double>& fitness) {
  if (incumbent_.done()) throw std::logic_error("RandomSearch::tell: the optimiser is done");
  if (fitness.size() != batch_.size()) {
    throw std::invalid_argument("RandomSearch::tell: expected " + std::to_string(batch_.size()) +
                                " fitnesses, got " + std::to_string(fitness.size()));
  }
  for (std::size_t i = 0; i < batch_.size(); ++i) {
    if (incumbent_.beaten_by(fitness[i], settings_.minimize)) {
      incumbent_.set_best({batch_[i].bits, batch_[i].values, fitness[i]});
    }
  }
  evaluations_ += static_cast<int>(batch_.size());
  ++generation_;
  if (evaluations_ >= settings_.max_evaluations) {
    incumbent_.finish(evaluation_budget_reached(settings_.max_evaluations));
    batch_.clear();
    return;
  }
  draw_batch();
}

nlohmann::json RandomSearch::settings_json() const {
  return settings_to_json(settings_);
}

nlohmann::json RandomSearch::save_fields() const {
  nlohmann::json batch = nlohmann::json::array();
  for (const Candidate& candidate : batch_) batch.push_back(to_bit_text(candidate.bits));
  return {{"total_bits", total_bits_},
          {"generation", generation_},
          {"evaluations", evaluations_},
          {"rng", rng_.save()},
          {"batch", batch}};
}

void RandomSearch::load_fields(const nlohmann::json& state) {
  if (state.at("total_bits").get<int>() != total_bits_) {
    throw std::invalid_argument("RandomSearch::load: state was saved over another space");
  }
  std::vector<Candidate> batch;
  for (const auto& text : state.at("batch")) {
    Candidate candidate;
    candidate.index = batch.size();
    try {
      candidate.bits = bits_from_text(text.get<std::string>(), total_bits_);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("RandomSearch::load: ") + e.what());
    }
    candidate.values = space_.decode(candidate.bits);
    batch.push_back(std::move(candidate));
  }
  Rng rng;
  rng.load(state.at("rng").get<std::string>());
  generation_ = state.at("generation").get<int>();
  evaluations_ = state.at("evaluations").get<int>();
  rng_ = rng;
  batch_ = std::move(batch);
}

}  // namespace evocpg
