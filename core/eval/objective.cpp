#include "core/eval/objective.hpp"

#include <stdexcept>
#include <vector>

namespace evocpg {

Evaluation Objective::evaluate_part(std::span<const double> values, std::uint64_t seed, int,
                                    int part, const Cancellation& cancellation) const {
  if (part != 0)
    throw std::logic_error("an objective of one part has no part " + std::to_string(part));
  return evaluate(values, seed, cancellation);
}

Evaluation Objective::combine(std::span<const Evaluation> parts, int) const {
  if (parts.size() != 1) throw std::logic_error("an objective of one part combines one evaluation");
  return parts.front();
}

Evaluation evaluate_whole(const Objective& objective, std::span<const double> values,
                          std::uint64_t seed, int generation, const Cancellation& cancellation) {
  std::vector<Evaluation> parts;
  for (int part = 0; part < objective.parts(); ++part) {
    parts.push_back(objective.evaluate_part(values, seed, generation, part, cancellation));
    if (parts.back().status == EvalStatus::cancelled) return parts.back();
  }
  return objective.combine(parts, generation);
}

}  // namespace evocpg
