// Tests for tools/peer/qhull_peer.cpp: the real qhull, driven the way grasp planners drive it.
#include <gtest/gtest.h>

#include <cmath>

#include "pqh/objects.h"
#include "qhull_peer.h"

namespace pqh {
namespace {

// qhull's facet offsets carry its own rounding (DISTround, about 1e-15 here).
constexpr double kQhullTolerance = 1e-12;

Points cube_vertices(int d, double half, double shift = 0.0) {
  Points points(d, 1 << d);
  for (int j = 0; j < (1 << d); ++j) {
    for (int i = 0; i < d; ++i) points(i, j) = ((j >> i) & 1) ? half : -half;
    points(0, j) += shift;
  }
  return points;
}

TEST(QhullPeer, CubeQualityIsTheHalfWidth) {
  for (int d : {2, 3, 4, 6}) {
    const Result result = qhull_quality(cube_vertices(d, 0.5));
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_NEAR(result.quality, 0.5, kQhullTolerance) << "d = " << d;
    EXPECT_TRUE(result.force_closure);
    EXPECT_EQ(result.algorithm, Algorithm::qhull);
    EXPECT_EQ(result.stats.points_added, 1 << d);
    EXPECT_GE(result.nearest_facet.size(), static_cast<std::size_t>(d));
  }
}

// Outside the hull qhull reports the most negative facet offset: for a cube shifted by 5/2 along x
// that is -(2.5 - 0.5) = -2, which here happens to equal the Euclidean distance.
TEST(QhullPeer, ShiftedCubeGivesTheMostNegativeOffset) {
  const Result result = qhull_quality(cube_vertices(6, 0.5, 2.5));
  ASSERT_EQ(result.status, Status::ok) << result.message;
  EXPECT_NEAR(result.quality, -2.0, kQhullTolerance);
  EXPECT_FALSE(result.force_closure);
}

TEST(QhullPeer, FlatInputPassesQhullsErrorThrough) {
  Points flat = Points::Zero(3, 10);
  Random random(5);
  for (int j = 0; j < 10; ++j) {
    flat(0, j) = random.uniform(-1, 1);
    flat(1, j) = random.uniform(-1, 1);
  }
  const Result result = qhull_quality(flat);
  EXPECT_EQ(result.status, Status::numerical_failure);
  EXPECT_EQ(result.message.rfind("qhull: QH", 0), 0u) << result.message;
}

TEST(QhullPeer, InvalidMatrixIsRefusedBeforeQhullSeesIt) {
  Points points = cube_vertices(3, 0.5);
  points(1, 1) = std::nan("");
  EXPECT_EQ(qhull_quality(points).status, Status::invalid_input);
}

TEST(QhullPeer, BarGraspRunsAndCountsFacets) {
  const WrenchResult wrenches = build_wrenches(sample_grasp(Object::bar, 4, 8, 0.5, 1));
  const Result result = qhull_quality(wrenches.wrenches);
  ASSERT_EQ(result.status, Status::ok) << result.message;
  EXPECT_GT(result.stats.hyperplanes_created, 0);
  EXPECT_LE(result.stats.points_added, 32);
}

TEST(QhullPeer, VersionIsReported) { EXPECT_FALSE(qhull_version().empty()); }

}  // namespace
}  // namespace pqh
