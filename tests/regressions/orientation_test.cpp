// Sets within rounding of a hyperplane that affine_rank() calls full-dimensional: the initial
// simplex's centroid, which orients every facet, lies within rounding of its facets.
#include <gtest/gtest.h>

#include <cmath>

#include "corpus_file.h"

namespace pqh {
namespace {

// 3-D, 10 points at s = 2.68e154: four within 1e-154 s of the origin, a cluster at -s (1, 1, 1) and
// two more, every one within 6.4e-14 s (3 eps) of the plane y = z. affine_rank() calls the set
// full-dimensional and the exact Q is 0 within the tolerance. The initial simplex is 2.5e-14 s thin.
// With QR planes a hull built from it had a facet inside-out, an expansion dropped a vertex of the
// initial simplex, and every algorithm answered 7.2e-6 s. Every answer is now certified, and every
// hull valid.
TEST(OrientationRegression, SlabWithinRoundingIsCertified) {
  const char* file = "corpus/quality_diff/regression-too-thin-to-orient.bin";
  const Points points = decoded(file);
  const double s = points.cwiseAbs().maxCoeff();
  ASSERT_EQ(affine_rank(points), 3) << "the premise: full rank by the contract's test";
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_LT(std::abs(exact.quality), 1e-9 * s) << "the premise: Q is 0 within the tolerance";
  expect_valid_hulls(file);
}

// A square with two apexes at height +-t over its centre (the origin, so Q is about t), on both
// sides of the slab within rounding: at t = 5e-14 the greedy simplex's inradius is below 4 eps, at
// t = 1e-11 far beyond it. Every algorithm agrees with the oracle within its proved bracket.
TEST(OrientationRegression, ThinAndThickDoubleCones) {
  for (const double t : {5e-14, 1e-11}) {
    Points points(3, 6);
    points << 1, 1, -1, -1, 0, 0,  //
        1, -1, 1, -1, 0, 0,        //
        0, 0, 0, 0, t, -t;
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << t;
    ASSERT_GT(exact.quality, 0.0) << t << ": the premise, the origin inside";
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const Result result = quality(points, algorithm);
      EXPECT_EQ(result.status, Status::ok) << t << " " << to_string(algorithm);
      EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << t << " " << to_string(algorithm);
    }
    expect_exact_and_certified(points, exact);
  }
}

}  // namespace
}  // namespace pqh
