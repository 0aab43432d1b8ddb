// Tests for fuzz/degeneracy.cpp: each mutation produces the degeneracy it is named after.
#include <gtest/gtest.h>

#include <cmath>

#include "degeneracy.h"
#include "pqh/min_norm.h"
#include "pqh/quality.h"

namespace pqh::fuzz {
namespace {

Points random_set(int d, int n, std::uint64_t seed) {
  Random random(seed);
  Points points(d, n);
  for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = random.uniform(-0.5, 0.5);
  return points;
}

TEST(Degeneracy, ScaleByPowerOfTwoIsExact) {
  const Points points = random_set(4, 12, 1);
  Points mutated = points;
  Random random(2);
  ASSERT_TRUE(mutate(mutated, Mutation::scale_by_power_of_two, random));
  const double ratio = mutated(0, 0) / points(0, 0);
  EXPECT_EQ(std::exp2(std::round(std::log2(ratio))), ratio);  // a power of two
  EXPECT_TRUE(mutated == ratio * points);
}

TEST(Degeneracy, CollapseToFlatLowersTheAffineRank) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Points points = random_set(5, 15, 10 + seed);
    Random random(seed);
    ASSERT_TRUE(mutate(points, Mutation::collapse_to_flat, random));
    EXPECT_LT(affine_rank(points), 5) << "seed " << seed;
  }
}

TEST(Degeneracy, DuplicateAndMidpointReuseExistingPoints) {
  Points points = random_set(3, 10, 3);
  Random random(4);
  ASSERT_TRUE(mutate(points, Mutation::duplicate_point, random));
  int equal_pairs = 0;
  for (Eigen::Index a = 0; a < 10; ++a) {
    for (Eigen::Index b = a + 1; b < 10; ++b) equal_pairs += points.col(a) == points.col(b);
  }
  // The copy may land on its own source (then nothing changes), so at most one pair.
  EXPECT_LE(equal_pairs, 1);
  const Points before = random_set(3, 10, 5);
  Points after = before;
  ASSERT_TRUE(mutate(after, Mutation::midpoint, random));
  EXPECT_EQ((after.array() != before.array()).colwise().any().count(), 1);
}

TEST(Degeneracy, OriginOntoFacetPutsTheOriginOnTheBoundary) {
  Points points = random_set(3, 20, 6);
  Random random(7);
  ASSERT_TRUE(mutate(points, Mutation::origin_onto_facet, random));
  const Result result = quality(points, Algorithm::quickhull);
  ASSERT_EQ(result.status, Status::ok) << result.message;
  // The translation by offset * normal is rounded, so the origin ends within rounding of the facet.
  EXPECT_LE(std::abs(result.quality), 1e-14);
}

TEST(Degeneracy, NudgeMovesOneCoordinateByOneUlp) {
  const Points before = random_set(2, 5, 8);
  Points after = before;
  Random random(9);
  ASSERT_TRUE(mutate(after, Mutation::nudge_by_ulp, random));
  int changed = 0;
  for (Eigen::Index i = 0; i < before.size(); ++i) {
    if (after.data()[i] != before.data()[i]) {
      ++changed;
      EXPECT_TRUE(after.data()[i] == std::nextafter(before.data()[i], INFINITY) ||
                  after.data()[i] == std::nextafter(before.data()[i], -INFINITY));
    }
  }
  EXPECT_EQ(changed, 1);
}

TEST(Degeneracy, RefusesWhatItCannotDo) {
  Points one = random_set(3, 1, 10);
  Random random(11);
  EXPECT_FALSE(mutate(one, Mutation::duplicate_point, random));
  EXPECT_FALSE(mutate(one, Mutation::project_onto_hyperplane, random));
  Points nan = random_set(3, 5, 12);
  nan(0, 0) = std::nan("");
  EXPECT_FALSE(mutate(nan, Mutation::scale_by_power_of_two, random));
}

}  // namespace
}  // namespace pqh::fuzz
