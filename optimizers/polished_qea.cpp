#include "optimizers/polished_qea.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/optimize/incumbent.hpp"
#include "core/optimize/saved_state.hpp"

namespace evocpg {

namespace {

constexpr const char* kStateFormat = "evocpg.polished_qea/2";
constexpr const char* kStateFormatBeforeSharedFields = "evocpg.polished_qea/1";

}  // namespace

PolishedQea::PolishedQea(SearchSpace space, qea::QeaSettings qea, NloptSettings polish)
    : space_(space), polish_settings_(std::move(polish)), qea_(std::move(space), qea) {
  polish_settings_.minimize = qea.minimize;
  polish_settings_.seed = qea.seed;
  polish_settings_.start.clear();
  polish_settings_.validate();
}

bool PolishedQea::better(double candidate, double reference) const {
  if (std::isnan(candidate)) return false;
  return qea_.settings().minimize ? candidate < reference : candidate > reference;
}

std::unique_ptr<NloptOptimizer> PolishedQea::make_polish() const {
  NloptSettings settings = polish_settings_;
  settings.start = qea_.best().values;
  // One more than the budget: the free first answer at b is counted by NLopt too.
  settings.max_evaluations = polish_settings_.max_evaluations + 1;
  return std::make_unique<NloptOptimizer>(space_, settings);
}

void PolishedQea::reuse_known_start() {
  if (polish_->done() || polish_->evaluations() != 0) return;
  const Solution b = qea_.best();
  if (polish_->ask().front().values == b.values) polish_->tell({b.fitness});
}

bool PolishedQea::polish_budget_spent() const {
  return polish_evaluations_ >= polish_settings_.max_evaluations;
}

bool PolishedQea::done() const {
  if (!qea_.done()) return false;
  return !polish_ || polish_->done() || polish_budget_spent();
}

std::string PolishedQea::termination_reason() const {
  if (!done()) return {};
  std::string reason = "QEA: " + qea_.termination_reason() + "; polish: ";
  if (polish_budget_spent()) {
    reason += evaluation_budget_reached(polish_settings_.max_evaluations);
  } else {
    reason += polish_->termination_reason();
  }
  return reason;
}

const std::vector<Candidate>& PolishedQea::ask() {
  if (done()) throw std::logic_error("PolishedQea::ask: the optimiser is done");
  return polish_ ? polish_->ask() : qea_.ask();
}

void PolishedQea::tell(const std::vector<double>& fitness) {
  if (done()) throw std::logic_error("PolishedQea::tell: the optimiser is done");
  if (polish_) {
    polish_->tell(fitness);
    ++polish_evaluations_;
  } else {
    qea_.tell(fitness);
    if (qea_.done() && polish_settings_.max_evaluations > 0) {
      polish_ = make_polish();
      reuse_known_start();
    }
  }
  ++generation_;
}

Solution PolishedQea::best() const {
  Solution b = qea_.best();
  if (polish_ && polish_->has_best()) {
    Solution polished = polish_->best();
    if (better(polished.fitness, b.fitness)) return polished;
  }
  return b;
}

nlohmann::json PolishedQea::save() const {
  return saved_state(*this, kStateFormat, to_json(polish_settings_),
                     {{"qea", qea_.save()},
                      {"polish", polish_ ? polish_->save() : nlohmann::json(nullptr)},
                      {"generation", generation_},
                      {"polish_evaluations", polish_evaluations_}});
}

void PolishedQea::load(const nlohmann::json& state) {
  if (state.value("format", std::string()) != kStateFormatBeforeSharedFields) {
    check_saved_state(state, "PolishedQea", kStateFormat, to_json(polish_settings_));
  }
  qea_.load(state.at("qea"));
  std::unique_ptr<NloptOptimizer> polish;
  if (!state.at("polish").is_null()) {
    polish = make_polish();
    polish->load(state.at("polish"));
  }
  polish_ = std::move(polish);
  generation_ = state.at("generation").get<int>();
  polish_evaluations_ = state.at("polish_evaluations").get<int>();
}

}  // namespace evocpg
