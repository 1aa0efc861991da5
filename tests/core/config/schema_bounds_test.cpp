// Every real and integer key of the schema at its bounds and just past them, and every count
// the schema bounds at its limit and just past it: generated from the Schema object, so a new
// key or limit is covered without a new test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::config {
namespace {

using ::testing::HasSubstr;

// The schema's keys without its count limits: a key's own range, alone.
const Schema& fields_only() {
  static const Schema schema(evocpg_schema().fields());
  return schema;
}

std::optional<std::string> rejection(const std::string& base, const std::string& key,
                                     const std::string& text, const Schema& schema) {
  try {
    Config::parse(base, "bounds.yaml", {key + "=" + text}, schema);
  } catch (const ConfigError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

std::string spelled(const FieldSpec& field, double v) {
  if (field.kind == Kind::integer) return std::to_string(static_cast<std::int64_t>(v));
  return to_text(Value{v});
}

// The nearest value of the field's kind beyond `v` towards `direction`.
double step(const FieldSpec& field, double v, double direction) {
  if (field.kind == Kind::integer) return v + direction;
  // yaml-cpp reads no subnormal number: the neighbour of 0 is the smallest normal one.
  if (v == 0.0) return direction * std::numeric_limits<double>::min();
  return std::nextafter(v, direction * std::numeric_limits<double>::infinity());
}

void expect_accepted(const FieldSpec& field, double v) {
  const auto e = rejection("seed: 1\n", field.path, spelled(field, v), fields_only());
  EXPECT_FALSE(e.has_value()) << field.path << " = " << spelled(field, v) << ": " << *e;
}

void expect_rejected(const FieldSpec& field, double v) {
  const auto e = rejection("seed: 1\n", field.path, spelled(field, v), fields_only());
  ASSERT_TRUE(e.has_value()) << field.path << " = " << spelled(field, v) << " was accepted";
  EXPECT_THAT(*e, HasSubstr("command line: " + field.path + ": out of range")) << *e;
}

// Each end of a key's range: a bound (inclusive or not) or, for an open end, the largest
// finite value of its kind.
void check_end(const FieldSpec& field, const std::optional<Bound>& bound, double outwards) {
  if (bound) {
    if (bound->inclusive) {
      expect_accepted(field, bound->value);
    } else {
      expect_rejected(field, bound->value);
      expect_accepted(field, step(field, bound->value, -outwards));
    }
    expect_rejected(field, step(field, bound->value, outwards));
    return;
  }
  if (field.kind == Kind::integer) {
    expect_accepted(field, outwards * 9e15);  // the largest integers a double spells exactly
  } else {
    expect_accepted(field, outwards * std::numeric_limits<double>::max());
    const auto e =
        rejection("seed: 1\n", field.path, outwards > 0 ? ".inf" : "-.inf", fields_only());
    ASSERT_TRUE(e.has_value()) << field.path << " accepted infinity";
    EXPECT_THAT(*e, HasSubstr(field.path + ": must be a finite number"));
  }
}

TEST(SchemaBounds, EveryNumberKeyIsAcceptedAtItsBoundsAndRejectedJustPastThem) {
  int checked = 0;
  for (const FieldSpec& field : evocpg_schema().fields()) {
    if (field.kind != Kind::real && field.kind != Kind::integer) continue;
    SCOPED_TRACE(field.path);
    check_end(field, field.min, -1.0);
    check_end(field, field.max, +1.0);
    if (field.kind == Kind::real) {
      const auto e = rejection("seed: 1\n", field.path, ".nan", fields_only());
      EXPECT_TRUE(e.has_value()) << field.path << " accepted NaN";
    }
    // The code counts in int; only seeds are 64 bits wide.
    if (field.kind == Kind::integer && field.path.find("seed") == std::string::npos) {
      EXPECT_TRUE(field.max && field.max->value <= std::numeric_limits<int>::max())
          << field.path << " may exceed an int";
    }
    ++checked;
  }
  EXPECT_GT(checked, 80);
}

// --- counts derived from several keys ------------------------------------------------------

bool in_numerator(const CountTerm& term) {
  return !term.divides;
}

// The count as the limit defines it, computed here from plain numbers.
double count_of(const CountLimit& limit, const std::map<std::string, double>& values) {
  double count = 1.0;
  for (const CountTerm& term : limit.terms) {
    double sum = term.offset;
    for (const auto& key : term.summed) sum += values.at(key);
    count = in_numerator(term) ? count * sum : count / sum;
  }
  return count;
}

double lowest_allowed(const FieldSpec& f) {
  return f.min->inclusive ? f.min->value : step(f, f.min->value, +1.0);
}
double highest_allowed(const FieldSpec& f) {
  return f.max->inclusive ? f.max->value : step(f, f.max->value, -1.0);
}

// Adjacent values of one kind, the first below the second (as integers for integer keys, as
// neighbouring doubles for real ones: these keys are positive, so their bit patterns order
// like their values).
double midpoint(const FieldSpec& f, double a, double b) {
  if (f.kind == Kind::integer) return std::floor((a + b) / 2.0);
  const auto ia = std::bit_cast<std::uint64_t>(a);
  const auto ib = std::bit_cast<std::uint64_t>(b);
  return std::bit_cast<double>(ia + (ib - ia) / 2);
}

bool adjacent(const FieldSpec& f, double a, double b) {
  return f.kind == Kind::integer ? b - a <= 1.0 : std::nextafter(a, b) == b;
}

TEST(SchemaBounds, EveryDerivedCountIsAcceptedAtItsLimitAndRejectedJustPastIt) {
  const Schema& full = evocpg_schema();
  ASSERT_FALSE(full.count_limits().empty());
  for (const CountLimit& limit : full.count_limits()) {
    SCOPED_TRACE(limit.what);
    const Schema alone(full.fields(), {limit});
    const bool maximum = limit.max.has_value();
    // Every key at the end of its range that drives the count towards the limit.
    std::map<std::string, std::string> worst_text;
    std::map<std::string, double> worst;
    std::vector<const FieldSpec*> keys;
    for (const CountTerm& term : limit.terms) {
      for (const auto& path : term.summed) {
        const FieldSpec* f = full.find(path);
        ASSERT_NE(f, nullptr) << path;
        ASSERT_TRUE(f->min && f->max) << path << " must be bounded on both sides";
        const bool largest = maximum == in_numerator(term);
        worst[path] = largest ? highest_allowed(*f) : lowest_allowed(*f);
        keys.push_back(f);
      }
    }
    std::string base = "seed: 1\n";
    if (!limit.when_key.empty()) base += limit.when_key + ": " + limit.when_value + "\n";
    int crossed = 0;
    for (const FieldSpec* key : keys) {
      // The others at their worst, this key across its range: where the count crosses the
      // limit, the config must turn from accepted to rejected.
      std::vector<std::string> overrides;
      for (const auto& [path, v] : worst) {
        if (path != key->path) overrides.push_back(path + "=" + spelled(*full.find(path), v));
      }
      auto accepted = [&](double v) {
        std::vector<std::string> all = overrides;
        all.push_back(key->path + "=" + spelled(*key, v));
        try {
          Config::parse(base, "limits.yaml", all, alone);
          return true;
        } catch (const ConfigError&) {
          return false;
        }
      };
      double lo = lowest_allowed(*key);
      double hi = highest_allowed(*key);
      const bool ok_lo = accepted(lo);
      const bool ok_hi = accepted(hi);
      if (ok_lo == ok_hi) continue;  // this key alone cannot cross the limit from here
      // Bisect to the two neighbouring values on either side of the limit.
      while (!adjacent(*key, lo, hi)) {
        const double mid = midpoint(*key, lo, hi);
        (accepted(mid) == ok_lo ? lo : hi) = mid;
      }
      const double inside = ok_lo ? lo : hi;
      const double outside = ok_lo ? hi : lo;
      std::map<std::string, double> at = worst;
      at[key->path] = inside;
      const double count_inside = count_of(limit, at);
      at[key->path] = outside;
      const double count_outside = count_of(limit, at);
      if (maximum) {
        EXPECT_LE(count_inside, *limit.max) << key->path << " = " << spelled(*key, inside);
        EXPECT_GT(count_outside, *limit.max) << key->path << " = " << spelled(*key, outside);
      } else {
        EXPECT_GE(count_inside, *limit.min) << key->path << " = " << spelled(*key, inside);
        EXPECT_LT(count_outside, *limit.min) << key->path << " = " << spelled(*key, outside);
      }
      try {
        std::vector<std::string> all = overrides;
        all.push_back(key->path + "=" + spelled(*key, outside));
        Config::parse(base, "limits.yaml", all, alone);
      } catch (const ConfigError& e) {
        EXPECT_THAT(e.what(), HasSubstr(limit.what));
        EXPECT_THAT(e.what(), HasSubstr("command line: "));
      }
      ++crossed;
    }
    EXPECT_GT(crossed, 0) << "no key of the limit reaches it from the others' worst values";
  }
}

// Defaults, and the shipped configs, stay inside every count.
TEST(SchemaBounds, DefaultsPassEveryLimit) {
  EXPECT_NO_THROW(Config::parse("seed: 1\n", "defaults.yaml", {}, evocpg::evocpg_schema()));
  EXPECT_NO_THROW(
      Config::parse("objective: knapsack\n", "defaults.yaml", {}, evocpg::evocpg_schema()));
}

}  // namespace
}  // namespace evocpg::config
