// Tests for oracle/src/exact_number.cpp: doubles as exact dyadic rationals, canonical strings,
// and square roots rounded to the nearest double (ties to even), proved against midpoints.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../../oracle/src/exact_number.h"
#include "pqh/objects.h"

namespace pqh::oracle::detail {
namespace {

TEST(ExactNumber, DoublesAreExactDyadicRationals) {
  EXPECT_EQ(to_rational(0.1).get_str(), "3602879701896397/36028797018963968");
  EXPECT_EQ(to_rational(-0.75).get_str(), "-3/4");
  EXPECT_EQ(to_rational(0.0).get_str(), "0");
  const double smallest = std::numeric_limits<double>::denorm_min();  // 2^-1074
  EXPECT_EQ(to_rational(smallest), mpq_class(mpz_class(1), mpz_class(1) << 1074));
  EXPECT_EQ(to_rational(std::ldexp(3.0, 900)), mpq_class(mpz_class(3) << 900));
}

TEST(ExactNumber, IntegerPointsShareOneExponent) {
  Points points(2, 2);
  points << 0.5, 3,  //
      -0.75, 0;
  const IntegerPoints integers = to_integers(points);
  EXPECT_EQ(integers.exponent, -2);
  EXPECT_EQ(integers.column(0)[0], 2);
  EXPECT_EQ(integers.column(0)[1], -3);
  EXPECT_EQ(integers.column(1)[0], 12);
  EXPECT_EQ(integers.column(1)[1], 0);
}

TEST(ExactNumber, UnitScaleIsAPowerOfTwo) {
  Points points(2, 1);
  points << 6, -1;
  const ScaledPoints unit = to_unit_scale(points);
  EXPECT_EQ(unit.exponent, 3);  // 6 = 0.75 * 2^3
  EXPECT_EQ(unit.points(0, 0), 0.75);
  EXPECT_EQ(unit.points(1, 0), -0.125);
}

TEST(ExactNumber, CanonicalStringsAreLowestTerms) {
  EXPECT_EQ(canonical(mpq_class(2, 8)), "1/4");
  EXPECT_EQ(canonical(mpq_class(12, 3)), "4");
  EXPECT_EQ(canonical(mpq_class(0)), "0");
  EXPECT_EQ(canonical(mpq_class(-6, 8)), "-3/4");
  EXPECT_EQ(scale_squared(mpq_class(1, 4), -3), mpq_class(1, 256));
  EXPECT_EQ(scale_squared(mpq_class(1, 4), 2), mpq_class(4));
}

TEST(ExactNumber, SquareRootsOfSquaresAreExact) {
  EXPECT_EQ(sqrt_nearest(mpq_class(1, 4)), 0.5);
  EXPECT_EQ(sqrt_nearest(mpq_class(4)), 2.0);
  EXPECT_EQ(sqrt_nearest(mpq_class(0)), 0.0);
  EXPECT_EQ(sqrt_nearest(mpq_class(2)), std::sqrt(2.0));  // IEEE sqrt is correctly rounded
  const double tiny = std::ldexp(1.0, -1070);                // subnormal result
  EXPECT_EQ(sqrt_nearest(to_rational(tiny) * to_rational(tiny)), tiny);
}

TEST(ExactNumber, TiesAtMidpointsGoToEven) {
  const mpq_class ulp = to_rational(std::ldexp(1.0, -52));
  const mpq_class low_midpoint = 1 + ulp / 2;  // between 1 (even) and 1 + ulp (odd)
  EXPECT_EQ(sqrt_nearest(low_midpoint * low_midpoint), 1.0);
  const mpq_class high_midpoint = 1 + 3 * ulp / 2;  // between 1 + ulp (odd) and 1 + 2 ulp (even)
  EXPECT_EQ(sqrt_nearest(high_midpoint * high_midpoint), 1.0 + std::ldexp(1.0, -51));
}

// Random rationals p/q: the result's rounding interval must contain the square root exactly.
TEST(ExactNumber, SquareRootIsTheNearestDouble) {
  Random random(20240601);  // fixed seed
  for (int trial = 0; trial < 500; ++trial) {
    const auto num = static_cast<unsigned long>(random.next() >> 11) + 1;
    const auto den = static_cast<unsigned long>(random.next() >> 20) + 1;
    mpq_class value(num, den);
    value.canonicalize();
    const double root = sqrt_nearest(value);
    const mpq_class r = to_rational(root);
    const mpq_class below = (r + to_rational(std::nextafter(root, 0.0))) / 2;
    const mpq_class above = (r + to_rational(std::nextafter(root, 1e308))) / 2;
    ASSERT_LE(below * below, value) << value.get_str();
    ASSERT_GE(above * above, value) << value.get_str();
    const double down = sqrt_directed(value, false);
    const double up = sqrt_directed(value, true);
    ASSERT_LE(to_rational(down) * to_rational(down), value);
    ASSERT_GE(to_rational(up) * to_rational(up), value);
    ASSERT_LE(up, std::nextafter(down, 1e308));
  }
}

TEST(ExactNumber, DistanceToASquareRoot) {
  EXPECT_EQ(distance_to_sqrt(0.5, mpq_class(1, 4)), 0.0);
  EXPECT_EQ(distance_to_sqrt(-0.5, mpq_class(1, 4)), 1.0);
  const double error = distance_to_sqrt(std::sqrt(2.0), mpq_class(2));
  EXPECT_GT(error, 0.0);
  EXPECT_LE(error, std::ldexp(1.0, -53));  // within half an ulp of 1.41...
}

// verify()'s upper bounds add an offset and a violation: rounded up only where the sum rounded
// down, so a subnormal sum (always exact) gains no spacing against a tolerance of one.
TEST(ExactNumber, SumUpStepsOnlyWhenTheSumRoundedDown) {
  const double spacing = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum_up(spacing, 0.0), spacing);
  EXPECT_EQ(sum_up(spacing, spacing), 2 * spacing);
  EXPECT_EQ(sum_up(1.0, 0x1p-60), std::nextafter(1.0, 2.0)) << "1 + 2^-60 rounds down to 1";
  EXPECT_EQ(sum_up(1.0, -0x1p-60), 1.0) << "1 - 2^-60 rounds up to 1";
  EXPECT_EQ(sum_up(-1.0, -0x1p-60), -1.0) << "-1 - 2^-60 rounds up to -1";
}

}  // namespace
}  // namespace pqh::oracle::detail
