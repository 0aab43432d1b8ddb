// Tests for tools/bench/experiments.cpp: the sizes, the names, and that a run is a pure function
// of its seed (the same inputs and answers; other seeds, other inputs).
#include <gtest/gtest.h>

#include <stdexcept>

#include "bench.h"

namespace pqh::bench {
namespace {

TEST(SizesFor, KeepTheQuickSuiteSmallerAndHonourAnOverride) {
  Plan plan;
  const Sizes full = sizes_for(plan);
  EXPECT_EQ(full.fig3_sets, 10);
  EXPECT_EQ(full.cube_points, 10000);  // the paper's set size
  EXPECT_EQ(full.fig6_grasps, 100);  // the paper's 100 grasps
  EXPECT_EQ(full.fig4_points, (std::vector<int>{10000, 20000, 30000, 40000}));
  EXPECT_EQ(full.fig7_edges, (std::vector<int>{4, 8, 16, 32, 64}));
  plan.quick = true;
  plan.sets = 3;
  const Sizes quick = sizes_for(plan);
  EXPECT_EQ(quick.fig4_points, (std::vector<int>{10000, 20000}));
  EXPECT_LT(quick.table1_mix, full.table1_mix);
  Sizes custom;
  custom.fig6_grasps = 7;
  plan.sizes = custom;
  EXPECT_EQ(sizes_for(plan).fig6_grasps, 7);
}

TEST(ExperimentNames, AreThePapersFiguresTableThresholdBatchAndMeshes) {
  const std::vector<std::string_view> names(experiment_names().begin(), experiment_names().end());
  EXPECT_EQ(names, (std::vector<std::string_view>{"fig3", "fig4", "fig5", "fig6", "fig7", "table1", "threshold",
                                                  "batch", "meshes"}));
}

TEST(RunExperiment, RefusesAnUnknownName) { EXPECT_THROW(run_experiment("fig9", Plan{}), std::invalid_argument); }

// Tiny sizes: the generators and checks are what is tested, not the speed.
Plan tiny_plan(std::uint64_t seed) {
  Plan plan;
  plan.seed = seed;
  plan.timing = Timing{0.0, 1};
  Sizes sizes;
  sizes.cube_points = 200;
  sizes.fig3_sets = 2;
  sizes.fig5_sets = 4;
  sizes.fig4_points = {150, 300};
  sizes.fig4_sets = 1;
  sizes.fig6_grasps = 3;
  sizes.fig7_edges = {4, 8};
  sizes.fig7_per_class = 2;
  plan.sizes = sizes;
  return plan;
}

std::vector<std::uint64_t> seeds_of(const Experiment& e) {
  std::vector<std::uint64_t> seeds;
  for (const Case& c : e.cases) seeds.push_back(c.seed);
  return seeds;
}

std::vector<double> qualities_of(const Experiment& e) {
  std::vector<double> qualities;
  for (const Case& c : e.cases) {
    for (const bench::Run& run : c.runs) qualities.push_back(run.result.quality);
  }
  return qualities;
}

TEST(RunExperiment, IsDeterministicInTheSeed) {
  // fig5 covers the cube generators (fig3 and fig4 share them), fig7 the grasps and the pre-sort.
  for (const char* name : {"fig5", "fig7"}) {
    Plan plan = tiny_plan(5);
    plan.sizes->fig7_edges = {4};
    plan.sizes->fig7_per_class = 1;
    Plan other_plan = plan;
    other_plan.seed = 6;
    const Experiment a = run_experiment(name, plan);
    const Experiment b = run_experiment(name, plan);
    const Experiment other = run_experiment(name, other_plan);
    EXPECT_TRUE(a.failures.empty()) << name << ": " << a.failures.front();
    EXPECT_EQ(seeds_of(a), seeds_of(b)) << name;
    EXPECT_EQ(qualities_of(a), qualities_of(b)) << name;
    EXPECT_NE(seeds_of(a), seeds_of(other)) << name;
    EXPECT_NE(qualities_of(a), qualities_of(other)) << name;
  }
}

TEST(RunExperiment, BuildsTheGroupsOfEachFigure) {
  const Experiment fig4 = run_experiment("fig4", tiny_plan(1));
  ASSERT_EQ(fig4.cases.size(), 2u);
  EXPECT_EQ(fig4.cases[0].group, "n=150");
  EXPECT_EQ(fig4.cases[1].points, 300);
  EXPECT_FALSE(fig4.per_input);
  const Experiment fig7 = run_experiment("fig7", tiny_plan(1));
  ASSERT_EQ(fig7.cases.size(), 8u);  // 2 force closure and 2 not, per k
  EXPECT_EQ(fig7.cases[0].points, 16);  // 4 contacts x 4 edges
  EXPECT_EQ(fig7.cases[7].points, 32);
  EXPECT_EQ(fig7.cases[7].recipe.rfind("pqh grasp --object bar --contacts 4 --edges 8", 0), 0u);
  int force_closure = 0;
  for (const Case& c : fig7.cases) {
    EXPECT_TRUE(c.oracle_checked);  // 16 and 32 points
    force_closure += c.closure == "fc" ? 1 : 0;
  }
  EXPECT_EQ(force_closure, 4);  // the min-norm pre-sort agrees with the oracle away from the boundary
  const Experiment fig3 = run_experiment("fig3", tiny_plan(1));
  ASSERT_EQ(fig3.cases.size(), 2u);
  EXPECT_EQ(fig3.cases[0].points, 200);
  for (const Case& c : fig3.cases) EXPECT_EQ(c.closure, "fc");  // the cube holds the origin
}

}  // namespace
}  // namespace pqh::bench
