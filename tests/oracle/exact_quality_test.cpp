// Tests for oracle/src/exact_quality.cpp: analytic cases as exact strings, and agreement of both
// branches (inside and outside) with a brute-force exact enumeration on tiny sets.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "pqh/objects.h"
#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

// The vertices of [-1/2, 1/2]^d, shifted by `shift` along the first axis.
Points cube_vertices(int d, double shift = 0.0) {
  const int n = 1 << d;
  Points points(d, n);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < d; ++k) points(k, j) = ((j >> k) & 1) ? 0.5 : -0.5;
    points(0, j) += shift;
  }
  return points;
}

// rbox's diamond: +-1/2 on each axis.
Points diamond(int d) {
  Points points = Points::Zero(d, 2 * d);
  for (int k = 0; k < d; ++k) {
    points(k, 2 * k) = 0.5;
    points(k, 2 * k + 1) = -0.5;
  }
  return points;
}

TEST(ExactQuality, CubeIsOneQuarter) {
  const ExactResult r = exact_quality(cube_vertices(6));
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.sign, 1);
  EXPECT_EQ(r.squared_distance, "1/4");
  EXPECT_EQ(r.quality, 0.5);
  EXPECT_TRUE(r.force_closure);
  EXPECT_EQ(r.nearest_facet.size(), 6U);
  EXPECT_EQ(r.affine_dimension, 6);
}

TEST(ExactQuality, DiamondIsOneTwentyFourth) {
  const ExactResult r = exact_quality(diamond(6));
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.sign, 1);
  EXPECT_EQ(r.squared_distance, "1/24");
  EXPECT_EQ(r.quality, std::sqrt(1.0 / 24.0));  // here the double rounding happens to be exact
}

TEST(ExactQuality, CubeShiftedByFiveHalvesIsMinusTwo) {
  const ExactResult r = exact_quality(cube_vertices(6, 2.5));
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.sign, -1);
  EXPECT_EQ(r.squared_distance, "4");
  EXPECT_EQ(r.quality, -2.0);
  EXPECT_FALSE(r.force_closure);
  ASSERT_FALSE(r.support.empty());
  double weight_sum = 0.0;
  for (const double w : r.support_weights) weight_sum += w;
  EXPECT_NEAR(weight_sum, 1.0, 1e-15);  // exact weights, each rounded once
  for (const std::int32_t j : r.support) EXPECT_EQ(cube_vertices(6, 2.5)(0, j), 2.0);
}

TEST(ExactQuality, OriginOnAFacetIsZero) {
  const ExactResult r = exact_quality(cube_vertices(6, 0.5));
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.sign, 0);
  EXPECT_EQ(r.squared_distance, "0");
  EXPECT_EQ(r.quality, 0.0);
  EXPECT_FALSE(r.force_closure);
  const Points points = cube_vertices(6, 0.5);
  for (const std::int32_t j : r.nearest_facet) EXPECT_EQ(points(0, j), 0.0);
}

// "near-origin-on-facet": the facet x = -+2^-60 just beyond or just short of the origin.
TEST(ExactQuality, OriginOneTinyStepFromAFacetIsDecidedExactly) {
  const double step = std::ldexp(1.0, -60);
  for (const int side : {1, -1}) {
    Points points = cube_vertices(6, 0.5);
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      if (points(0, j) == 0.0) points(0, j) = -side * step;
    }
    const ExactResult r = exact_quality(points);
    SCOPED_TRACE(side);
    EXPECT_EQ(r.sign, side);
    EXPECT_EQ(r.squared_distance, "1/1329227995784915872903807060280344576");  // 2^-120
    EXPECT_EQ(r.quality, side * step);
  }
}

TEST(ExactQuality, FlatSetThroughTheOriginIsZero) {
  Points points = Points::Zero(6, 32);
  points.topRows(5) = cube_vertices(5);
  const ExactResult r = exact_quality(points);
  EXPECT_EQ(r.status, Status::not_full_dimensional);
  EXPECT_EQ(r.affine_dimension, 5);
  EXPECT_EQ(r.sign, 0);
  EXPECT_EQ(r.squared_distance, "0");
  EXPECT_FALSE(r.force_closure);
}

TEST(ExactQuality, FlatSetBesideTheOriginIsMinusItsDistance) {
  Points points = Points::Constant(6, 32, 0.75);
  points.topRows(5) = cube_vertices(5);
  const ExactResult r = exact_quality(points);
  EXPECT_EQ(r.status, Status::not_full_dimensional);
  EXPECT_EQ(r.sign, -1);
  EXPECT_EQ(r.squared_distance, "9/16");
  EXPECT_EQ(r.quality, -0.75);
}

TEST(ExactQuality, SinglePointAndSegment) {
  Points point(3, 1);
  point << 3, 4, 0;
  EXPECT_EQ(exact_quality(point).squared_distance, "25");
  Points segment(2, 2);
  segment << -1, 3,  //
      1, 1;
  const ExactResult r = exact_quality(segment);
  EXPECT_EQ(r.sign, -1);
  EXPECT_EQ(r.squared_distance, "1");
}

// A tetrahedron whose incentre is the origin: the corner x, y, z >= 0, x/2 + y + z <= 1 has
// inradius r with 1 - 5r/2 = 3r/2 (the slanted face's normal (1/2, 1, 1) has length 3/2), so
// r = 1/4; shifted by -(1/4, 1/4, 1/4).
TEST(ExactQuality, SimplexWithHandComputedInradius) {
  Points tetrahedron(3, 4);
  tetrahedron << -0.25, 1.75, -0.25, -0.25,  //
      -0.25, -0.25, 0.75, -0.25,             //
      -0.25, -0.25, -0.25, 0.75;
  const ExactResult r = exact_quality(tetrahedron);
  EXPECT_EQ(r.sign, 1);
  EXPECT_EQ(r.squared_distance, "1/16");
  EXPECT_EQ(r.quality, 0.25);
  // The 3-4-5 triangle shifted so that its incentre (1, 1) is the origin: inradius 1.
  Points triangle(2, 3);
  triangle << -1, 3, -1,  //
      -1, -1, 2;
  EXPECT_EQ(exact_quality(triangle).squared_distance, "1");
}

// The corner simplex x_i >= -1, sum x_i <= 1: Q^2 = min(1, 1/d) = 1/d, an irrational Q.
TEST(ExactQuality, IrrationalQualityIsTheNearestDouble) {
  for (int d = 2; d <= 8; ++d) {
    Points simplex = Points::Constant(d, d + 1, -1.0);
    for (int i = 0; i < d; ++i) simplex(i, i + 1) = d;
    const ExactResult r = exact_quality(simplex);
    SCOPED_TRACE(d);
    EXPECT_EQ(r.squared_distance, "1/" + std::to_string(d));
    const mpq_class low(mpq_class(r.quality) - mpq_class(std::nextafter(r.quality, 0.0)));
    // |Q - quality| < ulp/2: (quality - ulp/2)^2 < 1/d < (quality + ulp/2)^2.
    const mpq_class q(r.quality);
    const mpq_class half_ulp = low / 2;
    EXPECT_LT((q - half_ulp) * (q - half_ulp), mpq_class(1, static_cast<unsigned>(d)));
    EXPECT_GT((q + half_ulp) * (q + half_ulp), mpq_class(1, static_cast<unsigned>(d)));
  }
}

TEST(ExactQuality, HugeAndTinyScalesStayExact) {
  const ExactResult huge = exact_quality(std::ldexp(1.0, 400) * cube_vertices(6));
  EXPECT_EQ(huge.quality, std::ldexp(1.0, 399));
  EXPECT_EQ(mpq_class(huge.squared_distance), mpq_class(mpz_class(1) << 798));
  const ExactResult tiny = exact_quality(std::ldexp(1.0, -600) * cube_vertices(6, 2.5));
  EXPECT_EQ(tiny.quality, -std::ldexp(1.0, -599));
  EXPECT_EQ(mpq_class(tiny.squared_distance), mpq_class(mpz_class(1), mpz_class(1) << 1198));
}

TEST(ExactQuality, DuplicatesAreHarmless) {
  Points points(2, 6);
  points << -1, -1, 1, 1, 0.5, 0.5,  //
      -1, 1, -1, 1, 0.5, 0.5;
  const ExactResult r = exact_quality(points);
  EXPECT_EQ(r.sign, 1);
  EXPECT_EQ(r.squared_distance, "1");
}

TEST(ExactQuality, RejectsBadInputWithAStatus) {
  Points nan = Points::Zero(3, 4);
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(exact_quality(nan).status, Status::invalid_input);
  Points infinite = Points::Zero(3, 4);
  infinite(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(exact_quality(infinite).status, Status::invalid_input);
  EXPECT_EQ(exact_quality(Points::Zero(1, 4)).status, Status::invalid_input);
  EXPECT_EQ(exact_quality(Points::Zero(9, 12)).status, Status::invalid_input);
  EXPECT_EQ(exact_quality(Points::Zero(3, 0)).status, Status::invalid_input);
  EXPECT_FALSE(exact_quality(nan).message.empty());
}

TEST(ExactQuality, GraspWrenchSetsAreDecided) {
  // The benchmark's bar grasps: near-degenerate by construction (every contact's edges span a
  // 2-flat up to rounding). The answer must be consistent across the two branches' certificates.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const WrenchResult wrenches = build_wrenches(sample_grasp(Object::bar, 4, 8, 0.5, seed));
    ASSERT_TRUE(wrenches.outcome.is_ok());
    const ExactResult r = exact_quality(wrenches.wrenches);
    ASSERT_EQ(r.status, Status::ok) << r.message;
    EXPECT_NE(r.sign, 0);
    EXPECT_EQ(r.force_closure, r.sign > 0);
    EXPECT_EQ(r.sign > 0, !r.nearest_facet.empty());
    EXPECT_EQ(r.sign < 0, !r.support.empty());
  }
}

// ---- Brute force: independent exact enumeration in mpq (no code shared with the oracle). ----

using Vector = std::vector<mpq_class>;

// Solves a x = b by Gaussian elimination; false when singular.
bool solve(std::vector<Vector> a, Vector b, Vector& x) {
  const std::size_t m = b.size();
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t pivot = c;
    while (pivot < m && a[pivot][c] == 0) ++pivot;
    if (pivot == m) return false;
    std::swap(a[pivot], a[c]);
    std::swap(b[pivot], b[c]);
    for (std::size_t r = 0; r < m; ++r) {
      if (r == c || a[r][c] == 0) continue;
      const mpq_class f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < m; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  x.resize(m);
  for (std::size_t i = 0; i < m; ++i) x[i] = b[i] / a[i][i];
  return true;
}

mpq_class dot(const Vector& a, const Vector& b) {
  mpq_class s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// A non-zero normal of the hyperplane through `face` (d points), or false if they are dependent:
// fix one coordinate of the normal to 1 and solve for the others, trying each coordinate.
bool normal_through(const std::vector<Vector>& face, Vector& normal) {
  const std::size_t d = face[0].size();
  for (std::size_t fixed = 0; fixed < d; ++fixed) {
    std::vector<Vector> a;
    Vector b;
    for (std::size_t i = 1; i < face.size(); ++i) {
      Vector row;
      for (std::size_t k = 0; k < d; ++k) {
        if (k != fixed) row.push_back(face[i][k] - face[0][k]);
      }
      a.push_back(row);
      b.push_back(-(face[i][fixed] - face[0][fixed]));
    }
    Vector rest;
    if (!solve(a, b, rest)) continue;
    normal.clear();
    for (std::size_t k = 0, r = 0; k < d; ++k) normal.push_back(k == fixed ? mpq_class(1) : rest[r++]);
    return true;
  }
  return false;
}

struct BruteForce {
  int sign{0};
  mpq_class squared;
};

BruteForce brute_force(const Points& points) {
  const auto d = static_cast<std::size_t>(points.rows());
  const auto n = static_cast<std::size_t>(points.cols());
  std::vector<Vector> p(n, Vector(d));
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < d; ++k) p[j][k] = mpq_class(points(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)));
  }
  // The min-norm point lies in the relative interior of a simplex of points, where it is that
  // simplex's affine min-norm point with non-negative weights.
  bool found = false;
  BruteForce result;
  bool full = false;
  for (unsigned mask = 1; mask < (1U << n); ++mask) {
    std::vector<std::size_t> s;
    for (std::size_t j = 0; j < n; ++j) {
      if (mask & (1U << j)) s.push_back(j);
    }
    if (s.size() > d + 1) continue;
    const std::size_t m = s.size();
    std::vector<Vector> a(m, Vector(m));
    Vector b(m, 0);
    for (std::size_t j = 0; j < m; ++j) a[0][j] = 1;
    b[0] = 1;
    for (std::size_t i = 1; i < m; ++i) {
      Vector difference(d);
      for (std::size_t k = 0; k < d; ++k) difference[k] = p[s[i]][k] - p[s[0]][k];
      for (std::size_t j = 0; j < m; ++j) a[i][j] = dot(difference, p[s[j]]);
    }
    Vector lambda;
    if (!solve(a, b, lambda)) continue;
    if (m == d + 1) full = true;
    bool feasible = true;
    for (const mpq_class& l : lambda) feasible = feasible && l >= 0;
    if (!feasible) continue;
    Vector y(d, 0);
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = 0; k < d; ++k) y[k] += lambda[i] * p[s[i]][k];
    }
    const mpq_class norm = dot(y, y);
    if (!found || norm < result.squared) result.squared = norm;
    found = true;
  }
  if (!full || result.squared > 0) {
    result.sign = result.squared > 0 ? -1 : 0;
    return result;
  }
  // The origin is in the full-dimensional hull: every supporting hyperplane through d points
  // holds a facet, and Q^2 is the least squared offset among them.
  bool any = false;
  for (unsigned mask = 1; mask < (1U << n); ++mask) {
    std::vector<Vector> face;
    for (std::size_t j = 0; j < n; ++j) {
      if (mask & (1U << j)) face.push_back(p[j]);
    }
    if (face.size() != d) continue;
    Vector normal;
    if (!normal_through(face, normal)) continue;
    const mpq_class offset = dot(normal, face[0]);
    bool below = true;
    bool above = true;
    for (const Vector& q : p) {
      const mpq_class value = dot(normal, q) - offset;
      below = below && value <= 0;
      above = above && value >= 0;
    }
    if (!below && !above) continue;
    if (offset == 0) return {0, 0};
    const mpq_class squared = offset * offset / dot(normal, normal);
    if (!any || squared < result.squared) result.squared = squared;
    any = true;
  }
  result.sign = 1;
  return result;
}

// Tiny sets, d + 2 (and d + 3) points: grid coordinates (many exact degeneracies: duplicates,
// coplanar points, the origin on facets) and full-mantissa coordinates (the float filters' work).
TEST(ExactQuality, AgreesWithBruteForceOnTinySets) {
  int inside = 0;
  int outside = 0;
  int zero = 0;
  for (int d = 2; d <= 4; ++d) {
    for (int extra = 2; extra <= 3; ++extra) {
      for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        Random random(seed * 1000 + static_cast<std::uint64_t>(d * 10 + extra));
        const bool grid = seed % 2 == 0;
        const double shift = seed % 3 == 0 ? 0.6 : 0.0;
        Points points(d, d + extra);
        for (Eigen::Index i = 0; i < points.size(); ++i) {
          points.data()[i] = grid ? std::floor(random.uniform(-2.0, 3.0)) / 2 : random.uniform(-1.0, 1.0);
        }
        points.row(0).array() += shift;
        SCOPED_TRACE("d " + std::to_string(d) + " n " + std::to_string(d + extra) + " seed " + std::to_string(seed));
        const BruteForce expected = brute_force(points);
        const ExactResult r = exact_quality(points);
        ASSERT_TRUE(r.status == Status::ok || r.status == Status::not_full_dimensional) << r.message;
        EXPECT_EQ(r.sign, expected.sign);
        EXPECT_EQ(r.squared_distance, expected.squared.get_str());
        (r.sign > 0 ? inside : r.sign < 0 ? outside : zero) += 1;
      }
    }
  }
  // Both branches and the boundary are exercised.
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
  EXPECT_GT(zero, 5);
}

}  // namespace
}  // namespace pqh::oracle
