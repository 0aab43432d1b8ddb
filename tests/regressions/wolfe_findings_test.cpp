// Regression tests for fuzzer findings in Wolfe's min-norm point (core/src/min_norm.cpp) found
// from session 7 on; the earlier ones are in findings_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"
#include "pqh/min_norm.h"

namespace pqh {
namespace {

// Found by session 6's 30-minute campaign (quality_diff, -seed=19001): 4-D sets at s = 4.8e148,
// flat, with many 1-ulp copies of one point and a few points at other scales. Wolfe went round
// five corrals: one step lowered |x|^2 by 5e-33 (relative 1e-10), the next ones raised it back
// within the rounding slack, and since any fall reset the stall count the run never ended and
// hit its cap of 2400 major cycles (iteration_limit). Only a new lowest |x|^2 counts as progress
// now, so the run ends after d + 1 stalled steps with the narrowest certificate it saw.
TEST(WolfeRegression, CycleWithinRoundingEndsAsAStall) {
  for (const std::string file : {"corpus/quality_diff/regression-wolfe-cycle-within-rounding.bin",
                                 "corpus/quality_diff/regression-wolfe-cycle-within-rounding-2.bin",
                                 "corpus/quality_diff/regression-wolfe-cycle-within-rounding-3.bin"}) {
    const Points points = decoded(file);
    ASSERT_EQ(points.rows(), 4) << file;
    const MinNormResult wolfe = min_norm_point(points);
    ASSERT_EQ(wolfe.status, Status::ok) << file << ": " << wolfe.message;
    EXPECT_LT(wolfe.iterations, 100) << file << ": the run had hit its cap of 2400 major cycles";
    EXPECT_LE(wolfe.error_bound, 1e-9 * points.cwiseAbs().maxCoeff()) << file;
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_TRUE(exact.status == Status::ok || exact.status == Status::not_full_dimensional) << file;
    expect_exact_and_certified(points, exact);
  }
}

}  // namespace
}  // namespace pqh
