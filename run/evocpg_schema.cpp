#include "run/evocpg_schema.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/key_declarations.hpp"
#include "objectives/objective_registry.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evaluator_settings.hpp"
#include "run/walk_trace_files.hpp"

namespace evocpg {

namespace {

std::vector<config::FieldSpec> run_keys(const ObjectiveRegistry& objectives) {
  using namespace config::declare;
  std::vector<std::string> names;
  std::string doc = "What a candidate is evaluated on:";
  for (const ObjectiveType& type : objectives.types()) {
    names.push_back(type.name);
    doc += (names.size() == 1 ? " " : "; ") + type.name + ", " + type.summary;
  }
  return {
      presentation(text("description", "", "Free text describing the config.")),
      choice("objective", names.front(), names, doc + "."),
      integer("seed", 1, at_least(0), {},
              "Run seed: the optimiser's generator and every evaluation's randomness derive "
              "from it."),
  };
}

// Adds `keys` to `fields`; a key two modules declare must be declared alike.
void add_keys(std::vector<config::FieldSpec>& fields, const std::vector<config::FieldSpec>& keys,
              const std::string& declared_by) {
  for (const config::FieldSpec& key : keys) {
    const auto same = std::find_if(fields.begin(), fields.end(),
                                   [&](const config::FieldSpec& f) { return f.path == key.path; });
    if (same == fields.end()) {
      fields.push_back(key);
    } else if (same->kind != key.kind || same->default_value != key.default_value ||
               same->affects_results != key.affects_results) {
      throw std::logic_error(declared_by + " declares " + key.path + " unlike another module");
    }
  }
}

void add_limits(std::vector<config::CountLimit>& limits,
                const std::vector<config::CountLimit>& more) {
  for (const config::CountLimit& limit : more) {
    if (std::none_of(limits.begin(), limits.end(),
                     [&](const config::CountLimit& l) { return l.what == limit.what; })) {
      limits.push_back(limit);
    }
  }
}

config::Schema assemble() {
  ObjectiveRegistry& objectives = objective_registry();
  objectives.seal();
  std::vector<config::FieldSpec> fields = run_keys(objectives);
  std::vector<config::CountLimit> limits;
  for (const ObjectiveType& type : objectives.types()) {
    add_keys(fields, type.keys, "objective " + type.name);
    add_limits(limits, type.count_limits);
  }
  OptimizerRegistry& optimizers = optimizer_registry();
  optimizers.seal();
  add_keys(fields, {optimizer_kind_key(optimizers)}, "the optimisers");
  for (const OptimizerType& type : optimizers.types()) {
    add_keys(fields, type.keys, "optimizer " + type.name);
    add_limits(limits, type.count_limits);
  }
  add_keys(fields, evaluator_keys(), "the evaluators");
  add_keys(fields, trace_keys(), "evocpg trace");
  add_limits(limits, trace_count_limits());
  return config::Schema(std::move(fields), std::move(limits));
}

}  // namespace

const config::Schema& evocpg_schema() {
  static const config::Schema schema = assemble();
  return schema;
}

}  // namespace evocpg
