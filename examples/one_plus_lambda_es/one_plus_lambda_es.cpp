// A user's own optimiser, in one file: the (1+lambda) evolution strategy with Rechenberg's
// 1/5 success rule. Each generation draws lambda offspring around the parent from a normal
// distribution, evaluated together (on threads or DDS workers); the best of them replaces the
// parent when it is no worse. The step size grows after a generation that improved and
// shrinks after one that did not, so that about one in five improves. evocpg stores, resumes
// and farms it out as it does QEA. This program is evocpg with one more optimizer.kind:
//   evocpg-es run examples/one_plus_lambda_es/es.yaml
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/config/key_declarations.hpp"
#include "core/eval/random.hpp"
#include "core/json/json_number.hpp"
#include "core/optimize/incumbent.hpp"
#include "experiments/cli/command_line.hpp"
#include "optimizers/optimizer_registry.hpp"

namespace {

struct EsSettings {
  int offspring = 4;  // lambda
  double step = 0.2;  // initial standard deviation, as a fraction of each range
  int max_evaluations = 1000;
  bool minimize = true;
  std::uint64_t seed = 1;
};

class OnePlusLambdaEs final : public evocpg::IncumbentOptimizer {
 public:
  OnePlusLambdaEs(evocpg::SearchSpace space, EsSettings settings)
      : IncumbentOptimizer("OnePlusLambdaEs", "example.one_plus_lambda_es/1", std::move(space)),
        settings_(settings),
        rng_(settings.seed),
        step_(settings.step) {
    // The first generation draws its offspring uniformly over the box: there is no parent yet.
    draw();
  }

  int generation() const override { return generation_; }
  const std::vector<evocpg::Candidate>& ask() override { return batch_; }

  void tell(const std::vector<double>& fitness) override {
    if (fitness.size() != batch_.size()) throw std::invalid_argument("OnePlusLambdaEs::tell");
    const bool had_parent = incumbent_.has_best();
    bool improved = false;
    for (std::size_t i = 0; i < batch_.size(); ++i) {
      // A NaN (a failed evaluation) never becomes the parent.
      const bool beats = incumbent_.beaten_by(fitness[i], settings_.minimize);
      const bool ties = had_parent && fitness[i] == incumbent_.best("OnePlusLambdaEs").fitness;
      if (beats || ties) {
        incumbent_.set_best({{}, batch_[i].values, fitness[i]});
        improved = improved || beats;
      }
    }
    // Rechenberg's 1/5 rule, per generation: a success multiplies the step by 1/0.817 and a
    // failure by 0.817^(1/4), which balance where one generation in five improves.
    if (had_parent) step_ *= improved ? 1.0 / 0.817 : std::pow(0.817, 0.25);
    evaluations_ += static_cast<int>(batch_.size());
    ++generation_;
    if (evaluations_ >= settings_.max_evaluations) {
      incumbent_.finish(evocpg::evaluation_budget_reached(settings_.max_evaluations));
      batch_.clear();
      return;
    }
    draw();
  }

 private:
  void draw() {
    const int size = std::min(settings_.offspring, settings_.max_evaluations - evaluations_);
    batch_.assign(static_cast<std::size_t>(size), {});
    for (std::size_t index = 0; index < batch_.size(); ++index) {
      batch_[index].index = index;
      for (std::size_t i = 0; i < space_.parameters.size(); ++i) {
        const evocpg::ParameterSpec& p = space_.parameters[i];
        const double value = incumbent_.has_best() ? incumbent_.best("OnePlusLambdaEs").values[i] +
                                                         step_ * (p.max - p.min) * rng_.normal()
                                                   : rng_.uniform(p.min, p.max);
        batch_[index].values.push_back(std::clamp(value, p.min, p.max));
      }
    }
  }

  nlohmann::json settings_json() const override {
    return {{"offspring", settings_.offspring},
            {"step", settings_.step},
            {"max_evaluations", settings_.max_evaluations},
            {"minimize", settings_.minimize},
            {"seed", settings_.seed}};
  }
  nlohmann::json save_fields() const override {
    nlohmann::json batch = nlohmann::json::array();
    for (const evocpg::Candidate& candidate : batch_) batch.push_back(candidate.values);
    return {{"rng", rng_.save()},
            {"step", evocpg::json_number(step_)},
            {"generation", generation_},
            {"evaluations", evaluations_},
            {"batch", batch}};
  }
  void load_fields(const nlohmann::json& state) override {
    std::vector<evocpg::Candidate> batch;
    for (const auto& values : state.at("batch")) {
      batch.push_back({batch.size(), {}, values.get<std::vector<double>>()});
    }
    evocpg::Rng rng;
    rng.load(state.at("rng").get<std::string>());
    step_ = evocpg::number_from_json(state.at("step"));
    generation_ = state.at("generation").get<int>();
    evaluations_ = state.at("evaluations").get<int>();
    rng_ = rng;
    batch_ = std::move(batch);
  }

  EsSettings settings_;
  evocpg::Rng rng_;
  double step_;
  int generation_ = 0;
  int evaluations_ = 0;
  std::vector<evocpg::Candidate> batch_;
};

evocpg::OptimizerType one_plus_lambda_es() {
  using namespace evocpg::config::declare;
  return {
      .name = "one_plus_lambda",
      .summary = "the (1+lambda) evolution strategy of examples/one_plus_lambda_es",
      .keys = {integer("es.offspring", 4, at_least(1), at_most(kMaxBatch),
                       "Offspring per generation (lambda), evaluated together."),
               real("es.step", 0.2, above(0), at_most(1), "",
                    "Initial standard deviation, as a fraction of each parameter's range."),
               evocpg::evaluation_budget_key()},
      .count_limits = {},
      .make =
          [](const evocpg::config::Config& config, const evocpg::Problem& problem) {
            evocpg::require_continuous(config, problem, "optimizer.kind",
                                       "optimizer.kind=one_plus_lambda");
            EsSettings settings;
            settings.offspring = static_cast<int>(config.integer("es.offspring"));
            settings.step = config.real("es.step");
            settings.max_evaluations = evocpg::evaluation_budget(config);
            settings.minimize = problem.minimize;
            settings.seed = static_cast<std::uint64_t>(config.integer("seed"));
            return std::unique_ptr<evocpg::Optimizer>(
                std::make_unique<OnePlusLambdaEs>(problem.space, settings));
          },
      .plan =
          [](const evocpg::config::Config& config) {
            const int batch = static_cast<int>(config.integer("es.offspring"));
            const int budget = evocpg::evaluation_budget(config);
            return evocpg::OptimizerPlan{.batch_size = batch,
                                         .generations = (budget + batch - 1) / batch,
                                         .evaluations = budget};
          },
  };
}

}  // namespace

int main(int argc, char** argv) {
  evocpg::optimizer_registry().add(one_plus_lambda_es());
  return evocpg::cli::run_command_line(argc, argv);
}
