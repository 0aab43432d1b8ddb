// Tests for tools/bench/summary.cpp: spreads per group, closure class and algorithm.
#include <gtest/gtest.h>

#include "bench_fixtures.h"

namespace pqh::bench {
namespace {

const Summary& find(const std::vector<Summary>& summaries, const std::string& closure, Algorithm algorithm) {
  for (const Summary& s : summaries) {
    if (s.closure == closure && s.algorithm == algorithm) return s;
  }
  throw std::runtime_error("no summary for " + closure);
}

TEST(Summarize, GivesEveryClassAndAlgorithm) {
  const Experiment e = testing::fake_experiment();
  EXPECT_EQ(e.summaries.size(), 6u);  // {all, fc, nfc} x {pqh, qhull}
  EXPECT_EQ(find(e.summaries, "all", Algorithm::pqh).cases, 3);
  EXPECT_EQ(find(e.summaries, "fc", Algorithm::pqh).cases, 2);
  EXPECT_EQ(find(e.summaries, "nfc", Algorithm::qhull).cases, 1);
  EXPECT_EQ(find(e.summaries, "all", Algorithm::pqh).group, "n=10000");
  EXPECT_EQ(find(e.summaries, "all", Algorithm::pqh).group_value, 10000.0);
}

TEST(Summarize, TakesTheRatioPerCaseThenItsSpread) {
  const Experiment e = testing::fake_experiment();
  const Summary& all = find(e.summaries, "all", Algorithm::pqh);
  EXPECT_EQ(all.ratio_seconds.min, 2.5);
  EXPECT_EQ(all.ratio_seconds.median, 5.0);
  EXPECT_EQ(all.ratio_seconds.max, 10.0);
  EXPECT_EQ(all.seconds.median, 2.0);
  EXPECT_EQ(all.points_added.median, 20.0);
  EXPECT_EQ(all.hyperplanes_created.median, 200.0);
  EXPECT_EQ(all.ratio_hyperplanes.median, 5.0);    // 1000 / 200
  EXPECT_EQ(all.ratio_points_added.median, 5.0);   // 100 / 20
  EXPECT_EQ(find(e.summaries, "fc", Algorithm::pqh).ratio_seconds.median, 7.5);
  EXPECT_EQ(find(e.summaries, "nfc", Algorithm::pqh).ratio_seconds.median, 2.5);
}

TEST(Summarize, GivesThePeerNoRatio) {
  const Experiment e = testing::fake_experiment();
  const Summary& peer = find(e.summaries, "all", Algorithm::qhull);
  EXPECT_EQ(peer.ratio_seconds.count, 0);
  EXPECT_EQ(peer.seconds.median, 10.0);
}

TEST(Summarize, LeavesAFailedRunOutOfTheSpreads) {
  Experiment e = testing::fake_experiment();
  e.cases[1].runs[0].result.status = Status::numerical_failure;
  const std::vector<Summary> summaries = summarize(e.cases, e.algorithms, false);
  EXPECT_EQ(summaries.size(), 2u);  // "all" only
  const Summary& all = find(summaries, "all", Algorithm::pqh);
  EXPECT_EQ(all.cases, 3);
  EXPECT_EQ(all.seconds.count, 2);
  EXPECT_EQ(all.ratio_seconds.median, 6.25);  // of 10 and 2.5
}

TEST(Summarize, KeepsGroupsInTheOrderFirstSeen) {
  Experiment e = testing::fake_experiment();
  e.cases[0].group = "n=40000";
  const std::vector<Summary> summaries = summarize(e.cases, e.algorithms, false);
  ASSERT_EQ(summaries.size(), 4u);
  EXPECT_EQ(summaries[0].group, "n=40000");
  EXPECT_EQ(summaries[2].group, "n=10000");
}

}  // namespace
}  // namespace pqh::bench
