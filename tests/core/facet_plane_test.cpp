// White-box tests of a facet's hyperplane (core/src/hull/refined_plane.h, exact_plane.cpp): the tilt
// each plane claims is checked against the exact normal, computed here in rationals.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "hull/exact_plane.h"
#include "hull/refined_plane.h"

namespace pqh::hull {
namespace {

// sin^2 of the angle between n and the exact normal n* (cofactors of the edges, by Gaussian
// elimination in rationals). A unit n within `tilt` of +-n*/|n*| has sin <= tilt.
mpq_class determinant(std::vector<std::vector<mpq_class>> a) {
  const std::size_t m = a.size();
  mpq_class det = 1;
  for (std::size_t k = 0; k < m; ++k) {
    std::size_t pivot = k;
    while (pivot < m && a[pivot][k] == 0) ++pivot;
    if (pivot == m) return 0;
    if (pivot != k) std::swap(a[pivot], a[k]), det = -det;
    det *= a[k][k];
    for (std::size_t r = k + 1; r < m; ++r) {
      const mpq_class f = a[r][k] / a[k][k];
      for (std::size_t c = k; c < m; ++c) a[r][c] -= f * a[k][c];
    }
  }
  return det;
}

template <int D>
double sin2_from_exact(const std::array<Vector<D>, D>& v, const Vector<D>& normal, int* sign = nullptr) {
  mpq_class dot = 0, n2 = 0, exact2 = 0;
  for (int i = 0; i < D; ++i) {
    std::vector<std::vector<mpq_class>> minor;
    for (int c = 1; c < D; ++c) {
      std::vector<mpq_class> row;
      for (int r = 0; r < D; ++r) {
        if (r != i) row.push_back(mpq_class(v[c][r]) - mpq_class(v[0][r]));
      }
      minor.push_back(row);
    }
    const mpq_class component = (i % 2 ? -1 : 1) * determinant(minor);
    dot += component * mpq_class(normal[i]);
    n2 += mpq_class(normal[i]) * mpq_class(normal[i]);
    exact2 += component * component;
  }
  if (sign != nullptr) *sign = sgn(dot);  // against the cofactors, not just up to sign
  const mpq_class sin2 = 1 - dot * dot / (n2 * exact2);
  return sin2.get_d();
}

// A 4-D simplex on two pairs of near-duplicate points, 1e-14 apart at unit scale: its edge matrix
// has a condition of about 1e14, beyond double-double refinement (which needs cond d u < 1e-2), and
// its QR normal tilts by far more than its rounding. The plane then comes from the exact normal, and
// its tilt claim holds.
TEST(FacetPlane, TwoNearDuplicatePairsGetTheExactNormal) {
  const std::uint32_t seed = 20261221;
  std::printf("seed %u\n", seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int exact_planes = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Vector<4>, 4> v{};
    for (int r = 0; r < 4; ++r) {
      v[0][r] = unit(random);
      v[2][r] = unit(random);
    }
    for (int r = 0; r < 4; ++r) {
      v[1][r] = v[0][r] + 1e-14 * unit(random);
      v[3][r] = v[2][r] + 1e-14 * unit(random);
    }
    std::array<const double*, 4> corners{};
    for (int i = 0; i < 4; ++i) corners[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)].data();
    const Vector<4> interior{};
    const Plane<4> qr = plane_through<4>(corners, interior.data());
    Plane<4> refined = qr;
    const bool refinable = refine_thin_plane<4>(corners, interior.data(), refined);
    const Plane<4> plane = facet_plane<4>(corners, interior.data(), 1e3, true);
    ASSERT_GT(plane.tilt, 0.0) << "trial " << trial;
    EXPECT_LE(sin2_from_exact<4>(v, plane.normal), plane.tilt * plane.tilt) << "trial " << trial;
    EXPECT_LT(plane.tilt, 64 * 0x1p-53) << "trial " << trial;
    if (!refinable) {
      ++exact_planes;
      // The premise: the QR normal is off by far more than the exact plane's tilt.
      EXPECT_GT(sin2_from_exact<4>(v, qr.normal), 1e6 * plane.tilt * plane.tilt) << "trial " << trial;
    }
  }
  EXPECT_GT(exact_planes, 25) << "most such simplices are beyond refinement";
}

// exact_unit_normal on random simplices in every dimension and over 950 binary orders of magnitude:
// the claimed tilt holds in rationals, and a simplex with a repeated vertex is refused.
TEST(FacetPlane, ExactNormalHoldsItsTiltInEveryDimension) {
  const std::uint32_t seed = 7;
  std::printf("seed %u\n", seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto check = [&](auto dimension) {
    constexpr int D = decltype(dimension)::value;
    for (int trial = 0; trial < 20; ++trial) {
      std::array<Vector<D>, D> v{};
      const double scale = std::ldexp(1.0, static_cast<int>(trial * 50) - 500);  // 2^-500 .. 2^450
      for (auto& vertex : v) {
        for (double& x : vertex) x = scale * unit(random);
      }
      std::array<const double*, D> corners{};
      for (int i = 0; i < D; ++i) corners[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)].data();
      Vector<D> normal{};
      double tilt = 0.0;
      ASSERT_TRUE(exact_unit_normal(corners.data(), D, normal.data(), tilt)) << D << " " << trial;
      double length2 = 0.0;
      for (double x : normal) length2 += x * x;
      EXPECT_NEAR(std::sqrt(length2), 1.0, 1e-15);
      EXPECT_LE(sin2_from_exact<D>(v, normal), tilt * tilt) << D << " " << trial;
      // The last vertex on the first: the edges are dependent, exactly.
      v[D - 1] = v[0];
      EXPECT_FALSE(exact_unit_normal(corners.data(), D, normal.data(), tilt)) << D << " " << trial;
    }
  };
  check(std::integral_constant<int, 2>{});
  check(std::integral_constant<int, 3>{});
  check(std::integral_constant<int, 4>{});
  check(std::integral_constant<int, 6>{});
  check(std::integral_constant<int, 8>{});
}

// The elimination's pivoting: simplices whose edge matrix has a zero column (all vertices share a
// coordinate: the normal is that axis, and the elimination must take a later column) or a zero
// leading entry (the first edge flat in coordinate 0: a row swap), with each coordinate at its own
// binary order of magnitude (2^-600 .. 2^600). The normal holds its tilt and points along the
// cofactors of the edges, whatever columns and rows were swapped.
TEST(FacetPlane, ExactNormalPivotsOnZeroColumnsAndRows) {
  const std::uint32_t seed = 11;
  std::printf("seed %u\n", seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> binade(-600, 600);
  const auto check = [&](auto dimension) {
    constexpr int D = decltype(dimension)::value;
    std::uniform_int_distribution<int> coordinate(0, D - 1);
    for (int trial = 0; trial < 30; ++trial) {
      std::array<double, D> scale{};
      for (double& x : scale) x = std::ldexp(1.0, binade(random));
      std::array<Vector<D>, D> v{};
      for (auto& vertex : v) {
        for (int r = 0; r < D; ++r) vertex[static_cast<std::size_t>(r)] = scale[static_cast<std::size_t>(r)] * unit(random);
      }
      const int shared = coordinate(random);
      if (trial % 3 == 0) {
        for (auto& vertex : v) vertex[static_cast<std::size_t>(shared)] = v[0][static_cast<std::size_t>(shared)];
      } else if (trial % 3 == 1) {
        v[1][0] = v[0][0];
      } else if (D > 2) {  // both: a zero column and a zero leading entry (in 2-D, one vertex twice)
        for (auto& vertex : v) vertex[static_cast<std::size_t>(shared)] = v[0][static_cast<std::size_t>(shared)];
        v[1][0] = v[0][0];
      }
      std::array<const double*, D> corners{};
      for (int i = 0; i < D; ++i) corners[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)].data();
      Vector<D> normal{};
      double tilt = 0.0;
      ASSERT_TRUE(exact_unit_normal(corners.data(), D, normal.data(), tilt)) << D << " " << trial;
      int sign = 0;
      EXPECT_LE(sin2_from_exact<D>(v, normal, &sign), tilt * tilt) << D << " " << trial;
      EXPECT_EQ(sign, 1) << D << " " << trial;
      if (trial % 3 == 0 || (trial % 3 == 2 && D > 2)) {
        EXPECT_EQ(std::abs(normal[static_cast<std::size_t>(shared)]), 1.0) << D << " " << trial;
      }
    }
  };
  check(std::integral_constant<int, 2>{});
  check(std::integral_constant<int, 3>{});
  check(std::integral_constant<int, 5>{});
  check(std::integral_constant<int, 6>{});
  check(std::integral_constant<int, 8>{});
}

}  // namespace
}  // namespace pqh::hull
