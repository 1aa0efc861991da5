#include "run/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "run/eta.hpp"

namespace evocpg {

ProgressReporter::ProgressReporter(int total_generations, const Evaluator& evaluator, bool terminal,
                                   std::FILE* out, std::string prefix)
    : evaluator_(evaluator),
      total_(std::max(1, total_generations)),
      terminal_(terminal),
      out_(out),
      prefix_(std::move(prefix)) {}

void ProgressReporter::generation_done(const GenerationOutcome& outcome) {
  report({outcome.generation, outcome.optimizer.best().fitness, outcome.mean_fitness,
          outcome.results.size(), outcome.wall_time_s, evaluator_.workers()});
}

bool ProgressReporter::stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

void ProgressReporter::report(const GenerationProgress& p) {
  elapsed_s_ += p.wall_time_s;
  evaluations_ += p.evaluations;
  generation_times_.push_back(p.wall_time_s);
  ++reported_;
  const double rate = elapsed_s_ > 0 ? static_cast<double>(evaluations_) / elapsed_s_ : 0.0;
  const int done = std::min(p.generation + 1, total_);
  const double eta = eta_seconds(generation_times_, total_ - done);
  std::string line =
      prefix_ + fmt::format("gen {:>4}/{}  best {:<12.6g} mean {:<12.6g} {:>8.1f} eval/s  ",
                            p.generation + 1, total_, p.best, p.mean, rate);
  if (p.workers > 0) line += fmt::format("workers {}  ", p.workers);
  line += "ETA " + format_duration(eta);
  if (terminal_) {
    constexpr int kWidth = 24;
    const int filled = kWidth * done / total_;
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    fmt::print(out_, "\r[{}] {}\x1b[K", bar, line);
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
}

void ProgressReporter::finish() {
  if (terminal_ && reported_ > 0) fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace evocpg
