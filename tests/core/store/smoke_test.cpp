// The CI smoke optimisation (configs/smoke.yaml): f2 over DDS with two spawned workers
// completes, improves on (or keeps) its first generation's best, and a run killed after its
// first committed generation and resumed ends bit-identical to it.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "tests/core/store/command.hpp"
#include "tests/core/store/run_history.hpp"

namespace evocpg::testing {
namespace {

namespace fs = std::filesystem;

TEST(Smoke, F2OverDdsCompletesImprovesAndResumesBitForBit) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir = fs::temp_directory_path() / "evocpg-smoke";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string domain = "evaluator.domain=" + std::to_string(use_loopback_domain());
  const std::string config = std::string(EVOCPG_SOURCE_DIR) + "/configs/smoke.yaml";

  const fs::path whole = dir / "whole";
  ASSERT_EQ(run_evocpg({"run", config, domain, "--out", whole.string()}, dir / "whole.log"), 0)
      << read_text(dir / "whole.log");
  const nlohmann::json summary = run_summary(whole);
  EXPECT_EQ(summary.at("status"), "finished");
  EXPECT_EQ(summary.at("generations"), 3);
  EXPECT_EQ(summary.at("evaluations"), 3 * 4 * 2);
  const nlohmann::json history = run_history(whole);
  ASSERT_EQ(history.size(), 3u);
  // f2 is minimised.
  EXPECT_LE(summary.at("best").at("fitness").get<double>(),
            history[0].at("best_fitness").get<double>());

  const fs::path killed = dir / "killed";
  {
    Command run({"run", config, domain, "--out", killed.string()}, dir / "killed.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (committed_generations(killed) < 1 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(400));  // into the next generation
    run.kill_hard();
  }
  ASSERT_GE(committed_generations(killed), 1);
  ASSERT_EQ(run_evocpg({"resume", killed.string(), domain}, dir / "killed.log"), 0)
      << read_text(dir / "killed.log");
  EXPECT_EQ(run_history(killed), history);
  EXPECT_EQ(run_summary(killed), summary);

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("smoke: %.1f s for a run and a killed-and-resumed run\n", seconds);
  RecordProperty("wall_time_s", std::to_string(seconds));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace evocpg::testing
