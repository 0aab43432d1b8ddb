// quality(): analytic cases, statuses, degenerate inputs and agreement with the qhull peer.
#include "pqh/quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hull_test_support.h"
#include "pqh/min_norm.h"
#include "qhull_peer.h"

namespace pqh {
namespace {

using test::cube_vertices;
using test::kEngineAlgorithms;
using test::run_checked;

// Analytic answers are computed by formulas of a few roundings on data of scale <= 2: 1e-12 is
// far above that and far below every distance the tests tell apart.
constexpr double kAnalyticTolerance = 1e-12;
// DESIGN.md's agreement rule with another implementation (qhull): |difference| <= 1e-9 * s.
constexpr double kAgreement = 1e-9;

class Analytic : public ::testing::TestWithParam<int> {};

TEST_P(Analytic, CubeGivesItsHalfWidth) {
  const int d = GetParam();
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = run_checked(cube_vertices(d, 0.75), algorithm);
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_NEAR(result.quality, 0.75, kAnalyticTolerance) << to_string(algorithm);
    EXPECT_TRUE(result.force_closure);
    EXPECT_EQ(result.nearest_facet.size(), static_cast<std::size_t>(d));
    EXPECT_LE(result.error_bound, 1e-10);
  }
}

TEST_P(Analytic, CrossPolytopeGivesAOverSqrtD) {
  const int d = GetParam();
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = run_checked(test::cross_polytope(d, 2.0), algorithm);
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_NEAR(result.quality, 2.0 / std::sqrt(static_cast<double>(d)), kAnalyticTolerance);
  }
}

TEST_P(Analytic, SimplexGivesItsInradius) {
  const int d = GetParam();
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = run_checked(test::corner_simplex(d), algorithm);
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_NEAR(result.quality, 1.0 / (d + std::sqrt(static_cast<double>(d))), kAnalyticTolerance);
    EXPECT_EQ(result.stats.points_added, d + 1);
  }
}

TEST_P(Analytic, ShiftedCubeGivesMinusTheGap) {
  const int d = GetParam();
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = run_checked(cube_vertices(d, 0.5, 1.25), algorithm);
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_NEAR(result.quality, -0.75, kAnalyticTolerance);
    EXPECT_FALSE(result.force_closure);
    // The projection of 0 falls inside the facet x_0 = 0.75, so Definition 4 agrees here.
    EXPECT_NEAR(result.definition4_distance, 0.75, kAnalyticTolerance);
    ASSERT_FALSE(result.witness_indices.empty());
    Eigen::VectorXd witness = Eigen::VectorXd::Zero(d);
    const Points points = cube_vertices(d, 0.5, 1.25);
    for (std::size_t i = 0; i < result.witness_indices.size(); ++i) {
      witness += result.witness_weights[i] * points.col(result.witness_indices[i]);
    }
    EXPECT_NEAR(witness.norm(), 0.75, kAnalyticTolerance);
  }
}

TEST_P(Analytic, OriginOnAFacetGivesZero) {
  const int d = GetParam();
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = run_checked(cube_vertices(d, 0.5, 0.5), algorithm);
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_EQ(result.quality, 0.0) << to_string(algorithm);
    EXPECT_FALSE(result.force_closure);
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, Analytic, ::testing::Values(2, 3, 4, 6));

// The error band around 0: a quality within error_bound of 0 is reported as 0 (on the boundary),
// one just outside the band keeps its sign. Both sides of the tolerance.
TEST(Quality, BoundaryBandIsHonest) {
  const Result inside = quality(cube_vertices(3, 0.5, 0.5 - 1e-6), Algorithm::pqh);
  EXPECT_NEAR(inside.quality, 1e-6, kAnalyticTolerance);
  EXPECT_TRUE(inside.force_closure);
  const Result outside = quality(cube_vertices(3, 0.5, 0.5 + 1e-6), Algorithm::pqh);
  EXPECT_NEAR(outside.quality, -1e-6, kAnalyticTolerance);
  EXPECT_FALSE(outside.force_closure);
  const Result tiny = quality(cube_vertices(3, 0.5, 0.5 + 1e-17), Algorithm::pqh);
  EXPECT_EQ(tiny.quality, 0.0);
  EXPECT_GE(tiny.error_bound, 1e-17);
}

TEST(Quality, QhullIsThePeersJob) {
  const Result result = quality(cube_vertices(3, 1.0), Algorithm::qhull);
  EXPECT_EQ(result.status, Status::invalid_input);
  EXPECT_NE(result.message.find("qhull_quality"), std::string::npos);
}

TEST(Quality, InvalidInputIsAStatus) {
  Points nan_point = cube_vertices(3, 1.0);
  nan_point(1, 2) = std::nan("");
  EXPECT_EQ(quality(nan_point, Algorithm::pqh).status, Status::invalid_input);
  EXPECT_EQ(quality(Points(9, 20), Algorithm::pqh).status, Status::invalid_input);
  EXPECT_EQ(quality(Points(3, 0), Algorithm::pqh).status, Status::invalid_input);
}

TEST(Quality, FlatSetContainingTheOriginGivesZero) {
  Points flat = test::uniform_cube(4, 40, 11);
  flat.row(3).setZero();  // the hyperplane x_3 = 0 through the origin
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = quality(flat, algorithm);
    EXPECT_EQ(result.status, Status::not_full_dimensional);
    EXPECT_EQ(result.quality, 0.0);
    EXPECT_FALSE(result.force_closure);
  }
}

TEST(Quality, FlatSetAwayFromTheOriginGivesMinusItsDistance) {
  Points flat = test::uniform_cube(3, 30, 12, 0.5);
  flat.row(2).setConstant(2.0);  // the plane x_2 = 2, the square's centre lies near (0, 0, 2)
  const Result result = quality(flat, Algorithm::pqh);
  EXPECT_EQ(result.status, Status::not_full_dimensional);
  EXPECT_NEAR(result.quality, -2.0, 1e-9);  // the hull of 30 points covers (0, 0) in the plane
  EXPECT_FALSE(result.witness_indices.empty());
}

TEST(Quality, FewerThanDPlusOnePointsAreFlat) {
  const Points three = test::uniform_cube(6, 3, 13);
  const Result result = quality(three, Algorithm::pqh);
  EXPECT_EQ(result.status, Status::not_full_dimensional);
  EXPECT_LT(result.quality, 0.0);
  const Result one = quality(Points::Zero(4, 1), Algorithm::pqh_heap);
  EXPECT_EQ(one.status, Status::not_full_dimensional);
  EXPECT_EQ(one.quality, 0.0);
}

TEST(Quality, DuplicatesChangeNothing) {
  const Points cube = cube_vertices(4, 0.5);
  Points triple(4, 3 * cube.cols());
  triple << cube, cube, cube;
  for (Algorithm algorithm : kEngineAlgorithms) {
    const Result result = run_checked(triple, algorithm);
    ASSERT_EQ(result.status, Status::ok);
    EXPECT_NEAR(result.quality, 0.5, kAnalyticTolerance);
  }
}

TEST(Quality, ScaleOneEPlusMinus150Works) {
  const Points base = test::uniform_cube(5, 200, 14);
  const Result reference = quality(base, Algorithm::pqh_heap);
  ASSERT_EQ(reference.status, Status::ok);
  for (double scale : {1e150, 1e-150}) {
    for (Algorithm algorithm : kEngineAlgorithms) {
      const Result result = run_checked(base * scale, algorithm);
      ASSERT_EQ(result.status, Status::ok) << scale;
      EXPECT_NEAR(result.quality / scale, reference.quality, 1e-12) << scale;
      EXPECT_GT(result.error_bound, 0.0);
    }
  }
}

// rbox 30 D6 C2,1e-13: each point with two companions within 1e-13. qhull fails on it (QH6271
// "wide merge"); the absorption rule keeps the engine's hull valid, and the answer agrees with the
// hull of the 30 centres to within the companions' radius.
TEST(Quality, NearlyAdjacentPointsLikeRboxC) {
  for (std::uint64_t seed : {21u, 22u, 23u}) {
    const Points centres = test::uniform_cube(6, 30, seed);
    Random random(seed + 1000);
    Points points(6, 90);
    for (int j = 0; j < 30; ++j) {
      points.col(3 * j) = centres.col(j);
      for (int c = 1; c <= 2; ++c) {
        for (int i = 0; i < 6; ++i) points(i, 3 * j + c) = centres(i, j) + random.uniform(-1e-13, 1e-13) / 3.0;
      }
    }
    const Result base = quality(centres, Algorithm::quickhull);
    for (Algorithm algorithm : kEngineAlgorithms) {
      const Result result = run_checked(points, algorithm);
      ASSERT_EQ(result.status, Status::ok) << "seed " << seed << ": " << result.message;
      EXPECT_NEAR(result.quality, base.quality, kAgreement) << "seed " << seed;
      EXPECT_LE(std::abs(result.quality - base.quality), result.error_bound + 1e-13) << "seed " << seed;
    }
    const Result peer = qhull_quality(points);
    if (peer.status == Status::ok) {
      EXPECT_NEAR(peer.quality, base.quality, kAgreement);
    }
  }
}

TEST(Quality, AgreesWithQhullWhereQhullSucceeds) {
  int compared = 0;
  for (std::uint64_t seed = 100; seed < 130; ++seed) {
    const int d = 2 + static_cast<int>(seed % 5);
    const Points points = test::uniform_cube(d, 150, seed, 0.5, (seed % 3 == 0) ? 0.6 : 0.0);
    const Result peer = qhull_quality(points);
    if (peer.status != Status::ok) continue;
    ++compared;
    for (Algorithm algorithm : kEngineAlgorithms) {
      const Result result = run_checked(points, algorithm);
      ASSERT_EQ(result.status, Status::ok) << "seed " << seed;
      // qhull reports the min facet offset even outside: compare the sign there, values inside.
      if (peer.quality > 0.0) {
        EXPECT_NEAR(result.quality, peer.quality, kAgreement) << "seed " << seed << " " << to_string(algorithm);
      } else {
        EXPECT_LT(result.quality, 0.0) << "seed " << seed;
        // The Euclidean distance is at least the largest facet violation qhull reports.
        EXPECT_LE(result.quality, peer.quality + kAgreement) << "seed " << seed;
      }
    }
  }
  EXPECT_GE(compared, 25);
}

}  // namespace
}  // namespace pqh
