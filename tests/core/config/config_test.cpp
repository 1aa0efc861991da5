#include "core/config/config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config/config_error.hpp"
#include "core/config/sweep_expansion.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::config {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    Config::parse(yaml, "test.yaml", overrides, evocpg::evocpg_schema());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Config, DefaultsComeFromTheSchema) {
  const Config c = Config::defaults(evocpg::evocpg_schema());
  EXPECT_EQ(c.text("objective"), "f1");
  EXPECT_DOUBLE_EQ(c.real("cpg.tau_ratio"), 0.5);
  EXPECT_DOUBLE_EQ(c.real("gait.zc"), 0.2395);
  EXPECT_FALSE(c.optional_real("gait.ux").has_value());
  EXPECT_EQ(c.integer("qea.population"), 10);
}

TEST(Config, NestedAndFlatValuesOverrideDefaults) {
  const Config c = Config::parse("cpg:\n  tau: 1.7\n  beta: 3\ngait: {uz: 0.4, ux: 0.3}\n", "t", {},
                                 evocpg::evocpg_schema());
  EXPECT_DOUBLE_EQ(c.real("cpg.tau"), 1.7);
  EXPECT_DOUBLE_EQ(c.real("cpg.beta"), 3.0);  // an integer is a valid real
  EXPECT_DOUBLE_EQ(*c.optional_real("gait.ux"), 0.3);
  EXPECT_EQ(c.where("cpg.tau").line, 2);
}

TEST(Config, UnknownKeyNamesFileLineAndKeyWithAHint) {
  const std::string e = error_of("seed: 3\ncpg:\n  bta: 2.5\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:3:3: cpg.bta: unknown key"));
  EXPECT_THAT(e, HasSubstr("did you mean 'cpg.beta'"));
  EXPECT_THAT(error_of("nonsense: 1\n"), HasSubstr("test.yaml:1:1: nonsense: unknown key"));
}

// A misspelt section, a key dedented out of its section, a key in the wrong section: each
// hint names what was meant, not the nearest string.
TEST(Config, UnknownKeyHintsTheSectionOrTheSectionOfThatName) {
  EXPECT_THAT(error_of("feedbak:\n  enabled: true\n"),
              HasSubstr("test.yaml:1:1: feedbak: unknown key (did you mean 'feedback'?)"));
  EXPECT_THAT(error_of("gait:\n  zc: 0.2\nuz: 0.1\n"),
              HasSubstr("test.yaml:3:1: uz: unknown key (did you mean 'gait.uz'?)"));
  const std::string misplaced = error_of("walk:\n  population: 20\n");
  EXPECT_THAT(misplaced, HasSubstr("test.yaml:2:3: walk.population: unknown key (did you mean "
                                   "'qea.population', "));
  EXPECT_THAT(misplaced, HasSubstr("'pagmo.population'"));
  EXPECT_THAT(misplaced, Not(HasSubstr("walk.duration")));
  // The config's own sections too, and an override as a file's key.
  EXPECT_THAT(error_of("parameter:\n  cpg.w1: {min: 0, max: 1}\n"),
              HasSubstr("did you mean 'parameters'?"));
  EXPECT_THAT(error_of("seed: 1\n", {"walk.population=20"}),
              HasSubstr("command line: walk.population: unknown key (did you mean "
                        "'qea.population'"));
  // An entry of parameters: names a key, and is hinted as one.
  EXPECT_THAT(error_of("parameters:\n  cpg.w3: {min: 0, max: 1}\n"),
              HasSubstr("parameters.cpg.w3: unknown key (did you mean 'parameters.cpg.w1' or "
                        "'parameters.cpg.w2'?)"));
}

TEST(Config, WrongTypeIsReported) {
  EXPECT_THAT(error_of("cpg:\n  tau: fast\n"),
              HasSubstr("test.yaml:2:3: cpg.tau: wrong type: expected a number"));
  // A quoted number is a string.
  EXPECT_THAT(error_of("cpg: {tau: \"1.0\"}\n"), HasSubstr("cpg.tau: wrong type"));
  EXPECT_THAT(error_of("cpg: {tau: !!str 1.0}\n"), HasSubstr("cpg.tau: wrong type"));
  EXPECT_THAT(error_of("seed: 1.5\n"), HasSubstr("seed: wrong type: expected an integer"));
  EXPECT_THAT(error_of("feedback: {enabled: 3}\n"), HasSubstr("feedback.enabled: wrong type"));
  EXPECT_THAT(error_of("cpg: {tau: [1, 2]}\n"), HasSubstr("got a list"));
  EXPECT_THAT(error_of("cpg: 3\n"), HasSubstr("cpg: is a section"));
  EXPECT_THAT(error_of("objective: f9\n"), HasSubstr("objective: \"f9\" is not one of f1"));
  EXPECT_THAT(error_of("cpg: {tau: ~}\n"), HasSubstr("cpg.tau: must not be null"));
}

TEST(Config, OutOfRangeIsReported) {
  EXPECT_THAT(error_of("cpg:\n  tau: 0\n"),
              HasSubstr("test.yaml:2:3: cpg.tau: out of range: 0.0 must be > 0.0"));
  EXPECT_THAT(error_of("cpg: {tau_ratio: 1.5}\n"), HasSubstr("must be <= 1.0"));
  EXPECT_THAT(error_of("qea: {population: 0}\n"), HasSubstr("qea.population: out of range"));
  EXPECT_THAT(error_of("cpg: {tau: .inf}\n"), HasSubstr("must be a finite number"));
}

TEST(Config, SyntaxErrorsCarryTheirPlace) {
  EXPECT_THAT(error_of("cpg:\n  tau: [1\n"), HasSubstr("test.yaml:"));
  EXPECT_THAT(error_of("seed: 1\nseed: 2\n"), HasSubstr("test.yaml:2:1: seed: duplicate key"));
}

TEST(Config, MissingFilesAreReported) {
  try {
    Config::load("/nonexistent/evocpg.yaml", {}, evocpg::evocpg_schema());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/evocpg.yaml: cannot open config file"));
  }
  const auto dir = std::filesystem::temp_directory_path() / "evocpg-config-test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "knap.yaml";
  std::ofstream(file) << "objective: knapsack\nknapsack:\n  instance: missing.txt\n";
  const Config c = Config::load(file, {}, evocpg::evocpg_schema());
  try {
    c.existing_file("knapsack.instance");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("knap.yaml:3:3: knapsack.instance: file not found"));
    EXPECT_THAT(e.what(), HasSubstr((dir / "missing.txt").string()));
  }
}

TEST(Config, OverridesAreValidatedLikeTheFile) {
  const Config c = Config::parse("cpg: {tau: 1.0}\n", "t", {"cpg.tau=1.7", "gait.uz=0.4"},
                                 evocpg::evocpg_schema());
  EXPECT_DOUBLE_EQ(c.real("cpg.tau"), 1.7);
  EXPECT_EQ(c.where("cpg.tau").source, "command line");
  EXPECT_THAT(error_of("seed: 1\n", {"cpg.bta=1"}),
              HasSubstr("command line: cpg.bta: unknown key"));
  EXPECT_THAT(error_of("seed: 1\n", {"cpg.tau=abc"}), HasSubstr("cpg.tau: wrong type"));
  EXPECT_THAT(error_of("seed: 1\n", {"cpg.tau=-1"}), HasSubstr("cpg.tau: out of range"));
  EXPECT_THAT(error_of("seed: 1\n", {"cpg.tau"}), HasSubstr("key=value"));
}

TEST(Config, ParametersSectionMapsConfigKeys) {
  const Config c = Config::parse(
      "parameters:\n  cpg.w1: {min: 0, max: 8, bits: 12}\n  cpg.w2: {min: -8, max: 0}\n", "t",
      {"parameters.cpg.w2.bits=10"}, evocpg::evocpg_schema());
  ASSERT_EQ(c.parameters().size(), 2u);
  EXPECT_EQ(c.parameters()[0].spec.name, "cpg.w1");
  EXPECT_EQ(c.parameters()[0].spec.bits, 12);
  EXPECT_DOUBLE_EQ(c.parameters()[1].spec.min, -8.0);
  EXPECT_EQ(c.parameters()[1].spec.bits, 10);
}

TEST(Config, ParametersSectionErrors) {
  EXPECT_THAT(error_of("parameters:\n  cpg.w3: {min: 0, max: 1}\n"),
              HasSubstr("test.yaml:2:3: parameters.cpg.w3: unknown key"));
  EXPECT_THAT(error_of("parameters:\n  cpg.w1: {min: 2, max: 1}\n"),
              HasSubstr("min must be below max"));
  EXPECT_THAT(error_of("parameters:\n  cpg.w1: {min: 0, max: 1, bits: 64}\n"),
              HasSubstr("parameters.cpg.w1.bits: out of range"));
  EXPECT_THAT(error_of("parameters:\n  cpg.w1: {max: 1}\n"), HasSubstr("needs both min and max"));
  EXPECT_THAT(error_of("parameters:\n  cpg.w1: {min: 0, max: 1, step: 2}\n"),
              HasSubstr("parameters.cpg.w1.step: unknown key"));
  EXPECT_THAT(error_of("parameters:\n  seed: {min: 0, max: 1}\n"),
              HasSubstr("only real-valued keys can be optimised"));
  EXPECT_THAT(error_of("parameters:\n  cpg.tau: {min: -1, max: 1}\n"),
              HasSubstr("cpg.tau: out of range"));
}

TEST(Config, HashIgnoresFormattingAndPresentationKeys) {
  const Config a = Config::parse("cpg: {tau: 1.0}\n", "a", {}, evocpg::evocpg_schema());
  const Config b = Config::parse("cpg:\n  tau: 1\nevaluator: {jobs: 3}\ndescription: x\n", "b", {},
                                 evocpg::evocpg_schema());
  EXPECT_EQ(a.hash(), b.hash());
  const Config c =
      Config::parse("cpg: {tau: 1.0000000000000002}\n", "c", {}, evocpg::evocpg_schema());
  EXPECT_NE(a.hash(), c.hash());
  EXPECT_EQ(a.hash().size(), 16u);
}

// sim.engine and mujoco.* came after runs were stored: at their defaults they must leave a
// config's hash as it was (the literal is that config's hash before they existed), or no
// stored run would resume; away from them they are part of what a run computes.
TEST(Config, KeysAddedLaterLeaveTheHashOfStoredRunsAlone) {
  const std::string text =
      "objective: f2\ncpg: {tau: 1.3}\nparameters:\n  feedback.k1: {min: -0.005, max: 0.005, "
      "bits: 8}\n";
  const Config stored = Config::parse(text, "a", {}, evocpg::evocpg_schema());
  EXPECT_EQ(stored.hash(), "3ad5213eed2b9157");
  EXPECT_THAT(stored.canonical(), Not(HasSubstr("sim.engine")));
  EXPECT_THAT(stored.canonical(), Not(HasSubstr("mujoco.")));
  const Config explicit_default =
      Config::parse(text + "sim: {engine: bullet}\nmujoco: {armature: 0.005}\n", "b", {},
                    evocpg::evocpg_schema());
  EXPECT_EQ(explicit_default.hash(), stored.hash());
  const Config other =
      Config::parse(text + "sim: {engine: mujoco}\n", "c", {}, evocpg::evocpg_schema());
  EXPECT_NE(other.hash(), stored.hash());
  EXPECT_THAT(other.canonical(), HasSubstr("sim.engine: \"mujoco\""));
  const Config stiffer =
      Config::parse(text + "mujoco: {armature: 0.01}\n", "d", {}, evocpg::evocpg_schema());
  EXPECT_NE(stiffer.hash(), stored.hash());
}

TEST(Config, EffectiveYamlReadsBackToTheSameConfig) {
  const Config a = Config::parse(
      "cpg: {tau: 0.1}\ngait: {uz: 0.4}\nparameters:\n  cpg.w1: {min: 0.1, max: 8, bits: 9}\n", "a",
      {}, evocpg::evocpg_schema());
  const Config b = Config::parse(a.to_yaml(), "b", {}, evocpg::evocpg_schema());
  EXPECT_EQ(a.canonical(), b.canonical());
}

TEST(Config, WithValueValidates) {
  const Config a = Config::defaults(evocpg::evocpg_schema());
  EXPECT_DOUBLE_EQ(a.with_value("cpg.w1", 3.0).real("cpg.w1"), 3.0);
  EXPECT_THROW(a.with_value("cpg.tau", -1.0), ConfigError);
  EXPECT_THROW(a.with_value("cpg.nope", 1.0), ConfigError);
}

TEST(Config, AKeyWrittenTwiceNamesBothPlaces) {
  EXPECT_THAT(error_of("cpg.tau: 1.5\ncpg: {tau: 1.0}\n"),
              HasSubstr("test.yaml:2:7: cpg.tau: duplicate key (also at test.yaml:1:1)"));
  EXPECT_THAT(error_of("cpg:\n  tau: 1.0\ncpg:\n  beta: 2.0\n"),
              HasSubstr("test.yaml:3:1: cpg: duplicate key (also at test.yaml:1:1)"));
  EXPECT_THAT(error_of("parameters:\n  cpg.w1: {min: 0, max: 8}\n  cpg.w1: {min: 1, max: 2}\n"),
              HasSubstr("test.yaml:3:3: parameters.cpg.w1: duplicate key (also at test.yaml:2:3)"));
  EXPECT_THAT(
      error_of("parameters:\n  cpg.w1: {min: 0, max: 8, max: 4}\n"),
      HasSubstr("test.yaml:2:28: parameters.cpg.w1.max: duplicate key (also at test.yaml:2:20)"));
  // Distinct keys of one section, nested and dotted, are no duplicate.
  EXPECT_EQ(error_of("cpg.tau: 1.5\ncpg: {beta: 2.0}\n"), "no error");
}

TEST(Config, ASyntaxErrorNamesTheKeyItIsIn) {
  EXPECT_THAT(error_of("seed: 1\ncpg:\n  tau: [1, {a: ]\n"), HasSubstr(": cpg.tau: "));
  EXPECT_THAT(error_of("parameters:\n  cpg.w1: {min: 0, max: \"8}\n"),
              HasSubstr(": parameters.cpg.w1.max: "));
  const std::string deep = "gait:\n  uz: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  EXPECT_THAT(error_of(deep), HasSubstr(": gait.uz: lists or mappings nested too deeply"));
  // A block under a key that already has its value: the error is in that key's entry.
  EXPECT_THAT(error_of("seed: 1\ncpg: {a: 1}\n  tau: 1.0\n"), HasSubstr("test.yaml:3:3: cpg: "));
  EXPECT_THAT(error_of("cpg:\n  tau: 1\n  beta: *nowhere\n"), HasSubstr(": cpg.beta: "));
}

TEST(Config, AConfigIsAMappingOfKeys) {
  EXPECT_THAT(error_of(""), HasSubstr("test.yaml: a config must be a mapping of keys"));
  EXPECT_THAT(error_of("# only a comment\n"), HasSubstr("a config must be a mapping of keys"));
  EXPECT_THAT(error_of("- seed\n"), HasSubstr("a config must be a mapping of keys, not a list"));
  EXPECT_THAT(error_of("seed\n"), HasSubstr("not a single value"));
}

TEST(Config, OnlyARegularFileOfAtMostAMebibyteIsRead) {
  const auto dir = std::filesystem::temp_directory_path() / "evocpg-config-files";
  std::filesystem::create_directories(dir);
  auto error_loading = [](const std::filesystem::path& file) -> std::string {
    try {
      Config::load(file, {}, evocpg::evocpg_schema());
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error_loading(dir), HasSubstr(dir.string() + ": is a directory"));
  EXPECT_THAT(error_loading("/dev/zero"), HasSubstr("/dev/zero: is not a regular file"));
  const auto big = dir / "big.yaml";
  std::ofstream(big) << "seed: 1\n# " << std::string(1 << 20, 'x') << "\n";
  EXPECT_THAT(error_loading(big), HasSubstr("big.yaml: larger than 1 MiB"));
  const auto small = dir / "small.yaml";
  std::ofstream(small) << "seed: 4\n";
  EXPECT_EQ(Config::load(small, {}, evocpg::evocpg_schema()).integer("seed"), 4);
}

TEST(Config, TextMustBeUtf8) {
  EXPECT_THAT(error_of("description: caf\xe9\n"),
              HasSubstr("test.yaml:1:1: description: not valid UTF-8 text: "));
  EXPECT_THAT(error_of("seed: 1\n", {"sim.model=\xff"}),
              HasSubstr("command line: sim.model: not valid UTF-8"));
  EXPECT_THAT(error_of("seed: 1\n", {"description=\xff\xfe"}),
              HasSubstr("command line: description: not valid UTF-8"));
  EXPECT_THAT(error_of("seed: 1\n", {"k\xffy=1"}),
              HasSubstr("command line: k\xef\xbf\xbdy: not valid UTF-8"));
  // What is not UTF-8 is shown replaced, never passed on.
  EXPECT_THAT(error_of("objective: f\xff\n"), HasSubstr("objective: \"f\xef\xbf\xbd\" is not"));
  EXPECT_EQ(Config::parse("description: caf\xc3\xa9\n", "t", {}, evocpg::evocpg_schema())
                .text("description"),
            "caf\xc3\xa9");
}

TEST(Config, TextOutsideValuesMustBeUtf8Too) {
  EXPECT_THAT(error_of("seed: 1\n# caf\xe9\n"), HasSubstr("test.yaml:2:1: not valid UTF-8 text"));
  EXPECT_EQ(
      Config::parse("seed: 1 # caf\xc3\xa9\n", "t", {}, evocpg::evocpg_schema()).integer("seed"),
      1);
}

// Content after the first document is no part of what the loader reads: refused, not
// dropped, and named at the line that starts the second document.
TEST(Config, ASecondDocumentIsRefused) {
  EXPECT_THAT(error_of("seed: 1\n---\nnosuch: 1\n"),
              HasSubstr("test.yaml:2:1: a second YAML document starts here"));
  EXPECT_THAT(error_of("seed: 1\n...\njunk\n"),
              HasSubstr("test.yaml:3:1: a second YAML document starts here"));
  EXPECT_THAT(error_of("seed: 1\n---\n"), HasSubstr("test.yaml:2:1: a second YAML document"));
  // A second document that does not parse is still a second document.
  EXPECT_THAT(error_of("seed: 1\n---\n[\n"), HasSubstr("test.yaml:2:1: a second YAML document"));
  EXPECT_THAT(error_of("seed: 3\n", {"seed=1\n---\n2"}),
              HasSubstr("seed: the value \"1\\n---\\n2\" holds a second YAML document"));
  // One document: marked at its start and its end, or holding "---" inside a block scalar.
  EXPECT_EQ(Config::parse("# run\n---\nseed: 2\n...\n# end\n", "t", {}, evocpg::evocpg_schema())
                .integer("seed"),
            2);
  EXPECT_EQ(
      Config::parse("description: |\n  ---\n  ...\nseed: 4\n", "t", {}, evocpg::evocpg_schema())
          .integer("seed"),
      4);
}

// On this input yaml-cpp's parser yields empty documents without end; the loader reads no
// more than two, so it answers (the file is refused).
TEST(Config, AnInputOfEndlessEmptyDocumentsIsRefused) {
  std::ifstream in(std::string(EVOCPG_SOURCE_DIR) + "/tests/fuzz/config/corpus/loadall_hang.yaml",
                   std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(text.size(), 400u);
  EXPECT_THAT(error_of(text), HasSubstr("test.yaml:"));
}

TEST(Config, EchoedValuesAreCut) {
  const std::string e = error_of("objective: " + std::string(100000, 'y') + "\n");
  EXPECT_THAT(e, HasSubstr("objective: \"" + std::string(80, 'y') + "\xe2\x80\xa6\" is not"));
  EXPECT_LT(e.size(), 300u);
  const std::string key = error_of(std::string(100000, 'k') + ": 1\n");
  EXPECT_LT(key.size(), 300u);
}

TEST(Config, CountsOfSeveralKeysAreBoundedAtLoad) {
  EXPECT_THAT(error_of("walk: {duration: 86400}\ncpg: {dt: 1.0e-6}\n"),
              HasSubstr("test.yaml:1:8: walk.duration: too many control steps of a walk"));
  // An optimised key counts at the end of its range that is worst for the bound.
  EXPECT_THAT(error_of("cpg: {dt: 1.0e-5}\nparameters:\n  walk.duration: {min: 1, max: 86400}\n"),
              HasSubstr("test.yaml:3:3: walk.duration: too many control steps of a walk: "
                        "(walk.settle 0.5 + walk.duration 86400.0 (parameter max)) / cpg.dt"));
  EXPECT_THAT(error_of("parameters:\n  walk.sample_period: {min: 0.01, max: 60}\n"),
              HasSubstr("walk.sample_period: too few samples of eq 24's sums"));
  EXPECT_THAT(error_of("qea: {population: 10000, observations: 100}\n"),
              HasSubstr("too many candidates per generation"));
  EXPECT_THAT(error_of("objective: knapsack\nknapsack: {items: 10000}\nqea: {population: 10000}\n"),
              HasSubstr("test.yaml:3:7: qea.population: too many Q-bits of a knapsack population"));
  EXPECT_EQ(error_of("knapsack: {items: 10000}\nqea: {population: 10000}\n"), "no error");
  // A sweep point is checked once all its assignments are made.
  const Config sweep = Config::parse(
      "parameters:\n  cpg.w1: {min: 0, max: 8}\nsweep:\n  zip:\n    walk.duration: [10, 86400]\n"
      "    cpg.dt: [1.0e-6, 0.001]\n",
      "sweep.yaml", {}, evocpg::evocpg_schema());
  EXPECT_EQ(expand_sweep(sweep).size(), 2u);
  const Config over = Config::parse(
      "parameters:\n  cpg.w1: {min: 0, max: 8}\nsweep:\n  grid:\n    walk.duration: [10, 86400]\n"
      "    cpg.dt: [1.0e-6, 0.001]\n",
      "sweep.yaml", {}, evocpg::evocpg_schema());
  EXPECT_THROW(expand_sweep(over), ConfigError);
}

}  // namespace
}  // namespace evocpg::config
