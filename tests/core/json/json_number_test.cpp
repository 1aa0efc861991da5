#include "core/json/json_number.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace evocpg {
namespace {

double through_text(double value) {
  return number_from_json(nlohmann::json::parse(json_number(value).dump()));
}

TEST(JsonNumber, EveryFiniteDoubleReadsBackBitForBit) {
  for (const double value : {0.0, -0.0, 1.0 / 3.0, -2.5e-300, 1.7976931348623157e308,
                             std::numeric_limits<double>::denorm_min(), 0x1.9e2d83852d014p+1}) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(through_text(value)),
              std::bit_cast<std::uint64_t>(value))
        << value;
  }
}

TEST(JsonNumber, InfinitiesAreStringsAndNanIsNull) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(json_number(inf), "inf");
  EXPECT_EQ(json_number(-inf), "-inf");
  EXPECT_TRUE(json_number(std::nan("")).is_null());
  EXPECT_EQ(through_text(inf), inf);
  EXPECT_EQ(through_text(-inf), -inf);
  EXPECT_TRUE(std::isnan(through_text(std::nan(""))));
}

TEST(JsonNumber, TheNanStringOfEarlierCheckpointsStillReads) {
  EXPECT_TRUE(std::isnan(number_from_json("nan")));
}

TEST(JsonNumber, AnythingElseIsRefusedNamingIt) {
  for (const nlohmann::json& value :
       {nlohmann::json("Infinity"), nlohmann::json("1.5"), nlohmann::json(true),
        nlohmann::json::array({1.0}), nlohmann::json::object()}) {
    try {
      number_from_json(value);
      ADD_FAILURE() << value.dump() << " was read as a number";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(value.dump()), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace evocpg
