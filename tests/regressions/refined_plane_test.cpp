// Inputs that need thin facets' hyperplanes refined (core/src/hull/refined_plane.h). A facet whose
// simplex is thin (longest edge over thinnest height above ~1e3) that keeps its QR normal is tilted
// by about u * edge / height, with a thickness to match: up to 1e-7 s. Points that far beyond the
// exact facet would count as coplanar, and the hull would never take them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "corpus_file.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"

namespace pqh {
namespace {

// 3-D and 4-D sets, s from 7e-307 to 3e239, exact Q of 1.9e-9 s to 1.1e-8 s; with QR planes every
// algorithm answers 0 with a bound of twice Q. The hull of four files is then a simplex with a facet
// whose exact offset is -5e-9 s, with points 1.7e-8 to 3.8e-8 s beyond it inside its thickness; in
// the fifth (-2) every offset is right but a thin facet's error bound (1e-7 s) puts the lower end of
// the bracket below 0.
TEST(RefinedPlaneRegression, ThinFacetHidesNoPoint) {
  for (const char* file : {"corpus/lemmas/regression-thin-facet-hides-a-point.bin",
                           "corpus/lemmas/regression-thin-facet-hides-a-point-2.bin",
                           "corpus/lemmas/regression-thin-facet-hides-a-point-3.bin",
                           "corpus/lemmas/regression-thin-facet-hides-a-point-4.bin",
                           "corpus/quality_diff/regression-thin-facet-hides-a-point.bin"}) {
    const Points points = decoded(file);
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_GT(exact.quality, 1e-9 * points.cwiseAbs().maxCoeff()) << file << ": the premise, Q beyond the 1e-9 s band";
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
      EXPECT_TRUE(quality(points, algorithm).force_closure) << file << " " << to_string(algorithm);
    }
    expect_exact_and_certified(points, exact);
  }
}

// The exact Q is -4.4e-16 and every answer 0; with a QR plane, the thin facet the run ends on is
// 3.4e-8 from supporting the points, beyond verify()'s facet tolerance of 1.6e-8.
TEST(RefinedPlaneRegression, ZeroClaimFacetSupportsThePoints) {
  const Points points = decoded("corpus/lemmas/regression-thin-facet-zero-claim.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  expect_exact_and_certified(points, exact);
}

// 6-D sets where thin facets' tilted QR planes misjudge dents and visibility, which the dent rule
// (absorb_for_convexity) can only partly repair: ridges concave by up to 1.85 times check_hull()'s
// tolerance, points beyond a facet and in no outside set (3.8 times the tolerance in the third file,
// far more in the second), and in the second facets facing the wrong way; every answer right.
TEST(RefinedPlaneRegression, ThinFacetsMakeNoFold) {
  for (const std::string suffix : {"", "-2", "-3", "-4"}) {
    expect_valid_hulls("corpus/quality_diff/regression-refined-plane-hull" + suffix + ".bin");
  }
}

// 20 points in 3-D, a cluster 3e-9 s across and one point at s = 1.8e10. Apex 16 absorbs two needle
// facets it lies within 1e-16 of, and the new cluster facet {16, 2, 0} over one's ridge leaves vertex
// 12 of the facet beyond 0.5 beyond it, at a check tolerance of 0.017, if a ridge is tested only when
// the apex lies above the facet beyond: exact convexity excuses only a truly visible facet, so a
// ridge of an absorbed facet is tested either way.
TEST(RefinedPlaneRegression, DentAcrossAnAbsorbedFacetIsTested) {
  expect_valid_hulls("corpus/quality_diff/regression-dent-across-absorbed-facet.bin");
}

// 4-D, 16 points: a unit cube shifted by -0.375, nudged by about 1e-9, with near-duplicate vertices.
// The exact Q is 2^-30 = 1.06e-9 s. If apex 7 absorbs a facet lying 5.6e-16 above it because the new
// facet over their ridge is 1.5e-8 thin (the degenerate-facet rule), the refined new facets over the
// absorbed facet's other ridges are concave by 9.7e-8 at a thickness of 5e-14, the apex is set aside,
// and the answer is 0 with a bound of twice Q. A refined thin facet is built, not absorbed.
TEST(RefinedPlaneRegression, RefinedThinFacetIsBuilt) {
  const Points points = decoded("corpus/lemmas/regression-refined-thin-facet-is-built.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_GT(exact.quality, 1e-9 * points.cwiseAbs().maxCoeff()) << "the premise, Q beyond the 1e-9 s band";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    Options options;
    options.keep_hull = true;
    const Result result = quality(points, algorithm, options);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_TRUE(result.skipped_points.empty()) << to_string(algorithm) << " set a point aside";
    EXPECT_TRUE(result.force_closure) << to_string(algorithm);
  }
  expect_exact_and_certified(points, exact);
}

// 8 points in 3-D, a cluster 0.8 wide and one point 1.07e9 away, exact Q = 0.027 (inside 1e-9 s, so
// no decision is owed, but the algorithms must agree). The needle facet {7, 1, 2}, whose two cluster
// points lie nearly in line with the far one, has edges of cond(R) 3.6e12 from the far vertex: with
// a refinement gate of cond(R) d u < 1e-3 it would keep its QR plane (thickness 0.13 s, offset error
// 0.04 s), and quickhull would answer 0 with a bound of 8e7 (the partial hulls of pqh never build
// that facet). The gate is 1e-2, with R^-1's error bounded to match.
TEST(RefinedPlaneRegression, NeedleFacetIsRefined) {
  const Points points = decoded("corpus/quality_diff/regression-needle-facet-refined.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_GT(exact.quality, 0.0) << "the premise, the origin inside";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_TRUE(result.force_closure) << to_string(algorithm);
    EXPECT_LT(result.error_bound, 0.01 * exact.quality) << to_string(algorithm);
  }
  expect_exact_and_certified(points, exact);
}

// Two files that need both that gate and refined thin facets built (RefinedThinFacetIsBuilt): with
// both, no apex of either is set aside.
// - 5-D, 19 points, eight of them on the true nearest facet: with QR planes quickhull sets point 12
//   aside over dents of 6e-13 and answers 0.0071900 against the exact 0.0071692 (bound 0.0019), 2e-5
//   off where DESIGN.md allows 1e-9 s.
// - 6-D, 24 points: with QR planes every algorithm's hull has a vertex 7.04e-12 beyond a later facet,
//   at a check tolerance of 6.73e-12 but inside the facet's QR thickness of 1.2e-11 (a rational check
//   puts the vertex exactly that far beyond the exact hyperplane: a real fold, not rounding).
TEST(RefinedPlaneRegression, NoApexSetAsideOnCoplanarFacets) {
  const Points points = decoded("corpus/quality_diff/regression-coplanar-apex-set-aside.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  expect_exact_and_certified(points, exact);
  expect_valid_hulls("corpus/quality_diff/regression-vertex-beyond-later-facet.bin");
}

// 4-D, 16 points: a lattice {-28, 4} x {-22, 10}^2 x {-28, 4} nudged by up to 2.4e-7 (6e-9 s), with
// two pairs of near-duplicate vertices and a point on an edge; exact Q 0.088. A facet through both
// pairs has an edge matrix too ill-conditioned for double-double refinement; with its QR plane
// (thickness 2.5e-5, a fold of 0.022 at a sub-ridge) every algorithm set the lattice vertex 9 and
// its duplicate aside and answered 0, uncertified. Such a plane is exact (exact_plane.cpp).
TEST(RefinedPlaneRegression, TwoNearDuplicatePairsSetNoVertexAside) {
  const Points points = decoded("corpus/quality_diff/regression-two-near-duplicate-pairs.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_GT(exact.quality, 1e-9 * points.cwiseAbs().maxCoeff()) << "the premise, Q beyond the 1e-9 s band";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    const Result result = quality(points, algorithm);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_TRUE(result.skipped_points.empty()) << to_string(algorithm) << " set a point aside";
  }
  expect_exact_and_certified(points, exact);
  expect_valid_hulls("corpus/quality_diff/regression-two-near-duplicate-pairs.bin");
}

// 6-D sets of 20 to 24 points with exact duplicates and near-duplicates (one, a cluster of 253
// pairs within 1e-6 s at s = 3.2e10). Facets through two near-duplicate pairs kept tilted QR planes,
// and quickhull's final hull had a point beyond a facet, in no outside set, by 1.2 to 3 times
// check_hull()'s tolerance (6.79 against 2.24 in the cluster). With exact planes every hull is valid.
TEST(RefinedPlaneRegression, DuplicatesInSixDimensionsHideNoPoint) {
  expect_valid_hulls("corpus/quality_diff/regression-6d-cluster-thin-facet-hides-a-point.bin");
  for (int k = 1; k <= 6; ++k) {
    expect_valid_hulls("corpus/quality_diff/regression-6d-duplicates-thin-facet-hides-a-point-" + std::to_string(k) + ".bin");
  }
}

// 4-D, 16 points: pqh's inscribed-ball bound must not fall by more than the answer's error bound
// between two expansions, which a thin facet's offset that far off would make it do.
// 4-D, a nudged cube with a duplicate: an apex 4.2e-12 above two facets, coned over one it lies
// exactly on by the rule that absorbs a facet the apex lies within eps of (absorb_for_convexity),
// makes the bound fall by 1.9e-4 at an error bound of 1.7e-9. That rule applies only to an apex
// beyond DESIGN.md's band.
TEST(RefinedPlaneRegression, BallBoundNeverDecreases) {
  for (const char* file : {"corpus/lemmas/regression-thin-facet-ball-bound.bin",
                           "corpus/lemmas/regression-coplanar-dent-below-the-band.bin"}) {
    expect_ball_bound_never_decreases(file);
  }
}

}  // namespace
}  // namespace pqh
