// Tests for fuzz/codec.cpp: the byte encoding the geometric fuzz targets and the mutator share.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "codec.h"

namespace pqh::fuzz {
namespace {

TEST(Codec, EncodeThenDecodeKeepsEveryBit) {
  Points points(4, 3);
  points << 0.1, -0.0, 1e-300, 5e-324, 1e300, 1.0 / 3.0, -2, 4, 8, 0.5, 0.25, -7;
  const auto bytes = encode_points(points);
  const Points back = decode_points(bytes.data(), bytes.size());
  ASSERT_EQ(back.rows(), 4);
  ASSERT_EQ(back.cols(), 3);
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.data()[i]), std::bit_cast<std::uint64_t>(points.data()[i]));
  }
}

TEST(Codec, GridModeGivesSixteenthsScaledByAPowerOfTwo) {
  // d = 2 + 1 = 3, grid, exponent (130 >> 1) - 64 = 1; bytes 16, -32, 1 -> 1*2, -2*2, 1/16*2.
  const std::uint8_t bytes[] = {1, 131, 16, static_cast<std::uint8_t>(-32), 1};
  const Points points = decode_points(bytes, sizeof bytes);
  ASSERT_EQ(points.rows(), 3);
  ASSERT_EQ(points.cols(), 1);
  EXPECT_EQ(points(0, 0), 2.0);
  EXPECT_EQ(points(1, 0), -4.0);
  EXPECT_EQ(points(2, 0), 0.125);
}

TEST(Codec, LimitsTheNumberOfPointsAndToleratesShortInput) {
  std::vector<std::uint8_t> bytes(2 + 100 * 2, 3);
  bytes[0] = 0;  // d = 2
  bytes[1] = 1;  // grid
  EXPECT_EQ(decode_points(bytes.data(), bytes.size()).cols(), 24);
  EXPECT_EQ(decode_points(bytes.data(), 1).cols(), 0);
  EXPECT_EQ(decode_points(bytes.data(), 3).cols(), 0);  // one coordinate is not a point
}

}  // namespace
}  // namespace pqh::fuzz
