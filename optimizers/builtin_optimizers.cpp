#include "optimizers/builtin_optimizers.hpp"

#include <string>

#include "core/config/key_declarations.hpp"
#include "core/config/section_table.hpp"
#include "optimizers/nlopt_optimizer.hpp"
#include "optimizers/pagmo_optimizer_type.hpp"
#include "optimizers/polished_qea.hpp"
#include "optimizers/random_search.hpp"
#include "qea/qea.hpp"

namespace evocpg {

namespace {

std::uint64_t run_seed(const config::Config& config) {
  return static_cast<std::uint64_t>(config.integer("seed"));
}

int qea_batch(const config::Config& config) {
  return static_cast<int>(config.integer("qea.population") * config.integer("qea.observations"));
}

// QEA's keys (Han & Kim 2002) and QeaSettings, bound once; the struct holds the defaults.
const config::SectionTable<qea::QeaSettings>& qea_table() {
  using namespace config::declare;
  static const auto table = [] {
    config::SectionTable<qea::QeaSettings> t;
    t.integer(
         "qea.population", [](auto& s) -> auto& { return s.population; }, at_least(1),
         at_most(10000), "Number of Q-bit individuals.")
        .integer(
            "qea.observations", [](auto& s) -> auto& { return s.observations; }, at_least(1),
            at_most(100), "Observations of each individual.")
        .integer(
            "qea.generations", [](auto& s) -> auto& { return s.max_generations; }, at_least(0),
            at_most(1e8), "Generations after the initial one (Han's MAXGENS).")
        .real(
            "qea.rotation.theta1", [](auto& s) -> auto& { return s.rotation_table[0]; }, {}, {},
            "pi", "x=0, b=0, f(x) worse than f(B_i).")
        .real(
            "qea.rotation.theta2", [](auto& s) -> auto& { return s.rotation_table[1]; }, {}, {},
            "pi", "x=0, b=0, f(x) not worse.")
        .real(
            "qea.rotation.theta3", [](auto& s) -> auto& { return s.rotation_table[2]; }, {}, {},
            "pi", "x=0, b=1, f(x) worse.")
        .real(
            "qea.rotation.theta4", [](auto& s) -> auto& { return s.rotation_table[3]; }, {}, {},
            "pi", "x=0, b=1, f(x) not worse.")
        .real(
            "qea.rotation.theta5", [](auto& s) -> auto& { return s.rotation_table[4]; }, {}, {},
            "pi", "x=1, b=0, f(x) worse.")
        .real(
            "qea.rotation.theta6", [](auto& s) -> auto& { return s.rotation_table[5]; }, {}, {},
            "pi", "x=1, b=0, f(x) not worse.")
        .real(
            "qea.rotation.theta7", [](auto& s) -> auto& { return s.rotation_table[6]; }, {}, {},
            "pi", "x=1, b=1, f(x) worse.")
        .real(
            "qea.rotation.theta8", [](auto& s) -> auto& { return s.rotation_table[7]; }, {}, {},
            "pi", "x=1, b=1, f(x) not worse.")
        .integer(
            "qea.local_group", [](auto& s) -> auto& { return s.local_group_size; }, at_least(1),
            at_most(10000), "Individuals per local-migration group.")
        .integer(
            "qea.local_period", [](auto& s) -> auto& { return s.local_period; }, at_least(1),
            at_most(1e8), "Generations between local migrations.")
        .integer(
            "qea.global_period", [](auto& s) -> auto& { return s.global_period; }, at_least(1),
            at_most(1e8), "Generations between global migrations.")
        .real(
            "qea.gamma", [](auto& s) -> auto& { return s.gamma; }, at_least(0), at_most(1), "",
            "Stop when the mean probability of observing b reaches gamma; 0 disables.")
        .real(
            "qea.h_epsilon", [](auto& s) -> auto& { return s.h_epsilon; }, at_least(0), below(0.5),
            "", "H-epsilon gate: keep |alpha|^2, |beta|^2 in [eps, 1-eps]; 0 disables.");
    return t;
  }();
  return table;
}

// The NLopt polish after QEA (optimizer.kind=qea): "none", or the local algorithm.
struct QeaPolish {
  std::string algorithm = "none";
  int evaluations = 100;
  double step = 0.01;
};

const config::SectionTable<QeaPolish>& polish_table() {
  using namespace config::declare;
  static const auto table = [] {
    config::SectionTable<QeaPolish> t;
    t.choice(
         "optimizer.polish", [](auto& s) -> auto& { return s.algorithm; },
         {"none", "LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX"},
         "Local NLopt algorithm that polishes QEA's best solution b after QEA ends "
         "(optimizer.kind=qea only).")
        .integer(
            "optimizer.polish_evaluations", [](auto& s) -> auto& { return s.evaluations; },
            at_least(1), at_most(kMaxEvaluations),
            "Evaluation budget of the polish, on top of QEA's.")
        .real(
            "optimizer.polish_step", [](auto& s) -> auto& { return s.step; }, above(0), at_most(1),
            "", "Initial step of the polish as a fraction of each parameter's range.");
    return t;
  }();
  return table;
}

qea::QeaSettings qea_settings(const config::Config& config, bool minimize) {
  qea::QeaSettings s = qea_table().decode(config);
  s.minimize = minimize;
  s.seed = run_seed(config);
  return s;
}

std::vector<config::FieldSpec> qea_keys() {
  std::vector<config::FieldSpec> keys = qea_table().keys();
  for (config::FieldSpec& key : polish_table().keys()) keys.push_back(std::move(key));
  return keys;
}

std::vector<config::CountLimit> qea_count_limits() {
  using namespace config::declare;
  return {
      at_most_count("candidates per generation",
                    {sum_of({"qea.population"}), sum_of({"qea.observations"})}, kMaxBatch),
      at_most_count("evaluations of a QEA run",
                    {sum_of({"qea.population"}), sum_of({"qea.observations"}),
                     sum_of({"qea.generations"}, 1.0)},
                    kMaxEvaluations),
  };
}

std::unique_ptr<Optimizer> make_qea(const config::Config& config, const Problem& problem) {
  const qea::QeaSettings settings = qea_settings(config, problem.minimize);
  const QeaPolish polish_keys = polish_table().decode(config);
  if (polish_keys.algorithm == "none") {
    return std::make_unique<qea::Qea>(problem.space, settings, problem.repair);
  }
  require_continuous(config, problem, "optimizer.polish", "optimizer.polish");
  NloptSettings polish;
  polish.algorithm = polish_keys.algorithm;
  polish.max_evaluations = polish_keys.evaluations;
  polish.initial_step = polish_keys.step;
  return std::make_unique<PolishedQea>(problem.space, settings, polish);
}

OptimizerPlan qea_plan(const config::Config& config) {
  OptimizerPlan plan;
  plan.batch_size = qea_batch(config);
  plan.generations = static_cast<int>(config.integer("qea.generations")) + 1;
  plan.evaluations = plan.batch_size * plan.generations;
  if (config.text("optimizer.polish") != "none") {
    const int polish = static_cast<int>(config.integer("optimizer.polish_evaluations"));
    plan.generations += polish;
    plan.evaluations += polish;
  }
  return plan;
}

// QEA reads its number of generations only to stop; a polish starts where QEA stopped, so a
// polished run cannot be given more generations afterwards.
std::vector<std::string> qea_extendable_budgets(const config::Config& config) {
  if (config.text("optimizer.polish") != "none") return {};
  return {"qea.generations"};
}

OptimizerType qea_type() {
  return {.name = "qea",
          .summary = "Han & Kim's QEA (qea.*), with optimizer.polish after it if set",
          .keys = qea_keys(),
          .count_limits = qea_count_limits(),
          .make = make_qea,
          .plan = qea_plan,
          .extendable_budgets = qea_extendable_budgets};
}

// NLopt's keys and NloptSettings, bound once. The budget is every optimiser's
// (optimizer.evaluations, whose 0 means QEA's), so make_nlopt sets it.
const config::SectionTable<NloptSettings>& nlopt_table() {
  using namespace config::declare;
  static const auto table = [] {
    config::SectionTable<NloptSettings> t;
    t.choice(
         "optimizer.algorithm", [](auto& s) -> auto& { return s.algorithm; },
         {"GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "GN_DIRECT", "LN_BOBYQA",
          "LN_NELDERMEAD", "LN_SBPLX", "LN_COBYLA"},
         "NLopt algorithm of optimizer.kind=nlopt (GN_: global, LN_: local from a random "
         "start drawn from the seed).")
        .declared(evaluation_budget_key())
        .integer(
            "optimizer.population", [](auto& s) -> auto& { return s.population; }, at_least(0),
            at_most(kMaxBatch),
            "Population of GN_CRS2_LM, GN_ISRES, GN_ESCH; 0 keeps NLopt's default.")
        .real(
            "optimizer.initial_step", [](auto& s) -> auto& { return s.initial_step; }, at_least(0),
            at_most(1), "",
            "Initial step of the LN_ algorithms as a fraction of each parameter's range; 0 "
            "keeps NLopt's default.");
    return t;
  }();
  return table;
}

std::unique_ptr<Optimizer> make_nlopt(const config::Config& config, const Problem& problem) {
  require_continuous(config, problem, "optimizer.kind", "optimizer.kind=nlopt");
  NloptSettings settings = nlopt_table().decode(config);
  settings.max_evaluations = evaluation_budget(config);
  settings.minimize = problem.minimize;
  settings.seed = run_seed(config);
  return std::make_unique<NloptOptimizer>(problem.space, settings);
}

// NLopt asks for one point at a time: each generation is one evaluation.
OptimizerPlan nlopt_plan(const config::Config& config) {
  const int budget = evaluation_budget(config);
  return {.batch_size = 1, .generations = budget, .evaluations = budget};
}

OptimizerType nlopt_type() {
  return {.name = "nlopt",
          .summary = "optimizer.algorithm over the parameters' [min, max]",
          .keys = nlopt_table().keys(),
          .count_limits = {},
          .make = make_nlopt,
          .plan = nlopt_plan};
}

int random_batch(const config::Config& config) {
  const auto batch = config.integer("optimizer.batch");
  return batch > 0 ? static_cast<int>(batch) : qea_batch(config);
}

std::unique_ptr<Optimizer> make_random(const config::Config& config, const Problem& problem) {
  RandomSearchSettings settings;
  settings.max_evaluations = evaluation_budget(config);
  settings.batch = random_batch(config);
  settings.minimize = problem.minimize;
  settings.seed = run_seed(config);
  return std::make_unique<RandomSearch>(problem.space, settings, problem.repair);
}

OptimizerPlan random_plan(const config::Config& config) {
  const int budget = evaluation_budget(config);
  const int batch = random_batch(config);
  return {.batch_size = batch, .generations = (budget + batch - 1) / batch, .evaluations = budget};
}

OptimizerType random_type() {
  using namespace config::declare;
  return {.name = "random",
          .summary = "uniform bit strings",
          .keys = {evaluation_budget_key(),
                   integer("optimizer.batch", 0, at_least(0), at_most(kMaxBatch),
                           "Candidates per generation of random search; 0 means "
                           "qea.population x qea.observations.")},
          .count_limits = {},
          .make = make_random,
          .plan = random_plan};
}

}  // namespace

std::vector<OptimizerType> builtin_optimizers() {
  return {qea_type(), nlopt_type(), random_type(), pagmo_optimizer_type()};
}

}  // namespace evocpg
