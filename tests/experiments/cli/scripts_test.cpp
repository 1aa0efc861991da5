// The Python scripts of scripts/: a python3 that cannot import matplotlib gets one line naming
// the package to install, and plot_convergence.py reads export's tables (of a run and of a
// sweep) as well as Fig. 8's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run/csv_reader.hpp"
#include "tests/core/store/cli_fixture.hpp"
#include "tests/experiments/cli/command_output.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kScripts = fs::path(EVOCPG_SOURCE_DIR) / "scripts";

class Scripts : public CliFixture {
 protected:
  Scripts() : CliFixture("evocpg-scripts") {}

  // A file that is a PNG image, by its signature.
  static bool is_png(const fs::path& file) {
    return read_text(file).starts_with("\x89PNG\r\n\x1a\n");
  }

  // The interpreter a script's #! line names: the one evocpg runs it with.
  static std::string interpreter_of(const fs::path& script) {
    std::ifstream in(script);
    std::string line;
    std::getline(in, line);
    return line.starts_with("#!") ? line.substr(2) : std::string();
  }

  // The labels plot_convergence.py gives the lines of `csv`.
  std::vector<std::string> convergence_labels(const fs::path& csv) {
    const fs::path script = kScripts / "plot_convergence.py";
    const Output output =
        run_program({interpreter_of(script), "-c",
                     "import sys; sys.path.insert(0, sys.argv[1]); import plot_convergence; "
                     "print('\\n'.join(str(c.label) for c in "
                     "plot_convergence.read_convergence(sys.argv[2])[1]))",
                     kScripts.string(), csv.string()},
                    dir_);
    EXPECT_EQ(output.status, 0) << output.err;
    std::vector<std::string> labels;
    std::stringstream lines(output.out);
    for (std::string line; std::getline(lines, line);) labels.push_back(line);
    return labels;
  }
};

// python3 -S leaves out site-packages, where every python3 has matplotlib if it has it at all.
TEST_F(Scripts, APython3WithoutMatplotlibGetsOneLineNamingTheDebianPackage) {
  const std::string python = EVOCPG_PYTHON3;
  ASSERT_FALSE(python.empty() || python.ends_with("NOTFOUND"))
      << "python3 was not found when this tree was configured (scripts/setup installs it)";
  ASSERT_NE(run_program({python, "-S", "-c", "import matplotlib"}, dir_).status, 0)
      << "python3 -S still imports matplotlib: this test cannot hide it";
  int scripts = 0;
  for (const auto& entry : fs::directory_iterator(kScripts)) {
    const fs::path& script = entry.path();
    if (script.extension() != ".py" || script.filename() == "python_packages.py") continue;
    ++scripts;
    const Output output = run_program({python, "-S", script.string()}, dir_);
    EXPECT_EQ(output.status, 1) << script;
    EXPECT_EQ(std::count(output.err.begin(), output.err.end(), '\n'), 1) << script << output.err;
    EXPECT_THAT(output.err, Not(HasSubstr("Traceback"))) << script;
    EXPECT_THAT(output.err, HasSubstr(script.filename().string() + ": ")) << script;
    EXPECT_THAT(output.err, HasSubstr("cannot import matplotlib")) << script;
    EXPECT_THAT(output.err, HasSubstr("apt-get install python3-matplotlib")) << script;
    EXPECT_TRUE(output.out.empty()) << script;
  }
  EXPECT_GE(scripts, 7);  // every plotting script at least
}

TEST_F(Scripts, PlotConvergenceReadsExportsTablesOfARunAndOfASweep) {
  const fs::path script = kScripts / "plot_convergence.py";
  const fs::path run = dir_ / "run";
  ASSERT_EQ(evocpg({"run", std::string(EVOCPG_SOURCE_DIR) + "/configs/benchmarks/dejong_f1.yaml",
                    "qea.generations=4", "--out", run.string()}),
            0)
      << read_text(log());
  ASSERT_EQ(evocpg({"export", run.string(), "--csv", (dir_ / "run-csv").string()}), 0);
  Output output = run_program(
      {script.string(), (dir_ / "run-csv/generations.csv").string(), (dir_ / "run.png").string()},
      dir_);
  EXPECT_EQ(output.status, 0) << output.err;
  EXPECT_TRUE(is_png(dir_ / "run.png"));

  const fs::path yaml = dir_ / "sweep.yaml";
  std::ofstream(yaml) << "objective: dejong1\nqea:\n  population: 4\n  generations: 2\n"
                         "sweep:\n  grid:\n    seed: [1, 2]\n    qea.population: [4, 6]\n";
  const fs::path sweep = dir_ / "sweep";
  ASSERT_EQ(evocpg({"sweep", yaml.string(), "--out", sweep.string()}), 0) << read_text(log());
  ASSERT_EQ(evocpg({"export", sweep.string(), "--csv", (dir_ / "sweep-csv").string()}), 0);
  output = run_program({script.string(), (dir_ / "sweep-csv/generations.csv").string(),
                        (dir_ / "sweep.png").string(), "--title", "a sweep"},
                       dir_);
  EXPECT_EQ(output.status, 0) << output.err;
  EXPECT_TRUE(is_png(dir_ / "sweep.png"));
  // One line per point, labelled by its swept values.
  std::vector<std::string> expected;
  const auto points = read_csv_rows(sweep / "summary.csv");
  for (std::size_t p = 1; p < points.size(); ++p) {
    expected.push_back("seed=" + points[p][1] + " qea.population=" + points[p][2]);
  }
  EXPECT_EQ(convergence_labels(dir_ / "sweep-csv/generations.csv"), expected);
}

TEST_F(Scripts, PlotConvergenceStillReadsFig8sTable) {
  const fs::path csv = dir_ / "fig8_convergence.csv";
  std::ofstream(csv) << "seed,generation,evaluations,best_f2,mean_f2\n"
                        "1,0,12,3.5,40\n1,1,24,3.1,22\n1,2,36,2.9,9\n"
                        "2,0,12,3.7,51\n2,1,24,3.0,30\n2,2,36,3.0,12\n";
  const Output output = run_program({(kScripts / "plot_convergence.py").string(), csv.string(),
                                     (dir_ / "fig8.png").string(), "--reference", "3.2"},
                                    dir_);
  EXPECT_EQ(output.status, 0) << output.err;
  EXPECT_TRUE(is_png(dir_ / "fig8.png"));
  EXPECT_EQ(convergence_labels(csv), (std::vector<std::string>{"seed 1", "seed 2"}));
}

}  // namespace
}  // namespace evocpg::testing
