#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "core/config/config.hpp"
#include "core/config/count_limit.hpp"
#include "core/config/schema.hpp"
#include "sim/robot_model.hpp"
#include "sim/walk.hpp"

namespace evocpg {

// The config keys of `evocpg trace` (trace.*) and the rows of a trace they make.
std::vector<config::FieldSpec> trace_keys();
std::vector<config::CountLimit> trace_count_limits();

// A walk's time series as CSV, every `every`-th sample: the CPG outputs and gait pose (eqs
// 1-16), the pelvis attitude and position, the eight FSR pads as the controller reads them
// (filtered), and whether each foot carries load. scripts/plot_walk.py reads it.
void write_walk_csv(std::ostream& out, const std::vector<sim::WalkSample>& samples,
                    std::size_t every);

// The robot as a stick figure over time, for scripts/animate_walk.py: every link's name and
// parent, and per kept sample the time and the world position of every link origin.
nlohmann::json walk_skeleton(const sim::RobotModel& model,
                             const std::vector<sim::WalkSample>& samples, std::size_t every);

// What trace_walk walked.
struct TracedWalk {
  Evaluation evaluation;
  std::size_t rows = 0;  // of the CSV
};

// The walk of an f2 config's own values, as long as its walk.duration, traced as `evocpg
// trace` writes it: its time series into `csv` (write_walk_csv, every trace.every-th sample)
// and, when `skeleton` is given, the robot over the walk into it (walk_skeleton).
TracedWalk trace_walk(const config::Config& config, std::ostream& csv, std::ostream* skeleton);

}  // namespace evocpg
