// Inputs where an answer of 0 is right and its certificate needs more than the run's facet.
#include <gtest/gtest.h>

#include <algorithm>

#include "corpus_file.h"

namespace pqh {
namespace {

// 4-D, 24 points: eleven of a unit cube, the rest at s = 2.7e154, most in a cluster 4e-6 s across.
// The exact Q is 7.3e-172, 0 within 1e-9 s. With QR planes and the orientation rule off, the run
// ended inside on a needle facet 1.34e-9 s from the origin, whose plane put Q <= 1.34e-9 s, beyond
// verify()'s tolerance. By default the set ends as a flat set's: every point lies within 3.5e-14 s
// (1.25 eps) of a hyperplane, too thin to orient (Options::orientation_factor). With that rule off,
// the nearest facet's plane supports the points within rounding of the origin, and the answer 0 is
// certified.
TEST(ZeroClaimRegression, ZeroClaimOnANeedleFacetIsCertified) {
  const Points points = decoded("corpus/lemmas/regression-zero-claim-open-bracket.bin");
  const double s = points.cwiseAbs().maxCoeff();
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_LT(std::abs(exact.quality), 1e-9 * s) << "the premise: Q is 0 within the tolerance";
  EXPECT_EQ(quality(points, Algorithm::pqh).status, Status::not_full_dimensional) << "too thin to orient";
  expect_exact_and_certified(points, exact);
  Options engine_only;
  engine_only.orientation_factor = 0.0;
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    const Result result = quality(points, algorithm, engine_only);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_EQ(result.quality, 0.0) << to_string(algorithm);
    double highest = -INFINITY;
    for (Eigen::Index j = 0; j < points.cols(); ++j) highest = std::max(highest, result.nearest_normal.dot(points.col(j)));
    EXPECT_LT(highest, 1e-9 * s) << to_string(algorithm);
  }
  expect_exact_and_certified(points, exact, engine_only);
}

// 12 points in 4-D at s = 6.5e4, one set aside: every algorithm answers 0, certified by certify()'s
// directions within [-1.1e-10, 8.0e-11], but the facet the result names, moved out to support the
// points, lies 2.5e-4 from the origin. verify() decides the handed directions exactly too
// (nearest_normal and witness_normal) and accepts the claim on one of them.
TEST(ZeroClaimRegression, NamedFacetFarFromTheOriginIsBackedByADirection) {
  const char* file = "corpus/lemmas/regression-zero-claim-named-facet-far-from-the-origin.bin";
  const Points points = decoded(file);
  ASSERT_EQ(points.rows(), 4);
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    ASSERT_EQ(result.quality, 0.0) << to_string(algorithm) << ": the premise, a zero claim";
    ASSERT_TRUE(result.certified) << to_string(algorithm);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
  }
  expect_exact_and_certified(points, oracle::exact_quality(points));
}

}  // namespace
}  // namespace pqh
