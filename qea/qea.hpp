#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/eval/random.hpp"
#include "core/eval/search_space.hpp"
#include "core/optimize/incumbent.hpp"
#include "core/optimize/optimizer.hpp"
#include "qea/qea_settings.hpp"

namespace evocpg::qea {

// Quantum-inspired evolutionary algorithm, following the procedure of Han & Kim 2002 as in
// Han's own implementation:
//   t = 0: observe P(0) from Q(0), repair, evaluate, store B(0) and b.
//   while not terminated: t = t + 1; observe P(t) from Q(t-1), repair, evaluate; rotate Q
//   towards each individual's own B_i(t-1); store B(t) and b; migrate globally or locally.
// Each ask()/tell() pair is one generation. Observation is the only use of randomness here;
// repairs draw from derive_seed(seed, generation, candidate index).
//
// A NaN fitness (a failed evaluation) counts as the worst possible value, +inf when minimising
// and -inf when maximising, so it never displaces a real solution from B or b.
class Qea final : public IncumbentOptimizer {
 public:
  Qea(SearchSpace space, QeaSettings settings, Repair repair = {});

  int generation() const override { return generation_; }
  // Throws std::logic_error once done().
  const std::vector<Candidate>& ask() override;
  // Throws std::invalid_argument when the count does not match ask(), std::logic_error once
  // done().
  void tell(const std::vector<double>& fitness) override;

  const QeaSettings& settings() const { return settings_; }
  int bits_per_individual() const { return bits_per_individual_; }
  // Q-bit angles of one individual: alpha_k = cos(theta_k), beta_k = sin(theta_k).
  std::span<const double> q_angles(int individual) const;
  // B(t): the best solution each individual has attracted so far (after migration).
  const std::vector<Solution>& stored_bests() const { return stored_bests_; }
  // Han's termination statistic: mean over individuals of prod_k P(observing b_k); 0 before
  // the first tell().
  double best_observation_probability() const;

 private:
  nlohmann::json settings_json() const override;
  nlohmann::json save_fields() const override;
  // Accepts only a state saved by a Qea with the same search space size and settings.
  void load_fields(const nlohmann::json& state) override;
  std::string budget_setting() const override { return "max_generations"; }
  void continue_under_larger_budget() override;

  void observe_batch();
  void store_initial_bests(const std::vector<double>& fitness);
  void rotate_towards_stored_bests(const std::vector<double>& fitness);
  void store_bests(const std::vector<double>& fitness);
  void select_global_best();
  void migrate();
  void check_termination();
  bool at_least_as_good(double candidate, double reference) const;
  double worst_fitness() const;
  Solution solution_of(const Candidate& candidate, double fitness) const;

  QeaSettings settings_;
  Repair repair_;
  int bits_per_individual_ = 0;

  int generation_ = 0;
  Rng rng_;
  std::vector<double> theta_;           // population x bits_per_individual_, row-major
  std::vector<Candidate> batch_;        // P(t), pending evaluation
  std::vector<Solution> stored_bests_;  // B(t)
};

}  // namespace evocpg::qea
