// `evocpg export SWEEP_DIR`: points.csv holds each point as `show` tells it, generations.csv
// every point's generations as the point's own export has them, after its swept values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/csv_reader.hpp"
#include "tests/core/store/cli_fixture.hpp"
#include "tests/experiments/cli/command_output.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Rows = std::vector<std::vector<std::string>>;

const char* const kSweep = R"(objective: dejong1
qea:
  population: 4
  observations: 2
  generations: 3
sweep:
  grid:
    seed: [1, 2]
    qea.population: [4, 6]
)";

class SweepExport : public CliFixture {
 protected:
  SweepExport() : CliFixture("evocpg-sweep-export") {}

  void SetUp() override {
    CliFixture::SetUp();
    const fs::path yaml = dir_ / "sweep.yaml";
    std::ofstream(yaml) << kSweep;
    sweep_ = dir_ / "sweep";
    ASSERT_EQ(evocpg({"sweep", yaml.string(), "--out", sweep_.string()}), 0) << read_text(log());
  }

  // A point's rows of the sweep's generations.csv, without the run and swept columns.
  static Rows rows_of(const Rows& generations, const std::string& run) {
    Rows rows;
    for (std::size_t r = 1; r < generations.size(); ++r) {
      if (generations[r].front() == run) {
        rows.emplace_back(generations[r].begin() + 3, generations[r].end());
      }
    }
    return rows;
  }

  fs::path sweep_;
};

TEST_F(SweepExport, PointsAreAsShowTellsThemAndGenerationsAsEachPointsOwnExport) {
  const fs::path csv = dir_ / "csv";
  ASSERT_EQ(evocpg({"export", sweep_.string(), "--csv", csv.string()}), 0) << read_text(log());
  EXPECT_THAT(read_text(log()), HasSubstr(": 4 points, "));

  const Rows points = read_csv_rows(csv / "points.csv");
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(points.front(),
            (std::vector<std::string>{"run", "seed", "qea.population", "status", "generations",
                                      "evaluations", "best_fitness"}));
  const nlohmann::json swept = evocpg_json({"show", sweep_.string(), "--json"}, dir_);
  const Rows generations = read_csv_rows(csv / "generations.csv");
  for (std::size_t p = 1; p < points.size(); ++p) {
    const std::vector<std::string>& row = points[p];
    const nlohmann::json& listed = swept.at("points").at(p - 1);
    EXPECT_EQ(row[0], listed.at("run").get<std::string>());
    EXPECT_EQ(row[1], listed.at("seed").get<std::string>());
    EXPECT_EQ(row[2], listed.at("qea.population").get<std::string>());

    const fs::path point = sweep_ / row[0];
    const nlohmann::json shown = evocpg_json({"show", point.string(), "--json"}, dir_);
    EXPECT_EQ(row[3], shown.at("status").get<std::string>());
    EXPECT_EQ(row[4], std::to_string(shown.at("generations").get<int>()));
    EXPECT_EQ(row[5], std::to_string(shown.at("evaluations").get<int>()));
    EXPECT_EQ(std::stod(row[6]), shown.at("best").at("fitness").get<double>());

    // The point's generations are its own export's, column for column.
    const fs::path own = dir_ / ("point-" + std::to_string(p));
    ASSERT_EQ(evocpg({"export", point.string(), "--csv", own.string()}), 0) << read_text(log());
    const Rows exported = read_csv_rows(own / "generations.csv");
    std::vector<std::string> header{"run", "seed", "qea.population"};
    header.insert(header.end(), exported.front().begin(), exported.front().end());
    EXPECT_EQ(generations.front(), header);
    EXPECT_EQ(rows_of(generations, row[0]), Rows(exported.begin() + 1, exported.end()));
    for (std::size_t r = 1; r < generations.size(); ++r) {
      if (generations[r][0] != row[0]) continue;
      EXPECT_EQ(generations[r][1], row[1]);
      EXPECT_EQ(generations[r][2], row[2]);
    }
  }
}

TEST_F(SweepExport, APointWithoutARunIsPendingAndHasNoGenerations) {
  const Rows listed = read_csv_rows(sweep_ / "summary.csv");
  const std::string removed = listed.at(2).at(0);
  fs::remove_all(sweep_ / removed);
  const fs::path csv = dir_ / "csv";
  ASSERT_EQ(evocpg({"export", sweep_.string(), "--csv", csv.string()}), 0) << read_text(log());
  const Rows points = read_csv_rows(csv / "points.csv");
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(points[2], (std::vector<std::string>{removed, listed[2][1], listed[2][2], "pending",
                                                 "0", "0", ""}));
  EXPECT_TRUE(rows_of(read_csv_rows(csv / "generations.csv"), removed).empty());
  EXPECT_FALSE(rows_of(read_csv_rows(csv / "generations.csv"), points[1][0]).empty());
}

// `ls DIR` names each point by its swept values: a link beside its directory, which nothing
// that lists the sweep's points takes for one more point, and which a sweep started again
// leaves as it was (or makes, for a point whose link is gone).
TEST_F(SweepExport, EachPointIsLinkedToByItsSweptValues) {
  const Rows listed = read_csv_rows(sweep_ / "summary.csv");
  ASSERT_EQ(listed.size(), 5u);
  std::vector<ino_t> inodes;
  for (std::size_t p = 1; p < listed.size(); ++p) {
    const fs::path link = sweep_ / ("seed=" + listed[p][1] + ",qea.population=" + listed[p][2]);
    ASSERT_TRUE(fs::is_symlink(link)) << link;
    EXPECT_EQ(fs::read_symlink(link), listed[p][0]);
    EXPECT_TRUE(fs::equivalent(link, sweep_ / listed[p][0]));
    struct stat status {};
    ASSERT_EQ(::lstat(link.c_str(), &status), 0);
    inodes.push_back(status.st_ino);
  }
  const nlohmann::json shown = evocpg_json({"show", sweep_.string(), "--json"}, dir_);
  EXPECT_EQ(shown.at("points").size(), 4u);
  const nlohmann::json status = evocpg_json({"status", sweep_.string(), "--json"}, dir_);
  EXPECT_EQ(status.at("points").size(), 4u);
  EXPECT_EQ(status.at("state"), "finished");
  const fs::path csv = dir_ / "csv";
  ASSERT_EQ(evocpg({"export", sweep_.string(), "--csv", csv.string()}), 0) << read_text(log());
  EXPECT_EQ(read_csv_rows(csv / "points.csv").size(), 5u);
  // A point through its link is the run itself.
  const fs::path first = sweep_ / ("seed=" + listed[1][1] + ",qea.population=" + listed[1][2]);
  ASSERT_EQ(evocpg({"check", first.string()}), 0) << read_text(log());
  EXPECT_EQ(evocpg_json({"show", first.string(), "--json"}, dir_),
            evocpg_json({"show", (sweep_ / listed[1][0]).string(), "--json"}, dir_));

  const fs::path last = sweep_ / ("seed=" + listed[4][1] + ",qea.population=" + listed[4][2]);
  fs::remove(last);
  const fs::path yaml = dir_ / "sweep.yaml";
  ASSERT_EQ(evocpg({"sweep", yaml.string(), "--out", sweep_.string()}), 0) << read_text(log());
  EXPECT_EQ(read_csv_rows(sweep_ / "summary.csv"), listed);
  for (std::size_t p = 1; p + 1 < listed.size(); ++p) {
    const fs::path link = sweep_ / ("seed=" + listed[p][1] + ",qea.population=" + listed[p][2]);
    struct stat again {};
    ASSERT_EQ(::lstat(link.c_str(), &again), 0);
    EXPECT_EQ(again.st_ino, inodes[p - 1]) << link;
  }
  ASSERT_TRUE(fs::is_symlink(last));
  EXPECT_EQ(fs::read_symlink(last), listed[4][0]);
}

}  // namespace
}  // namespace evocpg::testing
