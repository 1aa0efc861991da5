#include "core/eval/evaluation.hpp"

#include <stdexcept>
#include <string>

namespace evocpg {

std::string_view to_string(EvalStatus status) {
  switch (status) {
    case EvalStatus::ok:
      return "ok";
    case EvalStatus::no_oscillation:
      return "no_oscillation";
    case EvalStatus::physics_diverged:
      return "physics_diverged";
    case EvalStatus::invalid:
      return "invalid";
    case EvalStatus::failed:
      return "failed";
    case EvalStatus::cancelled:
      return "cancelled";
  }
  return "failed";
}

EvalStatus eval_status_from_string(std::string_view text) {
  for (auto s : {EvalStatus::ok, EvalStatus::no_oscillation, EvalStatus::physics_diverged,
                 EvalStatus::invalid, EvalStatus::failed}) {
    if (to_string(s) == text) return s;
  }
  throw std::invalid_argument("unknown evaluation status '" + std::string(text) + "'");
}

}  // namespace evocpg
