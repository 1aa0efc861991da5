#include "core/config/count_limit.hpp"

#include <algorithm>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"

namespace evocpg::config {

namespace {

struct KeyValue {
  double value = 0.0;
  std::string shown;  // "walk.duration 30.0", or with "(parameter max)" for an optimised key
  Location where;
};

// The value of `path` that pushes the count towards the bound being checked: `largest`
// for a key in a numerator when the maximum is checked, and so on.
KeyValue extreme(const Config& config, const std::string& path, bool largest) {
  for (const OptimizedParameter& parameter : config.parameters()) {
    if (parameter.spec.name != path) continue;
    const double v = largest ? parameter.spec.max : parameter.spec.min;
    return {v, path + " " + to_text(Value{v}) + (largest ? " (parameter max)" : " (parameter min)"),
            parameter.where};
  }
  const Value& value = config.value(path);
  const double v = std::holds_alternative<std::int64_t>(value)
                       ? static_cast<double>(std::get<std::int64_t>(value))
                       : std::get<double>(value);
  return {v, path + " " + to_text(value), config.where(path)};
}

struct Evaluated {
  double count = 1.0;
  std::string formula;
  std::vector<KeyValue> keys;
};

Evaluated evaluate(const Config& config, const CountLimit& limit, bool towards_max) {
  Evaluated out;
  std::string numerator;
  std::string divisors;
  for (const CountTerm& term : limit.terms) {
    // A divisor pushes the count up when it is small.
    const bool largest = towards_max != term.divides;
    double sum = term.offset;
    std::string text;
    for (const std::string& path : term.summed) {
      KeyValue key = extreme(config, path, largest);
      sum += key.value;
      text += (text.empty() ? "" : " + ") + key.shown;
      out.keys.push_back(std::move(key));
    }
    if (term.offset != 0.0) text += " + " + to_text(Value{term.offset});
    if (term.summed.size() + (term.offset != 0.0 ? 1 : 0) > 1) text = "(" + text + ")";
    if (term.divides) {
      divisors += " / " + text;
      out.count /= sum;
    } else {
      numerator += (numerator.empty() ? "" : " x ") + text;
      out.count *= sum;
    }
  }
  out.formula = (numerator.empty() ? "1" : numerator) + divisors;
  return out;
}

// The key an error names: the first set on the command line (overrides come last, so one of
// them made the count wrong), else the first set in a file, else the first of all.
const KeyValue& named_key(const std::vector<KeyValue>& keys) {
  for (const char* source : {"command line", ""}) {
    const auto set = std::find_if(keys.begin(), keys.end(), [&](const KeyValue& k) {
      return *source ? k.where.source == source : k.where.source != "default";
    });
    if (set != keys.end()) return *set;
  }
  return keys.front();
}

std::string key_of(const KeyValue& key) {
  return key.shown.substr(0, key.shown.find(' '));
}

}  // namespace

void check_count_limits(const Config& config) {
  for (const CountLimit& limit : config.schema().count_limits()) {
    if (!limit.when_key.empty()) {
      const auto* value = std::get_if<std::string>(&config.value(limit.when_key));
      if (!value || *value != limit.when_value) continue;
    }
    if (limit.max) {
      const Evaluated e = evaluate(config, limit, true);
      if (!(e.count <= *limit.max)) {
        const KeyValue& key = named_key(e.keys);
        throw ConfigError(key.where, key_of(key),
                          "too many " + limit.what + ": " + e.formula + " = " +
                              to_text(Value{e.count}) + ", more than " +
                              to_text(Value{*limit.max}));
      }
    }
    if (limit.min) {
      const Evaluated e = evaluate(config, limit, false);
      if (!(e.count >= *limit.min)) {
        const KeyValue& key = named_key(e.keys);
        throw ConfigError(key.where, key_of(key),
                          "too few " + limit.what + ": " + e.formula + " = " +
                              to_text(Value{e.count}) + ", fewer than " +
                              to_text(Value{*limit.min}));
      }
    }
  }
}

}  // namespace evocpg::config
