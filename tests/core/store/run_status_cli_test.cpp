// Where a run's time went and how far it is, through the command line: `show`'s timing per
// generation and `status` of runs and sweeps, finished and live, read without changing them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>

#include "core/store/run_reader.hpp"
#include "core/store/store_schema.hpp"
#include "tests/core/store/cli_fixture.hpp"
#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/core/store/store_files.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Slow enough to be caught running: days of f1 generations on one thread.
constexpr const char* endless = "qea.generations=10000000";

const char* sweep_yaml = R"(objective: f1
evaluator:
  jobs: 1
parameters:
  cpg.w1: {min: 0.0, max: 8.0, bits: 12}
  cpg.w2: {min: -8.0, max: 0.0, bits: 12}
sweep:
  grid:
    seed: [1, 2]
)";

// A generation's evaluation time is its results' wall times, summed in batch order, and its
// workers those named in its evaluations.
void expect_evaluations_account_for(const store::GenerationRecord& g) {
  double evaluation_s = 0.0;
  std::set<std::string> workers;
  for (const auto& e : g.evaluations) {
    evaluation_s += e.result.wall_time_s;
    workers.insert(e.result.worker);
  }
  EXPECT_EQ(g.timing->batch.evaluation_s, evaluation_s) << g.generation;
  EXPECT_EQ(g.timing->batch.workers_seen, static_cast<int>(workers.size())) << g.generation;
}

class RunStatusCli : public CliFixture {
 protected:
  RunStatusCli() : CliFixture("evocpg-status") {}

  static std::string f1() { return std::string(EVOCPG_SOURCE_DIR) + "/configs/paper/f1.yaml"; }

  nlohmann::json status_json(const fs::path& directory) {
    EXPECT_EQ(evocpg({"status", directory.string(), "--json"}), 0) << read_text(log());
    return nlohmann::json::parse(read_text(log()));
  }

  // The sweep of two seeds, each a run of 1 + `generations` generations.
  fs::path sweep_config(const std::string& generations) const {
    const fs::path file = dir_ / ("sweep-" + generations + ".yaml");
    std::ofstream(file) << sweep_yaml << "qea:\n  generations: " << generations << "\n";
    return file;
  }

  static std::vector<std::string> sweep_points(const fs::path& sweep) {
    std::vector<std::string> points;
    for (const auto& row : read_csv(sweep / "summary.csv")) points.push_back(row.at(0));
    points.erase(points.begin());
    return points;
  }
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_F(RunStatusCli, StoresWhereEachGenerationsTimeWentAndShowPrintsIt) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=3", "evaluator.jobs=2", "--out", run.string()}),
            0)
      << read_text(log());
  const store::RunReader reader(run);
  ASSERT_EQ(reader.history().size(), 4u);
  ASSERT_EQ(evocpg({"show", run.string()}), 0);
  const std::vector<std::string> shown = lines_of(read_text(log()));
  const auto header = std::find_if(shown.begin(), shown.end(), [](const std::string& line) {
    return line.find("dispatch") != std::string::npos;
  });
  ASSERT_NE(header, shown.end()) << read_text(log());
  ASSERT_EQ(shown.end() - header, 5) << "one row per generation after the header";
  for (const auto& g : reader.history()) {
    ASSERT_TRUE(g.timing.has_value()) << g.generation;
    const BatchStats& b = g.timing->batch;
    // The local pool's workers are the threads named in the evaluations.
    expect_evaluations_account_for(g);
    EXPECT_EQ(b.dispatch_s, 0.0);
    EXPECT_EQ(b.tasks_resent, 0);
    EXPECT_GT(g.timing->commit_s, 0.0);
    // Each thread's evaluations lie within the generation's wall time.
    EXPECT_LE(b.evaluation_s, 2 * g.wall_time_s) << g.generation;
    std::istringstream row(*(header + 1 + g.generation));
    int generation = -1;
    double wall = 0, dispatch = 0, queueing = 0, evaluation = 0, collection = 0, commit = 0;
    int seen = -1, resent = -1;
    std::string backups;
    row >> generation >> wall >> dispatch >> queueing >> evaluation >> collection >> commit >>
        seen >> resent >> backups;
    EXPECT_EQ(generation, g.generation);
    EXPECT_NEAR(wall, g.wall_time_s, 0.0005);
    EXPECT_NEAR(evaluation, b.evaluation_s, 0.0005);
    EXPECT_NEAR(commit, g.timing->commit_s, 0.00005);
    EXPECT_EQ(seen, b.workers_seen);
    EXPECT_EQ(resent, 0);
    EXPECT_EQ(backups, "0/0");
  }
}

TEST_F(RunStatusCli, DdsRunsRecordTheirWorkersAndTheMastersTime) {
  const fs::path run = dir_ / "run";
  const int domain = use_loopback_domain();
  const std::string loopback = std::string(EVOCPG_SOURCE_DIR) + "/configs/dds/loopback.xml";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=2", "evaluator.kind=dds", "evaluator.spawn=2",
                    "evaluator.min_workers=2", "evaluator.domain=" + std::to_string(domain),
                    "evaluator.dds_config=" + loopback, "--out", run.string()}),
            0)
      << read_text(log());
  const store::RunReader reader(run);
  ASSERT_EQ(reader.history().size(), 3u);
  for (const auto& g : reader.history()) {
    ASSERT_TRUE(g.timing.has_value());
    const BatchStats& b = g.timing->batch;
    expect_evaluations_account_for(g);
    EXPECT_GT(b.dispatch_s, 0.0) << g.generation;
    EXPECT_GT(b.collection_s, 0.0) << g.generation;
    EXPECT_LE(b.dispatch_s + b.collection_s, g.wall_time_s) << g.generation;
    // Each sending waits at most its generation's wall time before it begins.
    EXPECT_GE(b.queueing_s, 0.0);
    EXPECT_LE(
        b.queueing_s,
        static_cast<double>(g.evaluations.size() + b.tasks_resent + b.backups_sent) * g.wall_time_s)
        << g.generation;
    // At the end of a generation an idle worker may take a copy of a task queued behind
    // another on the busy one; a copy wins at most once per task it was sent for.
    EXPECT_GE(b.backups_won, 0);
    EXPECT_LE(b.backups_won, b.backups_sent);
  }
  const nlohmann::json status = status_json(run);
  EXPECT_EQ(status.at("workers_seen"), reader.history().back().timing->batch.workers_seen);
}

TEST_F(RunStatusCli, AStoreOfTheLayoutBeforeTimingIsShownWithoutIt) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=1", "--out", run.string()}), 0);
  downgrade_to_schema_2(store::store_file(run), optimizer_states(run));
  const auto before = directory_contents(run);
  ASSERT_EQ(evocpg({"show", run.string()}), 0) << read_text(log());
  const std::vector<std::string> shown = lines_of(read_text(log()));
  ASSERT_GE(shown.size(), 2u);
  for (std::size_t i = shown.size() - 2; i < shown.size(); ++i) {
    std::istringstream row(shown[i]);
    int generation = -1;
    double wall = -1;
    std::string dispatch;
    row >> generation >> wall >> dispatch;
    EXPECT_EQ(generation, static_cast<int>(i - (shown.size() - 2))) << shown[i];
    EXPECT_GE(wall, 0.0);
    EXPECT_EQ(dispatch, "-") << shown[i];
  }
  const nlohmann::json status = status_json(run);
  EXPECT_EQ(status.at("state"), "finished");
  EXPECT_EQ(status.at("generations"), 2);
  EXPECT_TRUE(status.at("workers_seen").is_null());
  EXPECT_EQ(directory_contents(run), before) << "a reader upgraded the store";
}

TEST_F(RunStatusCli, AFinishedRun) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", f1(), "qea.generations=3", "evaluator.jobs=2", "--out", run.string()}),
            0);
  const auto before = directory_contents(run);
  const nlohmann::json status = status_json(run);
  EXPECT_EQ(directory_contents(run), before) << "status changed the run directory";
  const store::RunReader reader(run);
  EXPECT_EQ(status.at("kind"), "run");
  EXPECT_EQ(status.at("state"), "finished");
  EXPECT_EQ(status.at("generations"), 4);
  EXPECT_EQ(status.at("planned_generations"), 4);
  EXPECT_EQ(status.at("best_fitness").get<double>(), reader.summary().best_fitness);
  EXPECT_EQ(status.at("evaluations"), 80);
  double elapsed = 0.0;
  for (const auto& g : reader.history()) elapsed += g.wall_time_s;
  EXPECT_DOUBLE_EQ(status.at("evaluations_per_s").get<double>(), 80 / elapsed);
  EXPECT_EQ(status.at("eta_s"), 0.0);
  EXPECT_EQ(status.at("workers_seen"), reader.history().back().timing->batch.workers_seen);

  ASSERT_EQ(evocpg({"status", run.string()}), 0);
  const std::string text = read_text(log());
  EXPECT_THAT(text, HasSubstr("state        finished\n"));
  EXPECT_THAT(text, HasSubstr("generations  4 of 4\n"));
  EXPECT_THAT(text, HasSubstr("ETA          0:00\n"));

  EXPECT_EQ(evocpg({"status", (dir_ / "nothing").string()}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("no run here"));
}

TEST_F(RunStatusCli, ALiveRunIsRunningThenStoppedOnceKilled) {
  const fs::path run = dir_ / "run";
  Command writer({"run", f1(), endless, "evaluator.jobs=1", "--out", run.string()},
                 dir_ / "run.log");
  ASSERT_TRUE(eventually([&] { return committed_generations(run) >= 2; }, std::chrono::minutes(2)))
      << read_text(dir_ / "run.log");
  // Stopped while status reads, so that any change to the directory is status's own; the
  // writer's -wal and -shm are there, and its lock is held.
  ASSERT_EQ(kill(writer.pid(), SIGSTOP), 0);
  const auto before = directory_contents(run);
  const int committed = committed_generations(run);
  const nlohmann::json status = status_json(run);
  EXPECT_EQ(directory_contents(run), before) << "status changed a live run's directory";
  ASSERT_EQ(kill(writer.pid(), SIGCONT), 0);
  EXPECT_EQ(status.at("state"), "running");
  EXPECT_EQ(status.at("generations"), committed);
  EXPECT_EQ(status.at("planned_generations"), 10000001);
  EXPECT_TRUE(status.at("best_fitness").is_number());
  EXPECT_GT(status.at("evaluations_per_s").get<double>(), 0.0);
  // The remaining generations at the recent generations' pace.
  const auto history = store::RunReader(run).history();
  ASSERT_EQ(static_cast<int>(history.size()), committed);
  double recent = 0.0;
  const std::size_t first = history.size() > 10 ? history.size() - 10 : 0;
  for (std::size_t g = first; g < history.size(); ++g) recent += history[g].wall_time_s;
  const double pace = recent / static_cast<double>(history.size() - first);
  EXPECT_DOUBLE_EQ(status.at("eta_s").get<double>(), pace * (10000001 - committed));
  EXPECT_EQ(status.at("workers_seen"), 1);

  writer.kill_hard();
  const nlohmann::json killed = status_json(run);
  EXPECT_EQ(killed.at("state"), "stopped") << "a killed run is recorded running, yet not written";
}

TEST_F(RunStatusCli, WatchFollowsARunUntilItEnds) {
  const fs::path run = dir_ / "run";
  Command writer({"run", f1(), endless, "evaluator.jobs=1", "--out", run.string()},
                 dir_ / "run.log");
  ASSERT_TRUE(eventually([&] { return committed_generations(run) >= 1; }, std::chrono::minutes(2)));
  Command watch({"status", run.string(), "--watch", "--interval", "0.05", "--json"},
                dir_ / "watch.log");
  // Two looks at the running run, then the run ends.
  ASSERT_TRUE(eventually([&] { return lines_of(read_text(dir_ / "watch.log")).size() >= 2; },
                         std::chrono::minutes(2)));
  ASSERT_EQ(kill(writer.pid(), SIGINT), 0);
  EXPECT_EQ(writer.wait(), 130) << read_text(dir_ / "run.log");
  EXPECT_EQ(watch.wait(), 0) << "the watch did not end with the run";
  const auto looks = lines_of(read_text(dir_ / "watch.log"));
  ASSERT_GE(looks.size(), 3u);
  EXPECT_EQ(nlohmann::json::parse(looks.front()).at("state"), "running");
  const nlohmann::json last = nlohmann::json::parse(looks.back());
  EXPECT_EQ(last.at("state"), "interrupted");
  EXPECT_EQ(last.at("generations"), committed_generations(run));
  EXPECT_TRUE(last.at("eta_s").is_null()) << "an ETA for a run that no longer runs";
  int previous = 0;
  for (const auto& look : looks) {
    const int generations = nlohmann::json::parse(look).at("generations");
    EXPECT_GE(generations, previous);
    previous = generations;
  }

  // Watching a run that no longer runs is one look.
  EXPECT_EQ(evocpg({"status", run.string(), "--watch", "--interval", "0.05"}), 0);
  EXPECT_THAT(read_text(log()), HasSubstr("state        interrupted\n"));
  EXPECT_THAT(read_text(log()), HasSubstr("ETA          -\n"));
}

TEST_F(RunStatusCli, AFinishedSweep) {
  const fs::path out = dir_ / "sweep";
  ASSERT_EQ(
      run_evocpg({"sweep", sweep_config("2").string(), "--out", out.string()}, dir_ / "sweep.log"),
      0)
      << read_text(dir_ / "sweep.log");
  const auto points = sweep_points(out);
  ASSERT_EQ(points.size(), 2u);
  const nlohmann::json status = status_json(out);
  EXPECT_EQ(status.at("kind"), "sweep");
  EXPECT_EQ(status.at("state"), "finished");
  EXPECT_EQ(status.at("eta_s"), 0.0);
  ASSERT_EQ(status.at("points").size(), 2u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& point = status.at("points")[i];
    EXPECT_EQ(point.at("directory"), points[i]);
    EXPECT_EQ(point.at("state"), "finished");
    EXPECT_EQ(point.at("generations"), 3);
    EXPECT_EQ(point.at("planned_generations"), 3);
    EXPECT_EQ(point.at("best_fitness").get<double>(),
              store::RunReader(out / points[i]).summary().best_fitness);
  }
  // Each point named by its swept values, in the table and in JSON.
  EXPECT_EQ(status.at("points")[1].at("name"), "seed=2");
  EXPECT_EQ(status.at("points")[1].at("values"), nlohmann::json({{"seed", "2"}}));
  ASSERT_EQ(evocpg({"status", out.string()}), 0);
  const std::string text = read_text(log());
  EXPECT_THAT(text, HasSubstr("state        finished\n"));
  EXPECT_THAT(text, ::testing::ContainsRegex("\nseed=2 +finished +3 of 3 .* " + points[1]));

  // The sweep's progress lines name the point the same way.
  EXPECT_THAT(read_text(dir_ / "sweep.log"), HasSubstr("seed=1: gen    1/3"));

  // show prints the sweep's table.
  ASSERT_EQ(evocpg({"show", out.string()}), 0) << read_text(log());
  const std::string shown = read_text(log());
  EXPECT_THAT(shown, HasSubstr("2 points"));
  EXPECT_THAT(shown, ::testing::ContainsRegex("\n" + points[0] + " +1 +finished +3 +"));
  ASSERT_EQ(evocpg({"show", out.string(), "--json"}), 0) << read_text(log());
  const nlohmann::json table = nlohmann::json::parse(read_text(log()));
  EXPECT_EQ(table.at("kind"), "sweep");
  EXPECT_EQ(table.at("points")[1].at("seed"), "2");
  EXPECT_EQ(table.at("points")[1].at("run"), points[1]);
}

TEST_F(RunStatusCli, ALiveSweepHasOneRunningPointAndAnEta) {
  const fs::path out = dir_ / "sweep";
  Command sweep({"sweep", sweep_config("10000000").string(), "--out", out.string()},
                dir_ / "sweep.log");
  ASSERT_TRUE(eventually([&] { return fs::exists(out / "summary.csv"); }, std::chrono::minutes(1)));
  const auto points = sweep_points(out);
  ASSERT_EQ(points.size(), 2u);
  ASSERT_TRUE(eventually([&] { return committed_generations(out / points[0]) >= 1; },
                         std::chrono::minutes(2)))
      << read_text(dir_ / "sweep.log");
  const nlohmann::json status = status_json(out);
  EXPECT_EQ(status.at("state"), "running");
  const nlohmann::json& first = status.at("points")[0];
  const nlohmann::json& second = status.at("points")[1];
  EXPECT_EQ(first.at("state"), "running");
  EXPECT_GE(first.at("generations").get<int>(), 1);
  EXPECT_EQ(second.at("state"), "pending");
  EXPECT_TRUE(second.at("best_fitness").is_null());
  // The running point's time left, and the pending one as a whole run at the same pace.
  ASSERT_TRUE(status.at("eta_s").is_number());
  EXPECT_GT(status.at("eta_s").get<double>(), first.at("eta_s").get<double>());

  ASSERT_EQ(kill(sweep.pid(), SIGINT), 0);
  EXPECT_EQ(sweep.wait(), 130) << read_text(dir_ / "sweep.log");
  const nlohmann::json stopped = status_json(out);
  EXPECT_EQ(stopped.at("state"), "stopped");
  EXPECT_EQ(stopped.at("points")[0].at("state"), "interrupted");
  EXPECT_EQ(stopped.at("points")[1].at("state"), "pending");
  // Nothing runs: no time left, of the sweep or of its points.
  EXPECT_TRUE(stopped.at("eta_s").is_null()) << stopped.dump();
  EXPECT_TRUE(stopped.at("points")[0].at("eta_s").is_null()) << stopped.dump();
  ASSERT_EQ(evocpg({"status", out.string()}), 0);
  EXPECT_THAT(read_text(log()), HasSubstr("state        stopped\nETA          -\n"));
}

}  // namespace
}  // namespace evocpg::testing
