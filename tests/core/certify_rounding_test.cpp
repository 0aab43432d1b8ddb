// The certificate's outward rounding (core/src/certify/rounding.h), checked in exact rationals at
// the edges where a spacing is or is not owed: a difference that rounded, one that did not, and
// ends scaled back into the subnormal range whose nearest double lies outside or inside.
#include "certify/rounding.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace pqh::certify_detail {
namespace {

constexpr double kSpacing = std::numeric_limits<double>::denorm_min();

TEST(CertifyRounding, DifferenceUpKeepsAnExactDifference) {
  EXPECT_EQ(difference_up(3.0, 1.0), 2.0);
  EXPECT_EQ(difference_up(0.0, -kSpacing), kSpacing);
  EXPECT_EQ(difference_up(3 * kSpacing, -2 * kSpacing), 5 * kSpacing) << "subnormal differences are exact";
  EXPECT_EQ(difference_up(0.5, 0.5), 0.0);
}

TEST(CertifyRounding, DifferenceUpStepsOnlyWhenTheSubtractionRoundedDown) {
  // 1 - 2^-60 rounds up to 1: the computed difference already lies above the exact one.
  EXPECT_EQ(difference_up(1.0, 0x1p-60), 1.0);
  // 1 + 2^-60 rounds down to 1: the exact difference lies above it, so the next double is owed.
  EXPECT_EQ(difference_up(1.0, -0x1p-60), std::nextafter(1.0, 2.0));
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double a = std::ldexp(uniform(random), static_cast<int>(random() % 40) - 20);
    const double b = std::ldexp(uniform(random), static_cast<int>(random() % 40) - 20);
    const double r = difference_up(a, b);
    const mpq_class exact = mpq_class(a) - mpq_class(b);
    ASSERT_GE(mpq_class(r), exact) << a << " - " << b;
    ASSERT_LE(mpq_class(std::nextafter(r, -INFINITY)), exact) << a << " - " << b << ": a spacing too many";
  }
}

TEST(CertifyRounding, UnscaleIntoTheSubnormalsStepsOnlyWhenTheNearestWentInward) {
  // sqrt(2) * 2^-1074 scaled up by 2^1074: the nearest subnormal is -2^-1074, already above the
  // exact -1.41 spacings, so the upper end stays there and the lower end goes to -2 spacings.
  const double v = -std::sqrt(2.0);
  EXPECT_EQ(unscale(v, -1074, false), -kSpacing);
  EXPECT_EQ(unscale(v, -1074, true), -2 * kSpacing);
  // 1.6 spacings: the nearest, 2, lies above, so only the lower end steps (to 1).
  EXPECT_EQ(unscale(1.6, -1074, false), 2 * kSpacing);
  EXPECT_EQ(unscale(1.6, -1074, true), kSpacing);
  // Exact ends are not stepped at all.
  EXPECT_EQ(unscale(3.0, -1074, false), 3 * kSpacing);
  EXPECT_EQ(unscale(3.0, -1074, true), 3 * kSpacing);
  EXPECT_EQ(unscale(0.75, 4, true), 12.0);
}

}  // namespace
}  // namespace pqh::certify_detail
