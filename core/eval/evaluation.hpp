#pragma once

#include <map>
#include <string>
#include <string_view>

namespace evocpg {

// Why an evaluation produced the fitness it did. Anything but `ok` carries the configured
// penalty as fitness and a human-readable reason; none of them is an error of the program.
enum class EvalStatus {
  ok,
  no_oscillation,    // the CPG settles to a fixed point (f1, f2)
  physics_diverged,  // NaN or exploding simulation state (f2)
  invalid,           // the parameters describe something that cannot be run (e.g. u_z >= A_12)
  failed,            // the objective threw; the reason holds the message
  // Abandoned before it finished (see Cancellation): not a result. It is never recorded nor
  // sent, and eval_status_from_string does not accept it.
  cancelled,
};

std::string_view to_string(EvalStatus status);
EvalStatus eval_status_from_string(std::string_view text);  // throws std::invalid_argument

struct Evaluation {
  double fitness = 0.0;
  EvalStatus status = EvalStatus::ok;
  std::string reason;
  // Ordered so that every serialisation of an evaluation is byte-identical.
  std::map<std::string, double> metrics;
};

}  // namespace evocpg
