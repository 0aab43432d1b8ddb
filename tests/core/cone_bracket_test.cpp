// Tests for core/src/cone_bracket.cpp: the circumscribed pyramid's geometry, the bracket's order,
// exact qualities of finer pyramids inside it, its collapse without a cone, and bad grasps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "pqh/cone_bracket.h"
#include "pqh/objects.h"
#include "pqh/oracle.h"

namespace pqh {
namespace {

// cone_edges() rounds cos, sin and the tangent basis: a few ulps of the unit normal.
constexpr double kGeometryTolerance = 16 * std::numeric_limits<double>::epsilon();

// Seeds of 4-contact bar grasps (pqh grasp --object bar --contacts 4 --seed S): 1..kSeeds.
constexpr std::uint64_t kSeeds = 40;

Grasp bar(int edges, std::uint64_t seed, ContactModel model = ContactModel::hard) {
  Grasp grasp = sample_grasp(Object::bar, 4, edges, 0.5, seed);
  grasp.model = model;
  return grasp;
}

// The seeds whose 4-edge inscribed pyramid is proved force closure. The k-edge pyramid's edges are
// among the 2k-edge one's (theta_j = 2 pi j / k), so every finer power-of-two pyramid is too.
std::vector<std::uint64_t> force_closure_seeds() {
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    if (cone_bracket(bar(4, seed)).inscribed.lower_bound > 0.0) seeds.push_back(seed);
  }
  return seeds;
}

double exact_quality_of(const Grasp& grasp) {
  const WrenchResult wrenches = build_wrenches(grasp);
  EXPECT_TRUE(wrenches.outcome.is_ok()) << wrenches.outcome.message;
  const oracle::ExactResult exact = oracle::exact_quality(wrenches.wrenches);
  EXPECT_TRUE(exact.status == Status::ok || exact.status == Status::not_full_dimensional) << exact.message;
  return exact.quality;  // rounded to nearest: monotone, so a double bound below the exact Q stays below it
}

TEST(CircumscribedFriction, SideMidpointsTouchTheCircleOfRadiusMu) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (const int k : {3, 4, 7, 8, 64}) {
    const double mu = 0.7;
    const double outer = circumscribed_friction(mu, k);
    EXPECT_GT(outer, mu) << "k = " << k;
    const Eigen::Matrix3Xd edges = cone_edges(n, outer, k);
    for (int j = 0; j < k; ++j) {
      // Each edge's tangential part has length mu / cos(pi/k); the midpoint of a side, mu.
      const Eigen::Vector3d vertex = edges.col(j) - n;
      EXPECT_NEAR(vertex.norm(), mu / std::cos(std::numbers::pi / k), kGeometryTolerance) << "k = " << k;
      const Eigen::Vector3d midpoint = 0.5 * (edges.col(j) + edges.col((j + 1) % k)) - n;
      EXPECT_NEAR(midpoint.dot(n), 0.0, kGeometryTolerance);
      EXPECT_NEAR(midpoint.norm(), mu, kGeometryTolerance) << "k = " << k << ", side " << j;
    }
  }
  EXPECT_DOUBLE_EQ(circumscribed_friction(1.0, 4), std::numbers::sqrt2);
  EXPECT_DOUBLE_EQ(circumscribed_friction(1.0, 3), 2.0);
  EXPECT_EQ(circumscribed_friction(0.0, 8), 0.0);
}

TEST(ConeBracket, InscribedEndIsTheGraspsOwnQualityAndTheEndsAreOrdered) {
  int force_closure = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Grasp grasp = bar(8, seed);
    const ConeBracket bracket = cone_bracket(grasp);
    ASSERT_TRUE(bracket.outcome.is_ok()) << "seed " << seed << ": " << bracket.outcome.message;
    // The inscribed end is what quality() says of the grasp as given, bit for bit.
    const Result own = quality(build_wrenches(grasp).wrenches);
    EXPECT_EQ(bracket.inscribed.quality, own.quality) << "seed " << seed;
    EXPECT_EQ(bracket.true_cone_lower, own.lower_bound) << "seed " << seed;
    EXPECT_EQ(bracket.true_cone_upper, bracket.circumscribed.upper_bound) << "seed " << seed;
    EXPECT_DOUBLE_EQ(bracket.circumscribed_friction, 0.5 / std::cos(std::numbers::pi / 8));
    // W- is inside W+, so Q- <= Q+; each end inside its own proved bracket.
    EXPECT_LE(bracket.inscribed.quality, bracket.circumscribed.quality) << "seed " << seed;
    EXPECT_LE(bracket.true_cone_lower, bracket.inscribed.quality) << "seed " << seed;
    EXPECT_LE(bracket.circumscribed.quality, bracket.true_cone_upper) << "seed " << seed;
    EXPECT_TRUE(bracket.certified) << "seed " << seed;
    EXPECT_EQ(bracket.certified, bracket.inscribed.certified && bracket.circumscribed.certified);
    if (bracket.inscribed.force_closure) ++force_closure;
  }
  // Both kinds of grasp are among the seeds, so both signs of Q were ordered above.
  EXPECT_GT(force_closure, 0);
  EXPECT_LT(force_closure, static_cast<int>(kSeeds));
}

// The exact Q of the fine pyramid inscribed in the cones (W-_coarse within it, within the true set)
// lies inside the coarse bracket. Unless told not to, the fine circumscribed pyramid's (it holds
// the true set) is at least the bracket's lower end; it may exceed the upper end, since the
// circumscribed pyramids are not nested (the fine polygon's vertices between the coarse one's lie
// outside it).
void expect_finer_pyramids_respect_the_bracket(std::uint64_t seed, int coarse, int fine, bool circumscribed = true) {
  const ConeBracket bracket = cone_bracket(bar(coarse, seed));
  ASSERT_TRUE(bracket.outcome.is_ok()) << bracket.outcome.message;
  const double fine_inscribed = exact_quality_of(bar(fine, seed));
  EXPECT_LE(bracket.true_cone_lower, fine_inscribed) << "seed " << seed << ", k " << coarse << " / " << fine;
  EXPECT_LE(fine_inscribed, bracket.true_cone_upper) << "seed " << seed << ", k " << coarse << " / " << fine;
  if (!circumscribed) return;
  Grasp fine_outer = bar(fine, seed);
  fine_outer.friction = circumscribed_friction(fine_outer.friction, fine);
  const double fine_circumscribed = exact_quality_of(fine_outer);
  EXPECT_LE(bracket.true_cone_lower, fine_circumscribed) << "seed " << seed << ", k " << coarse << " / " << fine;
}

TEST(ConeBracket, HoldsTheExactQualityOfFinerInscribedPyramids) {
  const std::vector<std::uint64_t> seeds = force_closure_seeds();
  ASSERT_GE(seeds.size(), 3U);
  // Three force-closure grasps and three others, 4-edge brackets against 16-edge pyramids (128
  // points: a fifth of a second of CGAL each).
  std::vector<std::uint64_t> chosen(seeds.begin(), seeds.begin() + 3);
  for (std::uint64_t seed = 1, others = 0; others < 3; ++seed) {
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) {
      chosen.push_back(seed);
      ++others;
    }
  }
  for (const std::uint64_t seed : chosen) expect_finer_pyramids_respect_the_bracket(seed, 4, 16);
}

TEST(ConeBracket, HoldsTheExactQualityOfThe64EdgeInscribedPyramid) {
  // One force-closure grasp, the 8-edge bracket against the 64-edge inscribed pyramid (256 points,
  // ~6 s of CGAL, so one grasp only).
  expect_finer_pyramids_respect_the_bracket(force_closure_seeds().front(), 8, 64, false);
}

TEST(ConeBracket, SoftModelBracketsTheExactQualityOfAFinerSoftPyramid) {
  // One grasp: the 16-edge soft pyramid's 128-point exact hull is the slow part.
  const std::uint64_t seed = force_closure_seeds().front();
  const ConeBracket bracket = cone_bracket(bar(4, seed, ContactModel::soft));
  ASSERT_TRUE(bracket.outcome.is_ok()) << bracket.outcome.message;
  EXPECT_LE(bracket.true_cone_lower, bracket.true_cone_upper);
  const double fine = exact_quality_of(bar(16, seed, ContactModel::soft));
  EXPECT_LE(bracket.true_cone_lower, fine) << "seed " << seed;
  EXPECT_LE(fine, bracket.true_cone_upper) << "seed " << seed;
  // Torsion only adds wrenches: the soft inscribed pyramid is at least the hard one.
  EXPECT_GE(bracket.inscribed.upper_bound, cone_bracket(bar(4, seed)).inscribed.lower_bound);
}

TEST(ConeBracket, WidthFallsAsTheNumberOfEdgesGrows) {
  const std::vector<std::uint64_t> seeds = force_closure_seeds();
  ASSERT_GE(seeds.size(), 3U);
  for (const std::uint64_t seed : seeds) {
    double previous = std::numeric_limits<double>::infinity();
    for (const int k : {4, 16, 64}) {
      const ConeBracket bracket = cone_bracket(bar(k, seed));
      ASSERT_TRUE(bracket.certified) << "seed " << seed << ", k = " << k;
      const double width = bracket.true_cone_upper - bracket.true_cone_lower;
      EXPECT_GT(width, 0.0) << "seed " << seed << ", k = " << k;
      EXPECT_LT(width, previous) << "seed " << seed << ", k = " << k;
      previous = width;
    }
  }
}

TEST(ConeBracket, FrictionlessContactsHaveNoConeAndTheBracketCollapses) {
  Grasp grasp;
  // Seven frictionless contacts on a unit cube's faces, enough for force closure in 6-D.
  grasp.model = ContactModel::frictionless;
  grasp.contacts = {{{0.5, 0.2, 0.1}, {-1, 0, 0}},  {{-0.5, -0.2, 0.1}, {1, 0, 0}}, {{0.1, 0.5, -0.2}, {0, -1, 0}},
                    {{-0.1, -0.5, 0.2}, {0, 1, 0}}, {{0.2, -0.1, 0.5}, {0, 0, -1}}, {{-0.2, 0.1, -0.5}, {0, 0, 1}},
                    {{0.3, 0.3, 0.5}, {0, 0, -1}}};
  const ConeBracket bracket = cone_bracket(grasp);
  ASSERT_TRUE(bracket.outcome.is_ok()) << bracket.outcome.message;
  EXPECT_EQ(bracket.circumscribed_friction, bracket.inscribed_friction);
  EXPECT_EQ(bracket.inscribed.quality, bracket.circumscribed.quality);
  EXPECT_EQ(bracket.true_cone_lower, bracket.inscribed.lower_bound);
  EXPECT_EQ(bracket.true_cone_upper, bracket.inscribed.upper_bound);
  EXPECT_LE(bracket.true_cone_upper - bracket.true_cone_lower, 2 * bracket.inscribed.error_bound);
  // A hard grasp with mu = 0 has a cone of one ray: both pyramids are the same points.
  const ConeBracket flat = cone_bracket(sample_grasp(Object::bar, 4, 8, 0.0, 3));
  ASSERT_TRUE(flat.outcome.is_ok()) << flat.outcome.message;
  EXPECT_EQ(flat.circumscribed_friction, 0.0);
  EXPECT_EQ(flat.inscribed.quality, flat.circumscribed.quality);
  EXPECT_EQ(flat.true_cone_lower, flat.inscribed.lower_bound);
  EXPECT_EQ(flat.true_cone_upper, flat.inscribed.upper_bound);
}

TEST(ConeBracket, BadGraspsGetTheWrenchBuildersStatus) {
  Grasp zero_normal = bar(8, 1);
  zero_normal.contacts[2].normal = Eigen::Vector3d::Zero();
  ConeBracket bracket = cone_bracket(zero_normal);
  EXPECT_EQ(bracket.outcome.status, Status::invalid_input);
  EXPECT_EQ(bracket.outcome.message, "contacts[2].normal: zero normal");
  EXPECT_FALSE(bracket.certified);
  EXPECT_EQ(bracket.true_cone_lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(bracket.true_cone_upper, std::numeric_limits<double>::infinity());

  Grasp two_edges = bar(8, 1);
  two_edges.edges = 2;
  EXPECT_EQ(cone_bracket(two_edges).outcome.message, "edges: k must be >= 3");
  Grasp negative = bar(8, 1);
  negative.friction = -0.1;
  EXPECT_EQ(cone_bracket(negative).outcome.message, "friction: mu must be finite and >= 0");

  // mu / cos(pi/3) = 2 mu: finite for the largest mu below half the largest double, Inf above it.
  Grasp huge = bar(3, 1);
  huge.contacts = {{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}};
  huge.friction = std::numeric_limits<double>::max();
  bracket = cone_bracket(huge);
  EXPECT_EQ(bracket.outcome.status, Status::invalid_input);
  EXPECT_NE(bracket.outcome.message.find("friction: the circumscribed pyramid's mu / cos(pi/k) overflows"),
            std::string::npos)
      << bracket.outcome.message;
  huge.friction = std::numeric_limits<double>::max() / 4;
  bracket = cone_bracket(huge);
  EXPECT_TRUE(bracket.outcome.is_ok()) << bracket.outcome.message;
  EXPECT_TRUE(std::isfinite(bracket.circumscribed_friction));
  // At p = 2 z the inscribed torques fit (at most 0.75 of the largest double), the circumscribed
  // ones (twice the tangential force) do not.
  huge.contacts[0].position = Eigen::Vector3d(0, 0, 2);
  huge.friction = std::numeric_limits<double>::max() * 0.375;
  ASSERT_TRUE(build_wrenches(huge).outcome.is_ok());
  bracket = cone_bracket(huge);
  EXPECT_EQ(bracket.outcome.status, Status::invalid_input);
  EXPECT_EQ(bracket.outcome.message.rfind("circumscribed pyramid (friction ", 0), 0U) << bracket.outcome.message;

  EXPECT_EQ(cone_bracket(bar(8, 1), Algorithm::qhull).outcome.status, Status::invalid_input);
}

TEST(ConeBracket, EveryCoreAlgorithmGivesAProvedBracket) {
  const Grasp grasp = bar(8, force_closure_seeds().front());
  const ConeBracket reference = cone_bracket(grasp);
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const ConeBracket bracket = cone_bracket(grasp, algorithm);
    ASSERT_TRUE(bracket.certified) << to_string(algorithm);
    EXPECT_EQ(bracket.inscribed.algorithm, algorithm);
    EXPECT_EQ(bracket.circumscribed.algorithm, algorithm);
    // Proved brackets of the same two exact numbers overlap.
    EXPECT_LE(bracket.true_cone_lower, reference.inscribed.upper_bound) << to_string(algorithm);
    EXPECT_GE(bracket.true_cone_upper, reference.circumscribed.lower_bound) << to_string(algorithm);
  }
}

}  // namespace
}  // namespace pqh
