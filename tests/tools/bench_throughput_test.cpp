// Tests for tools/bench/throughput.cpp and threshold.cpp: Table I's mix has the paper's 80/20
// split, every answer is checked, the threshold loops report their speedup, and the batch run
// reports a rate per thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bench.h"

namespace pqh::bench {
namespace {

Plan tiny_plan() {
  Plan plan;
  plan.seed = 2;
  plan.threads = 2;
  Sizes sizes;
  sizes.table1_mix = 20;
  sizes.table1_rounds = 2;
  sizes.batch_inputs = 6;
  sizes.batch_rounds = 2;
  plan.sizes = sizes;
  return plan;
}

TEST(RunTable1, MixesEightyPercentForceClosureCheckedByTheOracle) {
  ThreadPool pool(2);
  const Experiment e = run_table1(tiny_plan(), pool);
  EXPECT_TRUE(e.failures.empty()) << e.failures.front();
  ASSERT_EQ(e.cases.size(), 20u);
  int fc = 0;
  for (const Case& c : e.cases) {
    EXPECT_TRUE(c.oracle_checked);
    EXPECT_EQ(c.points, 32);
    fc += c.closure == "fc" ? 1 : 0;
  }
  EXPECT_EQ(fc, 16);
  ASSERT_EQ(e.throughput.size(), std::size(kAlgorithms));
  for (const Throughput& t : e.throughput) {
    EXPECT_EQ(t.evaluations, 20);
    EXPECT_EQ(t.rate.count, 2);  // one rate per round
    EXPECT_GT(t.rate.median, 0.0);
    EXPECT_EQ(t.ratio.count, t.algorithm == kPeer ? 0 : 2);
    EXPECT_GT(t.cores_used, 0.0);  // one loop on one thread: at most about one core
  }
}

// The threshold experiment: the same mix, the full evaluation and qhull, then one loop per
// percentile of the exact Q, each answer checked against the oracle, with its speedup over the full
// evaluation.
TEST(RunThreshold, AsksThreePercentilesOfTheMixAndChecksEveryAnswer) {
  ThreadPool pool(2);
  const Experiment e = run_threshold(tiny_plan(), pool);
  EXPECT_TRUE(e.failures.empty()) << e.failures.front();
  ASSERT_EQ(e.cases.size(), 20u);
  for (const Case& c : e.cases) EXPECT_TRUE(c.oracle_checked);
  ASSERT_EQ(e.throughput.size(), 5u);
  EXPECT_EQ(e.throughput[0].label, "full evaluation");
  EXPECT_EQ(e.throughput[1].algorithm, kPeer);
  double previous = -INFINITY;
  for (const std::string key : {"threshold_p20", "threshold_p50", "threshold_p80"}) {
    ASSERT_TRUE(e.parameters.contains(key)) << key;
    const double q = e.parameters[key].get<double>();
    EXPECT_GE(q, previous) << key;
    previous = q;
  }
  for (std::size_t i = 2; i < e.throughput.size(); ++i) {
    const Throughput& t = e.throughput[i];
    EXPECT_EQ(t.algorithm, Algorithm::pqh_fast);
    EXPECT_EQ(t.rate.count, 2);
    EXPECT_GT(t.speedup, 0.0);
    EXPECT_EQ(t.speedup_over, "full evaluation");
    EXPECT_NE(t.label.find("percentile"), std::string::npos) << t.label;
  }
}

TEST(RunBatch, ReportsEachThreadCountWithTheSpeedupOverOne) {
  const Experiment e = run_batch(tiny_plan());
  EXPECT_TRUE(e.failures.empty()) << e.failures.front();
  ASSERT_EQ(e.throughput.size(), 2 * std::size(kAlgorithms));
  for (const Throughput& t : e.throughput) {
    EXPECT_EQ(t.evaluations, 6);
    if (t.threads == 1) {
      EXPECT_EQ(t.speedup, 1.0);
    }
    EXPECT_GT(t.speedup, 0.0);
  }
}

}  // namespace
}  // namespace pqh::bench
