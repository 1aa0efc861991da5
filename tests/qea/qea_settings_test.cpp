#include "qea/qea_settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace evocpg::qea {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void expect_rejected(const std::function<void(QeaSettings&)>& spoil, const std::string& field) {
  QeaSettings settings;
  spoil(settings);
  EXPECT_THAT([&] { settings.validate(); }, ThrowsMessage<std::invalid_argument>(HasSubstr(field)))
      << field;
}

TEST(QeaSettings, DefaultsAreHanAndKimKnapsackSetting) {
  const QeaSettings settings;
  EXPECT_NO_THROW(settings.validate());
  EXPECT_EQ(settings.rotation_table,
            (std::array<double, 8>{0.0, 0.0, 0.01, 0.0, -0.01, 0.0, 0.0, 0.0}));
}

TEST(QeaSettings, ValidateNamesTheOffendingField) {
  expect_rejected([](QeaSettings& s) { s.population = 0; }, "population");
  expect_rejected([](QeaSettings& s) { s.observations = 0; }, "observations");
  expect_rejected([](QeaSettings& s) { s.local_group_size = 0; }, "local_group_size");
  expect_rejected([](QeaSettings& s) { s.local_period = 0; }, "local_period");
  expect_rejected([](QeaSettings& s) { s.global_period = -3; }, "global_period");
  expect_rejected([](QeaSettings& s) { s.max_generations = -1; }, "max_generations");
  expect_rejected([](QeaSettings& s) { s.gamma = 1.5; }, "gamma");
  expect_rejected([](QeaSettings& s) { s.gamma = -0.1; }, "gamma");
  expect_rejected([](QeaSettings& s) { s.h_epsilon = 0.5; }, "h_epsilon");
  expect_rejected([](QeaSettings& s) { s.h_epsilon = -0.01; }, "h_epsilon");
  expect_rejected([](QeaSettings& s) { s.rotation_table[3] = std::nan(""); }, "rotation_table[3]");
}

TEST(QeaSettings, AcceptsBoundaryValues) {
  QeaSettings settings;
  settings.gamma = 1.0;
  settings.h_epsilon = 0.49;
  settings.max_generations = 0;
  EXPECT_NO_THROW(settings.validate());
}

}  // namespace
}  // namespace evocpg::qea
