// libpagmo is loaded only by a process that makes a pagmo optimiser: reading a pagmo config,
// its keys and its plan needs none of it (loading it costs about 35 MB), and the optimiser the
// module makes is the one the search library makes.
#include "optimizers/pagmo_module.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "objectives/problem.hpp"
#include "optimizers/optimizer_registry.hpp"
#include "run/evocpg_schema.hpp"

namespace evocpg {
namespace {

bool pagmo_is_loaded() {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find("libpagmo") != std::string::npos;
}

TEST(PagmoModule, LibpagmoIsLoadedOnlyWhenAPagmoOptimiserIsMade) {
  ASSERT_FALSE(pagmo_is_loaded()) << "the test program itself links libpagmo";
  const config::Config config = config::Config::parse(
      "objective: dejong1\noptimizer:\n  kind: pagmo\n  evaluations: 40\npagmo:\n  algorithm: "
      "xnes\n  population: 10\n",
      "xnes.yaml", {}, evocpg_schema());
  EXPECT_EQ(planned(config).batch_size, 10);
  EXPECT_EQ(planned(config).generations, 4);
  EXPECT_FALSE(pagmo_is_loaded()) << "the schema or the plan loaded libpagmo";

  const Problem problem = make_problem(config);
  const auto optimizer = make_optimizer(config, problem);
  EXPECT_TRUE(pagmo_is_loaded());
  EXPECT_EQ(optimizer->ask().size(), 10U);
  for (const Candidate& candidate : optimizer->ask()) {
    for (std::size_t i = 0; i < candidate.values.size(); ++i) {
      EXPECT_GE(candidate.values[i], problem.space.parameters[i].min);
      EXPECT_LE(candidate.values[i], problem.space.parameters[i].max);
    }
  }
  EXPECT_STREQ(pagmo_module().version, EVOCPG_PACKAGE_VERSION);
}

}  // namespace
}  // namespace evocpg
