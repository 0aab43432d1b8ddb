// Threshold queries and anytime bounds (Options::threshold, Options::max_expansions,
// Observer::on_bounds), checked against the full run's certified answer and analytic qualities.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hull_test_support.h"
#include "pqh/wrench.h"

namespace pqh {
namespace {

constexpr Algorithm kAlgorithms[] = {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast};

Points bar_grasp(std::uint64_t seed, int edges) {
  const WrenchResult wrenches = build_wrenches(sample_grasp(Object::bar, 4, edges, 0.5, seed));
  EXPECT_TRUE(wrenches.outcome.is_ok()) << wrenches.outcome.message;
  return wrenches.wrenches;
}

Result asked(const Points& points, Algorithm algorithm, double threshold) {
  Options options;
  options.threshold = threshold;
  return quality(points, algorithm, options);
}

// Two proved brackets on the same exact Q must meet.
void expect_brackets_meet(const Result& a, const Result& b, const std::string& what) {
  EXPECT_LE(a.lower_bound, b.upper_bound) << what;
  EXPECT_LE(b.lower_bound, a.upper_bound) << what;
}

// The answer the full run's certified bracket gives, or empty when it holds q.
std::optional<bool> side_of(const Result& full, double q) {
  if (full.lower_bound > q) return true;
  if (full.upper_bound <= q) return false;
  return std::nullopt;
}

// A threshold answer on a set whose full answer is certified: decided wherever the full bracket
// decides, consistent with it, and its own bracket meets the full one.
void expect_consistent(const Points& points, const Result& full, double q, const std::string& what) {
  for (const Algorithm algorithm : kAlgorithms) {
    const Result result = asked(points, algorithm, q);
    const std::string where = what + " " + std::string(to_string(algorithm)) + " q = " + std::to_string(q);
    ASSERT_TRUE(result.status == Status::ok || result.status == Status::not_full_dimensional) << where << result.message;
    EXPECT_EQ(result.threshold, q) << where;
    expect_brackets_meet(result, full, where);
    const std::optional<bool> expected = side_of(full, q);
    if (expected.has_value()) {
      ASSERT_TRUE(result.above.has_value()) << where << ": undecided with [" << result.lower_bound << ", "
                                            << result.upper_bound << "]";
      EXPECT_EQ(*result.above, *expected) << where;
    } else if (result.above.has_value()) {
      // Undecided by the full bracket: a decision is still owed to be on q's proved side.
      EXPECT_TRUE(*result.above ? result.lower_bound > q : result.upper_bound <= q) << where;
    }
    if (result.above.has_value()) {
      EXPECT_TRUE(*result.above ? result.lower_bound > q : result.upper_bound <= q) << where;
    } else {
      EXPECT_LE(std::abs(result.quality - q), 1e-9 * points.cwiseAbs().maxCoeff()) << where;
    }
  }
}

// The cross-polytope's facets lie at a / sqrt(d): thresholds below, at and above it.
TEST(Threshold, CrossPolytopeAnswersEitherSideAndNullOnTheAnswer) {
  for (const int d : {2, 3, 4, 6}) {
    const Points points = test::cross_polytope(d, 1.0);
    const double q = 1.0 / std::sqrt(static_cast<double>(d));
    for (const Algorithm algorithm : kAlgorithms) {
      EXPECT_EQ(asked(points, algorithm, 0.5 * q).above, std::optional<bool>(true)) << d;
      EXPECT_EQ(asked(points, algorithm, 1.5 * q).above, std::optional<bool>(false)) << d;
      const Result on = asked(points, algorithm, q);
      EXPECT_LE(std::abs(on.quality - q), 1e-9) << d << " " << to_string(algorithm);
      if (on.above.has_value()) {
        EXPECT_TRUE(*on.above ? on.lower_bound > q : on.upper_bound <= q);
      }
    }
  }
}

// Outside origins: pqh-fast's Wolfe bracket answers with no hull at all.
TEST(Threshold, OutsideOriginIsBelowAnyPositiveThreshold) {
  const Points points = test::cube_vertices(6, 0.5, 1.25);  // Q = -0.75
  const Result fast = asked(points, Algorithm::pqh_fast, 0.0);
  EXPECT_EQ(fast.above, std::optional<bool>(false));
  EXPECT_EQ(fast.stats.hyperplanes_created, 0);
  EXPECT_EQ(asked(points, Algorithm::pqh_fast, -1.0).above, std::optional<bool>(true));
  for (const Algorithm algorithm : kAlgorithms) {
    EXPECT_EQ(asked(points, algorithm, -0.5).above, std::optional<bool>(false)) << to_string(algorithm);
  }
}

// Bar grasps, force closure and not: every threshold between the 0.2 and 1.8 multiples of Q
// is answered as the full certified bracket says, and a query above or below Q stops early.
TEST(Threshold, BarGraspsAgreeWithTheFullAnswer) {
  int stopped = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Points points = bar_grasp(seed, 8);
    const Result full = quality(points);
    ASSERT_TRUE(full.certified) << seed;
    const double s = points.cwiseAbs().maxCoeff();
    for (const double q : {full.quality - 0.01 * s, full.quality * 0.2, full.quality * 0.9, full.quality,
                           full.quality * 1.1, full.quality * 1.8, full.quality + 0.01 * s}) {
      expect_consistent(points, full, q, "seed " + std::to_string(seed));
    }
    const Result high = asked(points, Algorithm::pqh_heap, full.quality + 0.01 * s);
    stopped += high.stopped_by == "threshold" ? 1 : 0;
  }
  EXPECT_GT(stopped, 20) << "a threshold far above Q should stop most runs before Lemma 2";
}

// The boundary cases: the origin on a facet (Q = 0) and flat sets. A threshold of 0 is undecided
// only within the agreement band; a negative one is above, a positive one below.
TEST(Threshold, OriginOnAFacetAndFlatSets) {
  Points on_facet = test::cube_vertices(4, 0.5, 0.5);  // the origin on the facet x_0 = 0
  Points flat = test::cube_vertices(3, 0.5);
  flat.row(2).setZero();
  for (const Points& points : {on_facet, flat}) {
    const Result full = quality(points);
    ASSERT_TRUE(full.certified);
    for (const double q : {-0.1, 0.0, 0.1}) expect_consistent(points, full, q, "boundary");
  }
}

// max_expansions: each bracket holds the full answer, the upper ends never rise, and enough
// expansions end the run with no stop at all.
TEST(AnytimeBounds, MaxExpansionsBracketsHoldTheAnswer) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Points points = bar_grasp(seed, 8);
    const Result full = quality(points, Algorithm::pqh_heap);
    ASSERT_TRUE(full.certified);
    double previous_upper = std::numeric_limits<double>::infinity();
    for (std::int64_t n = 0; n <= full.stats.iterations + 1; ++n) {
      Options options;
      options.max_expansions = n;
      const Result partial = quality(points, Algorithm::pqh_heap, options);
      ASSERT_EQ(partial.status, Status::ok) << partial.message;
      expect_brackets_meet(partial, full, "seed " + std::to_string(seed) + " n = " + std::to_string(n));
      // The least support so far never rises; its rounding bound may move by a few units of s.
      EXPECT_LE(partial.upper_bound, previous_upper + 1e-12) << seed << " " << n;
      previous_upper = partial.upper_bound;
      if (n < full.stats.iterations) {
        EXPECT_EQ(partial.stopped_by, "max_expansions") << seed << " " << n;
        EXPECT_LE(partial.stats.iterations, n);
      }
    }
    Options enough;
    enough.max_expansions = full.stats.iterations + 1;
    const Result whole = quality(points, Algorithm::pqh_heap, enough);
    EXPECT_TRUE(whole.stopped_by.empty());
    EXPECT_EQ(whole.quality, full.quality);
  }
}

class BoundsRecorder : public Observer {
 public:
  [[nodiscard]] bool wants_bounds() const override { return true; }
  void on_bounds(double lower, double upper) override { brackets.emplace_back(lower, upper); }
  std::vector<std::pair<double, double>> brackets;
};

// on_bounds after each expansion: brackets that hold the certified answer and close on it.
TEST(AnytimeBounds, ObserverBracketsCloseOnTheAnswer) {
  for (const Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap, Algorithm::quickhull}) {
    const Points points = test::uniform_cube(6, 300, 7);
    BoundsRecorder recorder;
    const Result result = quality(points, algorithm, {}, &recorder);
    ASSERT_TRUE(result.certified);
    ASSERT_EQ(static_cast<std::int64_t>(recorder.brackets.size()), result.stats.iterations) << to_string(algorithm);
    for (const auto& [lower, upper] : recorder.brackets) {
      EXPECT_LE(lower, result.upper_bound) << to_string(algorithm);
      EXPECT_GE(upper, result.lower_bound) << to_string(algorithm);
    }
    // Once the partial hull holds the origin, its lower end is positive (the cube's Q is ~0.4).
    EXPECT_GT(recorder.brackets.back().first, 0.0) << to_string(algorithm);
  }
}

// An observer that does not ask for bounds gets none and costs no certify() per expansion.
TEST(AnytimeBounds, NoBoundsUnlessAsked) {
  class Silent : public Observer {
   public:
    void on_bounds(double, double) override { ++calls; }
    int calls{0};
  } silent;
  const Result result = quality(test::uniform_cube(6, 200, 3), Algorithm::pqh_heap, {}, &silent);
  ASSERT_TRUE(result.certified);
  EXPECT_EQ(silent.calls, 0);
}

TEST(Threshold, InfiniteThresholdIsInvalidInput) {
  const Points points = test::cross_polytope(3, 1.0);
  for (const double q : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    const Result result = asked(points, Algorithm::pqh_fast, q);
    EXPECT_EQ(result.status, Status::invalid_input);
    EXPECT_NE(result.message.find("threshold"), std::string::npos) << result.message;
    EXPECT_FALSE(result.above.has_value());
  }
}

TEST(Threshold, NoThresholdLeavesAboveEmpty) {
  const Result result = quality(test::cross_polytope(3, 1.0));
  EXPECT_TRUE(std::isnan(result.threshold));
  EXPECT_FALSE(result.above.has_value());
  EXPECT_TRUE(result.stopped_by.empty());
}

}  // namespace
}  // namespace pqh
