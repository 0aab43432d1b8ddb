// Tests for oracle/src/triangulation.cpp: CGAL decides orientation signs exactly, our replacement
// predicate agrees with Epick_d's, and the hull facets come out with interior mirror vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../oracle/src/triangulation.h"
#include "pqh/objects.h"
#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

TEST(ExactOrientation, UnitSimplexIsPositiveAndSwapFlipsIt) {
  Points simplex = Points::Zero(3, 4);
  simplex(0, 1) = 1;
  simplex(1, 2) = 1;
  simplex(2, 3) = 1;
  const int sign = exact_orientation(simplex);
  EXPECT_NE(sign, 0);
  simplex.col(1).swap(simplex.col(2));
  EXPECT_EQ(exact_orientation(simplex), -sign);
}

// Three points on a line 1 ulp apart: a float determinant rounds to anything; the exact one is 0
// only when they really are collinear.
TEST(ExactOrientation, DecidesNearDegenerateCasesExactly) {
  Points line(2, 3);
  line << 0.1, 0.2, 0.3,  //
      0.1, 0.2, 0.3;
  EXPECT_EQ(exact_orientation(line), 0);
  line(1, 2) = std::nextafter(0.3, 1.0);
  EXPECT_NE(exact_orientation(line), 0);
}

TEST(ExactOrientation, ReplacementPredicateMatchesEpick) {
  Random random(3);  // fixed seed
  for (int d = 2; d <= 8; ++d) {
    for (int trial = 0; trial < 10; ++trial) {
      Points simplex(d, d + 1);
      for (Eigen::Index i = 0; i < simplex.size(); ++i) simplex.data()[i] = random.uniform(-1.0, 1.0);
      if (trial % 2) simplex.col(d) = 0.5 * (simplex.col(0) + simplex.col(1));
      ASSERT_EQ(detail::fallback_orientation(simplex), exact_orientation(simplex)) << d << " " << trial;
    }
  }
}

TEST(CgalVersion, IsReported) { EXPECT_FALSE(cgal_version().empty()); }

TEST(Triangulate, SimplexHasOneFacetPerVertex) {
  Points simplex = Points::Zero(4, 5);
  for (int k = 0; k < 4; ++k) simplex(k, k + 1) = 1;
  const detail::IntegerPoints integers = detail::to_integers(simplex);
  const detail::ScaledPoints unit = detail::to_unit_scale(simplex);
  detail::FacetPlanes planes(unit.points, integers);
  const detail::Hull hull = detail::triangulate(simplex, planes);
  EXPECT_EQ(hull.affine_dimension, 4);
  ASSERT_EQ(hull.facets.size(), 5U);
  for (const detail::HullFacet& facet : hull.facets) {
    ASSERT_EQ(facet.vertices.size(), 4U);
    // The mirror is the one vertex not on the facet.
    EXPECT_EQ(std::count(facet.vertices.begin(), facet.vertices.end(), facet.mirror), 0);
  }
}

TEST(Triangulate, DuplicatesAndFlatInputs) {
  Points square(2, 6);
  square << 0, 1, 0, 1, 1, 0,  //
      0, 0, 1, 1, 1, 0;
  const detail::IntegerPoints integers = detail::to_integers(square);
  const detail::ScaledPoints unit = detail::to_unit_scale(square);
  detail::FacetPlanes planes(unit.points, integers);
  const detail::Hull hull = detail::triangulate(square, planes);
  EXPECT_EQ(hull.distinct_points, 4);
  EXPECT_EQ(hull.facets.size(), 4U);
  Points line(2, 3);
  line << 0, 1, 2,  //
      0, 1, 2;
  const detail::IntegerPoints line_integers = detail::to_integers(line);
  const detail::ScaledPoints line_unit = detail::to_unit_scale(line);
  detail::FacetPlanes line_planes(line_unit.points, line_integers);
  EXPECT_EQ(detail::triangulate(line, line_planes).affine_dimension, 1);
}

}  // namespace
}  // namespace pqh::oracle
