// Inputs that test the hull the engine builds (check_hull() must pass, not only the answer), one
// test per rule, each on its named file in corpus/quality_diff/.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"
#include "pqh/check_hull.h"
#include "pqh/objects.h"
#include "pqh/wrench.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"

namespace pqh {
namespace {

// A 4-contact, 32-edge bar grasp (mu 0.5) of pqh bench --only fig6: every algorithm certified and
// in agreement, and every hull valid. Each contact's wrenches lie on an ellipse in a 2-flat.
void expect_bar_grasp_certified(std::uint64_t seed) {
  const WrenchResult wrenches = build_wrenches(sample_grasp(Object::bar, 4, 32, 0.5, seed));
  ASSERT_TRUE(wrenches.outcome.is_ok()) << wrenches.outcome.message;
  const Points& points = wrenches.wrenches;
  const double s = points.cwiseAbs().maxCoeff();
  const Result reference = quality(points, Algorithm::pqh_heap);
  ASSERT_TRUE(reference.certified) << "pqh-heap, seed " << seed;
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    Options options;
    options.keep_hull = true;
    const Result result = quality(points, algorithm, options);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_TRUE(result.certified) << to_string(algorithm) << ": [" << result.lower_bound << ", " << result.upper_bound << "]";
    EXPECT_NEAR(result.quality, reference.quality, 1e-9 * s) << to_string(algorithm);
    if (algorithm != Algorithm::pqh_fast) {
      const HullCheck hull = check_hull(points, result, options);
      EXPECT_TRUE(hull.ok()) << to_string(algorithm) << ": " << hull.summary();
    }
  }
}

// fig6's grasp #23: an apex coplanar with facets beyond the horizon pinches the visible region (a
// sub-ridge shared by four new facets). Absorbing the coplanar facets repairs it; setting every
// pinched apex aside instead sets two points aside in quickhull and leaves it uncertified, with a
// bracket [0.000839, 0.000940] around the others' answer.
TEST(HullRegression, PinchedHorizonOnABarGraspIsRepairedByAbsorption) { expect_bar_grasp_certified(7794174933476485990ULL); }

// fig6's grasp #16: new facets with apexes within 1e-7 s of their ridges' affine hulls, coplanar
// with the facets beyond. Absorbing those facets (degenerate_height_factor) keeps quickhull
// certified; building the flat facets instead, it answers 0 against the others' 0.0195, uncertified.
TEST(HullRegression, DegenerateFacetsOnABarGraspAreAbsorbed) { expect_bar_grasp_certified(7234659255825393233ULL); }

// Dropping a point as within a facet's thickness loses it once the facets that replace that one tilt
// past it: quickhull's full hull would have point 7 1.07e-9 beyond facet 24, at a check tolerance of
// 1.02e-9, and in no outside set. Points within a facet's thickness are kept as its coplanar points
// and placed again when it is replaced (Engine::partition_visible, as qhull's coplanar sets).
TEST(HullRegression, CoplanarPointIsPlacedAgainWhenItsFacetIsReplaced) {
  expect_valid_hulls("corpus/quality_diff/regression-coplanar-point-beyond-later-facet.bin");
}

// 6-D, s = 1.2e103, five points near the origin. Point 11, of a visible facet's outside set, lies
// beyond no new facet, but 1.19e96 (1e-7 s) beyond facet 2 across the horizon (tolerance 1.4e91),
// which the apex lies above within its thickness (so not visible). Such a point goes to that facet's
// outside set (Engine::partition_visible, as qhull's qh_findbesthorizon).
TEST(HullRegression, PointBeyondAFacetAcrossTheHorizonIsKept) {
  expect_valid_hulls("corpus/quality_diff/regression-point-beyond-horizon-facet.bin");
}

// A cluster far below the facets' resolution next to far points. With QR planes, an expansion absorbs
// facets the apex lies below (within their thickness), and a vertex of theirs that no horizon ridge
// keeps ends 0.17 to 0.5 beyond a new facet (tolerance 7e-4 to 0.08), in no outside set; the apex of
// such an expansion is set aside (Engine::loses_a_vertex). With the needle facets' planes refined
// (hull/refined_plane.h) their thicknesses fall to about eps, the rule does not fire on these files,
// and the hull keeps every point, none set aside.
TEST(HullRegression, AbsorbedVertexIsNotLost) {
  for (const std::string suffix : {"", "-2", "-3", "-4", "-5"}) {
    const std::string file = "corpus/quality_diff/regression-absorbed-vertex-sticks-out" + suffix + ".bin";
    expect_valid_hulls(file);
    EXPECT_TRUE(quality(decoded(file), Algorithm::quickhull).skipped_points.empty()) << file;
  }
}

// A point kept as coplanar with a thick facet (1.5e-10 above one of thickness 1e-4, in 3-D) lies far
// beyond a neighbour of that facet (0.158 at a tolerance of 4e-4), and no expansion tests it since it
// is in no outside set. Before the run ends, each coplanar point walks to the facets it lies above
// (Engine::rescue_coplanar) and joins the outside set of one it lies beyond.
TEST(HullRegression, CoplanarPointBeyondANeighbourIsRescued) {
  for (const std::string suffix : {"", "-2", "-3", "-4"}) {
    expect_valid_hulls("corpus/quality_diff/regression-coplanar-point-beyond-neighbour" + suffix + ".bin");
  }
}

// 3-D to 6-D sets where an apex within a horizon facet's thickness but above it, near the ridge,
// makes a dent that the lever amplifies past the new facet's thickness: ridges concave by 1.04 to 3.6
// times check_hull()'s tolerance, or a vertex that far beyond a facet, every answer right. Absorbing
// only at a dent beyond that thickness leaves them; a dent beyond eps absorbs a facet the apex lies
// above (absorb_for_convexity), as exact QuickHull would find it visible.
TEST(HullRegression, DentBeyondEpsAbsorbsAFacetTheApexLiesAbove) {
  for (const std::string suffix : {"", "-2", "-3", "-4", "-5", "-6", "-7", "-8", "-9"}) {
    expect_valid_hulls("corpus/quality_diff/regression-dent" + suffix + ".bin");
  }
}

// check_hull() takes the facet simplex's true thinnest height, and at its default tolerance
// (8 eps (1 + lever / h)) an engine without the eps dent rule passes most of the files above: only
// dent-4 fails. At half that tolerance it fails each of these five, while the engine with the rule
// passes them, each at a quarter too, so the eps dent rule stays tested.
TEST(HullRegression, DentRuleKeepsTheseHullsWithinHalfTheCheckTolerance) {
  CheckHullOptions strict;
  strict.tolerance_factor = 4.0;
  for (const std::string suffix : {"-2", "-4", "-6", "-7", "-9"}) {
    const std::string file = "corpus/quality_diff/regression-dent" + suffix + ".bin";
    expect_hulls_pass(file, decoded(file), strict);
  }
}

// A shifted 6-D cross-polytope (s = 0.58) and a 4-D set where an absorption at eps ends in a
// set-aside apex: the hull lacks that point and the answer becomes 0 with a bound of twice the exact
// Q (0.0088, 1.5e-2 s). expand() finds such an expansion again with absorption at the thickness
// alone, so no point is set aside and the answer is exact.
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

// Shifted 6-D cross-polytopes of 12 points, every coordinate k/12 - 1/12 rounded. The apex lies
// 1.1e-16 below, or exactly on, the facets beyond ridges whose new facets are refined 1.2e-5 thin,
// and their certified planes show dents of 1e-12 at a thickness of 5e-14. No facet beyond lies above
// the apex, so without this rule two or three apexes are set aside: pqh answers 0.0762 against the
// exact 0.0567 (bound 0.052), and every algorithm 0 against 0.0157 (bound 0.031). Such a dent absorbs
// a facet the apex lies within eps of (absorb_for_convexity).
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
