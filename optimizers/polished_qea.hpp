#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/search_space.hpp"
#include "core/optimize/optimizer.hpp"
#include "optimizers/nlopt_optimizer.hpp"
#include "optimizers/nlopt_settings.hpp"
#include "qea/qea.hpp"
#include "qea/qea_settings.hpp"

namespace evocpg {

// The hybrid: QEA runs to its own termination, then a local NLopt algorithm polishes its best
// solution b. QEA finds the basin on its binary grid; the local algorithm, started at b,
// resolves it below the grid's spacing. Every generation of the polish is one point.
//
// The polish's first point is b itself for LN_BOBYQA, LN_NELDERMEAD and LN_SBPLX; its fitness
// is known, so it is told without an evaluation. `polish_evaluations` counts only the
// evaluations actually asked for. best() is b until the polish finds something strictly
// better, so the polish can only improve or keep b.
class PolishedQea final : public Optimizer {
 public:
  // `polish.start` is ignored (it is b); polish.max_evaluations is the polish budget.
  PolishedQea(SearchSpace space, qea::QeaSettings qea, NloptSettings polish);

  int generation() const override { return generation_; }
  // Throws std::logic_error once done().
  const std::vector<Candidate>& ask() override;
  void tell(const std::vector<double>& fitness) override;

  bool done() const override;
  std::string termination_reason() const override;
  bool has_best() const override { return qea_.has_best(); }
  Solution best() const override;

  // In the layout every optimiser shares (core/optimize/saved_state.hpp), its settings those of
  // the polish; the best and the end are recomputed from QEA's and the polish's states.
  nlohmann::json save() const override;
  // Also reads the layout of before (evocpg.polished_qea/1, without the shared fields).
  void load(const nlohmann::json& state) override;

  bool polishing() const { return polish_ != nullptr; }
  int polish_evaluations() const { return polish_evaluations_; }

 private:
  std::unique_ptr<NloptOptimizer> make_polish() const;
  void reuse_known_start();
  bool polish_budget_spent() const;
  bool better(double candidate, double reference) const;

  SearchSpace space_;
  NloptSettings polish_settings_;
  qea::Qea qea_;
  std::unique_ptr<NloptOptimizer> polish_;
  int generation_ = 0;
  int polish_evaluations_ = 0;
};

}  // namespace evocpg
