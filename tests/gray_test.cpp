// Gray code and the bit-string-to-parameter map.
#include <gtest/gtest.h>

#include <bit>

#include "evodyn/genome/encoding.hpp"
#include "evodyn/genome/gray.hpp"

namespace evodyn {
namespace {

TEST(Gray, RoundTripsEveryValueOfUpToSixteenBits) {
  for (std::uint32_t bits = 1; bits <= 16; ++bits) {
    const std::uint32_t count = 1u << bits;
    for (std::uint32_t v = 0; v < count; ++v) {
      const std::uint32_t g = gray_encode(v);
      ASSERT_LT(g, count) << "code of " << v << " leaves " << bits << " bits";
      ASSERT_EQ(gray_decode(g), v);
    }
  }
}

TEST(Gray, NeighbouringValuesDifferInOneBit) {
  for (std::uint32_t v = 0; v + 1 < (1u << 16); ++v)
    ASSERT_EQ(std::popcount(gray_encode(v) ^ gray_encode(v + 1)), 1) << v;
}

TEST(Encoding, OnTheInclusiveGridLevelsZeroAndMaxDecodeToTheExactEndsOfTheRange) {
  for (int bits : {2, 4, 10, 17}) {
    const Encoding encoding({{"w", ParamKind::Weight}, {"tau", ParamKind::TimeConstant}}, bits, KindRanges{},
                            Grid::Inclusive);
    Bits genome(encoding.bit_count());
    encoding.set_level(genome, 0, 0);
    encoding.set_level(genome, 1, (1u << bits) - 1);
    EXPECT_EQ(encoding.value(genome, 0), -16.0);
    EXPECT_EQ(encoding.value(genome, 1), 5.0);
    encoding.set_level(genome, 0, (1u << bits) - 1);
    encoding.set_level(genome, 1, 0);
    EXPECT_EQ(encoding.value(genome, 0), 16.0);
    EXPECT_EQ(encoding.value(genome, 1), 0.5);
  }
}

TEST(Encoding, SetLevelWritesTheGrayCodeMostSignificantBitFirst) {
  const Encoding encoding({{"a", ParamKind::Threshold}, {"b", ParamKind::Threshold}}, 4, KindRanges{}, Grid::GAucsd);
  Bits genome(8, 0);
  encoding.set_level(genome, 1, 5);  // Gray 0111
  EXPECT_EQ(genome, (Bits{0, 0, 0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(encoding.level(genome, 1), 5u);
  EXPECT_EQ(encoding.level(genome, 0), 0u);
}

}  // namespace
}  // namespace evodyn
