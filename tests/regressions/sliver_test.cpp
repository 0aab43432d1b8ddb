// Inputs with slivers: facets over d points degenerate to rounding, whose hyperplanes are noise.
#include <gtest/gtest.h>

#include <cmath>

#include "corpus_file.h"

namespace pqh {
namespace {

// 4-D, 16 points, most of them vertices of a cube of side 32, some repeated, nudged by up to 2.4e-7
// (s = 38.7); the exact Q is 1.8966e-7 (4.9e-9 s), force closure owed. With QR planes the run ended
// outside, on a sliver [0 9 7 15] (two pairs of its vertices nearly parallel) whose offset of
// -4.7e-8 had the wrong sign: its plane was noise. With that sliver's plane exact
// (hull/exact_plane.cpp) the run ends inside, certified.
TEST(SliverRegression, OutsideEndingOnASliverIsCertifiedInside) {
  const Points points = decoded("corpus/lemmas/regression-sliver-outside-ending.bin");
  const double s = points.cwiseAbs().maxCoeff();
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_GT(exact.quality, 1e-9 * s) << "the premise: force closure is owed";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm) << ": " << result.message;
    EXPECT_TRUE(result.force_closure) << to_string(algorithm);
    EXPECT_LT(result.error_bound, 1e-9 * s) << to_string(algorithm) << ": a bracket inside the band";
  }
  expect_exact_and_certified(points, exact);
}

}  // namespace
}  // namespace pqh
