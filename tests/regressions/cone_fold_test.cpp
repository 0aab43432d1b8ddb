// Inputs where rounding folds a cone without a dent the tests next to each ridge can see.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"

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

}  // namespace
}  // namespace pqh
