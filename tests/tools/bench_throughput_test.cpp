// Tests for tools/bench/throughput.cpp: Table I's mix has the paper's 80/20 split, every answer
// is checked, and the batch run reports a rate per thread count.
#include <gtest/gtest.h>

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
