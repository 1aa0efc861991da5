#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/eval/evaluator.hpp"
#include "run/generation_loop.hpp"

namespace evocpg {

struct GenerationProgress {
  int generation = 0;
  double best = 0.0;
  double mean = 0.0;
  std::size_t evaluations = 0;  // in this generation
  double wall_time_s = 0.0;     // of this generation
  int workers = 0;
};

// One line per generation on stderr: the generations done of those planned (counted as status,
// show and the result line count them: generation 0 included), best, mean, evaluations per
// second and the time left. On a terminal the line also carries a bar and is redrawn in place.
// `total_generations` is what the optimiser plans (planned_generations()); the workers shown
// are those `evaluator` has.
class ProgressReporter final : public GenerationObserver {
 public:
  // `prefix` starts each line (the run's name, when several runs share `out`).
  ProgressReporter(int total_generations, const Evaluator& evaluator, bool terminal,
                   std::FILE* out = stderr, std::string prefix = "");

  void generation_done(const GenerationOutcome& outcome) override;
  void report(const GenerationProgress& progress);
  // Ends a line redrawn in place.
  void finish();

  static bool stderr_is_terminal();

 private:
  const Evaluator& evaluator_;
  int total_;
  bool terminal_;
  std::FILE* out_;
  std::string prefix_;
  double elapsed_s_ = 0.0;
  std::size_t evaluations_ = 0;
  std::vector<double> generation_times_;  // of the generations reported, for the ETA
  int reported_ = 0;
};

std::string format_duration(double seconds);  // "1:02:03" or "2:03"

}  // namespace evocpg
