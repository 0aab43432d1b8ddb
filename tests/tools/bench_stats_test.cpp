// Tests for tools/bench/stats.cpp: order statistics and ratios on values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stats.h"

namespace pqh::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Interpolated quantiles of small integers are exact in binary up to a rounding of the fraction.
constexpr double kExact = 1e-12;

TEST(Quantile, InterpolatesLinearlyBetweenOrderStatistics) {
  // Type 7 on {1, 2, 3, 4}: h = 3p, so p = 0.25 -> 1.75, 0.5 -> 2.5, 0.75 -> 3.25 (numpy's values).
  const std::vector<double> values{4.0, 1.0, 3.0, 2.0};
  EXPECT_NEAR(quantile(values, 0.25), 1.75, kExact);
  EXPECT_NEAR(quantile(values, 0.5), 2.5, kExact);
  EXPECT_NEAR(quantile(values, 0.75), 3.25, kExact);
  EXPECT_EQ(quantile(values, 0.0), 1.0);
  EXPECT_EQ(quantile(values, 1.0), 4.0);
}

TEST(Median, OfAnOddCountIsTheMiddleValue) {
  EXPECT_EQ(median({5.0, 1.0, 9.0}), 5.0);
  EXPECT_EQ(median({7.0}), 7.0);
}

TEST(Median, OfAnEvenCountIsTheMeanOfTheMiddleTwo) { EXPECT_EQ(median({1.0, 10.0, 2.0, 20.0}), 6.0); }

TEST(Median, LeavesOutNaNAndInfinity) {
  EXPECT_EQ(median({kNaN, 3.0, std::numeric_limits<double>::infinity(), 1.0, 2.0}), 2.0);
}

TEST(Median, OfNothingIsNaN) {
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(median({kNaN})));
}

TEST(Spread, GivesMinQuartilesMaxAndCount) {
  const Spread s = spread({10.0, 20.0, 30.0, 40.0, 50.0, kNaN});
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.min, 10.0);
  EXPECT_EQ(s.q1, 20.0);
  EXPECT_EQ(s.median, 30.0);
  EXPECT_EQ(s.q3, 40.0);
  EXPECT_EQ(s.max, 50.0);
}

TEST(Spread, OfAnEmptySampleIsAllNaN) {
  const Spread s = spread({});
  EXPECT_EQ(s.count, 0);
  EXPECT_TRUE(std::isnan(s.min));
  EXPECT_TRUE(std::isnan(s.median));
  EXPECT_TRUE(std::isnan(s.max));
}

TEST(Ratio, IsPeerOverOurs) {
  EXPECT_EQ(ratio(2.06, 0.16), 2.06 / 0.16);  // the paper's Fig. 3 averages: 12.9x
  EXPECT_EQ(ratio(1.0, 4.0), 0.25);
}

TEST(Ratio, OfAZeroNegativeOrMissingTimeIsNaN) {
  EXPECT_TRUE(std::isnan(ratio(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(ratio(0.0, 1.0)));
  EXPECT_TRUE(std::isnan(ratio(-1.0, 1.0)));
  EXPECT_TRUE(std::isnan(ratio(kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(ratio(1.0, std::numeric_limits<double>::infinity())));
}

TEST(Ratios, AreTakenPerInputThenSummarized) {
  // Per input 10, 1 and 2: the median of the ratios is 2, while the ratio of the medians is 8 / 1.
  const std::vector<double> peer{10.0, 1.0, 8.0};
  const std::vector<double> ours{1.0, 1.0, 4.0};
  const std::vector<double> r = ratios(peer, ours);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], 10.0);
  EXPECT_EQ(r[1], 1.0);
  EXPECT_EQ(r[2], 2.0);
  EXPECT_EQ(median(r), 2.0);
  EXPECT_EQ(median(peer) / median(ours), 8.0);
}

TEST(Ratios, MarkAFailedRunAsNaNAndTheSpreadSkipsIt) {
  const Spread s = spread(ratios({4.0, 9.0, 6.0}, {2.0, kNaN, 3.0}));
  EXPECT_EQ(s.count, 2);
  EXPECT_EQ(s.median, 2.0);
}

}  // namespace
}  // namespace pqh::bench
