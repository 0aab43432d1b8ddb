// Inputs that pin check_hull()'s own tolerance: it takes the simplex's thinnest height, not the
// smallest |R_kk| of the vertex order a facet lists, which overstates that height.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"

namespace pqh {
namespace {

// 5-D and 6-D sets whose hulls each have a point or far vertex 1.003 to 3.1 times the tolerance
// taken from the listed order's smallest |R_kk| beyond a facet (1.8e-12 to 1.2e-10), in no outside
// set. Every answer is exact and certified. With the true thinnest height, each lies within the
// tolerance.
TEST(HullRegression, FoldWithinTheThinnestHeightIsRounding) {
  for (const std::string name :
       {"coplanar-point", "coplanar-point-2", "ridge-fold", "fold", "fold-2", "fold-3", "fold-4", "fold-5"}) {
    expect_valid_hulls("corpus/quality_diff/regression-thin-height-" + name + ".bin");
  }
}

}  // namespace
}  // namespace pqh
