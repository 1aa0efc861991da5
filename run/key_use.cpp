#include "run/key_use.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>

#include "objectives/objective_registry.hpp"
#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/walk_trace_files.hpp"

namespace evocpg {

namespace {

bool starts_with(const std::string& path, const std::string& prefix) {
  return path.compare(0, prefix.size(), prefix) == 0;
}

bool declares(const std::vector<config::FieldSpec>& keys, const std::string& path) {
  return std::any_of(keys.begin(), keys.end(),
                     [&](const config::FieldSpec& key) { return key.path == path; });
}

// The optimiser's keys: those its optimizer.kind declares.
std::string optimizer_ignores(const std::string& path, const config::Config& config) {
  const std::string& kind = config.text("optimizer.kind");
  const OptimizerType* type = optimizer_registry().find(kind);
  if (type == nullptr || declares(type->keys, path)) return "";
  return "optimizer.kind is " + kind + ", which does not read it";
}

std::string evaluator_ignores(const std::string& path, const config::Config& config) {
  const std::string& kind = config.text("evaluator.kind");
  if (path == "evaluator.kind" || path == "evaluator.split_parts") return "";
  if (path == "evaluator.jobs") return kind == "local" ? "" : "evaluator.kind is dds";
  return kind == "dds" ? "" : "a DDS setting, and evaluator.kind is local";
}

std::string trace_ignores(const std::string& path, const config::Config& config) {
  const std::string& objective = config.text("objective");
  if (objective == "f1") return "";
  if (objective == "f2") {
    return path == "trace.duration" ? "an f2 trace is the walk, as long as walk.duration" : "";
  }
  return "objective " + objective + " has no CPG to trace";
}

// By its value, not its source: a stored config holds every key, each from the stored YAML,
// and a key left out at its default reads back the same.
bool sets_other_than_default(const config::Config& config, const config::FieldSpec& field) {
  return config.where(field.path).source != "default" &&
         config.value(field.path) != field.default_value;
}

}  // namespace

std::string why_nothing_reads(const std::string& path, const config::Config& config) {
  if (path == "description" || path == "objective" || path == "seed" || path == "optimizer.kind") {
    return "";
  }
  if (starts_with(path, "evaluator.")) return evaluator_ignores(path, config);
  if (declares(trace_keys(), path)) return trace_ignores(path, config);
  for (const OptimizerType& type : optimizer_registry().types()) {
    if (declares(type.keys, path)) return optimizer_ignores(path, config);
  }
  for (const ObjectiveType& type : objective_registry().types()) {
    if (declares(type.keys, path)) return objective_ignores(path, config);
  }
  return "";
}

std::vector<IdleKey> idle_keys(const config::Config& config) {
  std::vector<IdleKey> idle;
  for (const config::FieldSpec& field : config.schema().fields()) {
    const config::Location& where = config.where(field.path);
    // Written in the file, an override or a sweep: defaults are nobody's choice.
    if (where.source == "default" || where.source == "optimised parameter") continue;
    std::string why = why_nothing_reads(field.path, config);
    if (!why.empty()) idle.push_back({field.path, where, std::move(why)});
  }
  return idle;
}

std::vector<std::string> unread_sections(const config::Config& config) {
  const auto section_of = [](const std::string& path) { return path.substr(0, path.find('.')); };
  std::vector<std::string> order;
  std::map<std::string, bool> read;
  for (const config::FieldSpec& field : config.schema().fields()) {
    if (field.path.find('.') == std::string::npos) continue;  // a top-level key
    const std::string section = section_of(field.path);
    if (read.emplace(section, false).second) order.push_back(section);
    read[section] = read[section] || sets_other_than_default(config, field) ||
                    why_nothing_reads(field.path, config).empty();
  }
  for (const config::OptimizedParameter& parameter : config.parameters()) {
    read[section_of(parameter.spec.name)] = true;
  }
  std::vector<std::string> unread;
  for (const std::string& section : order) {
    if (!read[section]) unread.push_back(section);
  }
  return unread;
}

void check_keys_in_use(const config::Config& config) {
  refuse_parameters_changing_nothing(config);
  for (const IdleKey& key : idle_keys(config)) {
    spdlog::warn("{}: {}: changes nothing: {}", config::describe(key.where), key.path, key.why);
  }
}

}  // namespace evocpg
