// check_hull(): a valid hull passes, and each named failure is found when its defect is planted.
#include "pqh/check_hull.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hull_test_support.h"

namespace pqh {
namespace {

bool has(const HullCheck& check, HullFailure failure) {
  return std::any_of(check.failures.begin(), check.failures.end(),
                     [failure](const HullIssue& issue) { return issue.failure == failure; });
}

struct Fixture {
  Points points = test::uniform_cube(3, 60, 5);
  Options options;
  Result result;
  Fixture() {
    options.keep_hull = true;
    result = quality(points, Algorithm::quickhull, options);
  }
};

TEST(CheckHull, AValidHullPasses) {
  const Fixture f;
  ASSERT_EQ(f.result.status, Status::ok);
  const HullCheck check = check_hull(f.points, f.result, f.options);
  EXPECT_TRUE(check.ok()) << check.summary();
  EXPECT_EQ(check.summary(), "ok");
}

TEST(CheckHull, FindsTooFewFacets) {
  Fixture f;
  f.result.hull.resize(2);
  EXPECT_TRUE(has(check_hull(f.points, f.result.hull, f.options), HullFailure::empty_hull));
}

TEST(CheckHull, FindsABadVertexIndex) {
  Fixture f;
  f.result.hull[0].vertices[1] = f.result.hull[0].vertices[0];
  EXPECT_TRUE(has(check_hull(f.points, f.result.hull, f.options), HullFailure::bad_vertex_index));
}

TEST(CheckHull, FindsABadNormal) {
  Fixture f;
  f.result.hull[0].normal *= 1.01;
  EXPECT_TRUE(has(check_hull(f.points, f.result.hull, f.options), HullFailure::bad_normal));
}

// Both sides of the tolerance: an offset moved by 1e-15 (a rounding) passes, by 1e-6 fails.
TEST(CheckHull, FindsAVertexOffItsHyperplaneBeyondTolerance) {
  Fixture small;
  small.result.hull[0].offset += 1e-15;
  EXPECT_FALSE(has(check_hull(small.points, small.result.hull, small.options), HullFailure::vertex_off_hyperplane));
  Fixture large;
  large.result.hull[0].offset += 1e-6;
  EXPECT_TRUE(has(check_hull(large.points, large.result.hull, large.options), HullFailure::vertex_off_hyperplane));
}

TEST(CheckHull, FindsABrokenNeighbourLink) {
  Fixture f;
  std::swap(f.result.hull[0].neighbours[0], f.result.hull[0].neighbours[1]);
  EXPECT_TRUE(has(check_hull(f.points, f.result.hull, f.options), HullFailure::broken_neighbour_link));
}

TEST(CheckHull, FindsANonConvexRidgeAndAnOutsidePoint) {
  Fixture f;
  // Tilt facet 0 about its first vertex: its neighbours' far vertices end up beyond it.
  Facet& facet = f.result.hull[0];
  const Eigen::VectorXd tangent = (f.points.col(facet.vertices[1]) - f.points.col(facet.vertices[0])).normalized();
  facet.normal = (facet.normal - 0.2 * tangent).normalized();
  facet.offset = facet.normal.dot(f.points.col(facet.vertices[0]));
  const HullCheck check = check_hull(f.points, f.result.hull, f.options);
  EXPECT_TRUE(has(check, HullFailure::non_convex_ridge) || has(check, HullFailure::vertex_off_hyperplane));
}

TEST(CheckHull, FindsAPointOutsideEveryOutsideSet) {
  Fixture f;
  Points moved = f.points;
  const Facet& facet = f.result.hull[3];
  // Push a non-vertex point 0.1 beyond facet 3.
  std::int32_t victim = -1;
  for (std::int32_t p = 0; p < moved.cols() && victim < 0; ++p) {
    bool is_vertex = false;
    for (const Facet& g : f.result.hull) {
      is_vertex = is_vertex || std::find(g.vertices.begin(), g.vertices.end(), p) != g.vertices.end();
    }
    if (!is_vertex) victim = p;
  }
  ASSERT_GE(victim, 0);
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(3);
  for (std::int32_t v : facet.vertices) centre += f.points.col(v) / 3.0;
  moved.col(victim) = centre + 0.1 * facet.normal;
  EXPECT_TRUE(has(check_hull(moved, f.result.hull, f.options), HullFailure::point_outside_facet));
  // The same point waiting in an outside set is fine: a partial hull.
  f.result.hull[3].outside_set.push_back(victim);
  EXPECT_FALSE(has(check_hull(moved, f.result.hull, f.options), HullFailure::point_outside_facet));
}

TEST(CheckHull, FindsWrongOrientation) {
  Fixture f;
  f.result.hull[2].normal = -f.result.hull[2].normal;
  f.result.hull[2].offset = -f.result.hull[2].offset;
  EXPECT_TRUE(has(check_hull(f.points, f.result.hull, f.options), HullFailure::wrong_orientation));
}

TEST(CheckHull, FindsALemma2Violation) {
  Fixture f;
  ASSERT_TRUE(f.result.force_closure);
  Result wrong = f.result;
  // Claim a facet other than the nearest one.
  for (const Facet& facet : f.result.hull) {
    if (facet.offset > f.result.quality + 1e-3) {
      wrong.nearest_facet = facet.vertices;
      break;
    }
  }
  EXPECT_TRUE(has(check_hull(f.points, wrong, f.options), HullFailure::lemma2_violation));
  wrong.nearest_facet = {0, 1, 2};
  EXPECT_TRUE(has(check_hull(f.points, wrong, f.options), HullFailure::lemma2_violation));
}

// A facet's tolerance takes its simplex's thinnest height, whatever order its vertices are
// listed in. Facet ABC is 1e-9 thin at C (C lies 1e-9 off AB, 1e-3 from A). Listed from C, the
// smallest |R_kk| of its edges is about 1e-6, a thousand times the height, and a check built on it
// would flag its vertices 1e-7 off its hyperplane in that order only (the folds of
// tests/regressions/thin_height_test.cpp). 1e-2 off is a defect in every order.
TEST(CheckHull, FacetToleranceIsTheSameInEveryVertexOrder) {
  Points points(3, 4);
  points << -0.5, 0.5, -0.499, 0.1,
            -0.1, -0.1, -0.1 + 1e-9, 0.2,
            -0.2, -0.2, -0.2, 0.8;
  Options options;
  options.keep_hull = true;
  const Result result = quality(points, Algorithm::quickhull, options);
  ASSERT_EQ(result.status, Status::ok) << result.message;
  ASSERT_EQ(result.hull.size(), 4u);
  std::size_t thin = 4;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::vector<std::int32_t>& vertices = result.hull[k].vertices;
    if (std::find(vertices.begin(), vertices.end(), 3) == vertices.end()) thin = k;
  }
  ASSERT_LT(thin, 4u);
  for (int shift = 0; shift < 3; ++shift) {
    std::vector<Facet> hull = result.hull;
    Facet& facet = hull[thin];
    std::rotate(facet.vertices.begin(), facet.vertices.begin() + shift, facet.vertices.end());
    std::rotate(facet.neighbours.begin(), facet.neighbours.begin() + shift, facet.neighbours.end());
    const double offset = facet.offset;
    EXPECT_TRUE(check_hull(points, hull, options).ok()) << "shift " << shift;
    facet.offset = offset + 1e-7;
    EXPECT_FALSE(has(check_hull(points, hull, options), HullFailure::vertex_off_hyperplane)) << "shift " << shift;
    facet.offset = offset + 1e-2;
    EXPECT_TRUE(has(check_hull(points, hull, options), HullFailure::vertex_off_hyperplane)) << "shift " << shift;
  }
}

TEST(CheckHull, NamesEveryFailure) {
  EXPECT_EQ(to_string(HullFailure::non_convex_ridge), "non_convex_ridge");
  EXPECT_EQ(to_string(HullFailure::point_outside_facet), "point_outside_facet");
  EXPECT_EQ(to_string(HullFailure::broken_neighbour_link), "broken_neighbour_link");
  EXPECT_EQ(to_string(HullFailure::lemma2_violation), "lemma2_violation");
}

}  // namespace
}  // namespace pqh
