// The `parameters:` section and its overrides, read on their own against a small schema.
#include "core/config/parameters.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/config/config_error.hpp"
#include "tests/core/config/refusal_case.hpp"

namespace evocpg::config {
namespace {

using ::testing::HasSubstr;

const Schema& schema() {
  static const Schema keys({
      {"cpg.w1", Kind::real, 1.0, Bound{-8.0}, Bound{8.0}, {}, "", "connecting weight"},
      {"cpg.w2", Kind::real, -1.0, Bound{-8.0}, Bound{8.0}, {}, "", "connecting weight"},
      {"qea.population", Kind::integer, std::int64_t{10}, Bound{1}, {}, {}, "", "individuals"},
  });
  return keys;
}

std::vector<OptimizedParameter> parsed(const std::string& yaml) {
  std::vector<OptimizedParameter> parameters;
  ParametersParser parser(schema(), parameters);
  WrittenKeys written;
  parser.parse_section(YAML::Load(yaml)["parameters"], "p.yaml", written);
  return parameters;
}

ConfigError refusal(const std::string& yaml) {
  return testing::refusal_of(parsed, yaml);
}

TEST(ParametersParser, ReadsEachEntryInOrderWithItsPlaceAndDefaultBits) {
  const std::vector<OptimizedParameter> parameters = parsed(
      "parameters:\n"
      "  cpg.w2: {min: -6, max: -0.5, bits: 12}\n"
      "  cpg.w1:\n"
      "    min: 0.25\n"
      "    max: 7\n");
  ASSERT_EQ(parameters.size(), 2u);
  EXPECT_EQ(parameters[0].spec.name, "cpg.w2");
  EXPECT_EQ(parameters[0].spec.min, -6.0);
  EXPECT_EQ(parameters[0].spec.max, -0.5);
  EXPECT_EQ(parameters[0].spec.bits, 12);
  EXPECT_EQ(describe(parameters[0].where), "p.yaml:2:3");
  EXPECT_EQ(parameters[1].spec.name, "cpg.w1");
  EXPECT_EQ(parameters[1].spec.min, 0.25);
  EXPECT_EQ(parameters[1].spec.max, 7.0);
  EXPECT_EQ(parameters[1].spec.bits, 16);
  EXPECT_EQ(describe(parameters[1].where), "p.yaml:3:3");
}

TEST(ParametersParser, AnEmptySectionDeclaresNothing) {
  EXPECT_TRUE(parsed("parameters:\n").empty());
}

using testing::RefusalCase;

class ParametersParserRefusal : public ::testing::TestWithParam<RefusalCase> {};

// Each refusal names the file and line (or column), the key, and what is wrong.
TEST_P(ParametersParserRefusal, NamesItsPlaceItsKeyAndWhy) {
  testing::expect_refused_as(refusal(GetParam().yaml), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Refuses, ParametersParserRefusal,
    ::testing::Values(RefusalCase{"AnEntryWithoutMaxAtItsLine",
                                  "parameters:\n"
                                  "  cpg.w1: {min: 0, max: 1}\n"
                                  "  cpg.w2: {min: -1}\n",
                                  "p.yaml:3:3",
                                  "parameters.cpg.w2",
                                  {"needs both min and max"}},
                      RefusalCase{"AnUnknownAttributeAtItsOwnColumn",
                                  "parameters:\n"
                                  "  cpg.w1: {min: 0, max: 1, step: 2}\n",
                                  "p.yaml:2:28",
                                  "parameters.cpg.w1.step",
                                  {"unknown key (expected min, max or bits)"}},
                      RefusalCase{"AnAttributeWrittenTwice",
                                  "parameters:\n"
                                  "  cpg.w1:\n"
                                  "    min: 0\n"
                                  "    max: 1\n"
                                  "    min: 0.5\n",
                                  "p.yaml:5:5",
                                  "parameters.cpg.w1.min",
                                  {"duplicate key (also at p.yaml:3:5)"}},
                      RefusalCase{"BitsOutsideOneToThirtyTwo",
                                  "parameters:\n"
                                  "  cpg.w1: {min: 0, max: 1, bits: 33}\n",
                                  "p.yaml:2:",
                                  "parameters.cpg.w1.bits",
                                  {"out of range: 33.0 must be <= 32.0"}},
                      RefusalCase{"AnIntervalTheKeyDoesNotAccept",
                                  "parameters:\n"
                                  "  cpg.w1: {min: 0, max: 9}\n",
                                  "p.yaml:2:3",
                                  "cpg.w1",
                                  {"out of range: 9.0 must be <= 8.0"}},
                      RefusalCase{"AnEmptyInterval",
                                  "parameters:\n"
                                  "  cpg.w1: {min: 1, max: 1}\n",
                                  "p.yaml:2:",
                                  "parameters.cpg.w1",
                                  {"min must be below max"}},
                      RefusalCase{"AKeyThatIsNotRealValued",
                                  "parameters:\n"
                                  "  qea.population: {min: 2, max: 20}\n",
                                  "p.yaml:2:",
                                  "parameters.qea.population",
                                  {"only real-valued keys can be optimised"}},
                      RefusalCase{"AnUnknownKeyWithTheClosestAsHint",
                                  "parameters:\n"
                                  "  cpg.w3: {min: 0, max: 1}\n",
                                  "p.yaml:2:",
                                  "parameters.cpg.w3",
                                  {"unknown key (did you mean 'parameters.cpg.w"}},
                      RefusalCase{"ASectionThatIsNotAMap",
                                  "parameters: [cpg.w1]\n",
                                  "p.yaml:1:13",
                                  "parameters",
                                  {"expected a map from config keys to {min, max, bits}"}}),
    testing::refusal_case_name);

TEST(ParametersParser, OverridesBeginAnEntryOnceBothBoundsAreGiven) {
  std::vector<OptimizedParameter> parameters;
  ParametersParser parser(schema(), parameters);
  const Location where{"command line", 0, 0};
  parser.apply_override("cpg.w1.min", YAML::Load("-2"), where);
  EXPECT_TRUE(parameters.empty());
  parser.apply_override("cpg.w1.max", YAML::Load("2.5"), where);
  parser.refuse_unfinished();
  ASSERT_EQ(parameters.size(), 1u);
  EXPECT_EQ(parameters[0].spec.min, -2.0);
  EXPECT_EQ(parameters[0].spec.max, 2.5);
  EXPECT_EQ(parameters[0].spec.bits, 16);
  parser.apply_override("cpg.w1.bits", YAML::Load("6"), where);
  ASSERT_EQ(parameters.size(), 1u);
  EXPECT_EQ(parameters[0].spec.bits, 6);
}

TEST(ParametersParser, RefusesAnOverriddenEntryLeftWithoutItsOtherBound) {
  std::vector<OptimizedParameter> parameters;
  ParametersParser parser(schema(), parameters);
  parser.apply_override("cpg.w2.min", YAML::Load("-3"), {"command line", 0, 0});
  try {
    parser.refuse_unfinished();
    ADD_FAILURE() << "an entry with only its min was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "parameters.cpg.w2");
    EXPECT_THAT(e.what(), HasSubstr("(add parameters.cpg.w2.max=...)"));
  }
}

}  // namespace
}  // namespace evocpg::config
