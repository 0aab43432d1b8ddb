// Tests for tools/bench/check.cpp: each rule catches the wrong answer it is for, and only that.
#include <gtest/gtest.h>

#include "bench.h"

namespace pqh::bench {
namespace {

// The scale of the crafted cases is 1, so DESIGN.md's tolerance is 1e-9 exactly.
constexpr double kTolerance = 1e-9;

Run run_of(Algorithm algorithm, double quality, Status status = Status::ok) {
  Run run;
  run.algorithm = algorithm;
  run.result.algorithm = algorithm;
  run.result.status = status;
  run.result.quality = quality;
  run.result.force_closure = quality > 0.0;
  return run;
}

Case case_of(double quickhull, double pqh, double qhull) {
  Case c;
  c.scale = 1.0;
  c.runs = {run_of(Algorithm::quickhull, quickhull), run_of(Algorithm::pqh, pqh), run_of(Algorithm::qhull, qhull)};
  return c;
}

TEST(CheckAgainstPeer, PassesAnswersWithinTheTolerance) {
  Case c = case_of(0.25, 0.25 + 0.5 * kTolerance, 0.25 - 0.5 * kTolerance);
  check_against_peer(c, Tolerance{});
  EXPECT_TRUE(c.failures.empty()) << c.failures.front();
  EXPECT_TRUE(c.notes.empty());
}

TEST(CheckAgainstPeer, FailsAnInsideAnswerJustOutsideTheTolerance) {
  Case c = case_of(0.25, 0.25, 0.25 + 2 * kTolerance);
  check_against_peer(c, Tolerance{});
  ASSERT_EQ(c.failures.size(), 2u);  // both core algorithms against qhull
  EXPECT_NE(c.failures[0].find("vs qhull"), std::string::npos) << c.failures[0];
}

TEST(CheckAgainstPeer, FailsCoreAlgorithmsThatDisagree) {
  Case c = case_of(0.25, 0.25 + 2 * kTolerance, 0.25);
  check_against_peer(c, Tolerance{});
  ASSERT_FALSE(c.failures.empty());
  EXPECT_EQ(c.failures[0].rfind("pqh: quality", 0), 0u) << c.failures[0];
}

TEST(CheckAgainstPeer, OutsideComparesOnlyWhatQhullsOffsetProves) {
  // qhull's most negative facet offset -0.1 bounds the distance from below: -0.3 is fine.
  Case fine = case_of(-0.3, -0.3, -0.1);
  check_against_peer(fine, Tolerance{});
  EXPECT_TRUE(fine.failures.empty()) << fine.failures.front();
  // A distance smaller than a facet's violation is impossible.
  Case too_close = case_of(-0.05, -0.05, -0.1);
  check_against_peer(too_close, Tolerance{});
  EXPECT_EQ(too_close.failures.size(), 2u);
  // Claiming force closure when qhull sees the origin outside by more than the tolerance.
  Case wrong_side = case_of(0.01, 0.01, -0.1);
  check_against_peer(wrong_side, Tolerance{});
  EXPECT_EQ(wrong_side.failures.size(), 2u);
}

TEST(CheckAgainstPeer, FailsAFlagThatContradictsTheQuality) {
  Case c = case_of(0.25, 0.25, 0.25);
  c.runs[1].result.force_closure = false;
  check_against_peer(c, Tolerance{});
  ASSERT_EQ(c.failures.size(), 2u);  // the contradiction, and the decision differing from quickhull's
  EXPECT_NE(c.failures[0].find("force_closure false contradicts"), std::string::npos) << c.failures[0];
  EXPECT_NE(c.failures[1].find("force_closure differs from quickhull"), std::string::npos) << c.failures[1];
}

TEST(CheckAgainstPeer, FailsACoreStatusWithoutAQuality) {
  Case c = case_of(0.25, 0.25, 0.25);
  c.runs[1] = run_of(Algorithm::pqh, 0.0, Status::iteration_limit);
  check_against_peer(c, Tolerance{});
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0].rfind("pqh: status iteration_limit", 0), 0u) << c.failures[0];
}

TEST(CheckAgainstPeer, NotesAQhullFailureAndStillComparesTheCore) {
  Case c = case_of(0.25, 0.5, 0.0);
  c.runs[2] = run_of(Algorithm::qhull, 0.0, Status::numerical_failure);
  check_against_peer(c, Tolerance{});
  EXPECT_EQ(c.failures.size(), 1u);  // pqh vs quickhull
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_EQ(c.notes[0].rfind("qhull: numerical_failure", 0), 0u);
}

TEST(CheckAgainstPeer, LetsTheOracleOverruleQhull) {
  Case c = case_of(0.25, 0.25, 0.3);
  c.oracle_checked = true;
  check_against_peer(c, Tolerance{});
  EXPECT_TRUE(c.failures.empty());
  EXPECT_EQ(c.notes.size(), 2u);
}

TEST(CheckAgainstPeer, ScalesTheToleranceWithTheData) {
  Case c = case_of(250.0, 250.0 + 100 * kTolerance, 250.0);
  c.scale = 1000.0;  // tolerance 1e-6
  check_against_peer(c, Tolerance{});
  EXPECT_TRUE(c.failures.empty()) << c.failures.front();
}

Points cube_vertices_3d(double half) {
  Points points(3, 8);
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 3; ++i) points(i, j) = ((j >> i) & 1) ? half : -half;
  }
  return points;
}

TEST(CheckAgainstOracle, PassesTheCoreAnswerAndFailsATamperedOne) {
  const Points points = cube_vertices_3d(0.5);
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok) << exact.message;
  ASSERT_EQ(exact.quality, 0.5);
  Case c;
  c.scale = 0.5;
  for (const Algorithm algorithm : kAlgorithms) {
    bench::Run run;
    run.algorithm = algorithm;
    run.result = evaluate(points, algorithm);
    c.runs.push_back(run);
  }
  check_against_oracle(c, points, exact, Tolerance{});
  EXPECT_TRUE(c.oracle_checked);
  EXPECT_EQ(c.exact_sign, 1);
  EXPECT_TRUE(c.failures.empty()) << c.failures.front();
  c.runs[1].result.quality = 0.4;
  c.runs[1].result.nearest_offset = 0.4;
  check_against_oracle(c, points, exact, Tolerance{});
  bool named = false;
  for (const std::string& failure : c.failures) named |= failure.find("pqh vs oracle: quality_mismatch") != std::string::npos;
  EXPECT_TRUE(named) << testing::PrintToString(c.failures);
}

TEST(CheckAgainstOracle, FailsWhenTheOracleCannotRule) {
  Case c = case_of(0.25, 0.25, 0.25);
  oracle::ExactResult exact;
  exact.status = Status::numerical_failure;
  check_against_oracle(c, cube_vertices_3d(0.5), exact, Tolerance{});
  EXPECT_FALSE(c.oracle_checked);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_EQ(c.failures[0].rfind("oracle: status numerical_failure", 0), 0u);
}

TEST(ClosureOf, PrefersTheOracleThenQhullThenTheCore) {
  Case c = case_of(0.25, 0.25, -0.1);
  c.oracle_checked = true;
  c.exact_sign = 1;
  EXPECT_EQ(closure_of(c, Tolerance{}), "fc");
  c.oracle_checked = false;
  EXPECT_EQ(closure_of(c, Tolerance{}), "nfc");
  c.runs[2].result.quality = 0.1 * kTolerance;  // too close to zero for qhull's sign
  EXPECT_EQ(closure_of(c, Tolerance{}), "fc");
}

}  // namespace
}  // namespace pqh::bench
