// `evocpg report`: the page of a run, a sweep and an experiment, opened in a real browser
// (headless chromium): it renders offline, every figure decodes, and the numbers it shows are
// those `evocpg show --json` prints. --watch rewrites it while the run goes on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tests/core/store/cli_fixture.hpp"
#include "tests/core/store/run_history.hpp"
#include "tests/experiments/cli/command_output.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const char* const kRefresh = "http-equiv=\"refresh\"";

std::string config(const std::string& name) {
  return std::string(EVOCPG_SOURCE_DIR) + "/configs/" + name;
}

// The text of each match of `pattern`'s first group in `text`, in order.
std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> found;
  const std::regex expression(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), expression);
       it != std::sregex_iterator(); ++it) {
    found.push_back((*it)[1].str());
  }
  return found;
}

// The one element with this id's text.
std::string text_of(const std::string& dom, const std::string& id) {
  const std::vector<std::string> found = matches(dom, "id=\"" + id + "\">([^<]*)<");
  EXPECT_EQ(found.size(), 1u) << id;
  return found.empty() ? std::string() : found.front();
}

// The row of a table whose <tr> carries `attribute`, up to its end.
std::string row_with(const std::string& dom, const std::string& attribute) {
  const std::size_t start = dom.find(attribute);
  if (start == std::string::npos) return {};
  return dom.substr(start, dom.find("</tr>", start) - start);
}

class Report : public CliFixture {
 protected:
  Report() : CliFixture("evocpg-report") {}

  // The page as a browser has it once loaded: chromium's DOM after the page's own script ran.
  std::string rendered(const fs::path& page) {
    const std::string chromium = EVOCPG_CHROMIUM;
    if (chromium.empty() || chromium.ends_with("NOTFOUND")) {
      ADD_FAILURE() << "chromium was not found when this tree was configured: scripts/setup "
                       "installs it (Debian's chromium); then configure again";
      return {};
    }
    const Output output = run_program(
        {"timeout", "120", chromium, "--headless", "--no-sandbox", "--disable-gpu",
         "--user-data-dir=" + (dir_ / "chromium").string(), "--virtual-time-budget=10000",
         "--dump-dom", "file://" + fs::absolute(page).string()},
        dir_);
    EXPECT_EQ(output.status, 0) << output.err;
    return output.out;
  }

  // Every <img> of the page decoded (the page's own check, body data-images), `count` of them.
  void expect_images_loaded(const std::string& dom, std::size_t count) {
    EXPECT_THAT(dom, HasSubstr("data-images=\"loaded\""));
    EXPECT_THAT(dom, HasSubstr("data-images-loaded=\"" + std::to_string(count) + "/" +
                               std::to_string(count) + "\""));
    EXPECT_EQ(matches(dom, "(<img )").size(), count);
  }

  // The numbers of a run's page against `evocpg show RUN --json`.
  void expect_run_numbers(const std::string& dom, const fs::path& run) {
    const nlohmann::json shown = evocpg_json({"show", run.string(), "--json"}, dir_);
    EXPECT_EQ(text_of(dom, "status"), shown.at("status").get<std::string>());
    EXPECT_EQ(text_of(dom, "generations"), std::to_string(shown.at("generations").get<int>()));
    EXPECT_EQ(text_of(dom, "evaluations"), std::to_string(shown.at("evaluations").get<int>()));
    EXPECT_EQ(std::stod(text_of(dom, "best-fitness")),
              shown.at("best").at("fitness").get<double>());
    const std::vector<std::string> names =
        matches(dom, "<td class=\"name\">([^<]*)</td><td class=\"value number\">");
    const std::vector<std::string> values = matches(dom, "<td class=\"value number\">([^<]*)</td>");
    const nlohmann::json& parameters = shown.at("best").at("parameters");
    ASSERT_EQ(names.size(), parameters.size());
    ASSERT_EQ(values.size(), parameters.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      ASSERT_TRUE(parameters.contains(names[i])) << names[i];
      EXPECT_EQ(std::stod(values[i]), parameters.at(names[i]).get<double>()) << names[i];
    }
  }
};

TEST_F(Report, ARunsPageShowsWhatShowSaysAndEveryFigureLoads) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", config("benchmarks/dejong_f1.yaml"), "qea.generations=5", "--out",
                    run.string()}),
            0)
      << read_text(log());
  ASSERT_EQ(evocpg({"report", run.string()}), 0) << read_text(log());
  const fs::path page = run / "report.html";
  const std::string html = read_text(page);
  // Self-contained: nothing is fetched, and only a page being watched reloads itself.
  EXPECT_THAT(html, Not(HasSubstr(kRefresh)));
  EXPECT_THAT(html, Not(HasSubstr("src=\"http")));
  EXPECT_THAT(html, Not(HasSubstr("href=\"http")));
  EXPECT_THAT(html, HasSubstr("<img src=\"data:image/png;base64,"));

  const std::string dom = rendered(page);
  expect_images_loaded(dom, 2);  // convergence, evaluation statuses
  expect_run_numbers(dom, run);
  EXPECT_EQ(matches(dom, "data-status=\"ok\">([0-9]+)<"),
            std::vector<std::string>{text_of(dom, "evaluations")});

  // --out writes it elsewhere; a TMPDIR that names no directory (a hidden one) does not stop it.
  const fs::path elsewhere = dir_ / "elsewhere.html";
  const Output output =
      run_program({"env", "TMPDIR=" + (dir_ / "absent").string(), evocpg_executable().string(),
                   "report", run.string(), "--out", elsewhere.string()},
                  dir_);
  EXPECT_EQ(output.status, 0) << output.err;
  EXPECT_THAT(read_text(elsewhere), HasSubstr("<img src=\"data:image/png;base64,"));
}

TEST_F(Report, AWalkingRunsPageDrawsItsBestWalk) {
  const fs::path run = dir_ / "f2";
  ASSERT_EQ(evocpg({"run", config("smoke.yaml"), "evaluator.kind=local", "walk.duration=0.5",
                    "qea.population=2", "qea.generations=1", "--out", run.string()}),
            0)
      << read_text(log());
  ASSERT_EQ(evocpg({"report", run.string()}), 0) << read_text(log());
  const std::string dom = rendered(run / "report.html");
  // Convergence, statuses, and the best walk as plot_walk.py draws one (Figs 6 and 7).
  expect_images_loaded(dom, 4);
  EXPECT_THAT(dom, HasSubstr("Best walk"));
  EXPECT_THAT(dom, HasSubstr("pelvis trajectories of the best walk"));
  expect_run_numbers(dom, run);
}

const char* const kSweep = R"(objective: dejong1
qea:
  population: 4
  observations: 2
  generations: 4
sweep:
  grid:
    seed: [1, 2]
    qea.population: [4, 6]
)";

TEST_F(Report, ASweepsPageShowsEveryPointAsShowSaysIt) {
  const fs::path yaml = dir_ / "sweep.yaml";
  std::ofstream(yaml) << kSweep;
  const fs::path sweep = dir_ / "sweep";
  ASSERT_EQ(evocpg({"sweep", yaml.string(), "--out", sweep.string()}), 0) << read_text(log());
  ASSERT_EQ(evocpg({"report", sweep.string()}), 0) << read_text(log());
  const std::string dom = rendered(sweep / "report.html");
  expect_images_loaded(dom, 2);  // best fitness against the swept values, convergence
  const nlohmann::json shown = evocpg_json({"show", sweep.string(), "--json"}, dir_);
  ASSERT_EQ(shown.at("points").size(), 4u);
  EXPECT_EQ(text_of(dom, "point-count"), "4");
  for (const nlohmann::json& point : shown.at("points")) {
    const std::string run = point.at("run").get<std::string>();
    const std::string row = row_with(dom, "data-run=\"" + run + "\"");
    ASSERT_FALSE(row.empty()) << run;
    EXPECT_EQ(matches(row, "class=\"generations\">([^<]*)<"),
              std::vector<std::string>{point.at("generations").get<std::string>()});
    EXPECT_EQ(matches(row, "class=\"evaluations\">([^<]*)<"),
              std::vector<std::string>{point.at("evaluations").get<std::string>()});
    const std::vector<std::string> best = matches(row, "class=\"best-fitness\">([^<]*)<");
    ASSERT_EQ(best.size(), 1u);
    EXPECT_EQ(std::stod(best.front()), std::stod(point.at("best_fitness").get<std::string>()));
    EXPECT_EQ(matches(row, "<td class=\"value\">([^<]*)</td>"),
              (std::vector<std::string>{point.at("seed").get<std::string>(),
                                        point.at("qea.population").get<std::string>()}));
  }
}

TEST_F(Report, AnExperimentsPageEmbedsItsFiguresAndSummarisesItsRuns) {
  // An experiment's layout (evocpg experiment fig8 --out DIR): summary.json, the experiment's
  // figures and tables, and its run stores under runs/.
  const fs::path experiment = dir_ / "experiment";
  const fs::path run = experiment / "fig8" / "runs" / "seed-1";
  ASSERT_EQ(evocpg({"run", config("benchmarks/dejong_f1.yaml"), "qea.generations=3", "--out",
                    run.string()}),
            0)
      << read_text(log());
  for (const char* figure : {"fig8.png", "fig8_convergence.png"}) {
    fs::copy_file(fs::path(EVOCPG_SOURCE_DIR) / "experiments/figures" / figure,
                  experiment / "fig8" / figure);
  }
  std::ofstream(experiment / "fig8" / "fig8_seeds.csv") << "seed,f2\n1,0.5\n";
  std::ofstream(experiment / "summary.json") << R"({"fig8": {"seeds": 1, "best": {"seed": 1}}})";

  ASSERT_EQ(evocpg({"report", experiment.string()}), 0) << read_text(log());
  const std::string dom = rendered(experiment / "report.html");
  expect_images_loaded(dom, 3);  // its two figures, the convergence of its run
  EXPECT_THAT(dom, HasSubstr("<a href=\"fig8/fig8_seeds.csv\">"));
  EXPECT_THAT(dom, HasSubstr("best.seed"));
  const nlohmann::json shown = evocpg_json({"show", run.string(), "--json"}, dir_);
  const std::string row = row_with(dom, "<a href=\"fig8/runs/seed-1\">");
  EXPECT_EQ(matches(row, "class=\"number generations\">([^<]*)<"),
            std::vector<std::string>{std::to_string(shown.at("generations").get<int>())});
  EXPECT_EQ(matches(row, "class=\"number evaluations\">([^<]*)<"),
            std::vector<std::string>{std::to_string(shown.at("evaluations").get<int>())});
  const std::vector<std::string> best = matches(row, "class=\"number best-fitness\">([^<]*)<");
  ASSERT_EQ(best.size(), 1u);
  EXPECT_EQ(std::stod(best.front()), shown.at("best").at("fitness").get<double>());
}

// A run whose generations take 0.3 s each (two sleeps of 150 ms, one at a time).
std::vector<std::string> slow_run(const fs::path& out, int generations) {
  return {"run",
          config("benchmarks/sleep.yaml"),
          "sleep.min_ms=150",
          "sleep.max_ms=150",
          "qea.population=2",
          "qea.observations=1",
          "qea.generations=" + std::to_string(generations),
          "--jobs",
          "1",
          "--out",
          out.string()};
}

TEST_F(Report, WatchingARunRewritesThePageUntilTheRunHasFinished) {
  const fs::path run = dir_ / "run";
  Command running(slow_run(run, 30), dir_ / "run.log");
  ASSERT_TRUE(eventually([&] { return committed_generations(run) > 0; }, std::chrono::seconds(30)))
      << read_text(dir_ / "run.log");
  const fs::path page = dir_ / "watched.html";
  Command watching({"report", run.string(), "--out", page.string(), "--watch", "--interval", "0.2"},
                   dir_ / "watch.log");
  // A page written while the run goes on reloads itself.
  EXPECT_TRUE(eventually([&] { return read_text(page).find(kRefresh) != std::string::npos; },
                         std::chrono::seconds(30)))
      << read_text(dir_ / "watch.log");
  EXPECT_EQ(running.wait(), 0) << read_text(dir_ / "run.log");
  EXPECT_EQ(watching.wait(), 0) << read_text(dir_ / "watch.log");
  // The last one, written once the run had finished, does not.
  const std::string html = read_text(page);
  EXPECT_THAT(html, Not(HasSubstr(kRefresh)));
  const nlohmann::json shown = evocpg_json({"show", run.string(), "--json"}, dir_);
  EXPECT_EQ(shown.at("generations"), 31);
  EXPECT_EQ(text_of(html, "generations"), "31");
  EXPECT_EQ(text_of(html, "status"), "finished");
}

TEST_F(Report, CtrlCEndsTheWatchWithAPageThatNoLongerReloads) {
  const fs::path run = dir_ / "run";
  Command running(slow_run(run, 400), dir_ / "run.log");
  ASSERT_TRUE(eventually([&] { return committed_generations(run) > 0; }, std::chrono::seconds(30)))
      << read_text(dir_ / "run.log");
  const fs::path page = run / "report.html";
  Command watching({"report", run.string(), "--watch"}, dir_ / "watch.log");
  ASSERT_TRUE(eventually([&] { return read_text(page).find(kRefresh) != std::string::npos; },
                         std::chrono::seconds(30)))
      << read_text(dir_ / "watch.log");
  ::kill(watching.pid(), SIGINT);
  EXPECT_EQ(watching.wait(), 0) << read_text(dir_ / "watch.log");
  EXPECT_THAT(read_text(page), Not(HasSubstr(kRefresh)));
  EXPECT_THAT(read_text(dir_ / "watch.log"), HasSubstr("stopped watching"));
  ::kill(running.pid(), SIGINT);
  EXPECT_EQ(running.wait(), 130);
}

TEST_F(Report, WhatIsNotARunSweepOrExperimentIsRefusedWithExitStatus2) {
  const fs::path absent = dir_ / "absent";
  EXPECT_EQ(evocpg({"report", absent.string()}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("error: " + absent.string() + ": no such directory"));

  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(evocpg({"report", empty.string()}), 2);
  EXPECT_THAT(read_text(log()),
              HasSubstr(empty.string() + " is not a run directory (no run.sqlite), a sweep "
                                         "directory (no summary.csv) nor an experiment directory "
                                         "(no summary.json)"));
  EXPECT_TRUE(fs::is_empty(empty));

  const fs::path file = dir_ / "config.yaml";
  std::ofstream(file) << "objective: dejong1\n";
  EXPECT_EQ(evocpg({"report", file.string()}), 2);
  EXPECT_THAT(read_text(log()), HasSubstr("is not a directory"));
}

}  // namespace
}  // namespace evocpg::testing
