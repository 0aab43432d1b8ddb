// Properties of the quality that hold for every point set, checked by RapidCheck on small sets.
// A failure prints its seed; rerun it with RC_PARAMS="seed=N" (and "reproduce=..." as printed).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <Eigen/QR>

#include "../ball_bound.h"
#include "generators.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"

namespace pqh {
namespace {

using properties::agreement_tolerance;
using properties::small_point_set;

Result run(const Points& points, Algorithm algorithm = Algorithm::pqh) {
  Result result = quality(points, algorithm);
  RC_ASSERT(result.status == Status::ok || result.status == Status::not_full_dimensional);
  return result;
}

RC_GTEST_PROP(Quality, InvariantUnderRotation, ()) {
  const Points points = *small_point_set();
  const auto d = points.rows();
  Eigen::MatrixXd gaussian(d, d);
  for (Eigen::Index i = 0; i < gaussian.size(); ++i) gaussian.data()[i] = *rc::gen::inRange(-1000, 1001) / 1000.0 + 1e-3;
  const Eigen::MatrixXd rotation = Eigen::HouseholderQR<Eigen::MatrixXd>(gaussian).householderQ();
  const Result before = run(points);
  const Result after = run(rotation * points);
  // A rotation moves every point by rounding only, so Q moves by the sum of both error bounds
  // plus the rotation's own rounding (d ulps of the scale).
  RC_ASSERT(std::abs(before.quality - after.quality) <=
            before.error_bound + after.error_bound + agreement_tolerance(points));
}

RC_GTEST_PROP(Quality, ScalesExactlyByPowersOfTwo, ()) {
  const Points points = *small_point_set();
  const int k = *rc::gen::inRange(-40, 41);
  const double s = std::ldexp(1.0, k);
  const Result before = run(points);
  const Result after = run(s * points);
  // Scaling by 2^k is exact in binary floating point and every tolerance is relative to the data,
  // so the whole computation scales exactly: equality, not closeness.
  RC_ASSERT(after.quality == s * before.quality);
  RC_ASSERT(after.force_closure == before.force_closure);
}

RC_GTEST_PROP(Quality, InvariantUnderPermutationAndDuplication, ()) {
  const Points points = *small_point_set();
  const auto n = points.cols();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  // Fisher-Yates with RapidCheck's choices (this RapidCheck has no gen::shuffle).
  std::vector<Eigen::Index> shuffled = order;
  for (std::size_t i = shuffled.size() - 1; i > 0; --i) {
    std::swap(shuffled[i], shuffled[*rc::gen::inRange<std::size_t>(0, i + 1)]);
  }
  const int copies = *rc::gen::inRange(0, 4);
  Points other(points.rows(), n + copies);
  for (Eigen::Index j = 0; j < n; ++j) other.col(j) = points.col(shuffled[static_cast<std::size_t>(j)]);
  for (int c = 0; c < copies; ++c) other.col(n + c) = points.col(*rc::gen::inRange<Eigen::Index>(0, n));
  const Result before = run(points);
  const Result after = run(other);
  RC_ASSERT(std::abs(before.quality - after.quality) <= before.error_bound + after.error_bound);
}

RC_GTEST_PROP(Quality, AddingAPointInsideLeavesItUnchanged, ()) {
  const Points points = *small_point_set();
  const auto n = points.cols();
  // A convex combination of two points lies in the hull, so the hull is unchanged.
  const Eigen::Index a = *rc::gen::inRange<Eigen::Index>(0, n);
  const Eigen::Index b = *rc::gen::inRange<Eigen::Index>(0, n);
  const double t = *rc::gen::inRange(0, 1025) / 1024.0;
  Points more(points.rows(), n + 1);
  more << points, (1 - t) * points.col(a) + t * points.col(b);
  const Result before = run(points);
  const Result after = run(more);
  RC_ASSERT(std::abs(before.quality - after.quality) <=
            before.error_bound + after.error_bound + agreement_tolerance(points));
}

RC_GTEST_PROP(Quality, AddingAnyPointNeverDecreasesIt, ()) {
  const Points points = *small_point_set();
  Points more(points.rows(), points.cols() + 1);
  Eigen::VectorXd extra(points.rows());
  for (Eigen::Index i = 0; i < extra.size(); ++i) extra[i] = *rc::gen::inRange(-16, 17) / 16.0;
  more << points, extra;
  const Result before = run(points);
  const Result after = run(more);
  // conv grows, so the inside distance grows and the outside distance shrinks: Q never decreases.
  RC_ASSERT(after.quality >= before.quality - before.error_bound - after.error_bound);
}

RC_GTEST_PROP(Quality, AlgorithmsAgree, ()) {
  const Points points = *small_point_set();
  const Result quickhull = run(points, Algorithm::quickhull);
  for (Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result other = run(points, algorithm);
    RC_ASSERT(other.status == quickhull.status);
    RC_ASSERT(other.force_closure == quickhull.force_closure);
    RC_ASSERT(std::abs(other.quality - quickhull.quality) <= other.error_bound + quickhull.error_bound);
  }
}

// Once the origin is inside (Lemma 1), the partial hull's inscribed-ball bound (BallBound) never
// decreases as PQH expands, and never exceeds the final Q.
RC_GTEST_PROP(Quality, PqhLowerBoundIsMonotone, ()) {
  const Points points = *small_point_set();
  for (Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap}) {
    BallBound recorder;
    const Result result = quality(points, algorithm, {}, &recorder);
    RC_ASSERT(result.status == Status::ok || result.status == Status::not_full_dimensional);
    for (std::size_t i = 1; i < recorder.bounds.size(); ++i) {
      RC_ASSERT(recorder.bounds[i] >= recorder.bounds[i - 1] - result.error_bound);
    }
    for (double bound : recorder.bounds) RC_ASSERT(bound <= result.quality + result.error_bound);
  }
}

RC_GTEST_PROP(Quality, SignsAgreeWithTheExactOracle, ()) {
  const Points points = *small_point_set();
  const oracle::ExactResult exact = oracle::exact_quality(points);
  RC_ASSERT(exact.status == Status::ok || exact.status == Status::not_full_dimensional);
  const double tolerance = agreement_tolerance(points);
  for (Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = run(points, algorithm);
    // DESIGN.md: the decision must match the exact sign whenever |exact| > 1e-9 s.
    if (std::abs(exact.quality) > tolerance) RC_ASSERT(result.force_closure == (exact.sign > 0));
    RC_ASSERT(std::abs(result.quality - exact.quality) <= tolerance);
  }
}

// Slabs of width 1e-16 to 1e-9 (one coordinate squashed, then a random rotation), around the
// threshold where a run ends as a flat set's because its simplex is too thin to orient
// (Options::orientation_factor): every algorithm agrees with the exact oracle, within its own
// error bound and DESIGN.md's rule, on either side of the threshold.
RC_GTEST_PROP(Quality, ThinSlabsAgreeWithTheExactOracle, ()) {
  Points points = *small_point_set();
  const auto d = points.rows();
  const int exponent = *rc::gen::inRange(-53, -29);
  points.row(d - 1) *= std::ldexp(1.0, exponent);
  Eigen::MatrixXd gaussian(d, d);
  for (Eigen::Index i = 0; i < gaussian.size(); ++i) gaussian.data()[i] = *rc::gen::inRange(-1000, 1001) / 1000.0 + 1e-3;
  const Eigen::MatrixXd rotation = Eigen::HouseholderQR<Eigen::MatrixXd>(gaussian).householderQ();
  points = rotation * points;
  const oracle::ExactResult exact = oracle::exact_quality(points);
  RC_ASSERT(exact.status == Status::ok || exact.status == Status::not_full_dimensional);
  const double tolerance = agreement_tolerance(points);
  bool too_thin = false;
  for (Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = run(points, algorithm);
    too_thin = too_thin || result.message.find("too thin to orient") != std::string::npos;
    if (std::abs(exact.quality) > tolerance) RC_ASSERT(result.force_closure == (exact.sign > 0));
    RC_ASSERT(std::abs(result.quality - exact.quality) <= tolerance);
    RC_ASSERT(std::abs(result.quality - exact.quality) <= result.error_bound + std::numeric_limits<double>::denorm_min());
  }
  RC_CLASSIFY(too_thin, "ended as too thin to orient");
}

}  // namespace
}  // namespace pqh
