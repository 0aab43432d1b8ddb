// Inputs where rounding folds a cone without a dent the tests next to each ridge can see.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"
#include "pqh/certify.h"

namespace pqh {
namespace {

// 4-D, a nudged cube, s = 36, exact Q 18.4752086123205. The apex lies 1.34e-10 above three facets
// and at height exactly 0.0 over a fourth; the new facet over that one's ridge is nearly degenerate
// and the fourth's far vertex ends 1.13e-3 beyond it if the dent test there is skipped as if the apex
// were below the beyond facet, where exact convexity holds. In pqh and pqh-heap the inscribed-ball
// bound then falls from 18.475208612 to 18.475020677 (1.88e-4, at an error bound of 1.75e-9). The
// test is skipped only when the apex is below by more than eps (absorb_for_convexity, expand.h).
TEST(HullRegression, ApexOnTheBeyondFacetIsDentTested) {
  for (const std::string name : {"", "-2"}) {
    expect_ball_bound_never_decreases("corpus/lemmas/regression-apex-on-the-beyond-facet" + name + ".bin");
  }
}

// 6-D, 20 points, s = 0.553: an apex 3.2e-12 above its facet, in a sheet of facets within 5e-12 of
// it, builds a facet that a vertex two ridges away lies 3.77e-11 beyond (tolerance 2.26e-11, the
// facet's thickness 1.93e-11), in no outside set; in the second file 3.92e-11 (1.06 times the
// tolerance). Every ridge is convex within its thickness. When the apex lies within thickness of a
// facet of the visible region or beyond it, each new facet is tested against every vertex of the
// horizon and of the facets beyond it.
TEST(HullRegression, ConeIsTestedTwoRidgesAway) {
  for (const std::string name : {"", "-2"}) {
    expect_valid_hulls("corpus/quality_diff/regression-fold-two-ridges-away" + name + ".bin");
  }
}

// 6-D, 20 points, s = 1.106: quickhull's last apex, point 18, sees three needle facets, and a search
// for visible facets that stops at the three it lies 2.9e-12 above within their thickness (4.2e-12
// to 1.1e-11) never reaches the facets beyond them that it is above by more than their thickness:
// the final hull has 18, a vertex, 3.04e-12 beyond facet 15 (thickness 1e-12, check tolerance
// 1.6e-12) and above 35 more facets (exactly too). A facet the apex lies above beyond eps bridges the
// search to a facet across it that the apex sees beyond thickness (Engine::bridges, expand.h).
TEST(HullRegression, CoplanarFacetBridgesToVisibleOnes) {
  expect_valid_hulls("corpus/quality_diff/regression-coplanar-facet-bridges-visible.bin");
}

// 6-D sets with many near coplanarities. In the first (24 points, s = 1.88, origin outside) an apex
// lies 1e-13 above a belt of facets (eps 1e-14, within their thickness) and 0.0129 beyond a facet
// behind it; a search that bridged one coplanar facet stopped at the belt, and the cone left the
// apex 0.0129 beyond that facet in every hull-building algorithm. In the other two (24 points,
// s = 0.0234, exact Q 4.707e-6; 23 points, exact Q 3.879) the search stopped short in the same way,
// the horizon it found was dented, and the apex, which the origin needs, was set aside: the first
// answered 0, uncertified, in quickhull, pqh and pqh-heap; the second was certified only by coning
// the dent (Options::cone_dents) in a rerun. A chain of facets the apex lies above by more than eps
// bridges the search (Engine::bridges, expand.h); in the last two nothing is set aside or coned.
TEST(HullRegression, CoplanarBeltBridgesToAHiddenVisibleFacet) {
  expect_valid_hulls("corpus/quality_diff/regression-coplanar-belt-hides-a-visible-facet.bin");
  for (const char* file : {"corpus/quality_diff/regression-coplanar-belt-answer-zero.bin",
                           "corpus/lemmas/regression-coplanar-belt-essential-apex.bin"}) {
    expect_valid_hulls(file);
    const Points points = decoded(file);
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const Result result = quality(points, algorithm);
      EXPECT_TRUE(result.skipped_points.empty()) << file << " " << to_string(algorithm);
      EXPECT_TRUE(result.coned_dents.empty()) << file << " " << to_string(algorithm);
    }
  }
}

// Sets whose apex lies on the planes of a belt of facets (h = 0, or within their thickness below),
// which cut the facets it sees apart: a 60-wrench Minkowski grasp whose apex lay 0.00366 beyond a
// facet two belt facets away from the visible ones (the fold checked 0.00192 beyond, quickhull), a
// 6-D set of 18 points and a 4-D set of 16 that answered 0 against the exact 0.538 and 0.344
// (every algorithm, and quickhull) with the facet 0.168 and 2.9e-5 beyond one belt facet away.
// The search across the belt (Engine::beyond_the_belt) makes such a facet a second seed of the
// visible set; every hull is valid, and every algorithm exact and certified.
TEST(HullRegression, BeltTheApexLiesOnHidesAVisibleFacet) {
  const Points grasp = grasp_wrenches("corpus/grasp_diff/regression-belt-the-apex-lies-on-hides-a-visible-facet.bin");
  ASSERT_EQ(grasp.cols(), 60) << "the premise: the Minkowski set of 60 wrenches";
  const oracle::ExactResult exact = oracle::exact_quality(grasp);
  ASSERT_EQ(exact.status, Status::ok);
  expect_hulls_pass("grasp", grasp);
  expect_exact_and_certified(grasp, exact);
  // Wider belts: grasps of 88 and more wrenches whose apex lies 1.2e-4 to 1.9e-3 beyond a facet three or
  // four belt facets away (kBeltDepth = 4 crosses them).
  for (const char* file : {"corpus/grasp_diff/regression-belt-three-facets-wide-1.bin",
                           "corpus/grasp_diff/regression-belt-three-facets-wide-2.bin",
                           "corpus/grasp_diff/regression-belt-four-facets-wide.bin"}) {
    const Points wider = grasp_wrenches(file);
    ASSERT_GT(wider.cols(), 60) << file;
    expect_hulls_pass(file, wider);
  }
  for (const char* file : {"corpus/lemmas/regression-belt-hides-a-visible-facet-answer-zero.bin",
                           "corpus/quality_diff/regression-belt-hides-a-visible-facet-quickhull-zero.bin"}) {
    const Points points = decoded(file);
    ASSERT_GT(oracle::exact_quality(points).quality, 0.0) << file << ": the premise, the origin inside";
    expect_valid_hulls(file);
  }
}

// An 18-wrench grasp whose full hull (quickhull) is valid within its thickness but folded: a few
// thin facets face the origin the other way. The first test direction of the winding argument lies
// in one of their cones; another facet's proves the winding number, and quickhull's answer is
// certified like pqh's (it answered 0 against the exact 0.00429, uncertified).
TEST(HullRegression, FoldedFullHullIsProvedFromASecondTestDirection) {
  const Points grasp = grasp_wrenches("corpus/grasp_diff/regression-folded-full-hull-needs-a-second-test-direction.bin");
  ASSERT_EQ(grasp.cols(), 18);
  const Result result = quality(grasp, Algorithm::quickhull);
  const Bracket bracket = certify(grasp, result);
  EXPECT_EQ(bracket.lower_source, "surface") << bracket.refused;
  expect_hulls_pass("grasp", grasp);
  expect_exact_and_certified(grasp, oracle::exact_quality(grasp));
}

}  // namespace
}  // namespace pqh
