#pragma once

#include <cstddef>
#include <span>

namespace evocpg {

// Generations whose mean wall time is a run's pace: recent enough to follow a run that speeds
// up or slows down (workers joining or leaving, a polish after the search), enough to smooth
// one slow generation.
inline constexpr std::size_t eta_recent_generations = 10;

// The time a run still needs: `remaining_generations` at the mean wall time of the last
// eta_recent_generations of `generation_times` (the generations done so far, oldest first).
// 0 when nothing remains, NaN when there is no generation to take the pace from. The progress
// line of `run` and `evocpg status` both show this.
double eta_seconds(std::span<const double> generation_times, int remaining_generations);

// The time a sweep still needs. `points_left_s`: the unfinished started points' ETAs plus a
// whole run for each pending point, all at the paces measured while `running` points ran at
// once. Those paces already hold the sharing of the pool, so the points' times add up to
// `running` times the sweep's: the sum over max(1, running). NaN stays NaN.
double sweep_eta_seconds(double points_left_s, int running);

}  // namespace evocpg
