// Tests for core/src/affine_rank.cpp: the affine rank on full, flat, duplicate and thin sets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>

#include "pqh/min_norm.h"

namespace pqh {
namespace {

// Random points in [-1, 1]^d from a fixed, printed seed.
Points random_points(int d, int n, std::uint64_t seed) {
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  return Points::NullaryExpr(d, n, [&]() { return uniform(rng); });
}

// n points c + B a with random a: an affine flat of rank B.cols() (up to rounding of c + B a).
Points flat_points(int d, int rank, int n, std::uint64_t seed) {
  const Points basis = random_points(d, rank, seed);
  const Points centre = random_points(d, 1, seed + 1);
  const Points coefficients = random_points(rank, n, seed + 2);
  Points p = basis * coefficients;
  p.colwise() += centre.col(0);
  return p;
}

// Points on the hyperplane x_0 = 0.25 of R^d, then pushed off it by +-thickness / 2.
Points slab(int d, int n, double thickness, std::uint64_t seed) {
  Points p = random_points(d, n, seed);
  for (Eigen::Index j = 0; j < n; ++j) p(0, j) = 0.25 + ((j % 2 == 0) ? 0.5 : -0.5) * thickness;
  return p;
}

TEST(AffineRank, FullDimensionalRandomSets) {
  for (int d = 2; d <= 8; ++d) {
    EXPECT_EQ(affine_rank(random_points(d, 3 * d, 100 + static_cast<std::uint64_t>(d))), d);
  }
}

TEST(AffineRank, SimplexHasFullRankAndOneFewerPointDoesNot) {
  const Points simplex = random_points(6, 7, 11);
  EXPECT_EQ(affine_rank(simplex), 6);
  EXPECT_EQ(affine_rank(simplex.leftCols(6)), 5);
  EXPECT_EQ(affine_rank(simplex.leftCols(2)), 1);
}

TEST(AffineRank, FlatSetsIn6D) {
  EXPECT_EQ(affine_rank(flat_points(6, 2, 50, 21)), 2);
  EXPECT_EQ(affine_rank(flat_points(6, 4, 50, 31)), 4);
  EXPECT_EQ(affine_rank(flat_points(8, 1, 20, 41)), 1);
}

TEST(AffineRank, DuplicatesAndSinglePointsHaveRankZero) {
  EXPECT_EQ(affine_rank(Points::Constant(6, 1, 0.3)), 0);
  EXPECT_EQ(affine_rank(Points::Constant(6, 40, 0.3)), 0);
  EXPECT_EQ(affine_rank(Points::Zero(3, 5)), 0);
}

TEST(AffineRank, DuplicatedFlatKeepsItsRank) {
  Points p(6, 100);
  const Points flat = flat_points(6, 3, 10, 51);
  for (Eigen::Index j = 0; j < p.cols(); ++j) p.col(j) = flat.col(j % 10);
  EXPECT_EQ(affine_rank(p), 3);
}

TEST(AffineRank, ThinSlabOnBothSidesOfTheThreshold) {
  // 1e-13 at scale 1 is about 1800 ulps of 0.25, real extent far above the rounding threshold
  // 16 * max(n, d) * u * s (3.6e-14 for n = 20), so the slab counts as full-dimensional.
  EXPECT_EQ(affine_rank(slab(6, 20, 1e-13, 61)), 6);
  // 1e-16 is a few ulps, indistinguishable from rounding: the slab is flat.
  EXPECT_EQ(affine_rank(slab(6, 20, 1e-16, 61)), 5);
  // The option moves the threshold: a factor of 1e4 makes 1e-13 look like rounding.
  AffineRankOptions coarse;
  coarse.rounding_factor = 1e4;
  EXPECT_EQ(affine_rank(slab(6, 20, 1e-13, 61), coarse), 5);
}

TEST(AffineRank, ScaleInvariantFromTinyToHuge) {
  const Points full = random_points(6, 30, 71);
  const Points flat = flat_points(6, 2, 30, 81);
  for (double scale : {1e-300, 1e-150, 1.0, 1e150, 1e300}) {
    EXPECT_EQ(affine_rank(full * scale), 6) << scale;
    EXPECT_EQ(affine_rank(flat * scale), 2) << scale;
  }
}

TEST(AffineRank, ManyPointsAcrossSeveralBlocks) {
  // More points than one QR block (1024 rows), so the fold of triangles is exercised.
  EXPECT_EQ(affine_rank(flat_points(6, 5, 3000, 91)), 5);
  EXPECT_EQ(affine_rank(random_points(6, 3000, 92)), 6);
}

TEST(AffineRank, InvalidPointsGiveMinusOne) {
  Points p = Points::Ones(3, 4);
  p(2, 3) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(affine_rank(p), -1);
  EXPECT_EQ(affine_rank(Points(3, 0)), -1);
}

}  // namespace
}  // namespace pqh
