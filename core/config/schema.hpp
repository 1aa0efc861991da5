#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/count_limit.hpp"
#include "core/config/value.hpp"

namespace evocpg::config {

struct Bound {
  double value;
  bool inclusive = true;
};

// One documented config key: its type, default, range and unit. Each module declares its own
// keys beside the code that reads them (key_declarations.hpp); a program's schema holds those
// of every module it is made of.
struct FieldSpec {
  std::string path;  // dotted, e.g. "cpg.tau"
  Kind kind;
  Value default_value;  // std::monostate: null allowed and the default
  std::optional<Bound> min;
  std::optional<Bound> max;
  std::vector<std::string> choices;  // for Kind::choice
  std::string unit;                  // "s", "m", "rad", "" for dimensionless
  std::string doc;
  // False for keys that cannot change any result (evaluator placement, trace output), so a
  // run keeps its identity when it is resumed with another evaluator.
  bool affects_results = true;
  // False for keys added after runs were stored whose default keeps what came before: at the
  // default they are left out of the canonical text, so those runs keep their hash and resume.
  bool hashed_at_default = true;
};

class Schema {
 public:
  explicit Schema(std::vector<FieldSpec> fields, std::vector<CountLimit> count_limits = {});

  const FieldSpec* find(std::string_view path) const;
  const std::vector<FieldSpec>& fields() const { return fields_; }
  const std::vector<CountLimit>& count_limits() const { return count_limits_; }
  // True when `prefix` names a section (e.g. "cpg") that holds declared keys.
  bool is_section(std::string_view prefix) const;
  // What a user who wrote the undeclared `path` may have meant, best first, for "did you
  // mean" hints: a declared key or section a typo away (`feedbak` -> feedback); else the keys
  // and sections of the same name in other sections, for a key written in the wrong section
  // or dedented out of its own (`walk.population` -> qea.population, `uz` -> gait.uz); else
  // the nearest by edit distance, when it is near. `more_sections` are sections the schema
  // does not declare keys of (the config's own `parameters`, `sweep`). Empty: no good guess.
  std::vector<std::string> suggestions(std::string_view path,
                                       const std::vector<std::string>& more_sections = {}) const;

 private:
  std::vector<FieldSpec> fields_;
  std::vector<CountLimit> count_limits_;
};

}  // namespace evocpg::config
