#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "core/eval/search_space.hpp"
#include "core/optimize/optimizer.hpp"

namespace evocpg {

// An optimiser's saved state is one JSON object: its own fields (Q-bit angles, generator,
// told fitnesses, ...) beside the fields every optimiser writes alike:
//   format              the name of the layout; another layout's load refuses it
//   settings            what the optimiser was made with; one made otherwise refuses it
//   best                {bits, fitness}, or {values, fitness} for a point off the binary grid;
//                       null before the first tell
//   done, termination_reason
// `own_fields` must not use these names.
nlohmann::json saved_state(const Optimizer& optimizer, std::string_view format,
                           nlohmann::json settings, nlohmann::json own_fields);

// Throws std::invalid_argument, prefixed with `who`, unless `state` is an object of `format`
// saved with `settings`; the message names the first setting that differs.
void check_saved_state(const nlohmann::json& state, std::string_view who, std::string_view format,
                       const nlohmann::json& settings);

// The best solution a saved state holds, with its values decoded over `space`; nullopt when
// it holds none. Throws std::invalid_argument for a best that does not fit the space.
std::optional<Solution> saved_best(const nlohmann::json& state, const SearchSpace& space);

}  // namespace evocpg
