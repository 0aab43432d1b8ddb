// Findings where rounding folded a cone without a dent the tests next to each ridge could see.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"

namespace pqh {
namespace {

// Found by lemmas (session 11's 30-minute campaign, -seed=33002, and a 60 s run, -seed=34002;
// "lemmas-campaign11-ball-bound-decreases{,-2}"; 4-D, a nudged cube, s = 36, exact Q 18.4752086123205):
// in pqh and pqh-heap the inscribed-ball bound fell from 18.475208612 to 18.475020677 (1.88e-4, at
// an error bound of 1.75e-9). The apex lay 1.34e-10 above three facets and at height exactly 0.0
// over a fourth; the new facet over that one's ridge was nearly degenerate and the fourth's far
// vertex ended 1.13e-3 beyond it. The dent test there was skipped as if the apex were below the
// beyond facet, where exact convexity holds; it is skipped now only when the apex is below by more
// than eps (absorb_for_convexity, expand.h).
TEST(HullRegression, ApexOnTheBeyondFacetIsDentTested) {
  for (const std::string name : {"", "-2"}) {
    expect_ball_bound_never_decreases("corpus/lemmas/regression-apex-on-the-beyond-facet" + name + ".bin");
  }
}

// Found by quality_diff (session 9's campaign, "campaign9-ridge-fold-2", 6-D, 20 points, s = 0.553;
// session 11's campaign, "campaign11-fold"): an apex 3.2e-12 above its facet, in a sheet of facets
// within 5e-12 of it, built a facet that a vertex two ridges away lay 3.77e-11 beyond (tolerance
// 2.26e-11, the facet's thickness 1.93e-11), in no outside set; in the second file 3.92e-11 (1.06
// times the tolerance). Every ridge was convex within its thickness. When the apex lies within
// thickness of a facet of the visible region or beyond it, each new facet is now tested against
// every vertex of the horizon and of the facets beyond it.
TEST(HullRegression, ConeIsTestedTwoRidgesAway) {
  for (const std::string name : {"", "-2"}) {
    expect_valid_hulls("corpus/quality_diff/regression-fold-two-ridges-away" + name + ".bin");
  }
}

// Found by quality_diff (session 12's second campaign, "campaign12-point-beyond-facet", 6-D, 20
// points, s = 1.106): quickhull's last apex, point 18, saw three needle facets, and the search for
// visible facets stopped at three it lay 2.9e-12 above within their thickness (4.2e-12 to 1.1e-11).
// Beyond them lay facets it was above by more than their thickness, never reached: the final hull
// had 18, a vertex, 3.04e-12 beyond facet 15 (thickness 1e-12, check tolerance 1.6e-12) and above
// 35 more facets (exactly too). A facet the apex lies above beyond eps now bridges the search to a
// facet across it that the apex sees beyond thickness (Engine::bridges, expand.h).
TEST(HullRegression, CoplanarFacetBridgesToVisibleOnes) {
  expect_valid_hulls("corpus/quality_diff/regression-coplanar-facet-bridges-visible.bin");
}

}  // namespace
}  // namespace pqh
