// pqh-fast: Wolfe's min-norm point decides outside without a hull; inside it is pqh-heap.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hull_test_support.h"
#include "pqh/wrench.h"

namespace pqh {
namespace {

using test::run_checked;
using test::uniform_cube;

// Analytic answers: a few roundings on data of scale <= 2 (as in quality_test.cpp).
constexpr double kAnalyticTolerance = 1e-12;

Points bar_grasp(std::uint64_t seed, int edges) {
  const WrenchResult wrenches = build_wrenches(sample_grasp(Object::bar, 4, edges, 0.5, seed));
  EXPECT_TRUE(wrenches.outcome.is_ok()) << wrenches.outcome.message;
  return wrenches.wrenches;
}

TEST(PqhFast, NameRoundTrips) {
  Algorithm algorithm = Algorithm::pqh;
  ASSERT_TRUE(parse_algorithm("pqh-fast", algorithm));
  EXPECT_EQ(algorithm, Algorithm::pqh_fast);
  EXPECT_EQ(to_string(Algorithm::pqh_fast), "pqh-fast");
}

// The shifted cube's origin is 0.75 outside: one Wolfe run answers, no facet is ever built.
TEST(PqhFast, OutsideNeedsNoHull) {
  for (int d : {2, 3, 4, 6}) {
    const Points points = test::cube_vertices(d, 0.5, 1.25);
    const Result fast = quality(points, Algorithm::pqh_fast);
    ASSERT_EQ(fast.status, Status::ok) << fast.message;
    EXPECT_NEAR(fast.quality, -0.75, kAnalyticTolerance) << "d = " << d;
    EXPECT_FALSE(fast.force_closure);
    EXPECT_EQ(fast.stats.hyperplanes_created, 0);
    EXPECT_EQ(fast.stats.points_added, 0);
    EXPECT_GT(fast.stats.distance_tests, 0);
    EXPECT_TRUE(std::isnan(fast.definition4_distance));
    ASSERT_FALSE(fast.witness_indices.empty());
    // The full hull's outside answer is the same Wolfe run on the same points: the same bits.
    const Result full = quality(points, Algorithm::quickhull);
    EXPECT_EQ(fast.quality, full.quality) << "d = " << d;
    EXPECT_EQ(fast.error_bound, full.error_bound) << "d = " << d;
  }
}

// Inside (and on the boundary) the run after Wolfe is pqh-heap's, expansion for expansion.
TEST(PqhFast, InsideIsPqhHeap) {
  int inside = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int d = 2 + static_cast<int>(seed % 5);
    const Points points = uniform_cube(d, 30 + static_cast<int>(seed % 5) * 20, seed);
    const Result heap = run_checked(points, Algorithm::pqh_heap);
    const Result fast = run_checked(points, Algorithm::pqh_fast);
    ASSERT_EQ(fast.status, heap.status) << "seed " << seed;
    if (heap.quality <= 0.0) continue;
    ++inside;
    EXPECT_EQ(fast.quality, heap.quality) << "seed " << seed;
    EXPECT_EQ(fast.nearest_facet, heap.nearest_facet) << "seed " << seed;
    EXPECT_EQ(fast.stats.points_added, heap.stats.points_added) << "seed " << seed;
    EXPECT_GT(fast.stats.distance_tests, heap.stats.distance_tests) << "seed " << seed << ": Wolfe's tests count too";
  }
  EXPECT_GT(inside, 50);
}

// The benchmark's grasps (4 contacts, k = 8 and 32): every answer equals quickhull's, and every
// non-force-closure one comes from Wolfe alone.
TEST(PqhFast, GraspsAgreeWithTheFullHull) {
  int outside = 0;
  int inside = 0;
  for (const int edges : {8, 32}) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const Points points = bar_grasp(seed, edges);
      const std::string label = "k=" + std::to_string(edges) + " seed " + std::to_string(seed);
      const Result full = quality(points, Algorithm::quickhull);
      const Result fast = quality(points, Algorithm::pqh_fast);
      ASSERT_EQ(fast.status, full.status) << label;
      EXPECT_EQ(fast.force_closure, full.force_closure) << label;
      if (full.quality < 0.0) {
        ++outside;
        EXPECT_EQ(fast.quality, full.quality) << label;
        EXPECT_EQ(fast.stats.hyperplanes_created, 0) << label;
      } else {
        if (full.quality > 0.0) ++inside;
        // pqh-heap's Lemma 2 facet and quickhull's nearest facet: equal hyperplanes, offsets
        // rounded differently (hull_policies_test.cpp's kPolicyAgreement).
        EXPECT_NEAR(fast.quality, full.quality, 1e-12) << label;
      }
    }
  }
  EXPECT_GT(outside, 20);
  EXPECT_GT(inside, 10);
}

// A flat set away from the origin keeps the flat status and its certificate on the fast path.
TEST(PqhFast, FlatOutsideKeepsItsStatus) {
  Points flat = uniform_cube(3, 30, 12, 0.5);
  flat.row(2).setConstant(2.0);
  const Result fast = quality(flat, Algorithm::pqh_fast);
  EXPECT_EQ(fast.status, Status::not_full_dimensional);
  EXPECT_NEAR(fast.quality, -2.0, 1e-9);
  EXPECT_EQ(fast.nearest_normal.size(), 3);
  EXPECT_FALSE(fast.witness_indices.empty());
  EXPECT_EQ(fast.quality, quality(flat, Algorithm::pqh).quality);
}

// The origin on a facet: Wolfe's distance is within its bound of 0, so the hull decides (0).
TEST(PqhFast, OriginOnAFacetGoesToTheHull) {
  for (int d : {2, 3, 4, 6}) {
    const Result fast = run_checked(test::cube_vertices(d, 0.5, 0.5), Algorithm::pqh_fast);
    ASSERT_EQ(fast.status, Status::ok) << fast.message;
    EXPECT_EQ(fast.quality, 0.0) << "d = " << d;
    EXPECT_FALSE(fast.force_closure);
    EXPECT_GT(fast.stats.hyperplanes_created, 0);
  }
}

}  // namespace
}  // namespace pqh
