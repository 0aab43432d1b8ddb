// A set too thin for the engine to orient its facets ends as a flat set's.
#include <gtest/gtest.h>

#include <cmath>

#include "corpus_file.h"

namespace pqh {
namespace {

// 3-D, 10 points at s = 2.68e154: four within 1e-154 s of the origin, a cluster at -s (1, 1, 1) and
// two more, every one within 6.4e-14 s (3 eps) of the plane y = z. affine_rank() calls the set
// full-dimensional and the exact Q is 0 within the tolerance. The initial simplex is 2.5e-14 s thin,
// its centroid within rounding of the facets through the origin, which orient every later facet; a
// hull built from it has a facet inside-out, an expansion drops a vertex of the initial simplex
// (impossible in exact QuickHull), and every algorithm answers 7.2e-6 s with an error bound of
// 4.3e-14 s. A simplex whose inradius is within Options::orientation_factor eps, over a set that
// thin, ends the run as a flat set's: the min-norm point, with the slab's width in the bound.
TEST(OrientationRegression, TooThinToOrientIsFlat) {
  const Points points = decoded("corpus/quality_diff/regression-too-thin-to-orient.bin");
  const double s = points.cwiseAbs().maxCoeff();
  ASSERT_EQ(affine_rank(points), 3) << "the premise: full rank by the contract's test";
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_LT(std::abs(exact.quality), 1e-9 * s) << "the premise: Q is 0 within the tolerance";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    const Result result = quality(points, algorithm);
    EXPECT_EQ(result.status, Status::not_full_dimensional) << to_string(algorithm) << ": " << result.message;
    EXPECT_EQ(result.quality, 0.0) << to_string(algorithm);
    EXPECT_FALSE(result.force_closure) << to_string(algorithm);
    EXPECT_LT(result.error_bound, 1e-12 * s) << to_string(algorithm) << ": the slab's width, not the band";
  }
  expect_exact_and_certified(points, exact);
}

// Both sides of the rule on a square with two apexes at height +-t over its centre (the origin,
// so Q is about t). At t = 5e-14 the set is a slab within rounding: the greedy height t is above
// eps (2.1e-14 here), so a rule on the height alone (within eps) would build a hull, but the inradius is
// below 4 eps, so the run ends as a flat set's with Q 0. At t = 1e-11 the inradius is far beyond
// 4 eps and the hull is built: force closure, Q as the oracle's.
TEST(OrientationRegression, OnlyASlabWithinRoundingIsFlat) {
  for (const double t : {5e-14, 1e-11}) {
    Points points(3, 6);
    points << 1, 1, -1, -1, 0, 0,  //
        1, -1, 1, -1, 0, 0,        //
        0, 0, 0, 0, t, -t;
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << t;
    ASSERT_GT(exact.quality, 0.0) << t << ": the premise, the origin inside";
    const bool thin = t < 1e-13;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const Result result = quality(points, algorithm);
      EXPECT_EQ(result.status, thin ? Status::not_full_dimensional : Status::ok) << t << " " << to_string(algorithm);
      EXPECT_EQ(result.force_closure, !thin) << t << " " << to_string(algorithm);
      EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << t << " " << to_string(algorithm);
    }
    expect_exact_and_certified(points, exact);
  }
}

}  // namespace
}  // namespace pqh
