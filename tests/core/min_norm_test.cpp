// Tests for core/src/min_norm.cpp: Wolfe's min-norm point against hand values and a brute force.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "pqh/min_norm.h"

namespace pqh {
namespace {

// Hand values below are exact rationals or square roots; the core computes them with a handful of
// roundings of size u = 2^-53 each, so 16 ulps of the value is ample and still tight.
constexpr double kHandTolerance = 16 * std::numeric_limits<double>::epsilon();
// The brute force below works in long double (64-bit mantissa) on tiny systems; its own error is
// far below this, and its feasibility test lets barycentric weights dip this far below zero.
constexpr long double kBruteFeasibility = 1e-12L;
// The project's agreement tolerance (DESIGN.md, "Tolerance"): |error| <= 1e-9 * s. Wolfe's
// optimality tolerance is 1e-12 * s, so a correct run meets this with room to spare.
constexpr double kAgreement = 1e-9;

Points columns(std::initializer_list<std::initializer_list<double>> cols) {
  const auto d = static_cast<Eigen::Index>(cols.begin()->size());
  Points p(d, static_cast<Eigen::Index>(cols.size()));
  Eigen::Index j = 0;
  for (const auto& c : cols) {
    Eigen::Index i = 0;
    for (double v : c) p(i++, j) = v;
    ++j;
  }
  return p;
}

double scale_of(const Points& p) { return p.cwiseAbs().maxCoeff(); }

// Checks what every successful result must satisfy: x = sum w_i p_i with positive weights summing
// to 1, at most d + 1 support points, |x| == distance, and the KKT condition x.p_j >= |x|^2 - g
// with g within what the error bound allows.
void expect_well_formed(const Points& p, const MinNormResult& r) {
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_EQ(r.indices.size(), r.weights.size());
  ASSERT_GE(r.indices.size(), 1u);
  EXPECT_LE(r.indices.size(), static_cast<std::size_t>(p.rows() + 1));
  const double s = scale_of(p);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.rows());
  double sum = 0.0;
  for (std::size_t i = 0; i < r.indices.size(); ++i) {
    EXPECT_GT(r.weights[i], 0.0);
    x += r.weights[i] * p.col(r.indices[i]);
    sum += r.weights[i];
  }
  EXPECT_NEAR(sum, 1.0, kHandTolerance);
  EXPECT_LE((x - r.point).norm(), kHandTolerance * s);
  EXPECT_NEAR(r.point.norm(), r.distance, kHandTolerance * r.distance);
  EXPECT_GE(r.error_bound, 0.0);
  // KKT: x.p_j >= |x|^2 - g. The core certifies its bound with a direction n close to x; x itself
  // carries an error of about u * s in every direction, which adds about u * s^2 to its gap, and
  // the test's own dot products add d * u * s * |x|: kHandTolerance * s * (s + |x|) covers both.
  if (r.error_bound < r.distance) {
    for (Eigen::Index j = 0; j < p.cols(); ++j) {
      EXPECT_GE(r.point.dot(p.col(j)), r.distance * r.distance - r.error_bound * r.distance -
                                           kHandTolerance * s * (s + r.distance))
          << "KKT fails at point " << j;
    }
  }
}

// The exact distance by enumeration: every subset of <= d + 1 points, the origin projected onto
// its affine hull, kept when the barycentric weights are nonnegative (Caratheodory: the min-norm
// point is such a projection for some affinely independent subset).
long double brute_force_distance(const Points& p) {
  using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const int d = static_cast<int>(p.rows());
  const int n = static_cast<int>(p.cols());
  const MatrixL q = p.cast<long double>();
  long double best = std::numeric_limits<long double>::infinity();
  for (std::uint32_t mask = 1; mask < (1u << n); ++mask) {
    std::vector<int> subset;
    for (int j = 0; j < n; ++j) {
      if (mask & (1u << j)) subset.push_back(j);
    }
    if (static_cast<int>(subset.size()) > d + 1) continue;
    const int m = static_cast<int>(subset.size()) - 1;
    const VectorL q0 = q.col(subset[0]);
    VectorL y = q0;
    VectorL weights = VectorL::Ones(1);
    if (m > 0) {
      MatrixL differences(d, m);
      for (int i = 0; i < m; ++i) differences.col(i) = q.col(subset[i + 1]) - q0;
      const MatrixL gram = differences.transpose() * differences;
      const Eigen::FullPivLU<MatrixL> lu(gram);
      if (lu.rank() < m) continue;
      const VectorL a = lu.solve(-(differences.transpose() * q0));
      y = q0 + differences * a;
      weights.resize(m + 1);
      weights(0) = 1.0L - a.sum();
      weights.tail(m) = a;
    }
    if (weights.minCoeff() < -kBruteFeasibility) continue;
    best = std::min(best, y.norm());
  }
  return best;
}

TEST(MinNormPoint, SegmentInteriorIsNearest) {
  const Points p = columns({{1, -1}, {1, 1}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, 1.0, kHandTolerance);
  EXPECT_NEAR(r.point(0), 1.0, kHandTolerance);
  EXPECT_NEAR(r.point(1), 0.0, kHandTolerance);
  ASSERT_EQ(r.indices.size(), 2u);
  EXPECT_NEAR(r.weights[0], 0.5, kHandTolerance);
  EXPECT_LE(r.error_bound, kHandTolerance);
}

TEST(MinNormPoint, SegmentEndpointIsNearest) {
  const Points p = columns({{2, 3}, {1, 1}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, std::sqrt(2.0), kHandTolerance);
  EXPECT_EQ(r.indices, std::vector<std::int32_t>{1});
}

TEST(MinNormPoint, ShiftedSquare2D) {
  // [-0.5, 0.5]^2 + (2, 0): the nearest point is the edge midpoint (1.5, 0).
  const Points p = columns({{1.5, -0.5}, {2.5, -0.5}, {2.5, 0.5}, {1.5, 0.5}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, 1.5, kHandTolerance);
  EXPECT_EQ(r.indices, (std::vector<std::int32_t>{0, 3}));
}

// A start is the first corral: from the far edge (1, 2) or from the whole square, minor cycles
// and major cycles still end at the nearest edge (0, 3); from that edge the run has no step left.
TEST(MinNormPoint, StartOnAnyFaceEndsAtTheSameMinNormPoint) {
  const Points p = columns({{1.5, -0.5}, {2.5, -0.5}, {2.5, 0.5}, {1.5, 0.5}});
  for (const std::vector<std::int32_t>& start :
       {std::vector<std::int32_t>{1, 2}, std::vector<std::int32_t>{2}, std::vector<std::int32_t>{0, 1, 2}}) {
    const MinNormResult r = min_norm_point(p, {}, start);
    expect_well_formed(p, r);
    EXPECT_NEAR(r.distance, 1.5, kHandTolerance) << "start " << start[0];
    EXPECT_EQ(r.indices, (std::vector<std::int32_t>{0, 3})) << "start " << start[0];
  }
  const MinNormResult on_the_answer = min_norm_point(p, {}, {3, 0});
  expect_well_formed(p, on_the_answer);
  EXPECT_EQ(on_the_answer.iterations, 0);
  EXPECT_NEAR(on_the_answer.distance, 1.5, kHandTolerance);
}

// A start naming a point twice, no point, or affinely dependent points (three on a line in 2-D)
// is not a corral: the run starts from the nearest point, and gives what it gives without a start.
TEST(MinNormPoint, InvalidStartFallsBackToTheNearestPoint) {
  const Points p = columns({{1.5, -0.5}, {2.5, -0.5}, {2.5, 0.5}, {1.5, 0.5}, {2.0, -0.5}});
  const MinNormResult plain = min_norm_point(p);
  for (const std::vector<std::int32_t>& start :
       {std::vector<std::int32_t>{1, 1}, std::vector<std::int32_t>{0, 5}, std::vector<std::int32_t>{-1},
        std::vector<std::int32_t>{0, 4, 1}}) {
    const MinNormResult r = min_norm_point(p, {}, start);
    expect_well_formed(p, r);
    EXPECT_EQ(r.distance, plain.distance) << "start of " << start.size();
    EXPECT_EQ(r.indices, plain.indices) << "start of " << start.size();
    EXPECT_EQ(r.iterations, plain.iterations) << "start of " << start.size();
  }
}

TEST(MinNormPoint, TriangleAroundOriginGivesZeroWithinBound) {
  const Points p = columns({{1, 0}, {-1, 1}, {-1, -1}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_LE(r.distance, r.error_bound);  // the bound covers the exact distance 0
  EXPECT_LE(r.error_bound, 1e-12);
  EXPECT_EQ(r.indices.size(), 3u);
}

TEST(MinNormPoint, TriangleFaceInterior3D) {
  const Points p = columns({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 2, 2}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, 1.0 / std::sqrt(3.0), kHandTolerance);
  EXPECT_EQ(r.indices, (std::vector<std::int32_t>{0, 1, 2}));
  for (double w : r.weights) EXPECT_NEAR(w, 1.0 / 3.0, kHandTolerance);
}

TEST(MinNormPoint, EdgeOf3DTetrahedron) {
  const Points p = columns({{1, -1, 0}, {1, 1, 0}, {3, 0, 1}, {2, 0, -2}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, 1.0, kHandTolerance);
  EXPECT_EQ(r.indices, (std::vector<std::int32_t>{0, 1}));
}

TEST(MinNormPoint, VertexOf3DTetrahedron) {
  const Points p = columns({{2, 1, 1}, {1, 2, 1}, {1, 1, 1}, {1, 1, 2}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, std::sqrt(3.0), kHandTolerance);
  EXPECT_EQ(r.indices, std::vector<std::int32_t>{2});
}

TEST(MinNormPoint, SixCubeShiftedByFiveHalvesIsAtDistanceTwo) {
  // The 64 vertices of [-0.5, 0.5]^6 + (5/2) e_1: the nearest point is the centre (2, 0, ..., 0)
  // of the face x_1 = 2, reached only through a corral of at least 6 of its 32 vertices.
  Points p(6, 64);
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 6; ++i) p(i, j) = (j >> i & 1) ? 0.5 : -0.5;
    p(0, j) += 2.5;
  }
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, 2.0, 1e-15);
  EXPECT_LE(r.error_bound, 1e-12 * 3.0);
  for (std::int32_t index : r.indices) EXPECT_EQ(p(0, index), 2.0);
}

TEST(MinNormPoint, OriginInsideRandomCube) {
  const std::uint64_t seed = 20240601;
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  for (int d = 2; d <= 8; ++d) {
    Points p(d, 200);
    for (Eigen::Index j = 0; j < p.cols(); ++j) {
      for (int i = 0; i < d; ++i) p(i, j) = uniform(rng);
    }
    const MinNormResult r = min_norm_point(p);
    expect_well_formed(p, r);
    EXPECT_LE(r.distance, r.error_bound) << "d = " << d;
    EXPECT_LE(r.error_bound, 1e-12) << "d = " << d;
  }
}

TEST(MinNormPoint, FacetThroughOrNearTheOriginGivesATightBound) {
  // The box [off, 1 + off] x [-0.5, 0.5]^(d-1) (its 2^d vertices, exactly representable for these
  // offsets) plus 30 interior points: exact distance max(0, off). Distances far below s are where
  // Wolfe's plain gap |x|^2 - min x.p_j fails (x's own rounding adds u * s^2 to it); the
  // certificate on the de-tangented direction keeps the bound at the rounding level.
  const std::uint64_t seed = 11;
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> interior(0.1, 0.9);
  const double ulp = std::ldexp(1.0, -52);
  for (int d = 2; d <= 8; ++d) {
    for (double off : {0.0, ulp, -ulp, 1e-12, -1e-12, 1e-9, -1e-9}) {
      const int corners = 1 << d;
      Points p(d, corners + 30);
      for (int j = 0; j < corners; ++j) {
        p(0, j) = (j & 1) ? 1.0 + off : off;
        for (int i = 1; i < d; ++i) p(i, j) = (j >> i & 1) ? 0.5 : -0.5;
      }
      for (Eigen::Index j = corners; j < p.cols(); ++j) {
        for (int i = 0; i < d; ++i) p(i, j) = interior(rng) - (i == 0 ? 0.0 : 0.5);
      }
      SCOPED_TRACE(::testing::Message() << "d = " << d << " off = " << off);
      const MinNormResult r = min_norm_point(p);
      expect_well_formed(p, r);
      EXPECT_LE(std::abs(r.distance - std::max(0.0, off)), r.error_bound);
      // Outside or on the facet: twice the rounding term 8 * d * u * s, as the certified width
      // itself is at rounding level. Inside, Wolfe stops once |x| <= 1e-12 * s (the optimality
      // tolerance), so the bound is |x| plus rounding.
      const double rounding_level = 16.0 * d * std::numeric_limits<double>::epsilon() / 2;
      const double allowed = off >= 0.0 ? rounding_level : 1e-12 + rounding_level;
      EXPECT_LE(r.error_bound, allowed * scale_of(p));
      if (off >= 1e-12) {
        EXPECT_GT(r.distance - r.error_bound, 0.0);  // certified outside
      }
    }
  }
}

TEST(MinNormPoint, OriginAtAVertexGivesZero) {
  const Points p = columns({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_EQ(r.indices, std::vector<std::int32_t>{0});
}

TEST(MinNormPoint, SinglePointIsItsOwnNearest) {
  const Points p = columns({{3, 4, 0}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_EQ(r.distance, 5.0);
  EXPECT_EQ(r.weights, std::vector<double>{1.0});
  EXPECT_LE(r.error_bound, kHandTolerance * 4);
}

TEST(MinNormPoint, AllZeroPointsAreAtTheOrigin) {
  const MinNormResult r = min_norm_point(Points::Zero(3, 4));
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_EQ(r.error_bound, 0.0);
}

TEST(MinNormPoint, DuplicatesDoNotEnterTheCorralTwice) {
  const Points p = columns({{1, -1}, {1, -1}, {1, 1}, {1, -1}, {1, 1}, {1, 1}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  EXPECT_NEAR(r.distance, 1.0, kHandTolerance);
  EXPECT_EQ(r.indices.size(), 2u);
}

TEST(MinNormPoint, FlatSetIn6DMatchesBruteForce) {
  // Ten points on a 2-flat of R^6 that misses the origin, and one on a 2-flat through it.
  const std::uint64_t seed = 7;
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd base(6), u(6), v(6);
  base << 1, 2, -1, 0.5, 0, 1;
  u << 1, 0, 1, 0, 0, -1;
  v << 0, 1, 0, 1, -1, 0;
  Points outside(6, 10), through(6, 10);
  for (Eigen::Index j = 0; j < 10; ++j) {
    const double a = uniform(rng), b = uniform(rng);
    outside.col(j) = base + a * u + b * v;
    through.col(j) = a * u + b * v;
  }
  const MinNormResult r = min_norm_point(outside);
  expect_well_formed(outside, r);
  EXPECT_NEAR(r.distance, static_cast<double>(brute_force_distance(outside)), r.error_bound);
  const MinNormResult zero = min_norm_point(through);
  expect_well_formed(through, zero);
  EXPECT_LE(zero.distance, zero.error_bound);
}

TEST(MinNormPoint, PowerOfTwoScalingScalesExactly) {
  const Points p = columns({{1.5, -0.25, 3}, {2, 1, -1}, {0.75, 2, 1}, {3, 3, 0.125}});
  const MinNormResult r = min_norm_point(p);
  expect_well_formed(p, r);
  for (int k : {498, -498, 1000, -1000}) {
    const Points scaled = p.unaryExpr([k](double v) { return std::ldexp(v, k); });
    const MinNormResult rs = min_norm_point(scaled);
    ASSERT_EQ(rs.status, Status::ok) << "k = " << k;
    EXPECT_EQ(rs.distance, std::ldexp(r.distance, k)) << "k = " << k;
    const double scaled_bound = std::ldexp(r.error_bound, k);
    if (scaled_bound >= std::numeric_limits<double>::min()) {
      EXPECT_EQ(rs.error_bound, scaled_bound) << "k = " << k;
    } else {
      // Below 2^-1022 the scaled bound would round down; the bound adds a subnormal spacing.
      EXPECT_GE(rs.error_bound, scaled_bound) << "k = " << k;
    }
    EXPECT_EQ(rs.indices, r.indices);
  }
}

TEST(MinNormPoint, HugeAndTinyDecimalScales) {
  // 1e+-150 is not a power of two, so each coordinate rounds once: relative error u per entry.
  const Points p = columns({{1.5, -0.25, 3}, {2, 1, -1}, {0.75, 2, 1}, {3, 3, 0.125}});
  const MinNormResult r = min_norm_point(p);
  for (double scale : {1e150, 1e-150}) {
    const Points scaled = p * scale;
    const MinNormResult rs = min_norm_point(scaled);
    expect_well_formed(scaled, rs);
    EXPECT_NEAR(rs.distance / scale, r.distance, kHandTolerance * r.distance) << scale;
    EXPECT_GT(rs.error_bound, 0.0);
    EXPECT_LE(rs.error_bound, 1e-12 * scale_of(scaled)) << scale;
  }
}

TEST(MinNormPoint, RandomSetsMatchBruteForceWithinTheErrorBound) {
  const std::uint64_t seed = 1976;
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::uniform_real_distribution<double> shift(0.0, 2.0);
  int cases = 0;
  double worst = 0.0;
  for (int d = 2; d <= 6; ++d) {
    const int max_n = d <= 3 ? 9 : 11;
    for (int n = 1; n <= max_n; ++n) {
      for (int trial = 0; trial < 6; ++trial) {
        Points p(d, n);
        for (Eigen::Index j = 0; j < n; ++j) {
          for (int i = 0; i < d; ++i) p(i, j) = uniform(rng);
        }
        // Shift along a random direction so the origin lands inside, near or far outside.
        Eigen::VectorXd direction = Eigen::VectorXd::NullaryExpr(d, [&]() { return uniform(rng); });
        direction.normalize();
        p.colwise() += shift(rng) * direction;
        const MinNormResult r = min_norm_point(p);
        SCOPED_TRACE("d = " + std::to_string(d) + " n = " + std::to_string(n) + " trial " +
                     std::to_string(trial));
        expect_well_formed(p, r);
        const double exact = static_cast<double>(brute_force_distance(p));
        const double error = std::abs(r.distance - exact);
        EXPECT_LE(error, r.error_bound) << "the error bound lied: exact " << exact;
        EXPECT_LE(r.error_bound, kAgreement * scale_of(p));
        worst = std::max(worst, error / scale_of(p));
        ++cases;
      }
    }
  }
  std::cout << cases << " random cases, worst |distance - brute force| / s = " << worst << "\n";
}

TEST(MinNormPoint, LooseOptimalityToleranceStopsEarlyButHonestly) {
  // With z1 = 10 the first vertex is accepted: the bound must still cover the true distance 1.
  const Points p = columns({{1, -1}, {1, 1.5}});
  MinNormOptions options;
  options.optimality_tolerance = 10.0;
  const MinNormResult r = min_norm_point(p, options);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.indices, std::vector<std::int32_t>{0});
  EXPECT_LE(std::abs(r.distance - 1.0), r.error_bound);
  EXPECT_EQ(r.iterations, 0);
  // The default tolerance on the same input runs one major cycle and reaches the edge.
  const MinNormResult tight = min_norm_point(p);
  EXPECT_EQ(tight.iterations, 1);
  EXPECT_NEAR(tight.distance, 1.0, kHandTolerance);
}

TEST(MinNormPoint, IterationCapReturnsStatusWithHonestBound) {
  // n + d = 10 and factor -100 make the cap 0 major cycles.
  const Points p = columns({{1, -1}, {1, 1}, {2, 0}, {3, 1}, {3, -1}, {4, 0}, {5, 5}, {6, -6}});
  MinNormOptions options;
  options.iteration_factor = -100;
  const MinNormResult r = min_norm_point(p, options);
  EXPECT_EQ(r.status, Status::iteration_limit);
  EXPECT_NE(r.message.find("cap"), std::string::npos);
  EXPECT_LE(std::abs(r.distance - 1.0), r.error_bound);
}

TEST(MinNormPoint, CountsDistanceTests) {
  const Points p = columns({{1, -1}, {1, 1}, {2, 0}});
  const MinNormResult r = min_norm_point(p);
  ASSERT_EQ(r.status, Status::ok);
  // The initial nearest-vertex pass plus one scan per major cycle and the final scan, n each.
  EXPECT_EQ(r.distance_tests, 3 * (r.iterations + 2));
}

TEST(MinNormPoint, RejectsInvalidInput) {
  EXPECT_EQ(min_norm_point(Points(3, 0)).status, Status::invalid_input);
  EXPECT_EQ(min_norm_point(Points::Ones(1, 3)).status, Status::invalid_input);
  EXPECT_EQ(min_norm_point(Points::Ones(9, 3)).status, Status::invalid_input);
  Points p = Points::Ones(2, 2);
  p(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(min_norm_point(p).status, Status::invalid_input);
}

TEST(MinNormPoint, OverflowingDistanceIsANumericalFailure) {
  const Points p = Points::Constant(8, 2, 1.5e308);
  const MinNormResult r = min_norm_point(p);
  EXPECT_EQ(r.status, Status::numerical_failure);
  EXPECT_NE(r.message.find("exceeds the largest double (s = 1.5e+308)"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace pqh
