#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/eval/search_space.hpp"
#include "core/optimize/optimizer.hpp"

namespace evocpg {

// The termination reason of every optimiser that stops at `optimizer.evaluations`, as stores
// record it.
inline std::string evaluation_budget_reached(int budget) {
  return "evaluation budget of " + std::to_string(budget) + " reached";
}

// The best solution an optimiser has been told of, and how its search ended: what every
// optimiser answers has_best(), best(), done() and termination_reason() from.
class Incumbent {
 public:
  // True when `fitness` would replace the best so far, in the direction `minimize`. A NaN
  // (an evaluation that failed without a fitness) never does.
  bool beaten_by(double fitness, bool minimize) const {
    if (std::isnan(fitness)) return false;
    return !has_best_ || (minimize ? fitness < best_.fitness : fitness > best_.fitness);
  }
  void set_best(Solution best) {
    best_ = std::move(best);
    has_best_ = true;
  }
  bool has_best() const { return has_best_; }
  // Throws std::logic_error naming `optimizer` before anything was told.
  const Solution& best(const char* optimizer) const {
    if (!has_best_) throw std::logic_error(std::string(optimizer) + ": nothing evaluated yet");
    return best_;
  }

  void finish(std::string reason) {
    done_ = true;
    termination_reason_ = std::move(reason);
  }
  // The search goes on after all: its budget grew.
  void reopen() {
    done_ = false;
    termination_reason_.clear();
  }
  bool done() const { return done_; }
  const std::string& termination_reason() const { return termination_reason_; }

  // As a saved state holds it (`has_best` false: `best` is ignored).
  void restore(bool has_best, Solution best, bool done, std::string termination_reason) {
    has_best_ = has_best;
    best_ = has_best ? std::move(best) : Solution{};
    done_ = done;
    termination_reason_ = std::move(termination_reason);
  }

 private:
  Solution best_;
  bool has_best_ = false;
  bool done_ = false;
  std::string termination_reason_;  // empty while not done
};

// An optimiser whose best and end are an Incumbent: done(), termination_reason(), has_best()
// and best() answered once for all of them, and its saved state written and read in the
// layout every optimiser shares (core/optimize/saved_state.hpp). An optimiser of one's own
// derives from it and implements ask(), tell() and its own fields of the saved state.
// best() throws std::logic_error before the first tell().
class IncumbentOptimizer : public Optimizer {
 public:
  bool done() const override { return incumbent_.done(); }
  std::string termination_reason() const override { return incumbent_.termination_reason(); }
  bool has_best() const override { return incumbent_.has_best(); }
  Solution best() const override;

  nlohmann::json save() const final;
  // Refuses (std::invalid_argument) a state of another format, of other settings or of
  // another space, and leaves the optimiser as it was. A state saved under a smaller budget
  // (budget_setting()) is the exception: the search goes on from it under this optimiser's
  // larger one, as if it had been given that from the start (continue_under_larger_budget()).
  void load(const nlohmann::json& state) final;

  const SearchSpace& space() const { return space_; }

 protected:
  // `name` prefixes messages ("Qea" gives "Qea::best: nothing evaluated yet"); `format` names
  // the layout of the saved state. Throws std::invalid_argument for an invalid space.
  IncumbentOptimizer(const char* name, const char* format, SearchSpace space);

  // What the optimiser was made with, as JSON: a state saved with other settings is refused.
  virtual nlohmann::json settings_json() const = 0;
  // The optimiser's own fields of its saved state (not format, settings, best, done or
  // termination_reason).
  virtual nlohmann::json save_fields() const = 0;
  // Reads what save_fields() wrote; checks everything before changing a member, so that a
  // state it refuses leaves the optimiser as it was.
  virtual void load_fields(const nlohmann::json& state) = 0;
  // The field of settings_json() that is the search's budget, an integer, for an optimiser
  // whose search does not depend on it until it runs out; empty (the default) when a search
  // cannot be extended.
  virtual std::string budget_setting() const { return {}; }
  // After loading a state saved under a smaller budget: go on where a search given this
  // optimiser's budget from the start would (when the smaller one had ended the search).
  virtual void continue_under_larger_budget() {}

  const char* name() const { return name_; }

  Incumbent incumbent_;
  SearchSpace space_;

 private:
  bool saved_under_smaller_budget(const nlohmann::json& state) const;

  const char* name_;
  const char* format_;
};

}  // namespace evocpg
