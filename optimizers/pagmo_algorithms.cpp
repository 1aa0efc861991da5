#include "optimizers/pagmo_algorithms.hpp"

#include <algorithm>
#include <string>

#include "core/config/config_error.hpp"
#include "core/config/key_declarations.hpp"
#include "optimizers/pagmo_settings_reader.hpp"

namespace evocpg {

namespace {

using config::FieldSpec;

// The keys of an algorithm's settings, `pagmo.<algorithm>.<setting>`, added after runs were
// stored: at pagmo's defaults they leave every stored config's hash alone.
class Settings {
 public:
  explicit Settings(std::string algorithm) : prefix_("pagmo." + std::move(algorithm) + ".") {}

  Settings& real(const std::string& name, double def, std::optional<config::Bound> lo,
                 std::optional<config::Bound> hi, std::string doc) {
    keys_.push_back(config::declare::added_later(
        config::declare::real(prefix_ + name, def, lo, hi, "", std::move(doc))));
    return *this;
  }
  Settings& integer(const std::string& name, std::int64_t def, config::Bound lo, config::Bound hi,
                    std::string doc) {
    keys_.push_back(config::declare::added_later(
        config::declare::integer(prefix_ + name, def, lo, hi, std::move(doc))));
    return *this;
  }
  Settings& boolean(const std::string& name, bool def, std::string doc) {
    keys_.push_back(config::declare::added_later(
        config::declare::boolean(prefix_ + name, def, std::move(doc))));
    return *this;
  }
  Settings& choice(const std::string& name, std::string def, std::vector<std::string> choices,
                   std::string doc) {
    keys_.push_back(config::declare::added_later(config::declare::choice(
        prefix_ + name, std::move(def), std::move(choices), std::move(doc))));
    return *this;
  }
  Settings& text(const std::string& name, std::string def, std::string doc) {
    keys_.push_back(config::declare::added_later(
        config::declare::text(prefix_ + name, std::move(def), std::move(doc))));
    return *this;
  }
  // The convergence tolerances of cmaes, xnes, sade, de1220 and de: an evolve that finds its
  // population flatter than either returns without evaluating, which ends the search.
  Settings& tolerances() {
    using namespace config::declare;
    return real("ftol", 1e-6, at_least(0), {},
                "Stop when the population's best and worst fitness differ by less (0 never).")
        .real("xtol", 1e-6, at_least(0), {},
              "Stop when the population's spread in the parameters is less (0 never).");
  }
  std::vector<FieldSpec> keys() const { return keys_; }

 private:
  std::string prefix_;
  std::vector<FieldSpec> keys_;
};

PagmoAlgorithm cmaes() {
  using namespace config::declare;
  return {
      .name = "cmaes",
      .summary = "covariance matrix adaptation evolution strategy (Hansen)",
      .generational = true,
      .integers = false,
      .keys =
          Settings("cmaes")
              .real("cc", -1, at_least(-1.0), at_most(1),
                    "Backward time horizon of the evolution path (-1: automatic).")
              .real("cs", -1, at_least(-1.0), at_most(1), "Step-size cumulation (-1: automatic).")
              .real("c1", -1, at_least(-1.0), at_most(1),
                    "Learning rate of the rank-one update (-1: automatic).")
              .real("cmu", -1, at_least(-1.0), at_most(1),
                    "Learning rate of the rank-mu update (-1: automatic).")
              .real("sigma0", 0.5, above(0), {},
                    "Initial step size, as a fraction of each parameter's range.")
              .tolerances()
              .boolean("force_bounds", true,
                       "Clamp the points it draws into [min, max] before they are evaluated, so "
                       "that it learns from the points evaluated (pagmo's default is false).")
              .keys(),
      .min_population = [](const config::Config&) { return 5; },
  };
}

PagmoAlgorithm xnes() {
  using namespace config::declare;
  return {
      .name = "xnes",
      .summary = "exponential natural evolution strategy (Glasmachers et al.)",
      .generational = true,
      .integers = false,
      .keys = Settings("xnes")
                  .real("eta_mu", -1, at_least(-1.0), at_most(1),
                        "Learning rate of the mean (-1: automatic, 1).")
                  .real("eta_sigma", -1, at_least(-1.0), at_most(1),
                        "Learning rate of the step size (-1: automatic).")
                  .real("eta_b", -1, at_least(-1.0), at_most(1),
                        "Learning rate of the covariance (-1: automatic).")
                  .real("sigma0", -1, at_least(-1.0), at_most(1),
                        "Initial search width as a fraction of each parameter's range (-1: 0.5).")
                  .tolerances()
                  .boolean("force_bounds", true,
                           "Clamp the points it draws into [min, max] before they are evaluated "
                           "(pagmo's default is false).")
                  .keys(),
      .min_population = [](const config::Config&) { return 5; },
  };
}

PagmoAlgorithm sade() {
  using namespace config::declare;
  return {
      .name = "sade",
      .summary = "self-adaptive differential evolution (jDE or iDE adaptation)",
      .generational = true,
      .integers = false,
      .keys = Settings("sade")
                  .integer("variant", 2, at_least(1), at_most(18),
                           "Mutation variant (1-18; 2 is rand/1/exp).")
                  .integer("variant_adptv", 1, at_least(1), at_most(2), "Adaptation: 1 jDE, 2 iDE.")
                  .tolerances()
                  .keys(),
      .min_population = [](const config::Config&) { return 7; },
  };
}

PagmoAlgorithm de1220() {
  using namespace config::declare;
  return {
      .name = "de1220",
      .summary = "differential evolution that adapts its variant too (pagmo's DE 1220)",
      .generational = true,
      .integers = false,
      .keys = Settings("de1220")
                  .text("allowed_variants", "2,3,7,10,13,14,15,16",
                        "Mutation variants it adapts among (comma-separated, each in 1-18).")
                  .integer("variant_adptv", 1, at_least(1), at_most(2), "Adaptation: 1 jDE, 2 iDE.")
                  .tolerances()
                  .keys(),
      .min_population = [](const config::Config&) { return 7; },
  };
}

PagmoAlgorithm de() {
  using namespace config::declare;
  return {
      .name = "de",
      .summary = "differential evolution (Storn & Price)",
      .generational = true,
      .integers = false,
      .keys = Settings("de")
                  .real("F", 0.8, at_least(0), at_most(1), "Weight of the difference vector.")
                  .real("CR", 0.9, at_least(0), at_most(1), "Crossover probability.")
                  .integer("variant", 2, at_least(1), at_most(10),
                           "Mutation variant (1-10; 2 is rand/1/exp).")
                  .tolerances()
                  .keys(),
      .min_population = [](const config::Config&) { return 5; },
  };
}

Settings particle_swarm_settings(const std::string& name) {
  using namespace config::declare;
  return Settings(name)
      .real("omega", 0.7298, at_least(0), at_most(1),
            "Inertia weight, or the constriction coefficient (variants 5, 6).")
      .real("eta1", 2.05, at_least(0), at_most(4), "Pull towards the particle's own best.")
      .real("eta2", 2.05, at_least(0), at_most(4), "Pull towards its neighbours' best.")
      .real("max_vel", 0.5, above(0), at_most(1), "Largest velocity, as a fraction of each range.")
      .integer("variant", 5, at_least(1), at_most(6), "Velocity update variant (1-6).")
      .integer("neighb_type", 2, at_least(1), at_most(4),
               "Swarm topology: 1 gbest, 2 lbest, 3 von Neumann, 4 adaptive random.")
      .integer("neighb_param", 4, at_least(1), at_most(kMaxBatch),
               "Neighbourhood size (lbest: 2 to 2 x population + 1, a ring of neighb_param / 2 "
               "to each side; adaptive random: the most each particle informs).");
}

// pso_gen's lbest topology links each particle to the neighb_param / 2 particles on either
// side of it in a ring of the swarm, and wraps an index around the ring by adding or taking
// the swarm's size once: a radius beyond the population gives indices outside the swarm (a
// crash, or a huge allocation), and a radius of 0 no neighbour at all, whose best pagmo then
// reads from an empty list.
void lbest_ring_fits(const config::Config& config, int population) {
  const PagmoSettingsReader s(config, "pso_gen");
  if (s.count("neighb_type") != 2) return;
  const unsigned most = 2 * static_cast<unsigned>(population) + 1;
  const unsigned param = s.count("neighb_param");
  if (param < 2 || param > most) {
    s.refuse("neighb_param",
             "in [2, " + std::to_string(most) +
                 "] with neighb_type 2 (lbest) and a population of " + std::to_string(population) +
                 ": the ring reaches neighb_param / 2 particles to each side, at least one and "
                 "at most the population");
  }
}

PagmoAlgorithm pso_gen() {
  return {
      .name = "pso_gen",
      .summary = "particle swarm that moves every particle, then evaluates the swarm",
      .generational = true,
      .integers = false,
      .keys = particle_swarm_settings("pso_gen").keys(),
      .min_population = [](const config::Config&) { return 2; },
      .check_population = lbest_ring_fits,
  };
}

PagmoAlgorithm gaco() {
  using namespace config::declare;
  return {
      .name = "gaco",
      .summary = "extended ant colony optimisation (Schlueter); integers too",
      .generational = true,
      .integers = true,
      .keys = Settings("gaco")
                  .integer("ker", 63, at_least(1), at_most(kMaxBatch),
                           "Solutions kept in the archive; the population must be at least this.")
                  .real("q", 1.0, at_least(0), {}, "Convergence speed.")
                  .real("oracle", 0.0, {}, {}, "Oracle of the penalty method.")
                  .real("acc", 0.01, at_least(0), {}, "Accuracy of the penalties' spacing.")
                  .integer("threshold", 1, at_least(1), at_most(1e8),
                           "Generations after which q becomes 0.01.")
                  .integer("n_gen_mark", 7, at_least(1), at_most(1e8),
                           "Convergence speed of the standard deviations.")
                  .integer("impstop", 100000, at_least(0), at_most(1e9),
                           "Stop after this many generations without improvement (0 never).")
                  .integer("evalstop", 100000, at_least(0), at_most(1e9),
                           "Stop after this many evaluations without improvement (0 never).")
                  .real("focus", 0.0, at_least(0), {}, "Greediness towards the best solution.")
                  .keys(),
      .min_population =
          [](const config::Config& config) {
            return static_cast<int>(config.integer("pagmo.gaco.ker"));
          },
  };
}

PagmoAlgorithm sga() {
  using namespace config::declare;
  return {
      .name = "sga",
      .summary = "simple genetic algorithm; integers too",
      .generational = true,
      .integers = true,
      .keys =
          Settings("sga")
              .real("cr", 0.9, at_least(0), at_most(1), "Crossover probability.")
              .real("eta_c", 1.0, at_least(1), at_most(100), "Distribution index of sbx crossover.")
              .real("m", 0.02, at_least(0), at_most(1), "Mutation probability.")
              .real("param_m", 1.0, at_least(0), at_most(100),
                    "Distribution index (polynomial, in [1, 100]) or width (gaussian, uniform: "
                    "in [0, 1]) of mutation.")
              .integer("param_s", 2, at_least(1), at_most(kMaxBatch),
                       "Tournament size, or the best kept by truncated selection.")
              .choice("crossover", "exponential", {"exponential", "binomial", "single", "sbx"},
                      "Crossover operator.")
              .choice("mutation", "polynomial", {"polynomial", "gaussian", "uniform"},
                      "Mutation operator.")
              .choice("selection", "tournament", {"tournament", "truncated"}, "Selection operator.")
              .keys(),
      .min_population =
          [](const config::Config& config) {
            return std::max(2, static_cast<int>(config.integer("pagmo.sga.param_s")));
          },
      .check_population =
          [](const config::Config& config, int population) {
            if (config.text("pagmo.sga.crossover") == "sbx" && population % 2 != 0) {
              refuse_pagmo_population(
                  config, population,
                  "sga with crossover sbx needs an even population (sbx crosses pairs)");
            }
          },
  };
}

PagmoAlgorithm simulated_annealing() {
  using namespace config::declare;
  return {
      .name = "simulated_annealing",
      .summary =
          "Corana's simulated annealing on the population's best; each evolve anneals "
          "from Ts to Tf anew",
      .generational = false,
      .integers = false,
      .keys = Settings("simulated_annealing")
                  .real("Ts", 10.0, above(0), {}, "Starting temperature.")
                  .real("Tf", 0.1, above(0), {}, "Final temperature (below Ts).")
                  .integer("n_T_adj", 10, at_least(1), at_most(1e6),
                           "Temperature adjustments of a schedule.")
                  .integer("n_range_adj", 1, at_least(1), at_most(1e6),
                           "Range adjustments at each temperature.")
                  .integer("bin_size", 20, at_least(1), at_most(1e6),
                           "Mutations per acceptance-rate estimate.")
                  .real("start_range", 1.0, above(0), at_most(1),
                        "Starting mutation range, as a fraction of each range.")
                  .keys(),
      .min_population = [](const config::Config&) { return 1; },
  };
}

// pagmo's bee colony counts each food source's failed trials inside one evolve and forgets
// them after it, so that a source is given up only within an evolve of several generations.
PagmoAlgorithm bee_colony() {
  using namespace config::declare;
  return {
      .name = "bee_colony",
      .summary = "artificial bee colony (Karaboga)",
      .generational = false,
      .integers = false,
      .keys = Settings("bee_colony")
                  .integer("limit", 20, at_least(1), at_most(1e8),
                           "Failed trials after which a food source is given up.")
                  .integer("gen", 20, at_least(1), at_most(1e6),
                           "Generations of one evolve: pagmo forgets the failed trials between "
                           "evolves, so a source is given up only within one.")
                  .keys(),
      .min_population = [](const config::Config&) { return 2; },
  };
}

}  // namespace

const std::vector<PagmoAlgorithm>& pagmo_algorithms() {
  static const std::vector<PagmoAlgorithm> algorithms = {
      cmaes(),     xnes(), sade(), de1220(), de(), pso_gen(), gaco(), sga(), simulated_annealing(),
      bee_colony()};
  return algorithms;
}

const PagmoAlgorithm* find_pagmo_algorithm(const std::string& name) {
  const auto& all = pagmo_algorithms();
  const auto found = std::find_if(all.begin(), all.end(), [&](const PagmoAlgorithm& algorithm) {
    return algorithm.name == name;
  });
  return found == all.end() ? nullptr : &*found;
}

void refuse_pagmo_population(const config::Config& config, int population,
                             const std::string& need) {
  throw config::ConfigError(
      config.where("pagmo.population"), "pagmo.population",
      need + ", not " + std::to_string(population) +
          (config.integer("pagmo.population") == 0 ? " (pagmo.population 0 takes qea.population x "
                                                     "qea.observations)"
                                                   : ""));
}

nlohmann::json pagmo_algorithm_settings(const PagmoAlgorithm& algorithm,
                                        const config::Config& config) {
  nlohmann::json settings = nlohmann::json::object();
  for (const FieldSpec& key : algorithm.keys)
    settings[key.path] = config::to_text(config.value(key.path));
  return settings;
}

}  // namespace evocpg
