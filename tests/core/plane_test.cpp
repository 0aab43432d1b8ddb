// White-box tests of the hull's hyperplane through d points (core/src/hull/geometry.h): the
// conditioning numbers its error bounds read.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "hull/geometry.h"

namespace pqh::hull {
namespace {

// Vertex i's distance from the affine hull of the others, by least squares (independent of the QR).
template <int D>
double height_by_least_squares(const std::array<Vector<D>, D>& v, int i) {
  Eigen::MatrixXd edges(D, D - 2);
  const int base = i == 0 ? 1 : 0;
  int c = 0;
  for (int j = 0; j < D; ++j) {
    if (j == i || j == base) continue;
    for (int r = 0; r < D; ++r) edges(r, c) = v[j][r] - v[base][r];
    ++c;
  }
  Eigen::VectorXd target(D);
  for (int r = 0; r < D; ++r) target(r) = v[i][r] - v[base][r];
  if (D == 2) return target.norm();
  const Eigen::VectorXd fit = edges.colPivHouseholderQr().solve(target);
  return (target - edges * fit).norm();
}

template <int D>
Plane<D> plane_of(const std::array<Vector<D>, D>& v, const std::array<int, D>& order) {
  std::array<const double*, D> corners{};
  for (int i = 0; i < D; ++i) corners[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])].data();
  const Vector<D> far{};  // the origin orients the plane; its side does not matter here
  return plane_through<D>(corners, far.data(), true);
}

template <int D>
void expect_thinnest_height_of_random_simplices(unsigned seed) {
  std::printf("seed %u (d = %d)\n", seed, D);
  std::mt19937_64 rng(seed);
  int overstated = 0;  // orders whose smallest |R_kk| exceeds the thinnest height by 1%
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Vector<D>, D> v{};
    // Anisotropic simplices: one direction squashed by up to 1e-6, so the heights differ.
    const double squash = std::pow(10.0, -6.0 * (trial % 7) / 6.0);
    for (auto& p : v) {
      for (int r = 0; r < D; ++r) p[static_cast<std::size_t>(r)] = normal(rng) * (r == 0 ? squash : 1.0);
    }
    double expected = INFINITY;
    for (int i = 0; i < D; ++i) expected = std::min(expected, height_by_least_squares<D>(v, i));
    std::array<int, D> order{};
    for (int i = 0; i < D; ++i) order[static_cast<std::size_t>(i)] = i;
    do {
      const Plane<D> plane = plane_of<D>(v, order);
      ASSERT_NEAR(plane.min_height, expected, 1e-9 * expected) << "seed " << seed << " trial " << trial;
      EXPECT_GE(plane.qr_height, plane.min_height * (1.0 - 1e-12)) << "seed " << seed << " trial " << trial;
      EXPECT_LE(plane.height_floor, plane.min_height) << "seed " << seed << " trial " << trial;
      EXPECT_GT(plane.height_floor, 0.0) << "seed " << seed << " trial " << trial;
      overstated += plane.qr_height > 1.01 * plane.min_height;
    } while (std::next_permutation(order.begin(), order.end()));
  }
  // The premise, past a segment: the smallest |R_kk| is not the thinnest height.
  if (D > 2) {
    EXPECT_GT(overstated, 0) << "seed " << seed;
  }
}

TEST(PlaneThrough, MinHeightIsTheThinnestHeightInEveryVertexOrder) {
  expect_thinnest_height_of_random_simplices<2>(1401);
  expect_thinnest_height_of_random_simplices<3>(1402);
  expect_thinnest_height_of_random_simplices<4>(1403);
  expect_thinnest_height_of_random_simplices<5>(1404);
  expect_thinnest_height_of_random_simplices<6>(1405);
}

// Facet [11 7 12 15] of the nudged 4-D cube (corpus/lemmas/regression-sliver-outside-ending.bin,
// divided by 16): four points within 1e-7 of a 2-flat, a simplex degenerate to rounding. Its
// thinnest height is rounding in every vertex order; the smallest |R_kk| is not: 2.1e-8 in one
// order. The engine's build order had put that facet's offset error at 1.8e-5 (in its units, the
// points over 32) where the order it lists its vertices in gave 245; the offset itself moves from
// 0.758 to 0.839 between orders.
TEST(PlaneThrough, ThinnestHeightOfASliverDoesNotDependOnTheOrder) {
  const std::array<Vector<4>, 4> v{{
      {0x1.fffffffffffe5p-3, 0x1.4000006800000p-1, 0x1.3fffff87ffff9p-1, 0x1.ffffffbffffffp-3},
      {-0x1.c000000000003p+0, 0x1.3fffffe7fffffp-1, 0x1.40000007ffffdp-1, 0x1.ffffffc000007p-3},
      {-0x1.c000000000003p+0, 0x1.3fffffe7fffffp-1, 0x1.40000007ffffdp-1, -0x1.c0000007fffffp+0},
      {-0x1.c000003fffffep+0, 0x1.3fffffe800001p-1, 0x1.40000007ffffdp-1, 0x1.fffffdc000003p-3},
  }};
  std::array<int, 4> order{0, 1, 2, 3};
  double largest_qr = 0.0;
  do {
    const Plane<4> plane = plane_of<4>(v, order);
    EXPECT_LT(plane.min_height, 1e-14) << order[0] << order[1] << order[2] << order[3];
    EXPECT_LE(plane.height_floor, plane.min_height) << order[0] << order[1] << order[2] << order[3];
    largest_qr = std::max(largest_qr, plane.qr_height);
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_GT(largest_qr, 1e-9) << "the premise: min |R_kk| depends on the order";
}

// RidgeSweep (refit_nearest()'s subsets of a cloud) against plane_through on the same vertices:
// one ridge of D - 1 points and many apexes, random and nearly flat (apexes 1e-12 off the ridge's
// span, a ridge with two points 1e-13 apart), every normal the same bits and every plane that
// plane_through calls flat (qr_height 0: an apex on a vertex) refused.
template <int D>
void expect_sweep_is_plane_through(unsigned seed) {
  std::printf("seed %u (d = %d)\n", seed, D);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  int compared = 0, refused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::array<Vector<D>, D> ridge{};
    for (auto& p : ridge) {
      for (double& x : p) x = normal(rng);
    }
    if (trial % 4 == 3 && D > 2) {
      for (int r = 0; r < D; ++r) ridge[1][static_cast<std::size_t>(r)] = ridge[0][static_cast<std::size_t>(r)] + 1e-13 * normal(rng);
    }
    std::array<const double*, D> corners{};
    for (int i = 0; i + 1 < D; ++i) corners[static_cast<std::size_t>(i)] = ridge[static_cast<std::size_t>(i)].data();
    Vector<D> interior{};
    for (double& x : interior) x = normal(rng);
    RidgeSweep<D> sweep;
    sweep.fix(corners);
    for (int a = 0; a < 30; ++a) {
      Vector<D> apex{};
      if (a == 0) {
        apex = ridge[0];  // an apex on a vertex: flat
      } else {
        for (double& x : apex) x = normal(rng);
        if (a % 3 == 0) {  // 1e-12 off an affine combination of the ridge
          apex = ridge[0];
          for (int i = 1; i + 1 < D; ++i) {
            const double w = normal(rng);
            for (int r = 0; r < D; ++r) apex[static_cast<std::size_t>(r)] += w * (ridge[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)] - ridge[0][static_cast<std::size_t>(r)]);
          }
          for (double& x : apex) x += 1e-12 * normal(rng);
        }
      }
      corners[D - 1] = apex.data();
      const Plane<D> plane = plane_through<D>(corners, interior.data());
      Vector<D> swept{};
      const bool ok = sweep.normal(corners, interior.data(), swept);
      ASSERT_EQ(ok, plane.qr_height > 0.0) << trial << " " << a;
      if (!ok) {
        ++refused;
        continue;
      }
      for (int r = 0; r < D; ++r) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(swept[static_cast<std::size_t>(r)]),
                  std::bit_cast<std::uint64_t>(plane.normal[static_cast<std::size_t>(r)]))
            << trial << " " << a << " " << r;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GE(refused, 40);  // each trial's apex on a vertex
}

TEST(PlaneThrough, RidgeSweepIsPlaneThroughBitForBit) {
  expect_sweep_is_plane_through<2>(21);
  expect_sweep_is_plane_through<3>(22);
  expect_sweep_is_plane_through<4>(23);
  expect_sweep_is_plane_through<6>(24);
  expect_sweep_is_plane_through<8>(25);
}

}  // namespace
}  // namespace pqh::hull
