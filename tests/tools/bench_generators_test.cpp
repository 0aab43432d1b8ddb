// Tests for tools/bench/generators.cpp: every input is a pure function of its seed.
#include <gtest/gtest.h>

#include <set>

#include "bench.h"
#include "pqh/objects.h"
#include "pqh/wrench.h"

namespace pqh::bench {
namespace {

constexpr std::uint64_t kSeed = 20240613;

TEST(CaseSeed, IsAPureFunctionOfItsArguments) {
  EXPECT_EQ(case_seed(1, "fig3/n=10000", 4), case_seed(1, "fig3/n=10000", 4));
}

TEST(CaseSeed, DiffersAcrossIndicesExperimentsAndBases) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t base : {1u, 2u}) {
    for (const char* experiment : {"fig3/n=10000", "fig5/n=10000", "fig6/k=32"}) {
      for (int index = 0; index < 100; ++index) seeds.insert(case_seed(base, experiment, index));
    }
  }
  EXPECT_EQ(seeds.size(), 600u);
}

TEST(CubePoints, AreDeterministicInTheSeedAndInsideTheCube) {
  const Points a = cube_points(6, 1000, kSeed);
  const Points b = cube_points(6, 1000, kSeed);
  ASSERT_EQ(a.rows(), 6);
  ASSERT_EQ(a.cols(), 1000);
  EXPECT_EQ(a, b);
  EXPECT_LT(a.maxCoeff(), 0.5);
  EXPECT_GE(a.minCoeff(), -0.5);
  EXPECT_NE(a, cube_points(6, 1000, kSeed + 1));
}

TEST(CubePoints, FillTheCubeSoTheOriginIsInside) {
  // Every orthant holds some of 10,000 points (64 orthants, about 156 each), so the hull contains 0.
  const Points points = cube_points(6, 10000, kSeed);
  std::set<int> orthants;
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    int orthant = 0;
    for (int i = 0; i < 6; ++i) orthant |= (points(i, j) > 0.0 ? 1 : 0) << i;
    orthants.insert(orthant);
  }
  EXPECT_EQ(orthants.size(), 64u);
}

TEST(ShiftedCubePoints, AreTheCubeMovedByOneVectorWithinTheHalfWidth) {
  constexpr double kHalfWidth = 0.56;
  const Points cube = cube_points(6, 500, kSeed);
  const Points shifted = shifted_cube_points(6, 500, kHalfWidth, kSeed);
  EXPECT_EQ(shifted, shifted_cube_points(6, 500, kHalfWidth, kSeed));
  const Eigen::VectorXd shift = shifted.col(0) - cube.col(0);
  EXPECT_LE(shift.cwiseAbs().maxCoeff(), kHalfWidth);
  // The same vector for every point, up to the rounding of one addition.
  constexpr double kAdditionRounding = 1e-15;
  for (Eigen::Index j = 0; j < cube.cols(); ++j) {
    EXPECT_LE((shifted.col(j) - cube.col(j) - shift).cwiseAbs().maxCoeff(), kAdditionRounding) << "point " << j;
  }
}

TEST(ShiftedCubePoints, PutTheOriginOutsideForSomeSeedsAndInsideForOthers) {
  // Inside needs every |shift_i| < 0.5; with half-width 0.5612 that holds for about half the seeds.
  int inside = 0;
  constexpr int kSeeds = 200;
  for (int s = 0; s < kSeeds; ++s) {
    const Points cube = cube_points(6, 1, static_cast<std::uint64_t>(s));
    const Points shifted = shifted_cube_points(6, 1, 0.5612, static_cast<std::uint64_t>(s));
    inside += (shifted - cube).cwiseAbs().maxCoeff() < 0.5 ? 1 : 0;
  }
  EXPECT_GT(inside, kSeeds / 4);
  EXPECT_LT(inside, 3 * kSeeds / 4);
}

TEST(BarGraspPoints, AreTheWrenchesOfThePaperBarGrasp) {
  const Points points = bar_grasp_points(4, 32, 0.5, kSeed);
  ASSERT_EQ(points.rows(), 6);
  ASSERT_EQ(points.cols(), 4 * 32);
  const WrenchResult expected = build_wrenches(sample_grasp(Object::bar, 4, 32, 0.5, kSeed));
  ASSERT_TRUE(expected.outcome.is_ok());
  EXPECT_EQ(points, expected.wrenches);
  EXPECT_NE(points, bar_grasp_points(4, 32, 0.5, kSeed + 1));
}

TEST(BarGraspPoints, AreEmptyForARefusedGrasp) { EXPECT_EQ(bar_grasp_points(4, 2, 0.5, kSeed).size(), 0); }

}  // namespace
}  // namespace pqh::bench
