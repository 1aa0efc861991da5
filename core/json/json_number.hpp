#pragma once

#include <nlohmann/json.hpp>

namespace evocpg {

// The one JSON encoding of a double that may not be finite, for the run store and for every
// optimiser's checkpoint, so that each reads back bit for bit: finite values as numbers
// (nlohmann writes the shortest form that round-trips), NaN as null (what SQLite's JSON
// functions and most JSON readers expect of it), infinities as "inf" and "-inf".
nlohmann::json json_number(double value);

// The inverse of json_number. Also reads "nan", which checkpoints of earlier builds wrote for
// a NaN, so their runs still resume. Throws std::invalid_argument for anything else.
double number_from_json(const nlohmann::json& value);

}  // namespace evocpg
