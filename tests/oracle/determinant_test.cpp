// Tests for oracle/src/determinant.cpp: the cached, three-stage orientation test agrees with
// CGAL's Epick_d on random, nearly degenerate and exactly degenerate simplices, and each stage
// (double, double-double, GMP) is actually reached.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "../../oracle/src/determinant.h"
#include "pqh/objects.h"
#include "pqh/oracle.h"

namespace pqh::oracle::detail {
namespace {

// CGAL's orientation is sign det(p_1 - p_0, ..., p_d - p_0) = (-1)^d sign det[p_i^T 1].
int cgal_convention(int lifted_sign, int d) { return (d & 1) ? -lifted_sign : lifted_sign; }

enum class Kind { random, nearly_flat, exactly_flat };

// d + 1 points; the last one is an affine combination of two others (rounded: nearly flat, or on a
// dyadic grid: exactly flat).
Points simplex(int d, Kind kind, Random& random) {
  Points points(d, d + 1);
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    points.data()[i] = kind == Kind::exactly_flat ? std::floor(random.uniform(-8.0, 8.0)) / 8 : random.uniform(-1.0, 1.0);
  }
  if (kind != Kind::random) {
    const double t = kind == Kind::exactly_flat ? 0.25 : random.uniform(0.0, 1.0);
    points.col(d) = t * points.col(0) + (1 - t) * points.col(1);
  }
  return points;
}

int facet_planes_sign(const Points& points, std::vector<std::int32_t> order) {
  const IntegerPoints integers = to_integers(points);
  const ScaledPoints unit = to_unit_scale(points);
  FacetPlanes planes(unit.points, integers);
  return planes.orientation(order.data());
}

TEST(FacetPlanes, AgreesWithEpickOnEveryKindOfSimplex) {
  Random random(11);  // fixed seed
  for (int d = 2; d <= 8; ++d) {
    for (const Kind kind : {Kind::random, Kind::nearly_flat, Kind::exactly_flat}) {
      for (int trial = 0; trial < 20; ++trial) {
        const Points points = simplex(d, kind, random);
        std::vector<std::int32_t> order(static_cast<std::size_t>(d + 1));
        std::iota(order.begin(), order.end(), 0);
        const int expected = exact_orientation(points);
        ASSERT_EQ(cgal_convention(facet_planes_sign(points, order), d), expected)
            << "d " << d << " kind " << static_cast<int>(kind) << " trial " << trial;
        // Any row order: the permutation's parity is accounted for.
        std::swap(order[0], order[static_cast<std::size_t>(d)]);
        Points swapped = points;
        swapped.col(0).swap(swapped.col(d));
        ASSERT_EQ(cgal_convention(facet_planes_sign(points, order), d), exact_orientation(swapped));
        LiftedDeterminant lifted(d);
        std::vector<const double*> rows;
        for (int j = 0; j <= d; ++j) rows.push_back(points.col(j).data());
        ASSERT_EQ(cgal_convention(lifted.sign(rows.data()), d), expected);
      }
    }
  }
}

TEST(FacetPlanes, EachStageIsReached) {
  Random random(12);  // fixed seed
  const int d = 6;
  Points points(d, 3 * (d + 1));
  for (int block = 0; block < 3; ++block) {
    points.middleCols(block * (d + 1), d + 1) = simplex(d, static_cast<Kind>(block), random);
  }
  const IntegerPoints integers = to_integers(points);
  const ScaledPoints unit = to_unit_scale(points);
  FacetPlanes planes(unit.points, integers);
  for (int block = 0; block < 3; ++block) {
    std::vector<std::int32_t> order(static_cast<std::size_t>(d + 1));
    std::iota(order.begin(), order.end(), block * (d + 1));
    const int sign = planes.orientation(order.data());
    EXPECT_EQ(sign == 0, block == 2) << block;  // only the exactly flat one is zero
  }
  EXPECT_EQ(planes.counts().calls, 3);
  EXPECT_EQ(planes.counts().double_double, 1);  // nearly flat: 1e-16 relative, far above 1e-29
  EXPECT_EQ(planes.counts().integer, 1);        // exactly flat: only integers prove a zero
  EXPECT_EQ(planes.exact_planes(), 1);
}

TEST(FacetPlanes, CachesAPlaneAcrossTests) {
  Points points(2, 4);
  points << 0, 1, 0, 0.5,  //
      0, 0, 1, 0.5;
  const IntegerPoints integers = to_integers(points);
  const ScaledPoints unit = to_unit_scale(points);
  FacetPlanes planes(unit.points, integers);
  const std::int32_t a[] = {0, 1, 2};
  const std::int32_t b[] = {1, 0, 3};
  EXPECT_NE(planes.orientation(a), 0);
  EXPECT_EQ(planes.orientation(b), -planes.orientation(std::array<std::int32_t, 3>{0, 1, 3}.data()));
  std::int32_t sorted[2];
  EXPECT_TRUE(planes.sort(std::array<std::int32_t, 2>{1, 0}.data(), sorted));
  EXPECT_EQ(sorted[0], 0);
  // The point (1/2, 1/2) lies on the line through (1, 0) and (0, 1).
  CachedPlane& plane = planes.plane(std::array<std::int32_t, 2>{1, 2}.data());
  const std::int32_t line[] = {1, 2};
  EXPECT_EQ(planes.side(plane, line, 3), 0);
  EXPECT_NE(planes.side(plane, line, 0), 0);
}

TEST(LiftedDeterminant, HandlesHugeAndTinyScales) {
  for (const int exponent : {-700, 600}) {
    Points points(3, 4);
    points << 0, 1, 0, 0,  //
        0, 0, 1, 0,        //
        0, 0, 0, 1;
    points *= std::ldexp(1.0, exponent);
    LiftedDeterminant lifted(3);
    std::vector<const double*> rows;
    for (int j = 0; j < 4; ++j) rows.push_back(points.col(j).data());
    EXPECT_EQ(cgal_convention(lifted.sign(rows.data()), 3), exact_orientation(points)) << exponent;
  }
}

}  // namespace
}  // namespace pqh::oracle::detail
