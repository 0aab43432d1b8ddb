// Inputs with slivers: facets over d points degenerate to rounding, whose hyperplanes are noise.
#include <gtest/gtest.h>

#include <cmath>

#include "corpus_file.h"

namespace pqh {
namespace {

// 4-D, 16 points, most of them vertices of a cube of side 32, some repeated, nudged by up to 2.4e-7
// (s = 38.7); the exact Q is 1.8966e-7 (4.9e-9 s), force closure owed. The run ends outside, on a
// sliver [0 9 7 15] (two pairs of its vertices nearly parallel) whose offset of -4.7e-8 has the wrong
// sign, well within its own error bound (3.9e3: its plane is noise). The outside refit's U is right,
// but an outside ending adds outside_reach to the bound, so every algorithm would answer 0. Every
// facet's floor (Engine::distance_floor: the least n . v over its vertices, for a hyperplane that
// also separates it from the segment from the interior point to the origin, its own or a
// neighbour's) certifies the origin inside, and the sliver's refit gives the inside bracket. The
// lower end needs the true thinnest height too (Plane::min_height): the smallest |R_kk| of the order
// a facet is built in understates another sliver's offset error 1e7 times.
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
