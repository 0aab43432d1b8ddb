// The observer hooks: Lemma 1 and Lemma 2 checked on the partial hull while a run is under way.
#include <gtest/gtest.h>

#include <algorithm>

#include "hull_test_support.h"

namespace pqh {
namespace {

class LemmaChecker : public Observer {
 public:
  void on_lemma1_switch(const PartialHull& hull) override {
    ++switches;
    for (const Facet& facet : hull.facets()) EXPECT_GT(facet.offset, 0.0) << "Lemma 1";
    const HullCheck check = check_hull(hull.points(), hull.facets());
    EXPECT_TRUE(check.ok()) << check.summary();
  }
  void on_expand(const PartialHull& hull, const Facet& facet, std::int32_t apex) override {
    ++expansions;
    EXPECT_NE(std::find(facet.outside_set.begin(), facet.outside_set.end(), apex), facet.outside_set.end());
    if (expansions % 7 == 0) {
      const HullCheck check = check_hull(hull.points(), hull.facets());
      EXPECT_TRUE(check.ok()) << "before expansion " << expansions << ": " << check.summary();
    }
  }
  void on_terminate(const PartialHull& hull, const Facet* nearest) override {
    ++terminations;
    ASSERT_NE(nearest, nullptr);
    const std::vector<Facet> facets = hull.facets();
    double smallest = facets.front().offset;
    for (const Facet& facet : facets) smallest = std::min(smallest, facet.offset);
    EXPECT_EQ(nearest->offset, smallest) << "Lemma 2: the stopping facet is the nearest";
    EXPECT_TRUE(nearest->outside_set.empty());
  }
  int switches{0};
  int expansions{0};
  int terminations{0};
};

TEST(Observer, SeesLemma1AndLemma2DuringPqh) {
  for (Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap}) {
    for (std::uint64_t seed = 50; seed < 56; ++seed) {
      LemmaChecker checker;
      const Result result = test::run_checked(test::uniform_cube(4, 300, seed), algorithm, {}, &checker);
      ASSERT_TRUE(result.force_closure);
      EXPECT_GE(checker.switches, 1);
      EXPECT_EQ(checker.expansions, result.stats.iterations);
      EXPECT_EQ(checker.terminations, 1);
    }
  }
}

TEST(Observer, QuickHullNeverSwitches) {
  LemmaChecker checker;
  const Result result = quality(test::uniform_cube(3, 200, 57), Algorithm::quickhull, {}, &checker);
  ASSERT_EQ(result.status, Status::ok);
  EXPECT_EQ(checker.switches, 0);
  EXPECT_EQ(checker.expansions, result.stats.iterations);
  EXPECT_EQ(checker.terminations, 1);
}

TEST(Observer, OutsideOriginNeverReachesLemma1) {
  LemmaChecker checker;
  const Result result = quality(test::uniform_cube(4, 200, 58, 0.5, 2.0), Algorithm::pqh, {}, &checker);
  ASSERT_EQ(result.status, Status::ok);
  EXPECT_LT(result.quality, 0.0);
  EXPECT_EQ(checker.switches, 0);
  EXPECT_FALSE(result.stats.terminated_early);
}

}  // namespace
}  // namespace pqh
