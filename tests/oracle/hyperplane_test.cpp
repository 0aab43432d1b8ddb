// Tests for oracle/src/hyperplane.cpp: the minor recursion, exact planes through their points,
// the float filter's error bound on both sides of degeneracy, and the exact affine rank.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../oracle/src/exact_number.h"
#include "../../oracle/src/hyperplane.h"
#include "pqh/objects.h"

namespace pqh::oracle::detail {
namespace {

std::vector<const mpz_class*> columns(const IntegerPoints& points) {
  std::vector<const mpz_class*> result;
  for (std::int64_t j = 0; j < points.n; ++j) result.push_back(points.column(j));
  return result;
}

TEST(MinorSchedule, ListsEverySubsetOnce) {
  const MinorSchedule schedule(2, 2);
  EXPECT_EQ(schedule.minors.size(), 6U);  // C(3,1) + C(3,2)
  EXPECT_EQ(schedule.terms.size(), 9U);   // 3 * 1 + 3 * 2
  const MinorSchedule full(6, 7);
  EXPECT_EQ(full.minors.size(), 127U);    // every non-empty subset of 7 columns
  EXPECT_EQ(full.terms.size(), 7U * 64U);  // sum r C(7, r) = 7 * 2^6
}

TEST(ExactPlane, PassesThroughItsPointsAndGivesTheOffset) {
  Points points(2, 3);
  points << 1, 0, 0.25,  //
      0, 1, 0.25;
  const IntegerPoints integers = to_integers(points);
  ExactPlaneEngine engine(2);
  ExactPlane plane;
  const std::vector<const mpz_class*> rows = columns(integers);
  engine.compute(rows.data(), plane);
  EXPECT_EQ(evaluate(plane, integers.column(0)), 0);
  EXPECT_EQ(evaluate(plane, integers.column(1)), 0);
  EXPECT_NE(evaluate(plane, integers.column(2)), 0);
  // The line x + y = 1 is 1/sqrt(2) from the origin.
  EXPECT_EQ(scale_squared(squared_offset(plane), integers.exponent), mpq_class(1, 2));
}

// The float plane's coefficients lie within their error bounds of the exact ones, for random
// points and for points on a common hyperplane up to one ulp.
TEST(FloatPlane, ErrorBoundsHoldOnRandomAndNearDegenerateFacets) {
  Random random(7);  // fixed seed
  for (int d = 2; d <= 8; ++d) {
    for (int trial = 0; trial < 40; ++trial) {
      Points points(d, d);
      for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = random.uniform(-1.0, 1.0);
      if (trial % 2 == 1) {  // squeeze onto x_0 = sum of the others / d, then nudge by an ulp
        for (int j = 0; j < d; ++j) {
          points(0, j) = points.col(j).tail(d - 1).sum() / d;
          if (j == 0) points(0, j) = std::nextafter(points(0, j), 2.0);
        }
      }
      const IntegerPoints integers = to_integers(points);
      FloatPlaneEngine float_engine(d);
      ExactPlaneEngine exact_engine(d);
      FloatPlane approximate;
      ExactPlane exact;
      std::vector<const double*> rows;
      for (int j = 0; j < d; ++j) rows.push_back(points.col(j).data());
      float_engine.compute(rows.data(), approximate);
      const std::vector<const mpz_class*> integer_rows = columns(integers);
      exact_engine.compute(integer_rows.data(), exact);
      // Integer units: a_k has d - 1 coordinate factors, a0 has d.
      const mpq_class unit = to_rational(std::ldexp(1.0, static_cast<int>(integers.exponent)));
      mpq_class scale_a = 1;
      for (int i = 0; i < d - 1; ++i) scale_a *= unit;
      const mpq_class scale_a0 = scale_a * unit;
      for (int k = 0; k < d; ++k) {
        const mpq_class truth = exact.normal[static_cast<std::size_t>(k)] * scale_a;
        const mpq_class error = abs(to_rational(approximate.normal[k]) - truth);
        ASSERT_LE(error, to_rational(approximate.normal_error[k])) << "d " << d << " trial " << trial;
      }
      const mpq_class error0 = abs(to_rational(approximate.a0) - exact.a0 * scale_a0);
      ASSERT_LE(error0, to_rational(approximate.a0_error)) << "d " << d << " trial " << trial;
    }
  }
}

TEST(AffineRank, CountsTheSpanExactly) {
  Points line(3, 4);
  line << 0, 1, 2, 3,  //
      0, 2, 4, 6,      //
      1, 1, 1, 1;
  EXPECT_EQ(affine_rank(columns(to_integers(line)), 3), 1);
  line(2, 3) = std::nextafter(1.0, 2.0);
  EXPECT_EQ(affine_rank(columns(to_integers(line)), 3), 2);
  Points duplicates = Points::Constant(4, 5, 0.5);
  EXPECT_EQ(affine_rank(columns(to_integers(duplicates)), 4), 0);
  Points simplex = Points::Zero(4, 5);
  for (int k = 0; k < 4; ++k) simplex(k, k + 1) = 1;
  EXPECT_EQ(affine_rank(columns(to_integers(simplex)), 4), 4);
}

}  // namespace
}  // namespace pqh::oracle::detail
