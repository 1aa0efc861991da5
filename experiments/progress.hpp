#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace evocpg {

struct GenerationProgress {
  int generation = 0;
  double best = 0.0;
  double mean = 0.0;
  std::size_t evaluations = 0;  // in this generation
  double wall_time_s = 0.0;     // of this generation
  int workers = 0;
};

// One line per generation on stderr: generation, best, mean, evaluations per second and the
// time left. On a terminal the line also carries a bar and is redrawn in place.
class ProgressReporter {
 public:
  ProgressReporter(int total_generations, bool terminal, std::FILE* out = stderr);

  void report(const GenerationProgress& progress);
  void finish();

  static bool stderr_is_terminal();

 private:
  int total_;
  bool terminal_;
  std::FILE* out_;
  double elapsed_s_ = 0.0;
  std::size_t evaluations_ = 0;
  int reported_ = 0;
};

std::string format_duration(double seconds);  // "1:02:03" or "2:03"

}  // namespace evocpg
