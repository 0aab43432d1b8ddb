// One test per input the fuzzers and the gate's corpus check turned up, each on its named file in
// corpus/ (the fuzz_replay_* tests replay the same files through the whole target; these pin down
// the rule that handles each one).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "corpus_file.h"
#include "differential.h"
#include "pqh/check_hull.h"
#include "pqh/min_norm.h"
#include "pqh/oracle.h"
#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh {
namespace {

// Points within 1e-13 of a cube's surface (`rbox 100 D3 t603 W1e-13`, a corpus family file). The
// full hull's nearest facet has a vertex 4.5e-10 above it (a thin facet amplifying a coplanar drop),
// while an error bound summed from each rule's own loss would say 8.6e-11. The bound is measured:
// the largest height of any point above the nearest facet.
TEST(Regression, ThinShellErrorBoundCoversTheMeasuredError) {
  const PointFile file = parse_qhull(read_file("corpus/families/thin-shell/thin-shell-001.txt"));
  ASSERT_TRUE(file.outcome.is_ok()) << file.outcome.message;
  const oracle::ExactResult exact = oracle::exact_quality(file.points);
  ASSERT_EQ(exact.status, Status::ok);
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    const Result result = quality(file.points, algorithm);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(file.points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
  }
}

// Coordinates from 1e-322 to 3e231 (a 6-D quality_diff input and a 4-D lemmas input). Rounding makes
// them flat to the core (rank 2 at s = 3e231) while they are exactly full-dimensional, with the
// origin 2.1 outside in the 6-D case: quality 0, not force closure, is right within 1e-9 s. With no
// nearest_facet there is no facet certificate, so the core hands over the flat's hyperplane and the
// min-norm witness, and verify() checks the slab they span exactly.
TEST(Regression, FlatClaimOnExactlyFullDimensionalPointsIsCertified) {
  for (const char* file : {"corpus/quality_diff/regression-flat-claim-on-full-dimensional-points.bin",
                           "corpus/lemmas/regression-flat-claim-on-full-dimensional-points.bin"}) {
    const Points points = decoded(file);
    ASSERT_GT(points.cols(), 0) << file;
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.affine_dimension, points.rows()) << file;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const Result result = quality(points, algorithm);
      EXPECT_FALSE(result.force_closure) << file;
      if (result.status == Status::not_full_dimensional) {
        EXPECT_EQ(result.nearest_normal.size(), points.rows()) << file;
        EXPECT_FALSE(result.witness_indices.empty()) << file;
      }
      const oracle::Verdict verdict = oracle::verify(points, result);
      EXPECT_TRUE(verdict.ok) << file << " " << to_string(algorithm) << "\n" << failures(verdict.findings);
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      EXPECT_TRUE(agreement.agree) << file << "\n" << failures(agreement.findings);
    }
  }
}

// The slab certificate must be able to fail: the same claim with its hyperplane turned by 90
// degrees leaves points far from it.
TEST(Regression, SlabCertificateRejectsAWrongHyperplane) {
  const Points points = decoded("corpus/quality_diff/regression-flat-claim-on-full-dimensional-points.bin");
  Result result = quality(points, Algorithm::quickhull);
  ASSERT_EQ(result.status, Status::not_full_dimensional);
  Eigen::Index widest = 0;
  points.cwiseAbs().rowwise().maxCoeff().maxCoeff(&widest);
  result.nearest_normal = Eigen::VectorXd::Unit(6, widest);
  result.nearest_offset = 0.0;
  const oracle::Verdict verdict = oracle::verify(points, result);
  ASSERT_FALSE(verdict.ok);
  EXPECT_EQ(verdict.findings.front().failure, oracle::Failure::no_separating_hyperplane);
}

// The cube [-0.5, 0.5]^3 with one coordinate 1 ulp inside. The core's Q = 0.5 is right; the centroid's
// sum cancels to 0 in doubles (the exact centroid is 6.9e-18), so an interior certificate aimed with
// that norm would put the trial point -2^k c 2^1000 too far and report "no interior certificate".
// verify() takes the centroid from the exact sum.
TEST(Regression, InteriorCertificateSurvivesACentroidThatCancelsInDoubles) {
  const Points points = decoded("corpus/quality_diff/regression-centroid-cancels.bin");
  ASSERT_EQ(points.rows(), 3);
  ASSERT_EQ(points.rowwise().mean().norm(), 0.0) << "the premise: the mean cancels in doubles";
  const Result result = quality(points, Algorithm::quickhull);
  ASSERT_TRUE(result.force_closure);
  const oracle::Verdict verdict = oracle::verify(points, result);
  EXPECT_TRUE(verdict.ok) << failures(verdict.findings);
  EXPECT_EQ(verdict.certificate, "facet+positive_combination");
  EXPECT_EQ(verdict.lower_bound, 0.0);
}

// 2-D points with subnormal coordinates, two of them 1e-317 from the origin. The facet through those
// two has offset +1e-317 in doubles while the origin lies on or beyond it exactly, so a switch on the
// sign alone would apply Lemma 1 with the origin not strictly inside. The switch needs every offset
// beyond its facet's thickness; this observer checks Lemma 1 exactly at the switch.
class ExactLemma1 : public Observer {
 public:
  explicit ExactLemma1(const Points& points) : points_(points) {}
  void on_lemma1_switch(const PartialHull& hull) override {
    switched = true;
    const std::vector<Facet> facets = hull.facets();
    const Eigen::Index d = points_.rows();
    for (const Facet& facet : facets) {
      const auto side = [&](const Eigen::VectorXd& point) {
        Points simplex(d, d + 1);
        for (Eigen::Index i = 0; i < d; ++i) simplex.col(i) = points_.col(facet.vertices[static_cast<std::size_t>(i)]);
        simplex.col(d) = point;
        return oracle::exact_orientation(simplex);
      };
      int inner = 0;  // the side of any partial-hull vertex off the facet's hyperplane
      for (const Facet& other : facets) {
        for (const std::int32_t v : other.vertices) inner = inner != 0 ? inner : side(points_.col(v));
      }
      if (inner == 0 || side(Eigen::VectorXd::Zero(d)) != inner) ++violations;
    }
  }
  bool switched{false};
  int violations{0};

 private:
  const Points& points_;
};

TEST(Regression, Lemma1SwitchNeedsOffsetsBeyondRounding) {
  const Points points = decoded("corpus/lemmas/regression-lemma1-offset-within-rounding.bin");
  ASSERT_EQ(points.rows(), 2);
  for (const Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap}) {
    ExactLemma1 watcher(points);
    const Result result = quality(points, algorithm, {}, &watcher);
    ASSERT_EQ(result.status, Status::ok) << result.message;
    EXPECT_EQ(watcher.violations, 0) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, oracle::exact_quality(points));
    EXPECT_TRUE(agreement.agree) << failures(agreement.findings);
  }
}

// Three 2-D points near 5e-315 (subnormal), the origin outside. The distance, scaled back below
// 2^-1022, can be off by one subnormal spacing (4.9e-324) while the error bound underflows to 0, so
// a bound below 2^-1022 adds that spacing.
TEST(Regression, SubnormalResultsKeepAnHonestErrorBound) {
  const Points points = decoded("corpus/lemmas/regression-subnormal-error-bound.bin");
  ASSERT_LT(points.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min()) << "the premise: subnormal data";
  const oracle::ExactResult exact = oracle::exact_quality(points);
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    EXPECT_GT(result.error_bound, 0.0) << to_string(algorithm);
    EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
  }
}

// A 3-contact, 8-edge grasp nudged by 9.3e-10 and a 4-contact, 4-edge grasp nudged by 5.8e-11, the
// origin 0.354 and 0.110 outside. Without the repairs the first pinches its visible region
// (numerical_failure) or, with the apex set aside, leaves a full hull locally non-convex by 7.8e-2 at
// a 1e-10-thin facet; the second has a ridge concave by 5.2e-12 at a thickness of 4.3e-12 and a
// neighbour's far vertex 0.054 beyond a thin facet, which check_hull() must measure with the checked
// point's own lever. A cone that would be concave beyond its facets' thickness, where absorbing cannot
// repair it, sets its apex aside (Engine::absorb_for_convexity); both hulls are convex and every
// answer exact. With refined thin facets built, neither grasp sets an apex aside; the set-aside is
// tested on regression-point-beyond-horizon-facet.bin, whose cones dent.
TEST(Regression, DentedConeSetsTheApexAside) {
  for (const auto& [file, sets_aside] : {std::pair{"corpus/quality_diff/regression-pinched-horizon.bin", false},
                                         std::pair{"corpus/quality_diff/regression-nudged-4x4-grasp.bin", false},
                                         std::pair{"corpus/quality_diff/regression-point-beyond-horizon-facet.bin", true}}) {
    const Points points = decoded(file);
    ASSERT_EQ(points.rows(), 6) << file;
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_LT(exact.quality, 0.0) << file << ": the premise, the origin outside";
    Options options;
    options.keep_hull = true;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
      const std::string name = std::string(file) + " " + std::string(to_string(algorithm));
      const Result result = quality(points, algorithm, options);
      ASSERT_EQ(result.status, Status::ok) << name << ": " << result.message;
      EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << name;
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      EXPECT_TRUE(agreement.agree) << name << "\n" << failures(agreement.findings);
      const oracle::Verdict verdict = oracle::verify(points, result);
      EXPECT_TRUE(verdict.ok) << name << "\n" << failures(verdict.findings);
      if (algorithm == Algorithm::pqh_fast) continue;  // its outside path builds no hull
      const HullCheck check = check_hull(points, result, options);
      EXPECT_TRUE(check.ok()) << name << "\n" << check.summary();
      if (!sets_aside) continue;
      EXPECT_FALSE(result.skipped_points.empty()) << name << ": the premise, an apex set aside";
      // The set-aside points do lie beyond the hull: a check not told about them reports them.
      bool skipped_reported = false;
      for (const HullIssue& issue : check_hull(points, result.hull, options, CheckHullOptions{}).failures) {
        if (issue.failure != HullFailure::point_outside_facet) continue;
        for (const std::int32_t skipped : result.skipped_points) skipped_reported = skipped_reported || issue.other == skipped;
      }
      EXPECT_TRUE(skipped_reported) << name << ": the premise, skipped points beyond the hull";
    }
  }
}

// Points at s ~ 1e-319, where 1e-9 s is 0 in doubles. The core's answer is one subnormal spacing
// (4.9e-324) from the exact one, within its own bound; compare() and verify() take a tolerance of at
// least one spacing, the resolution of any double answer, instead of demanding an error of 0.
TEST(Regression, SubnormalScaleAgreementKeepsOneSpacing) {
  const Points points = decoded("corpus/quality_diff/regression-subnormal-agreement.bin");
  ASSERT_GT(points.cwiseAbs().maxCoeff(), 0.0);
  ASSERT_EQ(1e-9 * points.cwiseAbs().maxCoeff(), 0.0) << "the premise: 1e-9 s underflows";
  const oracle::ExactResult exact = oracle::exact_quality(points);
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_EQ(agreement.tolerance, std::numeric_limits<double>::denorm_min());
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
  }
}

// 2-D sets at s ~ 1e-316 whose points lie near a line through the origin (the answer 0), and one
// point at (2^-1074, -2^-1074), 1.41 spacings outside. At these scales the band is one spacing, and
// the bracket's two roundings must add none beyond it: the error bound is the exact difference
// where the subtraction is exact (every subnormal one is), and an end scaled back below 2^-1022 is
// stepped outward only when its nearest double lay inward. A spacing added by either left the
// answer two spacings wide, uncertified; the single point got the upper end -0 and so an answer
// of 0 against the exact -1.41 spacings. verify() rounds its own sums the same way.
TEST(Regression, SubnormalBracketsAreOneSpacingWide) {
  std::vector<std::string> files = {"corpus/quality_diff/regression-subnormal-single-point-outside.bin"};
  for (int i = 1; i <= 7; ++i) {
    files.push_back("corpus/quality_diff/regression-subnormal-near-collinear-zero-claim-" + std::to_string(i) + ".bin");
  }
  for (const std::string& file : files) {
    const Points points = decoded(file);
    ASSERT_LT(points.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min()) << file << ": the premise, subnormal data";
    const oracle::ExactResult exact = oracle::exact_quality(points);
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
      const std::string name = file + " " + std::string(to_string(algorithm));
      const Result result = quality(points, algorithm);
      EXPECT_TRUE(result.certified) << name << ": [" << result.lower_bound << ", " << result.upper_bound << "]";
      EXPECT_LE(result.error_bound, std::numeric_limits<double>::denorm_min()) << name;
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      EXPECT_TRUE(agreement.agree) << name << "\n" << failures(agreement.findings);
      const oracle::Verdict verdict = oracle::verify(points, result);
      EXPECT_TRUE(verdict.ok) << name << "\n" << failures(verdict.findings);
    }
  }
}

// 14 points in 5-D at s = 4.9e5 whose exact Q, about 2.0e-8, lies deep inside the band
// 1e-9 s = 4.9e-4. quickhull sets two points aside and answers 0, certified (its bracket holds 0
// within the band); pqh, pqh-heap and pqh-fast prove Q > 0. DESIGN.md asks a decision to match
// the exact sign only beyond the band, so every answer is right, and the fuzz targets compare
// answers, not decisions (fuzz_replay_quality_diff replays this file through them).
TEST(Regression, DecisionsWithinTheBandMayDiffer) {
  const Points points = decoded("corpus/quality_diff/regression-decisions-within-the-band-may-differ.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  const double band = 1e-9 * points.cwiseAbs().maxCoeff();
  ASSERT_GT(exact.quality, 0.0) << "the premise: force closure";
  ASSERT_LT(exact.quality, band) << "the premise: within the band";
  int force_closure = 0;
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    EXPECT_TRUE(result.certified) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
    force_closure += result.force_closure ? 1 : 0;
  }
  EXPECT_GT(force_closure, 0) << "the premise: some algorithm proves force closure";
  EXPECT_LT(force_closure, 4) << "the premise: some algorithm answers 0 within the band";
}

// One 2-D point at (4.0e-318, 0): Q = -4.0e-318, certified within one subnormal spacing. The
// lemmas target asks "is Q above q?" at q one spacing below the answer (its move of -1e-6 s
// rounds to one spacing), inside the proved bracket, so the query rightly stays undecided. The
// target called that a finding because its band, 1e-9 s, underflowed to 0; the core's band is at
// least one spacing, and the fuzz targets now take theirs from fuzz::decision_band().
TEST(Regression, ThresholdUndecidedWithinOneSubnormalSpacing) {
  const Points points = decoded("corpus/lemmas/regression-threshold-undecided-within-one-subnormal-spacing.bin");
  const double s = points.cwiseAbs().maxCoeff();
  ASSERT_EQ(1e-9 * s, 0.0) << "the premise: 1e-9 s underflows";
  const double band = fuzz::decision_band(points);
  EXPECT_EQ(band, std::numeric_limits<double>::denorm_min());
  const Result result = quality(points, Algorithm::pqh_fast);
  ASSERT_TRUE(result.certified);
  EXPECT_LE(result.error_bound, band);
  Options asked;
  asked.threshold = result.quality - 1e-6 * s;
  ASSERT_EQ(result.quality - asked.threshold, std::numeric_limits<double>::denorm_min()) << "the premise: q one spacing below";
  const Result query = quality(points, Algorithm::pqh_fast, asked);
  EXPECT_FALSE(query.above.has_value()) << "q lies inside the proved bracket";
  EXPECT_LE(query.lower_bound, asked.threshold);
  EXPECT_LE(std::abs(query.quality - asked.threshold), band);
}

// 14 thin 4-D points near (-1.6e308, 1.5e308, -1.7e308, 4.7e307), the origin outside: the exact
// distance exceeds the largest double, so no double can be the answer. Every algorithm says so
// with numerical_failure and a message that gives s in 17 digits, and the fuzz targets accept that
// status only where the exact oracle proves the overflow (fuzz::quality_overflows()).
TEST(Regression, AHullFartherThanTheLargestDoubleIsAStatus) {
  const Points points = decoded("corpus/quality_diff/regression-hull-farther-than-the-largest-double.bin");
  ASSERT_TRUE(std::isinf(oracle::exact_quality(points).quality)) << "the premise: |Q| > DBL_MAX";
  ASSERT_TRUE(fuzz::quality_overflows(points));
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    EXPECT_EQ(result.status, Status::numerical_failure) << to_string(algorithm);
    EXPECT_NE(result.message.find("exceeds the largest double (s = 1.72622540153197"), std::string::npos)
        << to_string(algorithm) << ": " << result.message;
  }
  Points nearer = points / 4.0;  // the same set a quarter as far: every answer is a double again
  EXPECT_FALSE(fuzz::quality_overflows(nearer));
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(nearer, algorithm);
    EXPECT_TRUE(result.status == Status::ok || result.status == Status::not_full_dimensional) << to_string(algorithm) << ": " << result.message;
    EXPECT_LT(result.quality, -1e307) << to_string(algorithm);
  }
}

// 17 points in 4-D at s = 1.7e308, the origin on the hull within the band: quickhull's hull has
// facets whose planes lie farther from the origin than the largest double, exported with the
// offset inf. check_hull() checks in the input's units scaled by 2^-e (exact), where such a facet's
// offset is the mean of n . v over its vertices, so the hull passes, and a facet turned inside
// out is still refused there.
TEST(Regression, FacetsFartherThanTheLargestDoubleAreChecked) {
  const Points points = decoded("corpus/quality_diff/regression-facets-farther-than-the-largest-double.bin");
  Options options;
  options.keep_hull = true;
  const Result result = quality(points, Algorithm::quickhull, options);
  ASSERT_EQ(result.status, Status::ok) << result.message;
  std::size_t beyond = result.hull.size();
  for (std::size_t k = 0; k < result.hull.size(); ++k) {
    if (std::isinf(result.hull[k].offset)) beyond = k;
  }
  ASSERT_LT(beyond, result.hull.size()) << "the premise: a facet's offset overflows";
  const HullCheck check = check_hull(points, result, options);
  EXPECT_TRUE(check.ok()) << check.summary();
  std::vector<Facet> flipped = result.hull;
  flipped[beyond].normal = -flipped[beyond].normal;
  flipped[beyond].offset = -flipped[beyond].offset;
  EXPECT_FALSE(check_hull(points, flipped, options).ok()) << "a facet turned inside out";
}

// 8 points in 3-D, point-symmetric with collinear triples through the centre, whose nearest face
// holds five points and two more lie within 1e-9 of it. A major cycle can fail to lower |x|^2 in
// doubles (the decrease is about gap^2); stopping there leaves a certified width of 2.4e-9 s, and
// verify() rejects the witness (its tolerance is 1e-9 s). Steps that keep |x|^2 are taken up to
// d + 1 in a row, keeping the narrowest certificate: both sets reach the exact support.
TEST(Regression, WolfeStallKeepsNarrowingTheCertificate) {
  for (const char* file : {"corpus/lemmas/regression-wolfe-stall-certificate.bin",
                           "corpus/lemmas/regression-wolfe-stall-certificate-2.bin"}) {
    const Points points = decoded(file);
    ASSERT_EQ(points.rows(), 3) << file;
    const double s = points.cwiseAbs().maxCoeff();
    const MinNormResult wolfe = min_norm_point(points);
    ASSERT_EQ(wolfe.status, Status::ok) << file;
    EXPECT_LT(wolfe.error_bound, 1e-12 * s) << file << ": the stall left a width of 2.4e-9 s";
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_LT(exact.quality, 0.0) << file << ": the premise, the origin outside";
    EXPECT_LE(std::abs(wolfe.distance + exact.quality), wolfe.error_bound) << file;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
      const Result result = quality(points, algorithm);
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      EXPECT_TRUE(agreement.agree) << file << " " << to_string(algorithm) << "\n" << failures(agreement.findings);
      const oracle::Verdict verdict = oracle::verify(points, result);
      EXPECT_TRUE(verdict.ok) << file << " " << to_string(algorithm) << "\n" << failures(verdict.findings);
    }
  }
}

// A cluster within 1 of the origin plus one point at 3.4e8, and 8 subnormal points of which one is
// 1e9 times further out than the rest. Every facet of such a needle-shaped hull is thin next to
// degenerate_height (1e-7 s), so the first expansion could absorb all the facets of the initial
// simplex and find no horizon (numerical_failure). Absorption always leaves one facet outside the
// visible region. The subnormal set lies within 9.9e-323 (14 eps) of the plane y = 0, so by default
// it ends as a flat set's (Options::orientation_factor: the simplex's inradius is 3.5 eps); the
// absorption repair is checked with that rule off.
TEST(Regression, NeedleHullAbsorptionKeepsAHorizon) {
  const char* needle = "corpus/quality_diff/regression-needle-no-horizon.bin";
  ASSERT_EQ(decoded(needle).rows(), 3);
  expect_valid_hulls(needle);

  const char* subnormal = "corpus/quality_diff/regression-subnormal-no-horizon.bin";
  const Points points = decoded(subnormal);
  ASSERT_EQ(points.rows(), 3);
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  EXPECT_EQ(quality(points, Algorithm::quickhull).status, Status::not_full_dimensional) << "too thin to orient";
  expect_exact_and_certified(points, exact);
  Options engine_only;
  engine_only.orientation_factor = 0.0;
  expect_hulls_pass(subnormal, points, {}, engine_only);
  expect_exact_and_certified(points, exact, engine_only);
}

// Cross-polytopes of radius 0.5 or 1/32 with one vertex nudged by 2e-289 or by 4.9e-324 (the least
// subnormal). The centroid, 1.7e-290, squares to 0 in Eigen's norm(); 4.9e-324 over n is below every
// double, and radius / |c| overflows. Either way an interior point -2^k c aimed in doubles lands far
// outside conv(P), so verify() takes |c| and the step as powers of two from the exact sum.
TEST(Regression, TinyCentroidStillGivesAnInteriorCertificate) {
  for (const char* file : {"corpus/quality_diff/regression-tiny-centroid-norm.bin",
                           "corpus/quality_diff/regression-subnormal-centroid.bin",
                           "corpus/lemmas/regression-subnormal-centroid.bin"}) {
    const Points points = decoded(file);
    // The exact centroid is the nudge over n (the +-r cancel exactly); its square underflows.
    double nudge = std::numeric_limits<double>::infinity();
    for (const double value : points.reshaped()) nudge = value != 0.0 ? std::min(nudge, std::abs(value)) : nudge;
    ASSERT_LT(nudge, 1e-280) << file << ": the premise, a tiny nudge";
    const double centroid = nudge / static_cast<double>(points.cols());
    ASSERT_EQ(centroid * centroid, 0.0) << file << ": the premise, the centroid's squared norm underflows";
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_GT(exact.quality, 0.0) << file;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
      const Result result = quality(points, algorithm);
      const oracle::Verdict verdict = oracle::verify(points, result);
      EXPECT_TRUE(verdict.ok) << file << " " << to_string(algorithm) << "\n" << failures(verdict.findings);
      EXPECT_EQ(verdict.certificate, "facet+positive_combination") << file << " " << to_string(algorithm);
    }
  }
}

// 9 points at 1.2e103 whose differences are 1e-6 of that, and 3 within 1e-2 of the origin; the exact Q
// is -1.3e-3, 0 within 1e-9 s. The core answers 0, but a nearest facet thick at that conditioning
// sits 1.2e96 (1e-7 s) from supporting the points, so the facet certificate cannot prove the claim,
// and Wolfe's bound alone (1.3e89) does not cover the hull's side. A zero claim is proved by its
// witness's plane when that supports the points within t, and the bound of an unseparated outside
// run adds the nearest facet's offset plus its reach.
TEST(Regression, ZeroClaimIsProvedByTheWitnessPlane) {
  const Points points = decoded("corpus/lemmas/regression-zero-claim-witness-plane.bin");
  const double s = points.cwiseAbs().maxCoeff();
  ASSERT_GT(s, 1e100);
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_LT(exact.quality, 0.0);
  ASSERT_LT(-exact.quality, 1e-9 * s) << "the premise: Q is 0 within the tolerance";
  Options options;
  options.keep_hull = true;
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm, options);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_EQ(result.quality, 0.0) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
    EXPECT_EQ(verdict.certificate, "witness-plane") << to_string(algorithm);
    // The bound covers the hull's side: the nearest facet's plane, moved out to support every
    // point, is that far from the origin. The run's own facet supports the points within t (the
    // dent rule of absorb_for_convexity absorbs the facets that would tilt it).
    double reach = 0.0;
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      reach = std::max(reach, result.nearest_normal.dot(points.col(j)) - result.nearest_offset);
    }
    EXPECT_LT(reach, 1e-9 * s) << to_string(algorithm);
    EXPECT_GE(result.error_bound, result.nearest_offset + reach) << to_string(algorithm);
  }
}

// 20 points of a 3-D disc 5.6e-12 below the origin, the exact Q -4.1e-12. Every algorithm returns the
// exact support, but the witness x* in doubles, 4e-12 long, carries a direction error of about
// u s / |x*|, and a Wolfe test through x* itself falls 2.9e-7 short of optimal. verify() settles such
// a witness by exact Wolfe from its support ("witness+exact-wolfe").
TEST(Regression, ShortWitnessIsSettledByExactWolfe) {
  const Points points = decoded("corpus/quality_diff/regression-witness-direction.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_LT(exact.quality, 0.0);
  ASSERT_LT(-exact.quality, 1e-10) << "the premise: a witness far shorter than s";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
    EXPECT_EQ(verdict.certificate, "witness+exact-wolfe") << to_string(algorithm);
    EXPECT_LE(verdict.lower_bound, exact.quality) << to_string(algorithm);
    EXPECT_GE(verdict.upper_bound, exact.quality) << to_string(algorithm);
  }
}

// Point sets mixing a unit-scale cluster with points at 1e13 (and, in the second, at 1e140), the
// exact Q 0 within 1e-9 s. The core answers 0, right, while the nearest facet's offset is -0.53 in
// the first (a thick facet 0.93 from supporting): comparing the claim with that offset would call
// the 0.53 difference a bound the core exceeded. A facet proves only Q <= offset + violation, and
// verify() checks the claim against that.
TEST(Regression, ZeroClaimFacetBoundsQFromAboveOnly) {
  // A facet that does not support the points (offset + violation still bounds Q) is tested on a
  // hand-made claim, Verify.ZeroClaimFacetNeedNotSupportThePoints: with refined planes no corpus
  // run ends on such a facet.
  for (const char* file : {"corpus/lemmas/regression-zero-claim-facet-bracket.bin",
                           "corpus/quality_diff/regression-zero-claim-facet-bracket.bin",
                           "corpus/quality_diff/regression-refined-plane-hull-2.bin"}) {
    const Points points = decoded(file);
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_LE(std::abs(exact.quality), 1e-9 * points.cwiseAbs().maxCoeff()) << file << ": the premise, Q is 0";
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const Result result = quality(points, algorithm);
      ASSERT_EQ(result.quality, 0.0) << file << " " << to_string(algorithm);
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      EXPECT_TRUE(agreement.agree) << file << " " << to_string(algorithm) << "\n" << failures(agreement.findings);
      const oracle::Verdict verdict = oracle::verify(points, result);
      EXPECT_TRUE(verdict.ok) << file << " " << to_string(algorithm) << "\n" << failures(verdict.findings);
      EXPECT_EQ(verdict.certificate, "facet") << file << " " << to_string(algorithm);
      EXPECT_GE(verdict.upper_bound, exact.quality) << file << " " << to_string(algorithm);
    }
  }
}

// 7 points within 0.6 of the origin and one at 1.07e9, the exact Q 0.0164. Counting only the nearest
// facet's rounding, every engine algorithm would answer 0.0297 (within 1e-9 s) with an error bound of
// 9e-5, a bound that lies: the needle facets through the far point carry offsets uncertain by far
// more. The inside bound counts every facet's (Engine::shortfall).
TEST(Regression, InsideBoundCountsEveryFacetsRounding) {
  const Points points = decoded("corpus/quality_diff/regression-needle-facet-shortfall.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_GT(exact.quality, 0.0);
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
  }
}

// 3 points in 3-D, one at 6e147 along z, two (a duplicate) at 3.8e154 along y. Wolfe's minor cycle
// drops the 2.6e-14 weight that moves the first point to the min-norm point, and the corral's own
// direction certifies nothing: the bound would equal the distance and every algorithm answer 0
// against the exact -6.0e147 (160 times the tolerance). The certificate also tries the undropped
// affine minimiser's direction.
TEST(Regression, DroppedWeightStillGivesACertificate) {
  const Points points = decoded("corpus/lemmas/regression-wolfe-dropped-weight.bin");
  const double s = points.cwiseAbs().maxCoeff();
  const MinNormResult wolfe = min_norm_point(points);
  ASSERT_EQ(wolfe.status, Status::ok);
  EXPECT_LT(wolfe.error_bound, 1e-9 * s) << "the bound had equalled the distance";
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_LT(exact.quality, -1e-9 * s) << "the premise: clearly outside";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    EXPECT_LT(result.quality, 0.0) << to_string(algorithm);
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
  }
}

// 5 points in 5-D, flat (the first coordinate is 0), one at s = 3e-310 along y and four within
// 1e-7 s of the origin. Wolfe's first corral is the nearest point; the far point and a near one tie
// as most opposed (both dots are exactly 0), and the far one enters with a weight of 9e-15, below
// weight_tolerance, and is dropped again. Taking it d + 1 times would leave the bound the whole
// distance and the answer 0 against the exact -8.8e-8 s, so a point whose step leaves the corral as
// it was is refused until the corral changes. Scaled up by 2^1000 the set behaves the same: it is
// the fine features, not the subnormals.
TEST(Regression, WolfeRefusesAPointThatLeavesTheCorralUnchanged) {
  const std::string file = "corpus/quality_diff/regression-wolfe-refused-point.bin";
  const Points points = decoded(file);
  ASSERT_LT(oracle::exact_quality(points).quality, -1e-9 * points.cwiseAbs().maxCoeff()) << "the premise: clearly outside";
  expect_sharp_wolfe(file, 1e-9, "the bound had equalled the distance");
}

// 6 points within 1e-7 s of each other and one at s = 2.3e-305. The hull engine cannot resolve
// features below degenerate_height (1e-7 s), so it ends inside at 1.8e-7 s with an honest bound of
// 3e-4 s, while the origin is 2e-7 s outside. When an inside bound leaves the sign open, Wolfe's
// min-norm point settles it whenever its own bracket excludes 0.
TEST(Regression, WideInsideBoundIsSettledByTheMinNormPoint) {
  const Points points = decoded("corpus/lemmas/regression-wide-inside-bound.bin");
  const double s = points.cwiseAbs().maxCoeff();
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_LT(exact.quality, -1e-9 * s) << "the premise: clearly outside";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    EXPECT_LT(quality(points, algorithm).quality, 0.0) << to_string(algorithm);
  }
  expect_exact_and_certified(points, exact);
}

// 8 points in 3-D, flat, point-symmetric with collinear triples. Wolfe stops on an edge {0, 6} whose
// affine minimiser sits 4e-8 along the face from the min-norm point of the triangle {0, 5, 6}; the
// distance is exact (second order) and the core's certificate 5e-14 wide, but verify()'s Wolfe test
// through x* finds a gap of 3.6e-8 against 1.9e-8 (first order). The triangle's minimiser, though
// its |x|^2 is one ulp larger, is taken whenever its certificate is narrower, as any point of conv(P)
// gives a valid bracket.
TEST(Regression, WitnessOnTheFaceNotOnlyOnItsEdge) {
  const Points points = decoded("corpus/lemmas/regression-witness-off-along-face.bin");
  const MinNormResult wolfe = min_norm_point(points);
  ASSERT_EQ(wolfe.status, Status::ok);
  EXPECT_EQ(wolfe.indices.size(), 3U) << "the witness had stayed on the edge {0, 6}";
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  expect_exact_and_certified(points, exact);
}

// 4-D cubes +-0.5 with a duplicate vertex and nudged ones (3.6e-12, 7.5e-9). With QR planes alone, a
// facet built over four nearly coplanar points of a face is thick (0.077) and tilted, a point 1.3e-8
// beyond it, and its offset 0.4999999869 against the exact 0.5 is 26 times the 1e-9 s contract,
// though within the honest bound. A Lemma 2 facet with a point beyond it is refitted through its
// coplanar cloud (hull/refit.h) and reported as a merged facet. On these files the thick facet's
// plane is refined (hull/refined_plane.h) and a refined thin facet is built, so neither needs the
// refit.
TEST(Regression, ThickNearestFacetIsRefitted) {
  for (const auto& [file, merged] : {std::pair{"corpus/lemmas/regression-cube-degenerate-nearest-facet.bin", false},
                                     std::pair{"corpus/lemmas/regression-cube-degenerate-nearest-facet-2.bin", false}}) {
    const Points points = decoded(file);
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    ASSERT_EQ(exact.quality, 0.5) << file;
    for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
      const Result result = quality(points, algorithm);
      EXPECT_NEAR(result.quality, 0.5, 1e-9) << file << " " << to_string(algorithm);
      if (merged) {
        EXPECT_GT(result.nearest_facet.size(), 4U) << file << " " << to_string(algorithm) << ": a merged facet";
      }
    }
    expect_exact_and_certified(points, exact);
  }
}

// The refit on other inputs with a point 1e-8 to 1e-7 s beyond the facet a run could end on:
// - 11 points in 3-D at s = 3e197, four of them equal; the origin 5.6e-8 s inside. A facet {8, 0, 6}
//   can lose point 7 within its thickness; the true facet {6, 7, 8} is among the refit's candidates.
// - s = 4.4e-308: the origin is input point 0, so Q = 0 exactly, and an outside run's facet can be
//   2.9e-8 s from supporting: no certificate for the 0.
// - s = 32: the exact Q is 3.6e-15, a run's facet 1e-8 s from supporting, so the 0 needs another
//   certificate.
// - 6-D, s = 1.2e103, two points near the origin: the refitted plane (U = 0 within 1e-106 s) touches
//   the points at the run's own vertices only, so a merged facet lists its cloud.
// With the engine's other rules none of these runs needs the refit: the first keeps point 7
// (Engine::rescue_coplanar finds it beyond a neighbour of the facet it was coplanar with, before the
// run ends), the second absorbs the horizon facet its apex lies above where the cone would be concave
// (absorb_for_convexity), and the other two refine their thin facets' planes (hull/refined_plane.h),
// so the facet each run ends on supports the points.
TEST(Regression, RefittedFacetCertifiesTheAnswer) {
  for (const char* file : {"corpus/quality_diff/regression-refit-thick-nearest-facet.bin",
                           "corpus/lemmas/regression-refit-origin-on-the-hull.bin",
                           "corpus/lemmas/regression-refit-zero-claim.bin",
                           "corpus/lemmas/regression-refit-touches-its-own-vertices.bin"}) {
    const Points points = decoded(file);
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_TRUE(exact.status == Status::ok || exact.status == Status::not_full_dimensional) << file;
    expect_exact_and_certified(points, exact);
  }
}

// 8 points in 3-D, point-symmetric with collinear triples (like regression-witness-off-along-face.bin).
// Wolfe's third step raises |x|^2 by one ulp; ending there leaves a certified width of 1.8e-9
// (verify()'s Wolfe test: 1.2e-9), while the face it would reach is 3.7e-10 nearer. A rise within the
// rounding of |x|^2 counts as a stall.
TEST(Regression, WolfeTakesAStepThatRisesWithinRounding) {
  expect_sharp_wolfe("corpus/lemmas/regression-wolfe-rounding-rise.bin", 1e-12, "the run had stopped at 1.8e-9");
}

// 8 points in 3-D at s = 4, the min-norm point (1.9e-6 from the origin) on the triangle {0, 1, 2} with
// a weight of 9.1e-13 on point 1. Wolfe stops on the edge {0, 2} (the step to 1 is dropped below
// weight_tolerance), and a single probe would take point 4, the most opposed to the edge, whose face
// certifies only 2.4e-7 (verify(): 4e-9). The d + 1 most opposed points are each probed.
TEST(Regression, WolfeProbesSeveralOpposedPoints) {
  expect_sharp_wolfe("corpus/lemmas/regression-wolfe-tiny-weight.bin", 1e-12, "the certificate had been 2.4e-7 wide");
}

}  // namespace
}  // namespace pqh
