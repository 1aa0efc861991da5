// The evaluator.* section: every key bound to its member, the structs' initialisers its
// defaults, and the DDS files resolved against the config that names them.
#include "run/evaluator_settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/config/config_error.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

using ::testing::HasSubstr;

config::Config config_of(const std::string& yaml, const std::vector<std::string>& overrides = {},
                         const std::string& source = "evaluators.yaml") {
  return config::Config::parse(yaml, source, overrides, evocpg_schema());
}

TEST(EvaluatorSettings, EveryKeyIsDeclaredWithTheStructsDefaultAndCannotChangeAResult) {
  const EvaluatorSettings defaults;
  const std::vector<config::FieldSpec> keys = evaluator_keys();
  EXPECT_EQ(keys.size(), 17u);
  for (const config::FieldSpec& key : keys) {
    EXPECT_EQ(key.path.rfind("evaluator.", 0), 0u) << key.path;
    EXPECT_FALSE(key.affects_results) << key.path;
  }
  const auto key = [&](const std::string& path) {
    const auto found = std::find_if(keys.begin(), keys.end(),
                                    [&](const config::FieldSpec& k) { return k.path == path; });
    EXPECT_NE(found, keys.end()) << path;
    return *found;
  };
  EXPECT_EQ(std::get<std::string>(key("evaluator.kind").default_value), defaults.kind);
  EXPECT_THAT(key("evaluator.kind").choices, ::testing::ElementsAre("local", "dds"));
  EXPECT_EQ(std::get<double>(key("evaluator.lease").default_value), defaults.dds.lease_s);
  EXPECT_EQ(std::get<double>(key("evaluator.discovery_timeout").default_value),
            defaults.dds.discovery_timeout_s);
  EXPECT_EQ(std::get<std::int64_t>(key("evaluator.max_attempts").default_value),
            defaults.dds.max_attempts);
  EXPECT_EQ(std::get<bool>(key("evaluator.split_parts").default_value), defaults.split_parts);
}

TEST(EvaluatorSettings, DecodesEveryKeyIntoItsMember) {
  const EvaluatorSettings set = evaluator_settings(config_of(
      "objective: dejong1\n",
      {"evaluator.kind=dds", "evaluator.jobs=3", "evaluator.spawn=2", "evaluator.split_parts=false",
       "evaluator.domain=12", "evaluator.min_workers=4", "evaluator.discovery_timeout=5",
       "evaluator.lease=0.25", "evaluator.max_attempts=5", "evaluator.timeout_factor=4",
       "evaluator.timeout_min=3", "evaluator.initial_timeout=7", "evaluator.backups=false",
       "evaluator.backup_after=1.5", "evaluator.verify=0.125"}));
  EXPECT_EQ(set.kind, "dds");
  EXPECT_EQ(set.jobs, 3);
  EXPECT_EQ(set.spawn, 2);
  EXPECT_FALSE(set.split_parts);
  EXPECT_EQ(set.dds.domain, 12);
  EXPECT_EQ(set.dds.min_workers, 4);
  EXPECT_EQ(set.dds.discovery_timeout_s, 5.0);
  EXPECT_EQ(set.dds.lease_s, 0.25);
  EXPECT_EQ(set.dds.max_attempts, 5);
  EXPECT_EQ(set.dds.timeout_factor, 4.0);
  EXPECT_EQ(set.dds.timeout_min_s, 3.0);
  EXPECT_EQ(set.dds.initial_timeout_s, 7.0);
  EXPECT_FALSE(set.dds.backups);
  EXPECT_EQ(set.dds.backup_after, 1.5);
  EXPECT_EQ(set.dds.verify, 0.125);
  EXPECT_TRUE(set.dds.dds_config.empty());
  EXPECT_TRUE(set.dds.security.empty());
}

TEST(EvaluatorSettings, TheDdsConfigurationIsAFileUriOfTheFileRelativeToItsConfig) {
  const std::filesystem::path configs = std::filesystem::path(EVOCPG_SOURCE_DIR) / "configs";
  const EvaluatorSettings set = evaluator_settings(
      config_of("objective: dejong1\nevaluator:\n  kind: dds\n  dds_config: dds/loopback.xml\n", {},
                (configs / "evaluators.yaml").string()));
  EXPECT_EQ(set.dds.dds_config,
            "file://" + std::filesystem::absolute(configs / "dds/loopback.xml").string());
}

TEST(EvaluatorSettings, ALocalRunLeavesTheDdsFilesUnread) {
  const EvaluatorSettings set =
      evaluator_settings(config_of("objective: dejong1\n", {"evaluator.security=/nonexistent",
                                                            "evaluator.dds_config=none.xml"}));
  EXPECT_TRUE(set.dds.dds_config.empty());
  EXPECT_TRUE(set.dds.security.empty());
}

TEST(EvaluatorSettings, AMissingSecurityDirectoryIsRefusedAtItsKey) {
  try {
    (void)evaluator_settings(
        config_of("objective: dejong1\nevaluator:\n  kind: dds\n  security: no-such-directory\n"));
    FAIL() << "a missing security directory was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("evaluator.security"));
    EXPECT_THAT(e.what(), HasSubstr("directory not found"));
    EXPECT_THAT(e.what(), HasSubstr("evaluators.yaml:4"));
  }
}

}  // namespace
}  // namespace evocpg
