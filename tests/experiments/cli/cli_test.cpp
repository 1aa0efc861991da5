// The evocpg command as a user runs it: exit codes, messages, outputs and run directories.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = evocpg::testing::fresh_test_directory("evocpg-cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome evocpg(const std::string& arguments) const {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = std::string(EVOCPG_BINARY_DIR) + "/experiments/evocpg " +
                                arguments + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  static std::string paper_f1() {
    return std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml";
  }

  fs::path dir_;
};

// The header of a run says what evaluates a candidate, for a walk the engine it walks in.
TEST_F(Cli, RunHeaderNamesTheEngineOfTheWalks) {
  const fs::path walk =
      write("walk.yaml",
            "objective: f2\nwalk: {duration: 0.2}\nqea: {population: 1, observations: 1, "
            "generations: 0}\nparameters:\n  cpg.w1: {min: 4.0, max: 5.0, bits: 4}\n");
  const Outcome bullet = evocpg("run " + walk.string() + " --out " + (dir_ / "bullet").string());
  ASSERT_EQ(bullet.exit_code, 0) << bullet.err;
  EXPECT_THAT(bullet.err,
              HasSubstr("evocpg run: " + walk.string() + " (f2, walks in bullet), config "));
  const Outcome mujoco =
      evocpg("run " + walk.string() + " sim.engine=mujoco --out " + (dir_ / "mujoco").string());
  ASSERT_EQ(mujoco.exit_code, 0) << mujoco.err;
  EXPECT_THAT(mujoco.err, HasSubstr(" (f2, walks in mujoco), config "));
  const Outcome both =
      evocpg("run " + walk.string() + " scenarios.count=2 scenarios.engine=both --out " +
             (dir_ / "both").string());
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_THAT(both.err, HasSubstr(" (f2, walks in bullet and mujoco), config "));
  const Outcome f1 =
      evocpg("run " + paper_f1() + " qea.generations=0 --out " + (dir_ / "f1").string());
  ASSERT_EQ(f1.exit_code, 0) << f1.err;
  EXPECT_THAT(f1.err, HasSubstr(" (f1), config "));
}

TEST_F(Cli, EverySubcommandHasHelp) {
  for (const std::string sub :
       {"run", "eval", "trace", "show", "status", "resume", "export", "report", "sweep",
        "experiment compare", "experiment table1", "experiment fig6", "experiment fig7",
        "experiment fig8", "experiment robustness", "experiment animation", "experiment engines",
        "experiment robust", "experiment all"}) {
    const Outcome o = evocpg(sub + " --help");
    EXPECT_EQ(o.exit_code, 0) << sub;
    EXPECT_THAT(o.out, HasSubstr("Usage")) << sub;
  }
  // The default the measured robust experiment ran with (experiments/README.md).
  EXPECT_THAT(evocpg("experiment robust --help").out,
              HasSubstr("training seeds of robust (2 if not given)"));
  EXPECT_EQ(evocpg("--help").exit_code, 0);
  EXPECT_EQ(evocpg("").exit_code, 2);  // a subcommand is required
}

TEST_F(Cli, CompareHelpNamesEveryFamilyOfContestants) {
  const Outcome o = evocpg("experiment compare --help");
  ASSERT_EQ(o.exit_code, 0);
  for (const std::string family : {"NLopt", "pagmo2", "QEA+LN_BOBYQA", "random search"})
    EXPECT_THAT(o.out, HasSubstr(family));
}

TEST_F(Cli, ConfigErrorsNameFileLineAndKeyAndExitWith2) {
  const fs::path unknown = write("unknown.yaml", "objective: f1\ncpg:\n  bta: 2\n");
  Outcome o = evocpg("eval " + unknown.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(unknown.string() + ":3:3: cpg.bta: unknown key"));

  const fs::path type = write("type.yaml", "cpg:\n  tau: quick\n");
  o = evocpg("run " + type.string() + " --out " + (dir_ / "r").string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(type.string() + ":2:3: cpg.tau: wrong type"));
  EXPECT_FALSE(fs::exists(dir_ / "r"));  // nothing started

  const fs::path range = write("range.yaml", "qea:\n  generations: -3\n");
  o = evocpg("run " + range.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(range.string() + ":2:3: qea.generations: out of range"));

  o = evocpg("eval " + (dir_ / "absent.yaml").string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("absent.yaml: cannot open config file"));

  const fs::path knapsack =
      write("knapsack.yaml", "objective: knapsack\nknapsack:\n  instance: items.txt\n");
  o = evocpg("run " + knapsack.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(knapsack.string() + ":3:3: knapsack.instance: file not found"));

  o = evocpg("eval " + paper_f1() + " cpg.tau=-2");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("command line: cpg.tau: out of range"));
  o = evocpg("eval " + paper_f1() + " cpg.tua=2");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("command line: cpg.tua: unknown key (did you mean 'cpg.tau'?)"));
}

// `key=a,b,c` is a sweep's grammar: a run (or its check) given one says which command sweeps.
TEST_F(Cli, AnOverrideListOfARunSaysHowToSweepIt) {
  const std::string hint = " (to sweep it, use evocpg sweep " + paper_f1();
  Outcome o = evocpg("run " + paper_f1() + " seed=1,2,3 --out " + (dir_ / "r").string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("command line: seed: wrong type: expected an integer, got "
                               "\"1,2,3\"" +
                               hint + " seed=1,2,3 --out DIR)"));
  EXPECT_FALSE(fs::exists(dir_ / "r"));
  o = evocpg("config check " + paper_f1() + " objective=f1,f2");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(hint + " objective=f1,f2 --out DIR)"));
  // A comma inside brackets is the value's own: no sweep to suggest.
  o = evocpg("run " + paper_f1() + " cpg.tau=[1,2] --out " + (dir_ / "r").string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("command line: cpg.tau: wrong type"));
  EXPECT_THAT(o.err, Not(HasSubstr("to sweep it")));
}

TEST_F(Cli, EvalPrintsTheF1MetricsAsJson) {
  const Outcome o = evocpg("eval " + paper_f1() + " gait.uz=0.4 --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_EQ(j.at("reason"), "");
  EXPECT_LT(j.at("fitness").get<double>(), 0.05);
  for (const char* metric :
       {"period", "phase_lag", "amplitude_12", "amplitude_34", "ds_fraction"}) {
    EXPECT_TRUE(j.at("metrics").contains(metric)) << metric;
  }
  EXPECT_GT(j["metrics"]["ds_fraction"].get<double>(), 0.2);
}

// stdout is the answer alone, so that a script can parse it; warnings go with the other
// diagnostics to stderr.
TEST_F(Cli, EvalJsonIsTheWholeStdoutAndItsWarningsGoToStderr) {
  const fs::path config = write("f1.yaml", "objective: f1\nsim:\n  contact_stiffness: 30000\n");
  const Outcome o = evocpg("eval " + config.string() + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(nlohmann::json::accept(o.out)) << o.out;
  EXPECT_THAT(o.err, HasSubstr("warning: " + config.string() +
                               ":3:3: sim.contact_stiffness: changes nothing: "));
}

// The speed-ups of the physics and of f1 are options whose old values give the old numbers
// bit for bit: these are what the build before them printed for the same commands.
TEST_F(Cli, TheSettingsBeforeTheSpeedUpsGiveTheirNumbersBitForBit) {
  const std::string walk = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig7-uz04.yaml";
  const Outcome w = evocpg("eval " + walk +
                           " walk.duration=2 sim.iterations=50 sim.articulated_warmstarting=false"
                           " sim.implicit_cone_friction=true sim.merge_rigid_links=false"
                           " sim.body_contact=true --json");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const auto walked = nlohmann::json::parse(w.out);
  EXPECT_EQ(walked.at("fitness").get<double>(), 0x1.9e2d83852d014p+1);
  EXPECT_EQ(walked["metrics"]["distance_forward"].get<double>(), 0x1.54185f8a75bd0p-4);
  EXPECT_EQ(walked["metrics"]["roll_abs_mean"].get<double>(), 0x1.5cb9e98735722p-2);

  const Outcome f = evocpg("eval " + paper_f1() + " f1.mirrored_half=false --json");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(nlohmann::json::parse(f.out).at("fitness").get<double>(), 0x1.41cfd3a098000p-16);
}

TEST_F(Cli, EvalReportsANonOscillatingNetworkAsAResult) {
  const Outcome o = evocpg("eval " + paper_f1() + " cpg.w1=0 cpg.w2=0 cpg.beta=0.1 --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("status"), "no_oscillation");
  EXPECT_DOUBLE_EQ(j.at("fitness").get<double>(), 100.0);
  EXPECT_NE(j.at("reason"), "");
}

TEST_F(Cli, RunResultsAreBitIdenticalForEveryNumberOfJobs) {
  const std::string args = "run " + paper_f1() + " qea.generations=4 seed=7 --out ";
  ASSERT_EQ(evocpg(args + (dir_ / "one").string() + " --jobs 1").exit_code, 0);
  ASSERT_EQ(evocpg(args + (dir_ / "eight").string() + " --jobs 8").exit_code, 0);
  const auto one = evocpg::testing::run_history(dir_ / "one");
  ASSERT_EQ(one.size(), 5u);
  EXPECT_EQ(one.dump(), evocpg::testing::run_history(dir_ / "eight").dump());
  EXPECT_EQ(evocpg("show " + (dir_ / "one").string() + " --json").out,
            evocpg("show " + (dir_ / "eight").string() + " --json").out);
}

TEST_F(Cli, ShowSummarisesARunAndRunRefusesToOverwriteIt) {
  const fs::path run = dir_ / "run";
  const Outcome r = evocpg("run " + paper_f1() + " qea.generations=2 --out " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("eval/s"));
  EXPECT_THAT(r.err, HasSubstr("ETA"));

  const Outcome s = evocpg("show " + run.string() + " --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto j = nlohmann::json::parse(s.out);
  EXPECT_EQ(j.at("status"), "finished");
  EXPECT_EQ(j.at("generations"), 3);
  EXPECT_EQ(j.at("evaluations"), 3 * 10 * 2);
  EXPECT_TRUE(j.at("best").at("parameters").contains("cpg.w1"));
  EXPECT_TRUE(j.at("best").at("parameters").contains("cpg.w2"));
  EXPECT_LT(j["best"]["fitness"].get<double>(), 100.0);

  const Outcome again = evocpg("run " + paper_f1() + " --out " + run.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("already holds a run"));
  EXPECT_EQ(evocpg("show " + (dir_ / "nothing").string()).exit_code, 2);
}

// qea.generations: 2 evolves two generations from the initial one: the progress line, the
// result line, status and show all count the three.
TEST_F(Cli, EveryCountOfGenerationsIsTheSame) {
  const fs::path run = dir_ / "run";
  const Outcome r = evocpg("run " + paper_f1() + " qea.generations=2 --out " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("gen    3/3"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("gen    2/2")));
  EXPECT_THAT(r.out, HasSubstr("finished after 3 generations"));
  EXPECT_THAT(evocpg("status " + run.string()).out, HasSubstr("generations  3 of 3\n"));
  EXPECT_THAT(evocpg("show " + run.string()).out, HasSubstr("generations  3\n"));
}

TEST_F(Cli, TraceWritesTheDocumentedColumns) {
  const fs::path csv = dir_ / "trace.csv";
  const Outcome o = evocpg("trace " + paper_f1() +
                           " gait.uz=0.4 trace.duration=2 trace.every=10 --csv " + csv.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,y1,y2,y3,y4,y5,y6,y7,y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 201);  // t = 0, 0.01, ..., 2 s at dt = 1 ms, every 10th step
}

// A walk (f2) evaluated in two processes: every metric but the wall times is bit-identical.
TEST_F(Cli, WalkMetricsAreBitIdenticalAcrossProcesses) {
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig7-uz04.yaml";
  const std::string args = "eval " + config + " walk.duration=1.5 feedback.enabled=true " +
                           "feedback.k1=0.001 feedback.k5=-0.001 --json";
  const Outcome first = evocpg(args);
  const Outcome second = evocpg(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_EQ(second.exit_code, 0) << second.err;
  auto a = nlohmann::json::parse(first.out);
  auto b = nlohmann::json::parse(second.out);
  for (auto* j : {&a, &b}) {
    (*j)["metrics"].erase("wall_time");
    (*j)["metrics"].erase("wall_time_physics");
  }
  EXPECT_EQ(a.dump(), b.dump());
  for (const char* metric :
       {"fell", "time_walked", "distance_forward", "distance_lateral", "heading_drift",
        "ds_fraction", "f_p", "f_r", "pitch_abs_mean", "roll_abs_mean", "ik_clamped", "sim_time"}) {
    EXPECT_TRUE(a.at("metrics").contains(metric)) << metric;
  }
}

TEST_F(Cli, WalkTraceAddsAttitudePelvisAndPads) {
  const fs::path csv = dir_ / "walk.csv";
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig7-uz04.yaml";
  const Outcome o = evocpg("trace " + config + " walk.duration=0.5 --csv " + csv.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t,y1,y2,y3,y4,y5,y6,y7,y8,pzl,pzr,pxl,pxr,py,theta_l,theta_r,ds,pitch,roll,pelvis_x,"
            "pelvis_y,pelvis_z,fsr_l_fl,fsr_l_fr,fsr_l_bl,fsr_l_br,fsr_r_fl,fsr_r_fr,fsr_r_bl,"
            "fsr_r_br,contact_l,contact_r");
}

// `evocpg experiment fig6`: the walk's trace, the figure and its section of summary.json.
TEST_F(Cli, ExperimentFig6WritesTraceFigureAndSummary) {
  const fs::path out = dir_ / "paper";
  const Outcome o = evocpg("experiment fig6 --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::exists(out / "fig6" / "fig6_walk.csv"));
  EXPECT_GT(fs::file_size(out / "fig6" / "fig6.png"), 10000U);
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  const nlohmann::json& fig6 = summary.at("fig6");
  EXPECT_FALSE(fig6.at("fell").get<bool>());
  EXPECT_EQ(fig6.at("uz").get<double>(), 0.4);
  // Eqs 13-14: the pelvis dips in double support, and it sways from foot to foot.
  EXPECT_GT(fig6.at("ds_fraction").get<double>(), 0.15);
  EXPECT_GT(fig6.at("pelvis_vertical_excursion").get<double>(), 0.005);
  EXPECT_GT(fig6.at("pelvis_lateral_excursion").get<double>(), 0.02);
}

// --engine walks every config of an experiment in that engine: Fig. 6's walk in MuJoCo is the
// walk `eval` gives with sim.engine=mujoco, and not Bullet's.
TEST_F(Cli, ExperimentEngineOptionWalksInThatEngine) {
  const fs::path out = dir_ / "paper";
  const Outcome o = evocpg("experiment fig6 --engine mujoco --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json fig6 = nlohmann::json::parse(slurp(out / "summary.json")).at("fig6");
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig7-uz04.yaml";
  const auto f2_of = [&](const std::string& engine) {
    const Outcome walked =
        evocpg("eval --json " + config + " walk.duration=6 sim.engine=" + engine);
    EXPECT_EQ(walked.exit_code, 0) << walked.err;
    return nlohmann::json::parse(walked.out).at("fitness").get<double>();
  };
  EXPECT_EQ(fig6.at("f2").get<double>(), f2_of("mujoco"));
  EXPECT_NE(fig6.at("f2").get<double>(), f2_of("bullet"));
  EXPECT_NE(evocpg("experiment fig6 --engine ode --out " + out.string()).exit_code, 0);
}

// A plot that cannot be made is reported with exit status 1 after the numbers are written,
// and an experiment's section replaces only its own in summary.json.
TEST_F(Cli, ExperimentKeepsItsNumbersWhenAPlotFails) {
  const fs::path source = dir_ / "source";
  fs::create_directories(source / "scripts");
  fs::create_directory_symlink(fs::path(EVOCPG_SOURCE_DIR) / "configs", source / "configs");
  const fs::path failing = write("source/scripts/plot_walk.py", "#!/bin/sh\nexit 1\n");
  fs::permissions(failing, fs::perms::owner_all);
  const fs::path out = dir_ / "paper";
  fs::create_directories(out);
  write("paper/summary.json", R"({"table1": {"kept": true}})");
  const Outcome o =
      evocpg("experiment fig6 --out " + out.string() + " --source " + source.string());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_THAT(o.err, HasSubstr("plot_walk.py failed"));
  EXPECT_TRUE(fs::exists(out / "fig6" / "fig6_walk.csv"));
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(summary.at("table1").at("kept").get<bool>());
  EXPECT_TRUE(summary.contains("fig6"));
}

// Table I's QEA runs live in run stores: a second invocation reads them back instead of
// optimising again, and reports the same numbers.
TEST_F(Cli, ExperimentTable1ReusesItsFinishedRuns) {
  const fs::path out = dir_ / "paper";
  const std::string command = "experiment table1 --seeds 1 --workers 2 --out " + out.string();
  const Outcome first = evocpg(command);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_THAT(first.err, HasSubstr("evocpg run:"));
  const nlohmann::json before = nlohmann::json::parse(slurp(out / "summary.json")).at("table1");
  const Outcome second = evocpg(command);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_THAT(second.err, ::testing::Not(HasSubstr("evocpg run:")));
  const nlohmann::json after = nlohmann::json::parse(slurp(out / "summary.json")).at("table1");
  EXPECT_EQ(before, after);
  const nlohmann::json& seed = after.at("qea").at(0);
  EXPECT_LT(seed.at("f1").get<double>(), 1e-3);
  EXPECT_NEAR(seed.at("phase_lag_fraction").get<double>(), 0.25, 0.01);
  // The paper's weights under the same beta and u0.
  EXPECT_LT(after.at("paper").at("f1").get<double>(), 1e-4);
  EXPECT_EQ(after.at("landscape").at("points").get<int>(), 33 * 33);
  EXPECT_GT(fs::file_size(out / "table1" / "table1_f1_landscape.png"), 10000U);
}

// Keys that become counts of steps or samples: values the schema's ranges once let through
// gave a perfect fitness (a step count overflowed to 0), per-step sampling, or a walk that
// never ends.
TEST_F(Cli, HugeWalkTimesAreRejectedWithTheirKey) {
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig7-uz04.yaml";
  for (const std::string key : {"walk.duration", "walk.sample_period", "walk.settle"}) {
    const std::string value = key == "walk.settle" ? "1e308" : "1e16";
    const Outcome o = evocpg("eval " + config + " " + key + "=" + value + " --json");
    EXPECT_EQ(o.exit_code, 2) << key << ": " << o.out << o.err;
    EXPECT_THAT(o.err, HasSubstr("command line: " + key + ": out of range")) << key;
    EXPECT_EQ(o.out, "") << key;
  }
  // Each key within its range, but together too many steps, or no sample of eq 24.
  Outcome o = evocpg("eval " + config + " walk.duration=86400 cpg.dt=1e-6 sim.dt=1e-6 --json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("command line: walk.duration: too many control steps of a walk"));
  o = evocpg("eval " + config + " walk.sample_period=100 --json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("command line: walk.sample_period: too few samples"));
}

TEST_F(Cli, AbsurdPopulationsAreRejectedBeforeAnythingIsAllocated) {
  const fs::path run = dir_ / "run";
  Outcome o = evocpg("run " + paper_f1() + " qea.population=1000000000 --out " + run.string());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("command line: qea.population: out of range"));
  o = evocpg("run " + paper_f1() + " qea.population=5000 qea.observations=100 --out " +
             run.string());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("too many candidates per generation"));
  EXPECT_FALSE(fs::exists(run));
}

// A robot whose joints form a loop is no tree: refused at load, naming the key and the file.
TEST_F(Cli, ARobotWithAJointLoopIsRefused) {
  std::string urdf = slurp(fs::path(EVOCPG_SOURCE_DIR) / "sim/models/hsr_ix.urdf");
  const std::string child = "<child link=\"head\"/>";
  ASSERT_NE(urdf.find(child), std::string::npos);
  urdf.replace(urdf.find(child), child.size(), "<child link=\"neck_link\"/>");
  const fs::path model = dir_ / "loop.urdf";
  std::ofstream(model) << urdf;
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/fig7-uz04.yaml";
  const Outcome o = evocpg("eval " + config + " sim.model=" + model.string() + " --json");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("command line: sim.model: " + model.string() +
                               ": URDF parse error: Failed to find root link"));
  EXPECT_EQ(o.out, "");
}

// Only a regular file of keys is a config: what is not one is refused at once, naming it.
TEST_F(Cli, WhatIsNotAConfigFileIsRefused) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir_.string(), "is a directory"},
      {write("empty.yaml", "").string(), "a config must be a mapping of keys"},
      {write("comments.yaml", "# nothing\n").string(), "a config must be a mapping of keys"},
      {write("list.yaml", "- seed\n").string(), "a config must be a mapping of keys, not a list"},
      {"/dev/null", "is not a regular file"},
      {"/dev/zero", "is not a regular file"},
      {fifo.string(), "is not a regular file"},
      {write("big.yaml", "# " + std::string(1 << 20, 'x') + "\nseed: 1\n").string(),
       "larger than 1 MiB"},
  };
  for (const auto& [file, problem] : cases) {
    const Outcome o = evocpg("eval " + file);
    EXPECT_EQ(o.exit_code, 2) << file << ": " << o.out;
    EXPECT_THAT(o.err, HasSubstr("error: " + file + ":")) << file;
    EXPECT_THAT(o.err, HasSubstr(problem)) << file;
  }
}

TEST_F(Cli, ATabInTheIndentationIsNamedAsOne) {
  const fs::path first = write("first.yaml", "objective: f1\ncpg:\n\ttau: 1.0\n");
  Outcome r = evocpg("eval " + first.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("first.yaml:3:1: a tab in the indentation")) << r.err;
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("illegal map value")));
  const fs::path later = write("later.yaml", "objective: f1\ncpg:\n  tau: 1.0\n  \tw1: 2.0\n");
  r = evocpg("eval " + later.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("later.yaml:4:3: a tab in the indentation")) << r.err;
}

TEST_F(Cli, DuplicateKeysNameBothPlaces) {
  const fs::path dotted = write("dotted.yaml", "cpg.tau: 1.5\nseed: 2\ncpg: {tau: 1.0}\n");
  Outcome o = evocpg("eval " + dotted.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(dotted.string() + ":3:7: cpg.tau: duplicate key (also at " +
                               dotted.string() + ":1:1)"));
  const fs::path twice = write("twice.yaml", "cpg:\n  tau: 1.0\ncpg:\n  beta: 2.0\n");
  o = evocpg("eval " + twice.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(twice.string() + ":3:1: cpg: duplicate key (also at " +
                               twice.string() + ":1:1)"));
}

TEST_F(Cli, LongValuesAreCutInErrors) {
  const std::string almost_a_megabyte(1000000, 'x');
  const fs::path file = write("long.yaml", "objective: " + almost_a_megabyte + "\n");
  const Outcome o = evocpg("eval " + file.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr(file.string() + ":1:1: objective: \"xxxx"));
  EXPECT_LT(o.err.size(), 600u);
}

// Text is hashed and stored as JSON, which holds UTF-8 only.
TEST_F(Cli, BytesThatAreNotUtf8AreBadInput) {
  const fs::path file = write("latin1.yaml", "description: caf\xe9\nobjective: f1\n");
  Outcome o = evocpg("eval " + file.string());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr(file.string() + ":1:1: description: not valid UTF-8"));
  o = evocpg("eval " + paper_f1() + " \"$(printf 'sim.model=caf\\351')\"");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("command line: sim.model: not valid UTF-8"));
}

TEST_F(Cli, EvalValuesOutsideTheSearchSpaceAreRefused) {
  for (const std::string values : {"9,-1", "nan,-1", "1,inf"}) {
    const Outcome o = evocpg("eval " + paper_f1() + " --values " + values);
    EXPECT_EQ(o.exit_code, 2) << values << ": " << o.out;
    EXPECT_THAT(o.err, HasSubstr(values[0] == '1' ? "cpg.w2" : "cpg.w1")) << values;
    EXPECT_THAT(o.err, HasSubstr("outside its range")) << values;
  }
  const Outcome o = evocpg("eval " + paper_f1() + " --values 1");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("takes 2 values, 1 given"));
  EXPECT_EQ(evocpg("eval " + paper_f1() + " --values 4.718,-3.907").exit_code, 0);
}

// Without --values, eval evaluates the config's own values: one outside its `parameters:`
// range is the file's to fix, at that entry.
TEST_F(Cli, EvalOfAConfigWhoseValueIsOutsideItsOwnRangeNamesTheEntry) {
  const fs::path config = write("narrow.yaml",
                                "objective: f1\n"
                                "cpg:\n"
                                "  w1: 4.718\n"
                                "parameters:\n"
                                "  cpg.w1: {min: 5.0, max: 8.0, bits: 16}\n");
  const Outcome o = evocpg("eval " + config.string());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("narrow.yaml:5:3: parameters.cpg.w1: the range [5, 8] leaves out "
                               "the config's own cpg.w1 = 4.718 ("));
  EXPECT_THAT(o.err, HasSubstr("narrow.yaml:3:3)"));
}

}  // namespace
