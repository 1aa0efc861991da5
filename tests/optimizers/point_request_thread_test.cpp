// The hand-over between a solver that calls its objective and an owner that answers.
#include "optimizers/point_request_thread.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace evocpg::qea {
namespace {

TEST(PointRequestThread, EachObjectiveCallBecomesARequestAnsweredInOrder) {
  std::vector<double> received;
  {
    PointRequestThread thread([&received](const PointRequestThread::Objective& objective) {
      double x = 1.0;
      for (int i = 0; i < 3; ++i) {
        const auto value = objective({x});
        ASSERT_TRUE(value.has_value());
        received.push_back(*value);
        x += *value;
      }
    });
    ASSERT_FALSE(thread.finished());
    EXPECT_EQ(thread.request(), std::vector<double>{1.0});
    thread.answer(10.0);
    EXPECT_EQ(thread.request(), std::vector<double>{11.0});
    thread.answer(100.0);
    EXPECT_EQ(thread.request(), std::vector<double>{111.0});
    thread.answer(1000.0);
    EXPECT_TRUE(thread.finished());
    EXPECT_THROW(thread.answer(0.0), std::logic_error);
  }
  EXPECT_EQ(received, (std::vector<double>{10.0, 100.0, 1000.0}));
}

TEST(PointRequestThread, DestroyingItWhileTheSolverWaitsStopsTheSolver) {
  int calls = 0;
  bool told_to_stop = false;
  {
    PointRequestThread thread([&](const PointRequestThread::Objective& objective) {
      while (true) {
        ++calls;
        if (!objective({0.0})) {
          told_to_stop = true;
          return;
        }
      }
    });
    thread.answer(1.0);
  }
  EXPECT_EQ(calls, 2);
  EXPECT_TRUE(told_to_stop);
}

TEST(PointRequestThread, SolverExceptionsReachTheOwner) {
  EXPECT_THROW(PointRequestThread([](const PointRequestThread::Objective&) {
                 throw std::runtime_error("solver failed");
               }),
               std::runtime_error);
  PointRequestThread thread([](const PointRequestThread::Objective& objective) {
    objective({0.0});
    throw std::runtime_error("solver failed later");
  });
  EXPECT_THROW(thread.answer(1.0), std::runtime_error);
  EXPECT_TRUE(thread.finished());
}

}  // namespace
}  // namespace evocpg::qea
