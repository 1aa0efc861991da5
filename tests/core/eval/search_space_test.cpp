#include "core/eval/search_space.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace evocpg::qea {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

SearchSpace two_parameters() {
  return SearchSpace{{{"a", -5.12, 5.12, 4}, {"b", 0.0, 1.0, 1}}};
}

TEST(SearchSpace, TotalBitsSumsParameters) {
  EXPECT_EQ(two_parameters().total_bits(), 5);
}

TEST(SearchSpace, DecodesEndpointsExactly) {
  const SearchSpace space = two_parameters();
  EXPECT_EQ(space.decode({0, 0, 0, 0, 0}), (std::vector<double>{-5.12, 0.0}));
  EXPECT_EQ(space.decode({1, 1, 1, 1, 1}), (std::vector<double>{5.12, 1.0}));
}

TEST(SearchSpace, FirstBitIsMostSignificant) {
  const SearchSpace space{{{"a", 0.0, 15.0, 4}}};
  EXPECT_DOUBLE_EQ(space.decode({1, 0, 0, 0})[0], 8.0);
  EXPECT_DOUBLE_EQ(space.decode({0, 0, 0, 1})[0], 1.0);
  EXPECT_DOUBLE_EQ(space.decode({0, 1, 1, 0})[0], 6.0);
}

TEST(SearchSpace, MatchesHansBinary2Double) {
  // 18-bit variable in [-5.12, 5.12]: x = LBND + int * (UBND - LBND) / (2^18 - 1).
  const SearchSpace space{{{"x", -5.12, 5.12, 18}}};
  std::vector<std::uint8_t> bits(18, 0);
  bits[0] = 1;  // 2^17 = 131072
  EXPECT_EQ(space.decode(bits)[0], -5.12 + 131072.0 * 10.24 / 262143.0);
}

TEST(SearchSpace, RejectsWrongBitCount) {
  EXPECT_THAT(
      [] {
        two_parameters().decode({0, 1});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("has 2 bits")));
}

TEST(SearchSpace, RejectsNonBinaryValues) {
  EXPECT_THROW(two_parameters().decode({0, 2, 0, 0, 0}), std::invalid_argument);
}

TEST(SearchSpace, ValidateNamesTheBadParameter) {
  const SearchSpace too_wide{{{"cpg.w1", 0.0, 1.0, 60}}};
  EXPECT_THAT([&] { too_wide.validate(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("cpg.w1")));
  const SearchSpace inverted{{{"gain", 1.0, 0.0, 8}}};
  EXPECT_THROW(inverted.validate(), std::invalid_argument);
  EXPECT_THROW(SearchSpace{}.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace evocpg::qea
