#include "optimizers/random_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/eval/seeding.hpp"
#include "core/json/json_number.hpp"

namespace evocpg {

namespace {

constexpr const char* kStateFormat = "evocpg.random_search/1";

std::vector<std::uint8_t> bits_from_string(const std::string& text, int expected) {
  if (static_cast<int>(text.size()) != expected ||
      text.find_first_not_of("01") != std::string::npos) {
    throw std::invalid_argument("RandomSearch::load: bit string '" + text + "' is not " +
                                std::to_string(expected) + " bits");
  }
  std::vector<std::uint8_t> bits(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) bits[i] = text[i] == '1' ? 1 : 0;
  return bits;
}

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
    : IncumbentOptimizer("RandomSearch::best"),
      space_(std::move(space)),
      settings_(settings),
      repair_(std::move(repair)),
      rng_(mix64(settings.seed)) {
  space_.validate();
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
    incumbent_.finish("evaluation budget of " + std::to_string(settings_.max_evaluations) +
                      " reached");
    batch_.clear();
    return;
  }
  draw_batch();
}

nlohmann::json RandomSearch::save() const {
  nlohmann::json batch = nlohmann::json::array();
  for (const Candidate& candidate : batch_) batch.push_back(to_bit_text(candidate.bits));
  nlohmann::json best = nullptr;
  if (incumbent_.has_best()) {
    const Solution& told = incumbent_.best("RandomSearch::save");
    best = {{"bits", to_bit_text(told.bits)}, {"fitness", json_number(told.fitness)}};
  }
  return {{"format", kStateFormat},
          {"settings", settings_to_json(settings_)},
          {"total_bits", total_bits_},
          {"generation", generation_},
          {"evaluations", evaluations_},
          {"rng", rng_.save()},
          {"batch", batch},
          {"best", best},
          {"done", incumbent_.done()},
          {"termination_reason", incumbent_.termination_reason()}};
}

void RandomSearch::load(const nlohmann::json& state) {
  if (state.value("format", std::string()) != kStateFormat) {
    throw std::invalid_argument(std::string("RandomSearch::load: not a state of format ") +
                                kStateFormat);
  }
  if (state.at("settings") != settings_to_json(settings_) ||
      state.at("total_bits").get<int>() != total_bits_) {
    throw std::invalid_argument(
        "RandomSearch::load: state was saved with other settings or another space");
  }
  std::vector<Candidate> batch;
  for (const auto& text : state.at("batch")) {
    Candidate candidate;
    candidate.index = batch.size();
    candidate.bits = bits_from_string(text.get<std::string>(), total_bits_);
    candidate.values = space_.decode(candidate.bits);
    batch.push_back(std::move(candidate));
  }
  Solution best;
  const bool has_best = !state.at("best").is_null();
  if (has_best) {
    best.bits = bits_from_string(state.at("best").at("bits").get<std::string>(), total_bits_);
    best.values = space_.decode(best.bits);
    best.fitness = number_from_json(state.at("best").at("fitness"));
  }
  Rng rng;
  rng.load(state.at("rng").get<std::string>());
  generation_ = state.at("generation").get<int>();
  evaluations_ = state.at("evaluations").get<int>();
  rng_ = rng;
  batch_ = std::move(batch);
  incumbent_.restore(has_best, std::move(best), state.at("done").get<bool>(),
                     state.at("termination_reason").get<std::string>());
}

}  // namespace evocpg
