// Tests for oracle/src/min_norm_exact.cpp: exact Wolfe gives exact min-norm points from any warm
// start, and its weights are positive and sum to one.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <vector>

#include "../../oracle/src/min_norm_exact.h"

namespace pqh::oracle::detail {
namespace {

constexpr std::int64_t kCycleCap = 10000;  // far above what these tiny inputs need

mpq_class weight_sum(const ExactMinNorm& result) {
  mpq_class sum = 0;
  for (const mpq_class& w : result.weights) sum += w;
  return sum;
}

TEST(ExactMinNorm, SegmentAboveTheOrigin) {
  Points points(2, 2);
  points << -1, 3,  //
      1, 1;
  const IntegerPoints integers = to_integers(points);
  for (const std::vector<std::int32_t>& warm : {std::vector<std::int32_t>{}, {0, 1}, {1}, {0, 0}, {5, -1}}) {
    const ExactMinNorm r = exact_min_norm(integers, warm, kCycleCap);
    ASSERT_EQ(r.status, Status::ok);
    EXPECT_EQ(scale_squared(r.squared_norm, integers.exponent), 1);  // x* = (0, 1)
    ASSERT_EQ(r.corral.size(), 2U);
    EXPECT_EQ(weight_sum(r), 1);
    EXPECT_EQ(r.weights[r.corral[0] == 0 ? 0 : 1], mpq_class(3, 4));
  }
}

TEST(ExactMinNorm, OriginInsideGivesZero) {
  Points points(3, 4);
  points << 1, -1, 0, 0,  //
      0, 0, 1, -1,        //
      1, 1, -1, -1;
  const IntegerPoints integers = to_integers(points);
  const ExactMinNorm r = exact_min_norm(integers, float_corral(to_unit_scale(points).points), kCycleCap);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.squared_norm, 0);
  EXPECT_EQ(weight_sum(r), 1);
  for (const mpq_class& w : r.weights) EXPECT_GT(w, 0);
}

// A triangle whose nearest point is interior to an edge only the exact run can settle: the float
// corral is a guess, the answer is exact either way.
TEST(ExactMinNorm, ExactFromAFloatGuess) {
  Points points(3, 3);
  points << 1, 0, 0,  //
      0, 1, 0,        //
      0, 0, 1;
  const IntegerPoints integers = to_integers(points);
  const std::vector<std::int32_t> guess = float_corral(to_unit_scale(points).points);
  for (const std::int32_t j : guess) {
    EXPECT_GE(j, 0);
    EXPECT_LT(j, 3);
  }
  const ExactMinNorm r = exact_min_norm(integers, guess, kCycleCap);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.squared_norm, mpq_class(1, 3));  // the centroid (1/3, 1/3, 1/3)
  EXPECT_EQ(r.corral.size(), 3U);
}

// Cold start at (2, 0), the first point of least norm; (0, 2) improves on it, so one major cycle
// is not enough; the answer is (1, 1), and (-1, 3) . (1, 1) = 2 = |x*|^2 keeps it optimal.
TEST(ExactMinNorm, CycleCapIsReported) {
  Points points(2, 3);
  points << 2, 0, -1,  //
      0, 2, 3;
  const IntegerPoints integers = to_integers(points);
  EXPECT_EQ(exact_min_norm(integers, {}, 1).status, Status::iteration_limit);
  const ExactMinNorm full = exact_min_norm(integers, {}, kCycleCap);
  ASSERT_EQ(full.status, Status::ok);
  EXPECT_EQ(scale_squared(full.squared_norm, integers.exponent), 2);
}

}  // namespace
}  // namespace pqh::oracle::detail
