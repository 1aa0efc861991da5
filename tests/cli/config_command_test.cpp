// `evocpg config reference|check|show` as a user runs them, and the committed reference.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/store/command.hpp"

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

}  // namespace
