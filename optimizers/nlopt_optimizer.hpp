#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/search_space.hpp"
#include "core/optimize/incumbent.hpp"
#include "core/optimize/optimizer.hpp"
#include "optimizers/nlopt_settings.hpp"
#include "optimizers/point_request_thread.hpp"

namespace evocpg {

// An NLopt algorithm over the search space's continuous bounds [min, max], behind ask/tell.
//
// NLopt drives its own loop and calls the objective for one point at a time, each point
// possibly depending on every value before it. NLopt therefore runs on its own thread
// (PointRequestThread) and each generation is a batch of one: the point NLopt is waiting for.
// Population-based algorithms (CRS2, ISRES, ESCH) could evaluate a population in parallel,
// but NLopt's C API offers no way to obtain the next point before the current value is
// returned, so that parallelism is lost: one evaluator worker is busy at a time.
//
// Candidates carry values only (bits stay empty): NLopt's points are not on the binary grid.
//
// NLopt cannot save its internal state. save() records what determines it instead: the
// settings, the start and every fitness told. load() runs NLopt again from the same seed
// (nlopt_srand, thread-local in NLopt), answers its first requests from that history, and
// checks that it asked for the same points (a hash of their bit patterns), so a resumed run
// asks exactly what the uninterrupted one would.
//
// A NaN fitness (a failed evaluation) is handed to NLopt as +inf and never becomes best().
class NloptOptimizer final : public IncumbentOptimizer {
 public:
  // Throws std::invalid_argument for an invalid space or settings, or a start of the wrong
  // size; std::runtime_error when NLopt rejects the problem.
  NloptOptimizer(SearchSpace space, NloptSettings settings);
  ~NloptOptimizer() override;

  int generation() const override { return static_cast<int>(told_.size()); }
  // Throws std::logic_error once done().
  const std::vector<Candidate>& ask() override;
  // Exactly one fitness. Throws std::invalid_argument for another count, std::logic_error
  // once done().
  void tell(const std::vector<double>& fitness) override;

  const std::vector<double>& start() const { return start_; }
  int evaluations() const { return static_cast<int>(told_.size()); }

 private:
  struct Replay;

  nlohmann::json settings_json() const override;
  nlohmann::json save_fields() const override;
  // Accepts only a state saved with the same settings over a space of the same bounds; throws
  // std::runtime_error when the replay does not reproduce the saved points.
  void load_fields(const nlohmann::json& state) override;

  std::unique_ptr<PointRequestThread> start_solver(std::shared_ptr<Replay> replay);
  double minimised(double fitness) const;
  void finish(std::string reason);

  NloptSettings settings_;
  std::vector<double> lower_;
  std::vector<double> upper_;
  std::vector<double> start_;

  std::vector<double> told_;   // every fitness told, in order
  std::uint64_t points_hash_;  // of every point told
  std::vector<Candidate> batch_;
  std::unique_ptr<PointRequestThread> solver_;
};

}  // namespace evocpg
