#pragma once

#include <nlohmann/json.hpp>

namespace evocpg::qea {

// JSON has no NaN or infinities, and checkpoints must restore every told fitness exactly:
// finite values are written as numbers (nlohmann round-trips doubles exactly), the others as
// "nan", "inf" and "-inf".
nlohmann::json fitness_to_json(double fitness);
// Throws std::invalid_argument for a string that is none of those three.
double fitness_from_json(const nlohmann::json& value);

}  // namespace evocpg::qea
