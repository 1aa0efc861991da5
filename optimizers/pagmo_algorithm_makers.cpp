#include "optimizers/pagmo_algorithm_makers.hpp"

#include <map>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/bfe.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config/config_error.hpp"
#include "optimizers/pagmo_settings_reader.hpp"

namespace evocpg {

namespace {

// pagmo checks its settings when the algorithm is made; what it refuses is named by the
// config's pagmo.algorithm key, with pagmo's reason.
template <class Make>
pagmo::algorithm made(const config::Config& config, Make make) {
  try {
    return pagmo::algorithm(make());
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(config.where("pagmo.algorithm"), "pagmo.algorithm",
                              std::string("pagmo refuses the settings: ") + e.what());
  }
}

// An algorithm that evaluates through a batch evaluator: the default bfe, which calls the
// problem's batch_fitness, so that a whole generation reaches our evaluator at once
// (thread_bfe would ignore it).
template <class Make>
pagmo::algorithm made_batched(const config::Config& config, Make make) {
  pagmo::algorithm algorithm = made(config, make);
  algorithm.extract<std::invoke_result_t<Make>>()->set_bfe(pagmo::bfe{});
  return algorithm;
}

// What sga's param_m is depends on the mutation: polynomial's distribution index, in
// [1, 100], or the width of gaussian and uniform mutation as a fraction of each range.
void mutation_parameter_fits(const PagmoSettingsReader& s) {
  const std::string mutation = s.text("mutation");
  const double param_m = s.real("param_m");
  if (mutation == "polynomial" && !(param_m >= 1.0 && param_m <= 100.0))
    s.refuse("param_m", "in [1, 100] with polynomial mutation (its distribution index)");
  if (mutation != "polynomial" && !(param_m >= 0.0 && param_m <= 1.0)) {
    s.refuse("param_m",
             "in [0, 1] with " + mutation + " mutation (its width, as a fraction of each range)");
  }
}

std::vector<unsigned> variants_of(const PagmoSettingsReader& s, const std::string& name) {
  std::vector<unsigned> variants;
  std::stringstream list(s.text(name));
  std::string item;
  while (std::getline(list, item, ',')) {
    std::size_t used = 0;
    int variant = 0;
    try {
      variant = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" 0123456789") != std::string::npos || variant < 1 ||
        variant > 18) {
      s.refuse(name, "a comma-separated list of variants in 1-18");
    }
    variants.push_back(static_cast<unsigned>(variant));
  }
  if (variants.empty()) s.refuse(name, "a comma-separated list of variants in 1-18");
  return variants;
}

using Make = pagmo::algorithm (*)(const config::Config&);

// Each algorithm of pagmo_algorithms() (whose keys these read), with gen = 1 and its memory on
// where it has one.
const std::map<std::string, Make, std::less<>>& makers() {
  static const std::map<std::string, Make, std::less<>> all = {
      {"cmaes",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "cmaes");
         return made(config, [&] {
           return pagmo::cmaes(1, s.automatic_or_fraction("cc"), s.automatic_or_fraction("cs"),
                               s.automatic_or_fraction("c1"), s.automatic_or_fraction("cmu"),
                               s.real("sigma0"), s.real("ftol"), s.real("xtol"), true,
                               s.boolean("force_bounds"));
         });
       }},
      {"xnes",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "xnes");
         return made(config, [&] {
           return pagmo::xnes(1, s.automatic_or_positive_fraction("eta_mu"),
                              s.automatic_or_positive_fraction("eta_sigma"),
                              s.automatic_or_positive_fraction("eta_b"),
                              s.automatic_or_positive_fraction("sigma0"), s.real("ftol"),
                              s.real("xtol"), true, s.boolean("force_bounds"));
         });
       }},
      {"sade",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "sade");
         return made(config, [&] {
           return pagmo::sade(1, s.count("variant"), s.count("variant_adptv"), s.real("ftol"),
                              s.real("xtol"), true);
         });
       }},
      {"de1220",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "de1220");
         const std::vector<unsigned> variants = variants_of(s, "allowed_variants");
         return made(config, [&] {
           return pagmo::de1220(1, variants, s.count("variant_adptv"), s.real("ftol"),
                                s.real("xtol"), true);
         });
       }},
      {"de",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "de");
         return made(config, [&] {
           return pagmo::de(1, s.real("F"), s.real("CR"), s.count("variant"), s.real("ftol"),
                            s.real("xtol"));
         });
       }},
      {"pso_gen",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "pso_gen");
         return made_batched(config, [&] {
           return pagmo::pso_gen(1, s.real("omega"), s.real("eta1"), s.real("eta2"),
                                 s.real("max_vel"), s.count("variant"), s.count("neighb_type"),
                                 s.count("neighb_param"), true);
         });
       }},
      {"gaco",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "gaco");
         return made_batched(config, [&] {
           return pagmo::gaco(1, s.count("ker"), s.real("q"), s.real("oracle"), s.real("acc"),
                              s.count("threshold"), s.count("n_gen_mark"), s.count("impstop"),
                              s.count("evalstop"), s.real("focus"), true);
         });
       }},
      {"sga",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "sga");
         mutation_parameter_fits(s);
         return made(config, [&] {
           return pagmo::sga(1, s.real("cr"), s.real("eta_c"), s.real("m"), s.real("param_m"),
                             s.count("param_s"), s.text("crossover"), s.text("mutation"),
                             s.text("selection"));
         });
       }},
      {"simulated_annealing",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "simulated_annealing");
         if (!(s.real("Tf") < s.real("Ts"))) s.refuse("Tf", "below pagmo.simulated_annealing.Ts");
         return made(config, [&] {
           return pagmo::simulated_annealing(s.real("Ts"), s.real("Tf"), s.count("n_T_adj"),
                                             s.count("n_range_adj"), s.count("bin_size"),
                                             s.real("start_range"));
         });
       }},
      {"bee_colony",
       [](const config::Config& config) {
         const PagmoSettingsReader s(config, "bee_colony");
         return made(config, [&] { return pagmo::bee_colony(s.count("gen"), s.count("limit")); });
       }},
  };
  return all;
}

}  // namespace

pagmo::algorithm make_pagmo_algorithm(const config::Config& config) {
  const std::string name = config.text("pagmo.algorithm");
  const auto found = makers().find(name);
  if (found == makers().end()) throw std::logic_error("no pagmo algorithm " + name);
  return found->second(config);
}

}  // namespace evocpg
