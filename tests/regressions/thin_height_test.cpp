// Findings that were check_hull()'s own: its tolerance took the smallest |R_kk| of the vertex
// order a facet lists for the simplex's thinnest height, which that overstates.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"

namespace pqh {
namespace {

// Found by quality_diff (sessions 9 and 10: campaigns and 60 s runs; "campaign9-ridge-fold",
// "session9-coplanar-point-beyond-facet", "session10-coplanar-point-beyond-facet" and
// "campaign10-fold-{1..5}" in corpus/open-findings/): 5-D and 6-D sets whose hulls each had a
// point or far vertex 1.003 to 3.1 times check_hull()'s tolerance beyond a facet (1.8e-12 to
// 1.2e-10), in no outside set. Every answer was exact and certified. With the true thinnest
// height, each lies within the tolerance.
TEST(HullRegression, FoldWithinTheThinnestHeightIsRounding) {
  for (const std::string name :
       {"coplanar-point", "coplanar-point-2", "ridge-fold", "fold", "fold-2", "fold-3", "fold-4", "fold-5"}) {
    expect_valid_hulls("corpus/quality_diff/regression-thin-height-" + name + ".bin");
  }
}

}  // namespace
}  // namespace pqh
