#pragma once
// Point sets with known qualities and a run-and-check helper shared by the core hull tests.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "pqh/check_hull.h"
#include "pqh/objects.h"
#include "pqh/quality.h"

namespace pqh::test {

inline constexpr Algorithm kEngineAlgorithms[] = {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap};

/// The 2^d vertices of [-a, a]^d, shifted by `shift` along x_0.
inline Points cube_vertices(int d, double a, double shift = 0.0) {
  const int n = 1 << d;
  Points points(d, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) points(i, j) = ((j >> i) & 1) ? a : -a;
    points(0, j) += shift;
  }
  return points;
}

/// The 2d vertices +-a e_i of the cross-polytope; its facets lie at a / sqrt(d) from the origin.
inline Points cross_polytope(int d, double a) {
  Points points = Points::Zero(d, 2 * d);
  for (int i = 0; i < d; ++i) {
    points(i, 2 * i) = a;
    points(i, 2 * i + 1) = -a;
  }
  return points;
}

/// conv{0, e_1, ..., e_d} moved so that its incentre (r, ..., r), r = 1 / (d + sqrt(d)), is the
/// origin: quality r.
inline Points corner_simplex(int d) {
  const double r = 1.0 / (d + std::sqrt(static_cast<double>(d)));
  Points points = Points::Constant(d, d + 1, -r);
  for (int i = 0; i < d; ++i) points(i, i + 1) += 1.0;
  return points;
}

/// n points uniform in [-half, half]^d plus `shift` along x_0 (rbox's cube for half = 0.5).
inline Points uniform_cube(int d, int n, std::uint64_t seed, double half = 0.5, double shift = 0.0) {
  Random random(seed);
  Points points(d, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) points(i, j) = random.uniform(-half, half);
    points(0, j) += shift;
  }
  return points;
}

/// Runs quality() with keep_hull and asserts check_hull() finds nothing wrong.
inline Result run_checked(const Points& points, Algorithm algorithm, Options options = {},
                          Observer* observer = nullptr) {
  options.keep_hull = true;
  Result result = quality(points, algorithm, options, observer);
  if (result.status == Status::ok) {
    const HullCheck check = check_hull(points, result, options);
    EXPECT_TRUE(check.ok()) << to_string(algorithm) << ": " << check.summary();
  }
  return result;
}

}  // namespace pqh::test
