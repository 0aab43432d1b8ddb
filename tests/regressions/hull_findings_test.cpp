// Findings about the hull the engine builds (check_hull() failures whose answers were right),
// one test per fix, each on its named file in corpus/quality_diff/.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"
#include "pqh/check_hull.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"

namespace pqh {
namespace {

// Found by quality_diff (session 4's 30-minute campaign; "thin-facet-fold-3" in
// corpus/open-findings/): quickhull's full hull had point 7 1.07e-9 beyond facet 24, at a check
// tolerance of 1.02e-9, and in no outside set. The point had been dropped as within an earlier
// facet's thickness; the facets that replaced that one tilted past it. Points dropped within a
// facet's thickness are now kept as its coplanar points and placed again when it is replaced
// (Engine::partition_visible, as qhull's coplanar sets).
TEST(HullRegression, CoplanarPointIsPlacedAgainWhenItsFacetIsReplaced) {
  expect_valid_hulls("corpus/quality_diff/regression-coplanar-point-beyond-later-facet.bin");
}

// Found by quality_diff (a 60 s run in session 4, then "zero claim without a certificate 2", then
// "thin-facet-fold-7" in corpus/open-findings/): 6-D, s = 1.2e103, five points near the origin.
// Point 11 lay 1.19e96 (1e-7 s) beyond facet 2 at a tolerance of 1.4e91, in no outside set: a
// point of a visible facet's set beyond no new facet, but beyond a facet across the horizon that
// the apex lay above within its thickness (so not visible). Such a point now goes to that facet's
// outside set (Engine::partition_visible, as qhull's qh_findbesthorizon).
TEST(HullRegression, PointBeyondAFacetAcrossTheHorizonIsKept) {
  expect_valid_hulls("corpus/quality_diff/regression-point-beyond-horizon-facet.bin");
}

// Found by quality_diff (60 s runs in session 5, -seeds 17001, 17021, 17031, and session 6's
// campaign; "needle-lost-point{,-2,-3}" and "campaign6-hull-{6,8}" in corpus/open-findings/):
// a cluster far below the facets' resolution next to far points. An expansion absorbed facets
// the apex lay below (within their thickness), and a vertex of theirs that no horizon ridge kept
// ended 0.17 to 0.5 beyond a new facet (tolerance 7e-4 to 0.08), in no outside set. The apex of
// such an expansion was set aside (Engine::loses_a_vertex, session 7), so each file's hull kept
// its vertices. Since session 8 the needle facets' planes are refined (hull/refined_plane.h): their
// thicknesses fall to about eps, the rule never fires on these files, and the hull keeps every
// point, none set aside.
TEST(HullRegression, AbsorbedVertexIsNotLost) {
  for (const std::string suffix : {"", "-2", "-3", "-4", "-5"}) {
    const std::string file = "corpus/quality_diff/regression-absorbed-vertex-sticks-out" + suffix + ".bin";
    expect_valid_hulls(file);
    EXPECT_TRUE(quality(decoded(file), Algorithm::quickhull).skipped_points.empty()) << file;
  }
}

// Found by quality_diff (session 4's campaign, "thin-facet-fold-4", and session 6's,
// "campaign6-hull-{1,2,5}" in corpus/open-findings/): a point kept as coplanar with a thick facet
// (1.5e-10 above one of thickness 1e-4, in 3-D) lay far beyond a neighbour of that facet (0.158 at
// a tolerance of 4e-4), and no expansion tested it since it was in no outside set. Before the run
// ends, each coplanar point now walks to the facets it lies above (Engine::rescue_coplanar) and
// joins the outside set of one it lies beyond.
TEST(HullRegression, CoplanarPointBeyondANeighbourIsRescued) {
  for (const std::string suffix : {"", "-2", "-3", "-4"}) {
    expect_valid_hulls("corpus/quality_diff/regression-coplanar-point-beyond-neighbour" + suffix + ".bin");
  }
}

// Found by quality_diff (sessions 4 to 6: 60 s runs, campaigns and the gate's smoke; the
// "thin-facet-fold-{1,2,5,6}", "hull-fold-9" and "campaign6-hull-{3,4,7,9}" files of
// corpus/open-findings/): ridges concave by 1.04 to 3.6 times
// check_hull()'s tolerance, or a vertex that far beyond a facet, in 3-D to 6-D sets; every answer
// was right. An apex within a horizon facet's thickness but above it, near the ridge, made a dent
// that the lever amplified past the new facet's thickness, and only a dent beyond that thickness
// absorbed the facet. A dent beyond eps now absorbs a facet the apex lies above
// (absorb_for_convexity), as exact QuickHull would find it visible.
TEST(HullRegression, DentBeyondEpsAbsorbsAFacetTheApexLiesAbove) {
  for (const std::string suffix : {"", "-2", "-3", "-4", "-5", "-6", "-7", "-8", "-9"}) {
    expect_valid_hulls("corpus/quality_diff/regression-dent" + suffix + ".bin");
  }
}

// Since session 11 check_hull() takes the facet simplex's true thinnest height, and at its
// default tolerance (8 eps (1 + lever / h)) it no longer sees most of the folds above on session
// 6's core: only dent-4 still fails there. At half that tolerance session 6's core (`0b7c451`
// with today's check_hull.cpp) fails each of these five and today's passes them, each at a
// quarter too, so the eps dent rule stays tested.
TEST(HullRegression, DentRuleKeepsTheseHullsWithinHalfTheCheckTolerance) {
  CheckHullOptions strict;
  strict.tolerance_factor = 4.0;
  for (const std::string suffix : {"-2", "-4", "-6", "-7", "-9"}) {
    const std::string file = "corpus/quality_diff/regression-dent" + suffix + ".bin";
    expect_hulls_pass(file, decoded(file), strict);
  }
}

// Found by session 7's campaign (lemmas, -seed=22002), on the first version of the eps dent rule:
// a shifted 6-D cross-polytope (s = 0.58) and a 4-D set. An absorption at eps led to a set-aside
// apex, the hull lacked that point, and the answer became 0 with a bound of twice the exact Q
// (0.0088, 1.5e-2 s). expand() now finds such an expansion again with absorption at the
// thickness alone, so no point is set aside and the answer is exact.
TEST(HullRegression, DentRuleThatWouldSetAPointAsideFallsBack) {
  for (const std::string suffix : {"", "-2"}) {
    const std::string file = "corpus/lemmas/regression-dent-sets-a-point-aside" + suffix + ".bin";
    const Points points = decoded(file);
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      EXPECT_TRUE(quality(points, algorithm).skipped_points.empty()) << file << " " << to_string(algorithm);
    }
    expect_valid_hulls(file);
  }
}

// Found by lemmas (session 9's campaign, -seed=27002; "campaign9-set-aside{,-2}" in
// corpus/open-findings/): shifted 6-D cross-polytopes of 12 points, every coordinate k/12 - 1/12
// rounded. The apex lay 1.1e-16 below, or exactly on, the facets beyond ridges whose new facets
// were refined 1.2e-5 thin, and their certified planes showed dents of 1e-12 at a thickness of
// 5e-14. No facet beyond lay above the apex, so two or three apexes were set aside: pqh answered
// 0.0762 against the exact 0.0567 (bound 0.052), and every algorithm 0 against 0.0157 (bound
// 0.031). Such a dent now absorbs a facet the apex lies within eps of (absorb_for_convexity).
TEST(HullRegression, DentAbsorbsAFacetTheApexLiesWithinEpsOf) {
  for (const std::string suffix : {"", "-2"}) {
    const std::string file = "corpus/lemmas/regression-coplanar-dent" + suffix + ".bin";
    const Points points = decoded(file);
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_GT(exact.quality, 1e-9 * points.cwiseAbs().maxCoeff()) << file << ": the premise, Q beyond the 1e-9 s band";
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
      EXPECT_TRUE(quality(points, algorithm).skipped_points.empty()) << file << " " << to_string(algorithm);
    }
    expect_valid_hulls(file);
  }
}

}  // namespace
}  // namespace pqh
