#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/evaluation.hpp"

namespace evocpg::paper {

// The numbers of a walk the report quotes (eq 24's f2, the fall, distances, double support,
// mean |pitch| and |roll| in degrees), as JSON and as the cells of a CSV row.
nlohmann::json walk_numbers(const Evaluation& walk);
const std::vector<std::string>& walk_columns();
std::vector<std::string> walk_cells(const Evaluation& walk);

}  // namespace evocpg::paper
