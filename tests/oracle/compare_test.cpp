// Tests for oracle/src/compare.cpp: DESIGN.md's agreement rule between a claim (built by hand)
// and exact_quality(): tolerance 1e-9 s, the decision rule, and the core's own error_bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

// The claimed rounding bound, below the agreement tolerance 1e-9 * s = 5e-10 for the cube.
constexpr double kClaimErrorBound = 1e-12;

// Vertex j of [-1/2, 1/2]^6 (+ shift along x) has coordinate k = +1/2 when bit k of j is set.
Points cube(double shift = 0.0) {
  Points points(6, 64);
  for (int j = 0; j < 64; ++j) {
    for (int k = 0; k < 6; ++k) points(k, j) = ((j >> k) & 1) ? 0.5 : -0.5;
    points(0, j) += shift;
  }
  return points;
}
const std::vector<std::int32_t> kUpperFacet{1, 3, 5, 9, 17, 33};
const std::vector<std::int32_t> kLowerFacet{0, 2, 4, 8, 16, 32};

Result claim(double quality, std::vector<std::int32_t> facet = {}) {
  Result r;
  r.dimension = 6;
  r.points = 64;
  r.quality = quality;
  r.force_closure = quality > 0.0;
  r.error_bound = kClaimErrorBound;
  r.nearest_facet = std::move(facet);
  return r;
}

bool has(const Agreement& agreement, Failure failure) {
  return std::any_of(agreement.findings.begin(), agreement.findings.end(),
                     [&](const Finding& f) { return f.failure == failure; });
}

TEST(Compare, AgreesWithAnExactClaim) {
  const Points points = cube();
  const Agreement a = compare(points, claim(0.5, kUpperFacet), exact_quality(points));
  EXPECT_TRUE(a.agree);
  EXPECT_EQ(a.error, 0.0);
  EXPECT_EQ(a.scale, 0.5);
}

TEST(Compare, QualityAndDecisionMismatch) {
  const Points points = cube();
  const Agreement a = compare(points, claim(-0.5), exact_quality(points));
  EXPECT_TRUE(has(a, Failure::quality_mismatch));
  EXPECT_TRUE(has(a, Failure::decision_mismatch));
  EXPECT_FALSE(a.agree);
}

TEST(Compare, BoundExceeded) {
  const Points points = cube();
  const Agreement a = compare(points, claim(0.5 + 1e-11, kUpperFacet), exact_quality(points));
  EXPECT_TRUE(has(a, Failure::bound_exceeded));
  EXPECT_FALSE(has(a, Failure::quality_mismatch));
}

TEST(Compare, ToleratesADecisionWithinTolerance) {
  // The origin 2^-60 inside: a claim of 0 (not force closure) is within 1e-9 s of the truth.
  Points points = cube(0.5);
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    if (points(0, j) == 0.0) points(0, j) = -std::ldexp(1.0, -60);
  }
  const ExactResult exact = exact_quality(points);
  ASSERT_EQ(exact.sign, 1);
  const Agreement a = compare(points, claim(0.0, kLowerFacet), exact);
  EXPECT_TRUE(a.agree);
}

// The band on both sides: the origin inside by 1.01 or 0.99 times 1e-9 s (s = 1 for the shifted
// cube), and the claim 0 (not force closure). Only the first owes the decision.
TEST(Compare, DecisionBandOnBothSides) {
  for (const double factor : {1.01, 0.99}) {
    const double inside = factor * 1e-9;  // the face x = 0 moved to x = -inside: Q = inside
    Points points = cube(0.5);
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      if (points(0, j) == 0.0) points(0, j) = -inside;
    }
    const ExactResult exact = exact_quality(points);
    ASSERT_EQ(exact.sign, 1);
    ASSERT_NEAR(exact.quality, inside, 1e-20);
    Result zero = claim(0.0, kLowerFacet);
    zero.error_bound = 1.0;  // the bound is not what this test is about
    const Agreement a = compare(points, zero, exact);
    EXPECT_EQ(has(a, Failure::decision_mismatch), factor > 1.0) << factor;
    EXPECT_EQ(has(a, Failure::quality_mismatch), factor > 1.0) << factor;
  }
}

// The proved bracket must hold the exact Q, decided exactly: an end one double past Q is a finding.
TEST(Compare, BracketMustHoldTheExactQuality) {
  const Points points = cube();
  const ExactResult exact = exact_quality(points);  // Q = 0.5
  Result r = claim(0.5, kUpperFacet);
  r.lower_bound = 0.5;
  r.upper_bound = 0.5;
  EXPECT_FALSE(has(compare(points, r, exact), Failure::bracket_excludes_exact));
  r.lower_bound = std::nextafter(0.5, 1.0);
  EXPECT_TRUE(has(compare(points, r, exact), Failure::bracket_excludes_exact));
  r.lower_bound = 0.5;
  r.upper_bound = std::nextafter(0.5, 0.0);
  EXPECT_TRUE(has(compare(points, r, exact), Failure::bracket_excludes_exact));
  // Outside (Q = -1 for the cube shifted by 1.5): the signs of the ends count too.
  const Points shifted = cube(1.5);
  const ExactResult outside = exact_quality(shifted);
  Result o = claim(-1.0);
  o.lower_bound = -1.0;
  o.upper_bound = -1.0;
  EXPECT_FALSE(has(compare(shifted, o, outside), Failure::bracket_excludes_exact));
  o.upper_bound = -std::nextafter(1.0, 2.0);
  EXPECT_TRUE(has(compare(shifted, o, outside), Failure::bracket_excludes_exact));
}

TEST(Compare, StatusMismatch) {
  const Points points = cube();
  Result r = claim(0.0);
  r.status = Status::invalid_input;
  EXPECT_TRUE(has(compare(points, r, exact_quality(points)), Failure::status_mismatch));
}

}  // namespace
}  // namespace pqh::oracle
