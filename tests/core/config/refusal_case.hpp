#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/config/config_error.hpp"

namespace evocpg::config::testing {

// A config a parser refuses, and how: the file and line (or column), the key, and what is
// wrong. One row of a table of refusals, each its own test (named Refuses<name>).
struct RefusalCase {
  const char* name;
  std::string yaml;
  std::string where;  // what describe() begins with: file:line:, or file:line:column
  std::string key;
  std::vector<std::string> says;
};

// The error `parse` throws for `yaml`; a test failure, and an empty error, when it accepts it.
template <class Parse>
ConfigError refusal_of(const Parse& parse, const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return ConfigError({}, "", "");
}

inline void expect_refused_as(const ConfigError& e, const RefusalCase& expected) {
  EXPECT_EQ(describe(e.where()).rfind(expected.where, 0), 0u) << describe(e.where());
  EXPECT_EQ(e.key(), expected.key);
  for (const std::string& text : expected.says) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(text));
  }
}

inline std::string refusal_case_name(const ::testing::TestParamInfo<RefusalCase>& info) {
  return info.param.name;
}

}  // namespace evocpg::config::testing
