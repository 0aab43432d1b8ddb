// Tests for tools/bench/runner.cpp: the rotation, the repetitions and the checks of run_cases().
#include <gtest/gtest.h>

#include "bench.h"

namespace pqh::bench {
namespace {

CaseInput small_cube(int index, std::uint64_t seed) {
  CaseInput input;
  input.group = "n=30";
  input.group_value = 30;
  input.index = index;
  input.seed = seed;
  input.recipe = "cube_points(6 30 seed)";
  input.points = cube_points(6, 30, seed);
  return input;
}

TEST(RunCase, KeepsThePlanOrderAndRotatesTheRunOrder) {
  const CaseInput input = small_cube(0, 7);
  const Timing once{0.0, 1};
  for (int rotation = 0; rotation < 5; ++rotation) {
    const Case c = run_case(input, kAlgorithms, Options{}, once, rotation);
    ASSERT_EQ(c.runs.size(), std::size(kAlgorithms));
    for (std::size_t slot = 0; slot < c.runs.size(); ++slot) {
      EXPECT_EQ(c.runs[slot].algorithm, kAlgorithms[slot]);
      // The algorithm in slot s runs at position (s - rotation) mod m.
      const int m = static_cast<int>(c.runs.size());
      EXPECT_EQ(c.runs[slot].position, ((static_cast<int>(slot) - rotation) % m + m) % m) << "rotation " << rotation;
      EXPECT_EQ(c.runs[slot].repeats, 1);
    }
  }
}

TEST(RunCase, CopiesTheInputsDescriptionAndScale) {
  const CaseInput input = small_cube(3, 11);
  const Case c = run_case(input, kAlgorithms, Options{}, Timing{0.0, 1}, 0);
  EXPECT_EQ(c.index, 3);
  EXPECT_EQ(c.seed, 11u);
  EXPECT_EQ(c.group, "n=30");
  EXPECT_EQ(c.points, 30);
  EXPECT_EQ(c.scale, input.points.cwiseAbs().maxCoeff());
}

TEST(RunCase, RepeatsAFastRunUpToTheCap) {
  // 30 points take microseconds: a 1-second floor is never reached, so the cap of 3 decides.
  const Case c = run_case(small_cube(0, 5), kAlgorithms, Options{}, Timing{1.0, 3}, 0);
  for (const bench::Run& run : c.runs) EXPECT_EQ(run.repeats, 3) << to_string(run.algorithm);
}

TEST(RunCases, ChecksEveryCaseAndTheSmallOnesExactly) {
  Plan plan;
  plan.timing = Timing{0.0, 1};
  Experiment experiment;
  experiment.name = "test";
  experiment.algorithms = plan.algorithms;
  experiment.split_by_closure = true;
  std::vector<CaseInput> inputs;
  for (int i = 0; i < 4; ++i) inputs.push_back(small_cube(i, 40 + static_cast<std::uint64_t>(i)));
  CaseInput grasp;
  grasp.group = "k=8";
  grasp.index = 4;
  grasp.seed = 9;
  grasp.points = bar_grasp_points(4, 8, 0.5, 9);
  inputs.push_back(grasp);
  ThreadPool pool(2);
  run_cases(experiment, inputs, plan, pool);
  ASSERT_EQ(experiment.cases.size(), 5u);
  EXPECT_TRUE(experiment.failures.empty()) << experiment.failures.front();
  for (const Case& c : experiment.cases) {
    EXPECT_TRUE(c.oracle_checked) << "case " << c.index;  // 30 and 32 points: within the oracle's reach
    EXPECT_TRUE(c.closure == "fc" || c.closure == "nfc");
    EXPECT_EQ(c.closure == "fc", c.exact_sign > 0);
  }
  EXPECT_FALSE(experiment.summaries.empty());
}

TEST(RunCases, ReportsAnEmptyInputAsAFailure) {
  Plan plan;
  plan.timing = Timing{0.0, 1};
  Experiment experiment;
  experiment.name = "test";
  std::vector<CaseInput> inputs(1);
  inputs[0].seed = 77;
  ThreadPool pool(1);
  run_cases(experiment, inputs, plan, pool);
  ASSERT_FALSE(experiment.failures.empty());
  EXPECT_NE(experiment.failures[0].find("seed=77"), std::string::npos) << experiment.failures[0];
}

}  // namespace
}  // namespace pqh::bench
