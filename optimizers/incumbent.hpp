#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "optimizers/optimizer.hpp"

namespace evocpg {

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
// and best() answered once for all of them. best() throws std::logic_error before the first
// tell().
class IncumbentOptimizer : public Optimizer {
 public:
  bool done() const override { return incumbent_.done(); }
  std::string termination_reason() const override { return incumbent_.termination_reason(); }
  bool has_best() const override { return incumbent_.has_best(); }
  Solution best() const override { return incumbent_.best(name_); }

 protected:
  explicit IncumbentOptimizer(const char* name) : name_(name) {}

  Incumbent incumbent_;

 private:
  const char* name_;  // for the message of a best() asked too early
};

}  // namespace evocpg
