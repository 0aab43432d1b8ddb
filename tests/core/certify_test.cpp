// certify(): the brackets it proves, the planted defects it must refuse, and each rounding term
// of its derivation, checked against exact rational arithmetic on inputs where dropping the term
// makes the bound lie.
#include "pqh/certify.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "pqh/quality.h"

namespace pqh {
namespace {

constexpr Algorithm kHullAlgorithms[] = {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap};
constexpr Algorithm kAlgorithms[] = {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast};

// The box [low, high]^3 with its 8 vertices and some seeded points inside.
Points box(double low, double high, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> inside(low, high);
  Points points(3, 20);
  for (int j = 0; j < 8; ++j) {
    for (int c = 0; c < 3; ++c) points(c, j) = (j >> c) & 1 ? high : low;
  }
  for (int j = 8; j < 20; ++j) {
    for (int c = 0; c < 3; ++c) points(c, j) = inside(random);
  }
  return points;
}

Points columns(std::initializer_list<std::initializer_list<double>> list) {
  Points points(static_cast<Eigen::Index>(list.begin()->size()), static_cast<Eigen::Index>(list.size()));
  Eigen::Index j = 0;
  for (const auto& column : list) {
    Eigen::Index c = 0;
    for (const double value : column) points(c++, j) = value;
    ++j;
  }
  return points;
}

// A surface from facet vertex lists: neighbours found by matching ridges, normals left to the
// caller (zero: no distance bound, which the winding argument does not need).
Surface link(int d, const std::vector<std::vector<std::int32_t>>& facets) {
  Surface surface;
  for (const auto& facet : facets) surface.vertices.insert(surface.vertices.end(), facet.begin(), facet.end());
  surface.normals.assign(surface.vertices.size(), 0.0);
  surface.neighbours.assign(surface.vertices.size(), -1);
  for (std::size_t f = 0; f < facets.size(); ++f) {
    for (int i = 0; i < d; ++i) {
      for (std::size_t g = 0; g < facets.size(); ++g) {
        int shared = 0;
        for (int a = 0; a < d; ++a) {
          if (a == i) continue;
          for (int b = 0; b < d; ++b) shared += facets[f][a] == facets[g][b] ? 1 : 0;
        }
        if (g != f && shared == d - 1) surface.neighbours[f * d + i] = static_cast<std::int32_t>(g);
      }
    }
  }
  return surface;
}

TEST(Certify, ABoxWithTheOriginInsideIsCertifiedFromTheSurface) {
  const Points points = box(-1.0, 1.0, 1);  // Q = 1 exactly
  for (const Algorithm algorithm : kAlgorithms) {
    const Result result = quality(points, algorithm);
    EXPECT_TRUE(result.certified) << to_string(algorithm);
    EXPECT_LE(result.lower_bound, 1.0) << to_string(algorithm);
    EXPECT_GE(result.upper_bound, 1.0) << to_string(algorithm);
    EXPECT_LT(result.upper_bound - result.lower_bound, 1e-14) << to_string(algorithm);
    EXPECT_EQ(certify(points, result).lower_source, "surface") << to_string(algorithm);
  }
}

TEST(Certify, AnOutsideOriginIsCertifiedFromTheWitness) {
  const Points points = box(2.0, 4.0, 2).array() - Eigen::Array<double, 3, 1>(0.0, 3.0, 3.0).replicate(1, 20);
  // The box [2, 4] x [-1, 1]^2: the nearest point is (2, 0, 0), Q = -2.
  for (const Algorithm algorithm : kAlgorithms) {
    const Result result = quality(points, algorithm);
    EXPECT_TRUE(result.certified) << to_string(algorithm);
    EXPECT_LE(result.lower_bound, -2.0) << to_string(algorithm);
    EXPECT_GE(result.upper_bound, -2.0) << to_string(algorithm);
    EXPECT_LT(result.upper_bound, 0.0) << to_string(algorithm);
    EXPECT_EQ(certify(points, result).lower_source, "witness") << to_string(algorithm);
  }
}

TEST(Certify, AFlatSetThroughTheOriginIsCertifiedZero) {
  Points points = box(-1.0, 1.0, 3);
  points.row(2).setZero();
  for (const Algorithm algorithm : kAlgorithms) {
    const Result result = quality(points, algorithm);
    EXPECT_EQ(result.status, Status::not_full_dimensional) << to_string(algorithm);
    EXPECT_TRUE(result.certified) << to_string(algorithm);
    EXPECT_EQ(result.quality, 0.0) << to_string(algorithm);
    EXPECT_LE(result.lower_bound, 0.0);
    EXPECT_GE(result.upper_bound, 0.0);
    EXPECT_LT(result.upper_bound - result.lower_bound, 1e-14) << to_string(algorithm);
  }
}

// Planted defects: each must be refused, by name, and prove nothing from the defective part.
TEST(Certify, RefusesAnOpenSurface) {
  const Points points = box(-1.0, 1.0, 4);
  for (const Algorithm algorithm : kHullAlgorithms) {
    Result result = quality(points, algorithm);
    Result open = result;
    open.surface.neighbours[0] = -1;  // the ridge opposite vertex 0 of facet 0 has no mate
    Bracket bracket = certify(points, open);
    EXPECT_NE(bracket.lower_source, "surface");
    EXPECT_NE(bracket.refused.find("does not exist"), std::string::npos) << bracket.refused;
    // A mate that does not share the ridge.
    const auto facets = static_cast<std::int32_t>(result.surface.vertices.size() / 3);
    for (std::int32_t g = 1; g < facets; ++g) {
      int shared = 0;
      for (int a = 1; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) shared += result.surface.vertices[a] == result.surface.vertices[3 * g + b] ? 1 : 0;
      }
      if (shared < 2) {
        open.surface.neighbours[0] = g;
        break;
      }
    }
    bracket = certify(points, open);
    EXPECT_NE(bracket.lower_source, "surface");
    EXPECT_NE(bracket.refused.find("is not matched"), std::string::npos) << bracket.refused;
  }
}

TEST(Certify, RefusesAFacetFoldedThroughTheOrigin) {
  // An octahedron whose top vertex is pulled below the origin: the four upper facets face the
  // origin the other way, the surface bounds a solid the origin is not in (exact Q = 0).
  const Points points = columns({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}, {0, 0, -0.5}});
  const Surface folded = link(3, {{0, 2, 5}, {2, 1, 5}, {1, 3, 5}, {3, 0, 5}, {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}});
  Result claim;
  claim.surface = folded;
  const Bracket bracket = certify(points, claim);
  EXPECT_EQ(bracket.lower, -INFINITY);
  EXPECT_NE(bracket.refused.find("folded"), std::string::npos) << bracket.refused;
  // The same facets with the top vertex above the origin enclose it.
  Points octahedron = points;
  octahedron(2, 5) = 1.0;
  EXPECT_EQ(certify(octahedron, claim).lower, 0.0) << certify(octahedron, claim).refused;
}

TEST(Certify, AFoldIsProvedFromAnotherTestDirection) {
  // A polygon around the origin that turns back once: the edge 1-2 runs from 60 to 40 degrees, so
  // the origin lies on its other side. The first edge's test direction (its vertices' sum, at 55
  // degrees: a short vertex at 0 and a long one at 60) lies in that edge's cone; the third edge's
  // (40 to 90 degrees, at 65) lies outside it, and proves the winding number 1.
  const double pi = std::acos(-1.0);
  Points points(2, 6);
  const double radius[] = {0.2, 2.0, 1.0, 1.0, 1.0, 1.0};
  const double degrees[] = {0.0, 60.0, 40.0, 90.0, 180.0, 270.0};
  for (int j = 0; j < 6; ++j) {
    points(0, j) = radius[j] * std::cos(degrees[j] * pi / 180.0);
    points(1, j) = radius[j] * std::sin(degrees[j] * pi / 180.0);
  }
  Result claim;
  claim.surface = link(2, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 0}});
  const Bracket bracket = certify(points, claim);
  EXPECT_EQ(bracket.lower, 0.0) << bracket.refused;
  EXPECT_EQ(bracket.lower_source, "surface");
  // Pulled through the origin, the same polygon winds 0 times around it: no direction proves it.
  Points outside = points;
  outside(0, 4) = 3.0, outside(1, 4) = 0.5;  // the vertex at 180 degrees moved to the right
  outside(0, 3) = 2.5, outside(1, 3) = 1.0;
  outside(0, 5) = 2.5, outside(1, 5) = -0.5;
  const Bracket refused = certify(outside, claim);
  EXPECT_EQ(refused.lower, -INFINITY);
  EXPECT_NE(refused.refused.find("folded"), std::string::npos) << refused.refused;
}

TEST(Certify, CountsAPointBeyondTheUpperBoundFacet) {
  const Points points = box(-1.0, 2.0, 5);  // faces at 1 (x, y, z = -1) and 2
  const Result result = quality(points, Algorithm::pqh_heap);
  ASSERT_TRUE(result.certified);
  ASSERT_NEAR(result.quality, 1.0, 1e-12);
  Points beyond(3, points.cols() + 1);
  beyond << points, 1.5 * result.nearest_normal;
  // The claimed facet no longer supports the points: its direction bounds Q by 1.5, not 1.
  Result claim = result;
  claim.surface = {};
  claim.witness_indices.clear();
  claim.witness_weights.clear();
  claim.witness_normal.resize(0);
  const Bracket bracket = certify(beyond, claim);
  EXPECT_GE(bracket.upper, 1.5);
  EXPECT_LT(bracket.upper, 1.5 + 1e-12);
}

TEST(Certify, RefusesAFacetInAHyperplaneThroughTheOrigin) {
  // The edge (1, 1)-(2, 2) lies on a line through the origin, which is outside the triangle.
  const Points points = columns({{1, 1}, {2, 2}, {-3, 0}});
  Result claim;
  claim.surface = link(2, {{0, 1}, {1, 2}, {2, 0}});
  const Bracket bracket = certify(points, claim);
  EXPECT_EQ(bracket.lower, -INFINITY);
  EXPECT_NE(bracket.refused.find("one hyperplane"), std::string::npos) << bracket.refused;
}

TEST(Certify, DecidesAFacetWithinRoundingOfTheOriginExactly) {
  // The edge y = 2^-60 passes that far from the origin, inside the triangle: the float filter
  // cannot tell the side, exact arithmetic can, and the origin is proved inside (Q >= 0).
  const double height = std::ldexp(1.0, -60);
  const Points points = columns({{-1, height}, {1, height}, {0, -1}});
  Result claim;
  claim.surface = link(2, {{0, 1}, {1, 2}, {2, 0}});
  const Bracket bracket = certify(points, claim);
  EXPECT_GE(bracket.exact_signs, 1);
  EXPECT_EQ(bracket.lower_source, "surface") << bracket.refused;
  EXPECT_EQ(bracket.lower, 0.0);
  // Moved to the other side of the origin, the same edge is refused.
  Points across = points;
  across(1, 0) = across(1, 1) = -height;
  EXPECT_EQ(certify(across, claim).lower, -INFINITY);
}

TEST(Certify, RefusesAWitnessWithANegativeWeight) {
  const Points points = box(2.0, 4.0, 6);
  Result result = quality(points, Algorithm::pqh_fast);
  ASSERT_FALSE(result.witness_weights.empty());
  result.witness_weights[0] = -result.witness_weights[0] - 0.5;
  const Bracket bracket = certify(points, result);
  EXPECT_EQ(bracket.lower, -INFINITY);
  EXPECT_NE(bracket.refused.find("negative"), std::string::npos) << bracket.refused;
}

// Exact rationals of doubles, for the rounding terms below.
mpq_class exact(double x) { return mpq_class(x); }

mpq_class exact_dot(const double* a, const double* b, int d) {
  mpq_class sum = 0;
  for (int c = 0; c < d; ++c) sum += exact(a[c]) * exact(b[c]);
  return sum;
}

// Q <= U must hold for the exact h = min over +-u of max_j (+-u) . p_j / |u|; points nearly
// orthogonal to u make fl(u . p) err by many ulps of h, so the bound lies without dot_error().
TEST(CertifyRounding, TheUpperEndCoversTheDotProductsRounding) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int d = 3 + trial % 4;
    Eigen::VectorXd u(d);
    for (int c = 0; c < d; ++c) u(c) = normal(random);
    u /= u.norm();
    Points points(d, 8);
    for (int j = 0; j < 8; ++j) {
      Eigen::VectorXd p(d);
      for (int c = 0; c < d; ++c) p(c) = normal(random);
      p -= (p.dot(u) - 1e-13 * normal(random)) * u;  // u . p about 1e-13, with p of length ~ 1
      points.col(j) = p;
    }
    Result claim;
    claim.nearest_normal = u;
    const double upper = certify(points, claim).upper;
    mpq_class norm2 = exact_dot(u.data(), u.data(), d);
    mpq_class high_plus = exact_dot(u.data(), points.col(0).data(), d), high_minus = -high_plus;
    for (int j = 1; j < 8; ++j) {
      const mpq_class h = exact_dot(u.data(), points.col(j).data(), d);
      if (h > high_plus) high_plus = h;
      if (-h > high_minus) high_minus = -h;
    }
    const mpq_class h = high_plus < high_minus ? high_plus : high_minus;  // Q <= h / |u|
    const mpq_class bound = exact(upper);
    const bool holds = h <= 0 ? (bound >= 0 || bound * bound * norm2 <= h * h) : (bound > 0 && bound * bound * norm2 >= h * h);
    EXPECT_TRUE(holds) << "trial " << trial << ": upper " << upper;
    ++checked;
  }
  EXPECT_EQ(checked, 400);
}

// Q >= L = -|x| for x = sum w_i p_i / sum w_i: a witness whose point nearly cancels to 0 has
// coordinates that err by many ulps of |x|, so the bound lies without the coordinate error.
TEST(CertifyRounding, TheWitnessEndCoversTheCombinationsRounding) {
  std::mt19937_64 random(8);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    const int d = 3 + trial % 4;
    const int k = d + 1;
    Points points(d, k);
    std::vector<double> weights(static_cast<std::size_t>(k));
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(d);
    for (int j = 0; j + 1 < k; ++j) {
      for (int c = 0; c < d; ++c) points(c, j) = normal(random);
      weights[static_cast<std::size_t>(j)] = weight(random);
      sum += weights[static_cast<std::size_t>(j)] * points.col(j);
    }
    weights[static_cast<std::size_t>(k - 1)] = 1.0;
    points.col(k - 1) = -sum;  // the combination is 0 up to rounding, and exactly tiny
    for (int c = 0; c < d; ++c) points(c, k - 1) += 1e-14 * normal(random);
    Result claim;
    for (int j = 0; j < k; ++j) claim.witness_indices.push_back(j);
    claim.witness_weights = weights;
    const double lower = certify(points, claim).lower;
    mpq_class total = 0;
    std::vector<mpq_class> x(static_cast<std::size_t>(d), mpq_class(0));
    for (int j = 0; j < k; ++j) {
      total += exact(weights[static_cast<std::size_t>(j)]);
      for (int c = 0; c < d; ++c) x[static_cast<std::size_t>(c)] += exact(weights[static_cast<std::size_t>(j)]) * exact(points(c, j));
    }
    mpq_class length2 = 0;
    for (const mpq_class& value : x) length2 += value * value;
    length2 /= total * total;  // |x|^2
    const mpq_class bound = exact(lower);
    EXPECT_TRUE(bound <= 0 && bound * bound >= length2) << "trial " << trial << ": lower " << lower;
  }
}

}  // namespace
}  // namespace pqh
