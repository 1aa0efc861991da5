// The sweep: section: grid axes as a cartesian product, zipped lists in step, every value
// validated where it was written.
#include "core/config/sweep_expansion.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "core/config/config.hpp"
#include "core/config/config_error.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg::config {
namespace {

using ::testing::HasSubstr;

const char* base = R"(objective: f1
parameters:
  cpg.w1: {min: 0.0, max: 8.0, bits: 16}
sweep:
  grid:
    gait.uz: [0, 0.2, 0.4]
    seed: [1, 2]
  zip:
    cpg.tau: [1.0, 1.7]
    parameters.cpg.w1.bits: [8, 12]
)";

std::string error_of(const std::string& yaml) {
  try {
    expand_sweep(Config::parse(yaml, "sweep.yaml", {}, evocpg::evocpg_schema()));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, GridIsACartesianProductAndZipAdvancesTogether) {
  const Config config = Config::parse(base, "sweep.yaml", {}, evocpg::evocpg_schema());
  const auto points = expand_sweep(config);
  ASSERT_EQ(points.size(), 3u * 2u * 2u);
  EXPECT_EQ(swept_paths(config.sweep()),
            (std::vector<std::string>{"gait.uz", "seed", "cpg.tau", "parameters.cpg.w1.bits"}));
  std::set<std::string> hashes;
  for (const auto& point : points) {
    hashes.insert(point.config.hash());
    EXPECT_TRUE(point.config.sweep().empty());
    const double tau = point.config.real("cpg.tau");
    EXPECT_EQ(point.config.parameters().front().spec.bits, tau == 1.0 ? 8 : 12);
  }
  EXPECT_EQ(hashes.size(), points.size());
  // First grid axis outermost, the zipped axis innermost.
  EXPECT_EQ(
      points[0].assignments,
      (std::vector<std::pair<std::string, std::string>>{
          {"gait.uz", "0"}, {"seed", "1"}, {"cpg.tau", "1.0"}, {"parameters.cpg.w1.bits", "8"}}));
  EXPECT_EQ(points[1].config.real("cpg.tau"), 1.7);
  EXPECT_EQ(points[2].config.integer("seed"), 2);
  EXPECT_EQ(points[4].config.real("gait.uz"), 0.2);
}

TEST(Sweep, AConfigWithoutASweepIsItsOwnSinglePoint) {
  const Config config =
      Config::parse("objective: f1\nseed: 3\n", "one.yaml", {}, evocpg::evocpg_schema());
  const auto points = expand_sweep(config);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].config.hash(), config.hash());
}

TEST(Sweep, BadSweepsNameTheirLineAndKey) {
  EXPECT_THAT(error_of("sweep:\n  grid:\n    cpg.tua: [1, 2]\n"),
              HasSubstr("sweep.yaml:3:15: cpg.tua: unknown key"));
  EXPECT_THAT(error_of("sweep:\n  grid:\n    cpg.tau: [1, -2]\n"),
              HasSubstr("sweep.yaml:3:18: cpg.tau: out of range"));
  EXPECT_THAT(error_of("sweep:\n  zip:\n    cpg.tau: [1, 2]\n    seed: [1]\n"),
              HasSubstr("sweep.zip.seed: zipped lists must have one length"));
  EXPECT_THAT(error_of("sweep:\n  grid:\n    seed: []\n"),
              HasSubstr("sweep.grid.seed: expected a non-empty list"));
  EXPECT_THAT(error_of("sweep:\n  grid:\n    seed: 3\n"),
              HasSubstr("sweep.grid.seed: expected a non-empty list"));
  EXPECT_THAT(error_of("sweep:\n  cartesian:\n    seed: [3]\n"),
              HasSubstr("sweep.cartesian: unknown key (expected grid or zip)"));
  EXPECT_THAT(error_of("sweep:\n  grid:\n    seed: [1]\n  zip:\n    seed: [2]\n"),
              HasSubstr("swept twice"));
}

}  // namespace
}  // namespace evocpg::config
