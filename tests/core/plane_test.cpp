// White-box tests of the hull's hyperplane through d points (core/src/hull/geometry.h): the
// conditioning numbers its thickness reads.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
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
  return plane_through<D>(corners, far.data());
}

// qr_height, the smallest |R_kk| in the order given, is never below the simplex's thinnest height
// (vertex i's least-squares distance from the affine hull of the others), in any order; past a
// segment it can be far above it, which is why the thickness depends on the build order.
template <int D>
void expect_qr_height_bounds_the_thinnest_height(unsigned seed) {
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
      EXPECT_GE(plane.qr_height, expected * (1.0 - 1e-9)) << "seed " << seed << " trial " << trial;
      overstated += plane.qr_height > 1.01 * expected;
    } while (std::next_permutation(order.begin(), order.end()));
  }
  if (D > 2) {
    EXPECT_GT(overstated, 0) << "seed " << seed;
  }
}

TEST(PlaneThrough, QrHeightBoundsTheThinnestHeightInEveryVertexOrder) {
  expect_qr_height_bounds_the_thinnest_height<2>(1401);
  expect_qr_height_bounds_the_thinnest_height<3>(1402);
  expect_qr_height_bounds_the_thinnest_height<4>(1403);
  expect_qr_height_bounds_the_thinnest_height<5>(1404);
  expect_qr_height_bounds_the_thinnest_height<6>(1405);
}

}  // namespace
}  // namespace pqh::hull
