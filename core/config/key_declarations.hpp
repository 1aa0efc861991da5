#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config/count_limit.hpp"
#include "core/config/schema.hpp"

// What a module needs to declare its config keys beside its code: one FieldSpec per key, with
// its type, default, range and unit; and the counts (of steps, samples, candidates) several
// keys make together, bounded. The program's schema concatenates every module's declarations.
namespace evocpg::config::declare {

using config::Bound;
using config::CountLimit;
using config::CountTerm;
using config::FieldSpec;

inline FieldSpec real(std::string path, double def, std::optional<Bound> lo,
                      std::optional<Bound> hi, std::string unit, std::string doc) {
  return {std::move(path), Kind::real, def, lo, hi, {}, std::move(unit), std::move(doc)};
}
inline FieldSpec nullable_real(std::string path, std::optional<Bound> lo, std::optional<Bound> hi,
                               std::string unit, std::string doc) {
  return {std::move(path), Kind::real,    std::monostate{}, lo, hi, {},
          std::move(unit), std::move(doc)};
}
inline FieldSpec integer(std::string path, std::int64_t def, std::optional<Bound> lo,
                         std::optional<Bound> hi, std::string doc) {
  return {std::move(path), Kind::integer, def, lo, hi, {}, "", std::move(doc)};
}
inline FieldSpec boolean(std::string path, bool def, std::string doc) {
  return {std::move(path), Kind::boolean, def, {}, {}, {}, "", std::move(doc)};
}
inline FieldSpec text(std::string path, std::string def, std::string doc) {
  return {std::move(path), Kind::text, std::move(def), {}, {}, {}, "", std::move(doc)};
}
inline FieldSpec choice(std::string path, std::string def, std::vector<std::string> choices,
                        std::string doc) {
  return {std::move(path),    Kind::choice, std::move(def), {}, {},
          std::move(choices), "",           std::move(doc)};
}

// A key that cannot change any result (evaluator placement, trace output).
inline FieldSpec presentation(FieldSpec field) {
  field.affects_results = false;
  return field;
}

// A key added to a schema that stored runs were hashed without, whose default reproduces
// what those runs computed: at its default it leaves Config::hash() unchanged.
inline FieldSpec added_later(FieldSpec field) {
  field.hashed_at_default = false;
  return field;
}

constexpr Bound above(double v) {
  return {v, false};
}
constexpr Bound at_least(double v) {
  return {v, true};
}
constexpr Bound at_most(double v) {
  return {v, true};
}
constexpr Bound below(double v) {
  return {v, false};
}

// Bounds of the keys that become counts of steps, samples or items. Each keeps its count
// well inside the integers the code counts in and a run finite; count limits bound the
// counts that several keys make together.
constexpr double kMinStep = 1e-6;          // s or tau: far below every time scale modelled
constexpr double kOneDay = 86400.0;        // s: the longest walk, trace or timeout
constexpr double kMaxF1Time = 1e5;         // tau: 1.7e4 periods of the network at tau = 1
constexpr double kMaxBatch = 1e5;          // candidates of one generation
constexpr double kMaxEvaluations = 1e9;    // evaluations of one run (counted in int)
constexpr double kMaxControlSteps = 1e8;   // a day's walk at the paper's 1 ms control period
constexpr double kMaxPhysicsSteps = 1e9;   // of one walk
constexpr double kMaxStoredSamples = 1e7;  // kept in memory by one evaluation or trace
constexpr double kMaxQbits = 1e7;          // Q-bit angles of one population

inline CountTerm sum_of(std::vector<std::string> keys, double offset = 0.0) {
  return {.summed = std::move(keys), .offset = offset, .divides = false};
}
inline CountTerm over(std::string key) {
  return {.summed = {std::move(key)}, .offset = 0.0, .divides = true};
}
inline CountLimit at_most_count(std::string what, std::vector<CountTerm> terms, double max) {
  return {.what = std::move(what),
          .terms = std::move(terms),
          .min = {},
          .max = max,
          .when_key = {},
          .when_value = {}};
}

}  // namespace evocpg::config::declare
