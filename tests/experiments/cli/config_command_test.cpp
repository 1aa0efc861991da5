// `evocpg config reference|check|show` as a user runs them, and the committed reference.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/core/store/command.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;
using evocpg::testing::read_text;
using evocpg::testing::run_evocpg;

class ConfigCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = evocpg::testing::fresh_test_directory("evocpg-config"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Exit status and what evocpg printed.
  std::pair<int, std::string> evocpg(const std::vector<std::string>& arguments) {
    const fs::path log = dir_ / ("log" + std::to_string(++calls_) + ".txt");
    const int status = run_evocpg(arguments, log);
    return {status, read_text(log)};
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  fs::path dir_;
  int calls_ = 0;
};

TEST_F(ConfigCommand, DocsConfigMdIsTheCurrentReference) {
  const auto [status, reference] = evocpg({"config", "reference", "--markdown"});
  ASSERT_EQ(status, 0);
  EXPECT_EQ(reference, read_text(fs::path(EVOCPG_SOURCE_DIR) / "docs/config.md"))
      << "docs/config.md is stale: evocpg config reference --markdown > docs/config.md";
}

TEST_F(ConfigCommand, ReferenceDescribesEveryKey) {
  const auto [status, reference] = evocpg({"config", "reference"});
  ASSERT_EQ(status, 0);
  EXPECT_THAT(reference, HasSubstr("cpg.tau (real, default 1, > 0, s)"));
  EXPECT_THAT(reference, HasSubstr("evaluator.kind (one of local | dds, default local, "
                                   "presentation)"));
  EXPECT_THAT(reference, HasSubstr("gait.ux (real or null, default null"));
}

// What is not a key of the schema: the fields of an entry of parameters:, and of sweep:.
TEST_F(ConfigCommand, ReferenceDescribesParametersEntriesAndTheSweep) {
  const auto [status, markdown] = evocpg({"config", "reference", "--markdown"});
  ASSERT_EQ(status, 0);
  EXPECT_THAT(markdown, HasSubstr("\n## `parameters:`\n"));
  EXPECT_THAT(markdown, HasSubstr("| `min` | real | required |"));
  EXPECT_THAT(markdown, HasSubstr("| `max` | real | required |"));
  EXPECT_THAT(markdown, HasSubstr("| `bits` | integer in [1, 32] | 16 |"));
  EXPECT_THAT(markdown, HasSubstr("\n## `sweep:`\n"));
  EXPECT_THAT(markdown, HasSubstr("| `grid` | map of key to list |"));
  EXPECT_THAT(markdown, HasSubstr("| `zip` | map of key to list |"));
  const auto [text_status, sweep] = evocpg({"config", "reference", "sweep"});
  ASSERT_EQ(text_status, 0);
  EXPECT_THAT(sweep, HasSubstr("sweep.grid (map of key to list, default none)"));
  EXPECT_THAT(sweep, Not(HasSubstr("cpg.tau")));
}

TEST_F(ConfigCommand, ReferenceOfSomeSectionsOnly) {
  const auto [status, reference] = evocpg({"config", "reference", "cpg", "top"});
  ASSERT_EQ(status, 0);
  EXPECT_THAT(reference, HasSubstr("cpg.tau (real, default 1, > 0, s)"));
  EXPECT_THAT(reference, HasSubstr("Top level:"));
  EXPECT_THAT(reference, ::testing::Not(HasSubstr("evaluator.kind")));
  EXPECT_THAT(reference, ::testing::Not(HasSubstr("gait.ux")));
  const auto [refused, message] = evocpg({"config", "reference", "feedbak"});
  EXPECT_EQ(refused, 2);
  EXPECT_THAT(message, HasSubstr("no section feedbak (sections: top, "));
  EXPECT_THAT(message, HasSubstr("feedback"));
}

// The walks of Fig. 7 are configs of `evocpg eval` and `trace`; every other one is run.
TEST_F(ConfigCommand, CheckAcceptsEveryShippedConfig) {
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(EVOCPG_SOURCE_DIR) / "configs")) {
    if (entry.path().extension() != ".yaml") continue;
    const bool walk = entry.path().stem().string().starts_with("fig7-");
    const auto [status, output] =
        evocpg({"config", "check", entry.path().string(), "--for", walk ? "eval" : "run"});
    EXPECT_EQ(status, 0) << output;
    EXPECT_THAT(output, HasSubstr(walk ? ": valid for eval," : ": valid for run,")) << entry.path();
  }
}

TEST_F(ConfigCommand, CheckForARunRefusesAConfigWithNothingToOptimise) {
  const fs::path walk = fs::path(EVOCPG_SOURCE_DIR) / "configs/paper/fig7-uz04.yaml";
  const auto [status, output] = evocpg({"config", "check", walk.string()});
  EXPECT_EQ(status, 2);
  EXPECT_THAT(output, HasSubstr("nothing to optimise"));
}

TEST_F(ConfigCommand, CheckNamesTheFileLineAndKeyOfWhatIsRefused) {
  const fs::path file = write("bad.yaml", "objective: f2\ncpg:\n  tau: -1\n");
  const auto [status, output] = evocpg({"config", "check", file.string()});
  EXPECT_EQ(status, 2);
  EXPECT_THAT(output, HasSubstr(file.string() + ":3:"));
  EXPECT_THAT(output, HasSubstr("cpg.tau"));
  const fs::path good = write("good.yaml", "objective: f1\n");
  const auto [override_status, override_output] =
      evocpg({"config", "check", good.string(), "cpg.tau=1.7", "walk.duration=abc"});
  EXPECT_EQ(override_status, 2);
  EXPECT_THAT(override_output, HasSubstr("walk.duration"));
}

// What only the objective or the optimiser refuses, as a run would before its first walk.
TEST_F(ConfigCommand, CheckRefusesWhatTheRunWouldRefuse) {
  const fs::path unread =
      write("unread.yaml", "objective: f2\nparameters:\n  qea.gamma: {min: 0.01, max: 0.1}\n");
  const auto [status, output] = evocpg({"config", "check", unread.string()});
  EXPECT_EQ(status, 2);
  EXPECT_THAT(output, HasSubstr("unread.yaml:3:"));
  EXPECT_THAT(output, HasSubstr("does not read qea.gamma"));
  const fs::path missing_model = write("model.yaml", "objective: f2\nsim:\n  model: no.urdf\n");
  EXPECT_EQ(evocpg({"config", "check", missing_model.string()}).first, 2);
}

// A key that cannot change what the config computes: optimised, refused at its line; set,
// warned of at its line, for f1, f2 in each engine, the evaluator, the trace and a benchmark.
TEST_F(ConfigCommand, KeysThatCannotChangeTheResultAreRefusedOrWarnedAtTheirLine) {
  const fs::path f1 =
      write("f1.yaml", "objective: f1\nparameters:\n  feedback.k1: {min: 0, max: 1}\n");
  auto [status, output] = evocpg({"config", "check", f1.string()});
  EXPECT_EQ(status, 2);
  EXPECT_THAT(output, HasSubstr("f1.yaml:3:"));
  EXPECT_THAT(output, HasSubstr("optimising it would change nothing"));

  const auto warned = [&](const std::string& name, const std::string& yaml, int line,
                          const std::string& key, const std::string& why) {
    const fs::path file = write(name, yaml);
    const auto [code, text] = evocpg({"config", "check", file.string(), "--for", "eval"});
    EXPECT_EQ(code, 0) << text;
    EXPECT_THAT(text, HasSubstr(name + ":" + std::to_string(line) + ":")) << name;
    EXPECT_THAT(text, HasSubstr(key + ": changes nothing: " + why)) << name;
  };
  warned("f1_walk.yaml", "objective: f1\nwalk:\n  duration: 5\n", 3, "walk.duration",
         "f1 evaluates the free-running network");
  warned("mujoco_bullet.yaml", "objective: f2\nsim:\n  engine: mujoco\n  iterations: 30\n", 4,
         "sim.iterations", "a Bullet key, and the walks are in MuJoCo");
  warned("bullet_mujoco.yaml", "objective: f2\nmujoco:\n  impratio: 2\n", 3, "mujoco.impratio",
         "a MuJoCo key, and the walks are in Bullet");
  warned("spawn.yaml", "objective: f2\nevaluator:\n  spawn: 2\n", 3, "evaluator.spawn",
         "a DDS setting, and evaluator.kind is local");
  warned("trace.yaml", "objective: f2\ntrace:\n  duration: 4\n", 3, "trace.duration",
         "an f2 trace is the walk");
  warned("dejong.yaml", "objective: dejong1\nfeedback:\n  k1: 0.1\n", 3, "feedback.k1", "");

  // An entry made by an override follows the rules of one in the file.
  const fs::path plain = write("plain.yaml", "objective: f2\n");
  std::tie(status, output) =
      evocpg({"config", "check", plain.string(), "parameters.feedback.k1.min=0"});
  EXPECT_EQ(status, 2);
  EXPECT_THAT(output, HasSubstr("needs both min and max"));
}

// pagmo's settings, and what an algorithm needs of its population and its problem, refused
// before the first evaluation at the line of the key.
TEST_F(ConfigCommand, CheckRefusesPagmoSettingsThatCannotWorkNamingFileLineAndKey) {
  const std::string dejong = "objective: dejong1\noptimizer:\n  kind: pagmo\npagmo:\n";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {dejong + "  cmaes:\n    sigma0: -0.1\n", "bad.yaml:6:5: pagmo.cmaes.sigma0: out of range"},
      {dejong + "  cmaes:\n    cc: -0.5\n",
       "bad.yaml:6:5: pagmo.cmaes.cc: must be -1 (automatic) or a value in [0, 1]"},
      {dejong + "  population: 4\n",
       "bad.yaml:5:3: pagmo.population: cmaes needs a population of at least 5, not 4"},
      {dejong + "  algorithm: sade\n  population: 6\n",
       "bad.yaml:6:3: pagmo.population: sade needs a population of at least 7, not 6"},
      {dejong + "  algorithm: gaco\n  population: 20\n",
       "pagmo.population: gaco needs a population of at least 63, not 20"},
      {dejong + "  algorithm: de1220\n  de1220:\n    allowed_variants: 2,x\n",
       "bad.yaml:7:5: pagmo.de1220.allowed_variants: must be a comma-separated list"},
      {dejong + "  algorithm: simulated_annealing\n  simulated_annealing:\n    Tf: 20\n",
       "bad.yaml:7:5: pagmo.simulated_annealing.Tf: must be below"},
      {dejong + "  algorithm: nsga2\n", "bad.yaml:5:3: pagmo.algorithm"},
      // What pagmo's evolve would crash on, or refuse only in the middle of the run.
      {dejong + "  algorithm: pso_gen\n  population: 10\n  pso_gen:\n    neighb_param: 22\n",
       "bad.yaml:8:5: pagmo.pso_gen.neighb_param: must be in [2, 21] with neighb_type 2 (lbest) "
       "and a population of 10"},
      {dejong + "  algorithm: pso_gen\n  population: 100\n  pso_gen:\n    neighb_param: 300\n",
       "bad.yaml:8:5: pagmo.pso_gen.neighb_param: must be in [2, 201]"},
      {dejong + "  algorithm: pso_gen\n  pso_gen:\n    neighb_param: 1\n",
       "bad.yaml:7:5: pagmo.pso_gen.neighb_param: must be in [2, "},
      {dejong + "  algorithm: sga\n  population: 11\n  sga:\n    crossover: sbx\n",
       "bad.yaml:6:3: pagmo.population: sga with crossover sbx needs an even population"},
      // What pagmo's constructors refuse, at the setting's own line.
      {dejong + "  algorithm: sga\n  sga:\n    mutation: gaussian\n    param_m: 5\n",
       "bad.yaml:8:5: pagmo.sga.param_m: must be in [0, 1] with gaussian mutation"},
      {dejong + "  algorithm: sga\n  sga:\n    param_m: 0.5\n",
       "bad.yaml:7:5: pagmo.sga.param_m: must be in [1, 100] with polynomial mutation"},
      {dejong + "  algorithm: xnes\n  xnes:\n    sigma0: 0\n",
       "bad.yaml:7:5: pagmo.xnes.sigma0: must be -1 (automatic) or a value in (0, 1]"},
      {dejong + "  algorithm: xnes\n  xnes:\n    eta_b: 0\n",
       "bad.yaml:7:5: pagmo.xnes.eta_b: must be -1 (automatic) or a value in (0, 1]"},
      {"objective: knapsack\noptimizer:\n  kind: pagmo\npagmo:\n  algorithm: xnes\n",
       "bad.yaml:5:3: pagmo.algorithm: xnes searches continuous parameters; objective knapsack "
       "is binary"},
  };
  for (const auto& [text, message] : refused) {
    const fs::path file = write("bad.yaml", text);
    const auto [status, output] = evocpg({"config", "check", file.string()});
    EXPECT_EQ(status, 2) << text;
    EXPECT_THAT(output, HasSubstr(message)) << text;
  }
  // What they take: integers for sga and gaco, a population of qea.population x
  // qea.observations by default.
  const fs::path knapsack = write("knapsack.yaml",
                                  "objective: knapsack\noptimizer:\n  kind: pagmo\n"
                                  "pagmo:\n  algorithm: sga\n");
  EXPECT_EQ(evocpg({"config", "check", knapsack.string()}).first, 0);
  const fs::path fourteen =
      write("sade.yaml", dejong + "  algorithm: sade\nqea:\n  population: 7\n  observations: 2\n");
  EXPECT_EQ(evocpg({"config", "check", fourteen.string()}).first, 0);
  // The limits themselves: a ring whose radius is the population, sbx on an even one.
  const fs::path ring = write("ring.yaml", dejong +
                                               "  algorithm: pso_gen\n  population: 10\n"
                                               "  pso_gen:\n    neighb_param: 21\n");
  EXPECT_EQ(evocpg({"config", "check", ring.string()}).first, 0);
  const fs::path sbx = write("sbx.yaml", dejong +
                                             "  algorithm: sga\n  population: 12\n"
                                             "  sga:\n    crossover: sbx\n");
  EXPECT_EQ(evocpg({"config", "check", sbx.string()}).first, 0);
}

TEST_F(ConfigCommand, CheckRefusesBadScenarioSettingsNamingFileLineAndKey) {
  const std::string f2 = "objective: f2\nscenarios:\n";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {f2 + "  push:\n    impulse_min: 2\n    impulse_max: 1\n",
       "bad.yaml:4:5: scenarios.push.impulse_min: above scenarios.push.impulse_max"},
      {f2 + "  push:\n    impulse_max: -1\n",
       "bad.yaml:4:5: scenarios.push.impulse_max: out of range"},
      {f2 + "  count: -2\n", "bad.yaml:3:3: scenarios.count: out of range"},
      {f2 + "  engine: physx\n", "bad.yaml:3:3: scenarios.engine: \"physx\" is not one of"},
      {f2 + "  slope:\n    angle_min: 0.1\n    angle_max: 0.05\n",
       "bad.yaml:4:5: scenarios.slope.angle_min: above scenarios.slope.angle_max"},
  };
  for (const auto& [text, message] : refused) {
    const fs::path file = write("bad.yaml", text);
    const auto [status, output] = evocpg({"config", "check", file.string()});
    EXPECT_EQ(status, 2) << text;
    EXPECT_THAT(output, HasSubstr(message)) << text;
  }
}

TEST_F(ConfigCommand, CheckCountsTheSweepPoints) {
  const auto [status, output] = evocpg(
      {"config", "check", (fs::path(EVOCPG_SOURCE_DIR) / "configs/sweeps/uz.yaml").string()});
  EXPECT_EQ(status, 0);
  EXPECT_THAT(output, HasSubstr("sweep points"));
}

TEST_F(ConfigCommand, ShowFillsInTheDefaultsAndIsTheSameConfig) {
  const fs::path file = write("short.yaml", "objective: f2\ncpg:\n  tau: 1.7\n");
  const auto [status, shown] = evocpg({"config", "show", file.string(), "walk.duration=4"});
  ASSERT_EQ(status, 0);
  EXPECT_THAT(shown, HasSubstr("tau: 1.7"));
  EXPECT_THAT(shown, HasSubstr("duration: 4"));
  EXPECT_THAT(shown, HasSubstr("beta: 2.5"));  // a default
  // The shown config is the effective one: checked, it has the same hash.
  const fs::path again = write("shown.yaml", shown);
  const auto [check_status, original] =
      evocpg({"config", "check", "--for", "eval", file.string(), "walk.duration=4"});
  const auto [again_status, reread] = evocpg({"config", "check", "--for", "eval", again.string()});
  ASSERT_EQ(check_status, 0);
  ASSERT_EQ(again_status, 0);
  EXPECT_EQ(original.substr(original.rfind("config ")), reread.substr(reread.rfind("config ")));
  EXPECT_THAT(shown, Not(HasSubstr("error")));
}

// A walk in Bullet: the sections of the other objectives and of MuJoCo are left out, and
// named; --all shows them.
TEST_F(ConfigCommand, ShowLeavesOutTheSectionsNothingTheConfigRunsReads) {
  const fs::path file = write("walk.yaml", "objective: f2\ncpg:\n  tau: 1.7\n");
  const auto [status, text] = evocpg({"config", "show", file.string()});
  ASSERT_EQ(status, 0) << text;
  const std::string shown = "\n" + text;  // each section's line begins after a newline
  for (const std::string read : {"\ncpg:", "\nwalk:", "\nsim:", "\nqea:", "\nevaluator:"}) {
    EXPECT_THAT(shown, HasSubstr(read)) << shown;
  }
  for (const std::string unread : {"\ndejong:", "\nknapsack:", "\nsleep:", "\nmujoco:", "\nf1:"}) {
    EXPECT_THAT(shown, Not(HasSubstr(unread))) << shown;
  }
  EXPECT_THAT(shown, HasSubstr("# Not shown, as nothing this config runs reads them (--all shows "
                               "them): "));
  EXPECT_THAT(shown, HasSubstr("mujoco"));
  const auto [all_status, all_text] = evocpg({"config", "show", file.string(), "--all"});
  const std::string all = "\n" + all_text;
  ASSERT_EQ(all_status, 0);
  for (const std::string section : {"\ndejong:", "\nknapsack:", "\nmujoco:", "\nf1:"}) {
    EXPECT_THAT(all, HasSubstr(section)) << all;
  }
  EXPECT_THAT(all, Not(HasSubstr("Not shown")));
  // A section the config sets is shown, read or not: the text read back is the same config.
  const auto [set_status, set] = evocpg({"config", "show", file.string(), "mujoco.impratio=2"});
  ASSERT_EQ(set_status, 0);
  EXPECT_THAT(set, HasSubstr("\nmujoco:"));
}

// A stored config holds every key, each from the stored YAML: what it leaves out is still what
// the config file it was run from leaves out.
TEST_F(ConfigCommand, ShowOfARunDirectoryLeavesOutTheSectionsItsConfigFileDoes) {
  const std::string f1 = (fs::path(EVOCPG_SOURCE_DIR) / "configs/paper/f1.yaml").string();
  const fs::path run = dir_ / "run";
  const auto [run_status, run_log] =
      evocpg({"run", f1, "qea.generations=1", "--out", run.string()});
  ASSERT_EQ(run_status, 0) << run_log;
  const auto footer = [](const std::string& shown) {
    const auto at = shown.find("# Not shown");
    return at == std::string::npos ? std::string("(no footer)") : shown.substr(at);
  };
  const auto [file_status, of_file] = evocpg({"config", "show", f1});
  ASSERT_EQ(file_status, 0) << of_file;
  const auto [status, of_run] = evocpg({"config", "show", run.string()});
  ASSERT_EQ(status, 0) << of_run;
  EXPECT_THAT(footer(of_file), HasSubstr("dejong"));
  EXPECT_EQ(footer(of_run), footer(of_file)) << of_run;
  const std::string shown = "\n" + of_run;
  for (const std::string unread : {"\ndejong:", "\nknapsack:", "\nmujoco:", "\npagmo:"}) {
    EXPECT_THAT(shown, Not(HasSubstr(unread)));
  }
  EXPECT_THAT(shown, HasSubstr("\ncpg:"));
}

TEST_F(ConfigCommand, ShowIncludesTheSweep) {
  const fs::path sweep = fs::path(EVOCPG_SOURCE_DIR) / "configs/sweeps/uz.yaml";
  const auto [status, shown] = evocpg({"config", "show", sweep.string()});
  ASSERT_EQ(status, 0) << shown;
  EXPECT_THAT(shown, HasSubstr("\nsweep:\n  grid:\n"));
  // Read back, it is the same sweep.
  const fs::path again = write("shown.yaml", shown);
  const auto [original_status, original] = evocpg({"config", "check", sweep.string()});
  const auto [again_status, reread] = evocpg({"config", "check", again.string()});
  ASSERT_EQ(original_status, 0) << original;
  ASSERT_EQ(again_status, 0) << reread;
  EXPECT_EQ(original.substr(original.find(": valid")), reread.substr(reread.find(": valid")));
}

}  // namespace
