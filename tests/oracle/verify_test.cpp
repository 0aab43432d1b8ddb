// Tests for oracle/src/verify.cpp: verify() accepts correct certificates and names each corruption;
// results are built by hand: no core involved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

// The core's rounding bound these hand-made claims carry; well below the agreement tolerance
// 1e-9 * s so that the two failure levels (distance_mismatch, bound_exceeded) can be told apart.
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
// Six affinely independent vertices of the facet x0 = +1/2 (bit 0 set), and of x0 = -1/2.
const std::vector<std::int32_t> kUpperFacet{1, 3, 5, 9, 17, 33};
const std::vector<std::int32_t> kLowerFacet{0, 2, 4, 8, 16, 32};

Result claim(double quality, std::vector<std::int32_t> facet = {}) {
  Result r;
  r.status = Status::ok;
  r.dimension = 6;
  r.points = 64;
  r.quality = quality;
  r.force_closure = quality > 0.0;
  r.error_bound = kClaimErrorBound;
  r.nearest_facet = std::move(facet);
  return r;
}

bool has(const Verdict& verdict, Failure failure) {
  return std::any_of(verdict.findings.begin(), verdict.findings.end(),
                     [&](const Finding& f) { return f.failure == failure; });
}
std::string describe(const Verdict& verdict) {
  std::string text = verdict.certificate;
  for (const Finding& f : verdict.findings) text += "; " + std::string(to_string(f.failure)) + ": " + f.message;
  return text;
}

TEST(Verify, AcceptsACorrectInsideClaim) {
  const Verdict v = verify(cube(), claim(0.5, kUpperFacet));
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate.rfind("facet+", 0), 0U) << v.certificate;
  EXPECT_EQ(v.upper_bound, 0.5);
  EXPECT_EQ(v.lower_bound, 0.0);
  EXPECT_EQ(v.tolerance, 0.5e-9);
}

TEST(Verify, ProvesForceClosureByASimplexWhenOneContainsTheOrigin) {
  Points tetrahedron(3, 4);  // incentre at the origin, inradius 1/4
  tetrahedron << -0.25, 1.75, -0.25, -0.25, -0.25, -0.25, 0.75, -0.25, -0.25, -0.25, -0.25, 0.75;
  Result r = claim(0.25, {0, 1, 2});
  r.dimension = 3;
  const Verdict v = verify(tetrahedron, r);
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "facet+simplex");
}

TEST(Verify, ProvesForceClosureByPositiveWeightsWhenNoSimplexContainsTheOrigin) {
  Points diamond = Points::Zero(6, 12);  // every simplex of its vertices has 0 on its boundary
  for (int k = 0; k < 6; ++k) {
    diamond(k, 2 * k) = 0.5;
    diamond(k, 2 * k + 1) = -0.5;
  }
  const Verdict v = verify(diamond, claim(std::sqrt(1.0 / 24.0), {0, 2, 4, 6, 8, 10}));
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "facet+positive_combination");
}

TEST(Verify, FindsPositiveWeightsAroundAnOffCentreOrigin) {
  Points points = cube(0.25);  // centroid (1/4, 0, ...): the step -e c must be found in conv(P)
  const Verdict v = verify(points, claim(0.25, kLowerFacet));
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_NE(v.certificate.find("facet+"), std::string::npos);
}

TEST(Verify, AcceptsACorrectOutsideClaim) {
  Result r = claim(-2.0);
  for (std::int32_t j = 0; j < 64; j += 2) {  // the facet x0 = 2, equal weights: x* = (2, 0, ...)
    r.witness_indices.push_back(j);
    r.witness_weights.push_back(1.0 / 32);
  }
  const Verdict v = verify(cube(2.5), r);
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "witness");
  EXPECT_EQ(v.lower_bound, -2.0);
  EXPECT_EQ(v.upper_bound, -2.0);
}

// qhull merges coplanar facets: more than d vertices, and the claim's own hyperplane is used.
TEST(Verify, AcceptsAMergedFacetByItsHyperplane) {
  Result r = claim(0.5, {1, 3, 5, 7, 9, 17, 33, 63});
  r.nearest_normal = Eigen::VectorXd::Unit(6, 0);
  r.nearest_offset = 0.5;
  const Verdict v = verify(cube(), r);
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.upper_bound, 0.5);
  // Without the hyperplane, the best-spread d of its vertices give the same plane.
  EXPECT_TRUE(verify(cube(), claim(0.5, {1, 3, 5, 7, 9, 17, 33, 63})).ok);
}

// qhull's outside claims carry a separating facet and no witness: a lower bound on the distance.
TEST(Verify, AcceptsAnOutsideClaimBySeparatingFacet) {
  const Verdict v = verify(cube(2.5), claim(-2.0, kLowerFacet));
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "facet");
  EXPECT_EQ(v.upper_bound, -2.0);
  EXPECT_TRUE(has(verify(cube(2.5), claim(-1.0, kLowerFacet)), Failure::distance_mismatch));
  EXPECT_TRUE(has(verify(cube(), claim(-0.5, kLowerFacet)), Failure::wrong_side));
}

TEST(Verify, AcceptsAZeroClaimWithAFacetThroughTheOrigin) {
  const Verdict v = verify(cube(0.5), claim(0.0, kLowerFacet));
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "facet");
}

TEST(Verify, AcceptsAZeroClaimOnAFlatSet) {
  Points flat = cube();
  flat.row(5).setZero();
  Result r = claim(0.0);
  r.status = Status::not_full_dimensional;
  const Verdict v = verify(flat, r);
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "flat");
}

TEST(Verify, AcceptsInvalidInputRejectedByTheCore) {
  Points points = cube();
  points(2, 7) = std::numeric_limits<double>::quiet_NaN();
  Result r;
  r.status = Status::invalid_input;
  const Verdict v = verify(points, r);
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "invalid_input");
}

// ---- One test per named failure. ----

TEST(VerifyFailure, StatusMismatch) {
  Result r = claim(0.5, kUpperFacet);
  r.status = Status::invalid_input;
  EXPECT_TRUE(has(verify(cube(), r), Failure::status_mismatch));
  Points points = cube();
  points(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(has(verify(points, claim(0.5, kUpperFacet)), Failure::status_mismatch));
}

TEST(VerifyFailure, CoreFailed) {
  Result r = claim(0.5, kUpperFacet);
  r.status = Status::iteration_limit;
  EXPECT_TRUE(has(verify(cube(), r), Failure::core_failed));
}

TEST(VerifyFailure, InvalidClaim) {
  EXPECT_TRUE(has(verify(cube(), claim(0.5, {1, 3, 5, 9, 17, 64})), Failure::invalid_claim));
  Result r = claim(-2.0);
  r.witness_indices = {0, 2};
  r.witness_weights = {1.0};
  EXPECT_TRUE(has(verify(cube(2.5), r), Failure::invalid_claim));
  Result nan = claim(0.5, kUpperFacet);
  nan.error_bound = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(has(verify(cube(), nan), Failure::invalid_claim));
}

TEST(VerifyFailure, ForceClosureMismatch) {
  Result r = claim(0.5, kUpperFacet);
  r.force_closure = false;
  EXPECT_TRUE(has(verify(cube(), r), Failure::force_closure_mismatch));
}

TEST(VerifyFailure, FacetDegenerate) {
  EXPECT_TRUE(has(verify(cube(), claim(0.5, {1, 1, 3, 5, 9, 17})), Failure::facet_degenerate));
}

TEST(VerifyFailure, FacetNotSupporting) {
  // Vertex 0 has x0 = -1/2, the rest +1/2: the plane through them slices the cube.
  const Verdict v = verify(cube(), claim(0.5, {0, 3, 5, 9, 17, 33}));
  EXPECT_TRUE(has(v, Failure::facet_not_supporting)) << describe(v);
}

TEST(VerifyFailure, WrongSide) {
  // The cube at x0 in [2, 3] with an inside claim on its near facet: the origin is beyond it.
  const Verdict v = verify(cube(2.5), claim(2.0, kLowerFacet));
  EXPECT_TRUE(has(v, Failure::wrong_side)) << describe(v);
  EXPECT_TRUE(has(v, Failure::no_interior_certificate));
}

TEST(VerifyFailure, DistanceMismatch) {
  const Verdict v = verify(cube(), claim(0.6, kUpperFacet));
  EXPECT_TRUE(has(v, Failure::distance_mismatch)) << describe(v);
  EXPECT_FALSE(has(v, Failure::bound_exceeded));
}

TEST(VerifyFailure, BoundExceeded) {
  // 1e-11 off: inside the agreement tolerance (5e-10), outside the claimed bound (1e-12).
  const Verdict v = verify(cube(), claim(0.5 + 1e-11, kUpperFacet));
  EXPECT_TRUE(has(v, Failure::bound_exceeded)) << describe(v);
  EXPECT_FALSE(has(v, Failure::distance_mismatch));
  // Just inside the bound: no finding.
  EXPECT_TRUE(verify(cube(), claim(0.5 + 1e-13, kUpperFacet)).ok);
}

TEST(VerifyFailure, WitnessNotInHull) {
  Result r = claim(-2.0);
  r.witness_indices = {0, 2};
  r.witness_weights = {1.5, -0.5};
  EXPECT_TRUE(has(verify(cube(2.5), r), Failure::witness_not_in_hull));
}

TEST(VerifyFailure, WitnessNotOptimal) {
  Result r = claim(-2.0);
  r.witness_indices = {63};  // the far corner (3, 1/2, ..., 1/2)
  r.witness_weights = {1.0};
  const Verdict v = verify(cube(2.5), r);
  EXPECT_TRUE(has(v, Failure::witness_not_optimal)) << describe(v);
  EXPECT_FALSE(has(v, Failure::distance_mismatch));  // 2 lies inside the witness's bracket
}

TEST(VerifyFailure, OutsideDistanceMismatch) {
  Result r = claim(-2.5);
  for (std::int32_t j = 0; j < 64; j += 2) {
    r.witness_indices.push_back(j);
    r.witness_weights.push_back(1.0 / 32);
  }
  EXPECT_TRUE(has(verify(cube(2.5), r), Failure::distance_mismatch));
}

TEST(VerifyFailure, NoInteriorCertificate) {
  // The origin is on the facet x0 = 0; an inside claim within tolerance of the truth still has no
  // interior certificate.
  const Verdict v = verify(cube(0.5), claim(1e-12, kLowerFacet));
  EXPECT_TRUE(has(v, Failure::no_interior_certificate)) << describe(v);
  EXPECT_FALSE(has(v, Failure::distance_mismatch));
}

TEST(VerifyFailure, NoSeparatingHyperplane) {
  EXPECT_TRUE(has(verify(cube(), claim(0.0)), Failure::no_separating_hyperplane));
}

TEST(Verify, FailureNamesAreSnakeCase) {
  EXPECT_EQ(to_string(Failure::facet_not_supporting), "facet_not_supporting");
  EXPECT_EQ(to_string(Failure::witness_not_optimal), "witness_not_optimal");
  EXPECT_EQ(to_string(Failure::bound_exceeded), "bound_exceeded");
}

// A zero claim's facet bounds Q from above by offset + violation whether or not it supports the
// points (any unit normal does). Here the facet through (-1, c) and (1, c), c = 2e-9, has the
// origin, a vertex, c beyond it: twice the tolerance (1e-9 s), and Q = 0 exactly. Asking that facet
// to support the points would fail the right answer. With refined planes no corpus run ends on such
// a facet (corpus/quality_diff/regression-refined-plane-hull-2.bin reaches it only with QR planes),
// so this hand-made claim keeps the path tested.
TEST(Verify, ZeroClaimFacetNeedNotSupportThePoints) {
  Points points(2, 4);
  points << -1.0, 1.0, 0.0, 0.0,
            2e-9, 2e-9, 1.0, 0.0;
  Result r = claim(0.0, {0, 1});
  r.dimension = 2;
  r.points = 4;
  r.nearest_normal = Eigen::Vector2d(0.0, -1.0);
  r.nearest_offset = -2e-9;
  r.error_bound = 1e-9;
  const Verdict v = verify(points, r);
  EXPECT_TRUE(v.ok) << describe(v);
  EXPECT_EQ(v.certificate, "facet");
  EXPECT_FALSE(has(v, Failure::facet_not_supporting)) << describe(v);
}

// A zero claim whose named facet lies far from the origin: the square [0, 2] x [-1, 1] shifted by
// delta, the origin delta inside its left edge, claimed 0 with its right edge as the facet (Q <= 2
// moved out). The direction handed as nearest_normal, (-1, 0), puts Q <= delta exactly: the claim
// stands for delta within the tolerance t = 1e-9 s and fails beyond it; a direction that bounds Q
// only by 1 does not save it.
TEST(Verify, ZeroClaimStandsOnAHandedDirectionWithinTheTolerance) {
  const auto square = [](double delta) {
    Points points(2, 4);
    points << -delta, -delta, 2.0 - delta, 2.0 - delta,
              -1.0, 1.0, -1.0, 1.0;
    return points;
  };
  const double t = 1e-9 * 2.0;  // s = 2 - delta, rounded: 2
  const auto zero_claim = [](const Eigen::Vector2d& direction) {
    Result r = claim(0.0, {2, 3});
    r.dimension = 2;
    r.points = 4;
    r.nearest_normal = direction;
    r.nearest_offset = 0.0;
    r.error_bound = 1e-9;
    return r;
  };
  const Verdict within = verify(square(0.99 * t), zero_claim(Eigen::Vector2d(-1.0, 0.0)));
  EXPECT_TRUE(within.ok) << describe(within);
  EXPECT_EQ(within.certificate, "direction");
  EXPECT_LE(within.upper_bound, t);
  const Verdict beyond = verify(square(1.01 * t), zero_claim(Eigen::Vector2d(-1.0, 0.0)));
  EXPECT_TRUE(has(beyond, Failure::distance_mismatch)) << describe(beyond);
  const Verdict loose = verify(square(0.0), zero_claim(Eigen::Vector2d(0.0, 1.0)));
  EXPECT_TRUE(has(loose, Failure::distance_mismatch)) << describe(loose);
}

}  // namespace
}  // namespace pqh::oracle
