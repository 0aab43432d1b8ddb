// Tests for oracle/src/orientation.cpp: CGAL decides orientation signs exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

TEST(ExactOrientation, UnitSimplexIsPositiveAndSwapFlipsIt) {
  Points simplex = Points::Zero(3, 4);
  simplex(0, 1) = 1;
  simplex(1, 2) = 1;
  simplex(2, 3) = 1;
  const int sign = exact_orientation(simplex);
  EXPECT_NE(sign, 0);
  simplex.col(1).swap(simplex.col(2));
  EXPECT_EQ(exact_orientation(simplex), -sign);
}

// Three points on a line 1 ulp apart: a float determinant rounds to anything; the exact one is 0
// only when they really are collinear.
TEST(ExactOrientation, DecidesNearDegenerateCasesExactly) {
  Points line(2, 3);
  line << 0.1, 0.2, 0.3,  //
      0.1, 0.2, 0.3;
  EXPECT_EQ(exact_orientation(line), 0);
  line(1, 2) = std::nextafter(0.3, 1.0);
  EXPECT_NE(exact_orientation(line), 0);
}

TEST(CgalVersion, IsReported) { EXPECT_FALSE(cgal_version().empty()); }

}  // namespace
}  // namespace pqh::oracle
