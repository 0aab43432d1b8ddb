// Regression tests for Wolfe's min-norm point (core/src/min_norm.cpp) on fuzzer inputs: its stalls,
// its certificate's sharpening and probes, and the separating facet's bound; findings_test.cpp
// holds the others.
#include <gtest/gtest.h>

#include <string>

#include "corpus_file.h"
#include "pqh/min_norm.h"

namespace pqh {
namespace {

// 4-D sets at s = 4.8e148, flat, with many 1-ulp copies of one point and a few points at other
// scales. Wolfe goes round five corrals: one step lowers |x|^2 by 5e-33 (relative 1e-10), the next
// ones raise it back within the rounding slack. If any fall reset the stall count the run would
// never end and would hit its cap of 2400 major cycles (iteration_limit). Only a new lowest |x|^2
// counts as progress, so the run ends after d + 1 stalled steps with the narrowest certificate it
// saw.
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

// The min-norm point within 1e-12 of a vertex, on a triangle whose two other weights are about
// 2e-13 and 9e-13, below weight_tolerance (1e-12). The main loop ends at the vertex or an edge, and
// a single probe from there certifies 4.6e-7 and 7.6e-7 (verify()'s Wolfe test: 2e-9 and 4e-9),
// though the answers are exact. sharpen_certificate() runs Wolfe's steps again keeping such weights,
// and reaches the triangle.
TEST(WolfeRegression, TinyWeightsAreKeptWhenSharpening) {
  expect_sharp_wolfe("corpus/lemmas/regression-wolfe-two-tiny-weights.bin", 1e-12, "the certificate had been 4.6e-7 wide");
  expect_sharp_wolfe("corpus/lemmas/regression-wolfe-two-tiny-weights-2.bin", 1e-12, "the certificate had been 7.6e-7 wide");
}

// 16 points in 4-D at s = 32, near-coplanar groups at 7e-7. The main loop stalls on a corral whose
// point is 7.45e-7 from the origin, twice the exact distance 3.73e-7: within its bound (7.07e-7) but
// 12 times DESIGN.md's 1e-9 s. The steps of sharpen_certificate() reach the exact distance.
TEST(WolfeRegression, StallFarFromTheAnswerIsSharpened) {
  const std::string file = "corpus/lemmas/regression-wolfe-stalled-far-from-the-answer.bin";
  const MinNormResult wolfe = min_norm_point(decoded(file));
  ASSERT_EQ(wolfe.status, Status::ok) << file;
  EXPECT_NEAR(wolfe.distance, 3.7252902829187907e-07, 1e-15) << file << ": the distance had been 7.45e-7";
  expect_sharp_wolfe(file, 1e-12, "the certificate had been 7.07e-7 wide");
}

// A 4-D cube of side 2^-9 nudged by about 5e-9 s, the origin 1.24e-9 s outside one face (exact
// Q = -2.4e-12, s = 2e-3). A Wolfe bracket 4.85e-12 wide, twice the distance, would make every
// algorithm answer 0 where DESIGN.md owes the outside decision (|Q| > 1e-9 s). The face's hyperplane,
// with every point within 7e-16 s of it, certifies the distance to about 3e-14 s, and the outside
// case takes that lower end when it beats Wolfe's (quality.cpp, EngineOutput::separation). Wolfe's
// own bracket is sharp here too, since a probe that makes the corral dependent replaces a member
// (DependentProbeReplacesACorralMember below), so no corpus file reaches the separation; the test
// keeps the outcome.
TEST(WolfeRegression, SeparatingFacetNarrowsTheBracket) {
  const Points points = decoded("corpus/lemmas/regression-separating-facet-bound.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_LT(exact.quality, -1e-9 * points.cwiseAbs().maxCoeff()) << "the premise, a decision owed";
  const MinNormResult wolfe = min_norm_point(points);
  ASSERT_EQ(wolfe.status, Status::ok);
  EXPECT_LT(wolfe.error_bound, 1e-3 * wolfe.distance) << "Wolfe's bracket had reached 0 (4.85e-12 wide)";
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm);
    ASSERT_EQ(result.status, Status::ok) << to_string(algorithm);
    EXPECT_LT(result.quality, 0.0) << to_string(algorithm);
    EXPECT_LT(result.error_bound, 0.1 * std::abs(exact.quality)) << to_string(algorithm);
  }
  expect_exact_and_certified(points, exact);
}

// 6 points in 3-D at s = 2, exact Q = -2.3e-13, inside DESIGN.md's band. Narrowed everywhere, every
// algorithm would claim -3.3e-13 with Wolfe's witness, whose plane lies 1.35 from supporting the
// points, and verify() would fail the claim. The bracket is narrowed only where a decision is owed
// (Options::decision_band_factor); here the answer stays 0.
TEST(WolfeRegression, SeparationBelowTheBandKeepsZero) {
  const Points points = decoded("corpus/lemmas/regression-separation-below-the-band.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_LT(exact.quality, 0.0) << "the premise, the origin outside";
  ASSERT_GT(exact.quality, -1e-9 * points.cwiseAbs().maxCoeff()) << "the premise, within the band";
  expect_exact_and_certified(points, exact);
}

// Two 2-D sets at s ~ 1e-315, outside. A narrowed bound can be 0, below the one subnormal spacing by
// which the rescaled answer may differ from the exact one. The narrowing applies only when Wolfe's
// bracket leaves the sign open, and a bound below DBL_MIN keeps one spacing.
TEST(WolfeRegression, SeparationKeepsTheSubnormalSpacing) {
  for (const char* file : {"corpus/lemmas/regression-separation-subnormal.bin",
                           "corpus/lemmas/regression-separation-subnormal-2.bin"}) {
    const Points points = decoded(file);
    ASSERT_LT(points.cwiseAbs().maxCoeff(), 1e-300) << file << ": the premise, a subnormal scale";
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_EQ(exact.status, Status::ok) << file;
    expect_exact_and_certified(points, exact);
  }
}

// 3-D, 5 or 6 points at s = 512 or 496. Four lie within 1.2e-10 of each other at 2.36e-4 from the
// origin, and one or two about 500 away, nearly orthogonal to that direction. Wolfe's point is right
// to 1e-16, on a cluster pair, but the far point has to join the corral with a weight of 2.3e-13,
// and the pair plus that point is affinely dependent in floating point (the far point within
// 1e-19 s of the pair's line): the step, the sharpening and the plain probes all fail, the bracket
// holds 0, and the answer would be 0 against the exact -2.36e-4 (4.6e-7 s). A probe point that makes
// the corral dependent replaces each member in turn (probe_opposed_points); the edge to the far
// point certifies.
TEST(WolfeRegression, DependentProbeReplacesACorralMember) {
  for (const char* file : {"corpus/lemmas/regression-wolfe-far-point.bin", "corpus/lemmas/regression-wolfe-far-point-2.bin",
                           "corpus/lemmas/regression-wolfe-far-point-3.bin"}) {
    expect_sharp_wolfe(file, 1e-12, "the certificate had been 4.6e-7 s wide");
    const Points points = decoded(file);
    EXPECT_NEAR(min_norm_point(points).distance, 2.3623988518605e-4, 1e-15) << file;
  }
}

// 16 points of a 4-D cube with nudged coordinates (s = 1), the origin 4.6e-9 outside. Wolfe's own
// bound excludes 0, but the bracket its witness proves alone still holds 0 by 1.1e-15: pqh-fast's
// hull-free answer would be an uncertified 0, so the hull decides, and every algorithm is certified.
TEST(WolfeRegression, HullFreeOutsideAtTheMarginFallsThroughToTheHull) {
  const Points points = decoded("corpus/lemmas/regression-hull-free-outside-at-the-margin.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_LT(exact.quality, -1e-9 * points.cwiseAbs().maxCoeff()) << "the premise: a decision owed";
  expect_exact_and_certified(points, exact);
  EXPECT_GT(quality(points, Algorithm::pqh_fast).stats.hyperplanes_created, 0) << "the hull decided";
}

// 16 points in 4-D at s = 36 (a cube of side 64 nudged by up to 5e-7), the origin 7.6e-10 outside,
// within DESIGN.md's band (3.6e-8). Wolfe's own bound excludes 0, and the bracket its witness
// proves, [-7.55e-10, 5.7e-9], is within the band: pqh-fast's hull-free answer would be a certified
// 0 with no facet behind it, which verify() refuses. The hull-free answer stands only when its
// bracket proves the origin outside; here the hull answers -7.553e-10, as every other algorithm.
TEST(WolfeRegression, HullFreeZeroWithinTheBandFallsThroughToTheHull) {
  const Points points = decoded("corpus/lemmas/regression-hull-free-zero-within-the-band.bin");
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_LT(exact.quality, 0.0) << "the premise: the origin outside";
  ASSERT_GT(exact.quality, -1e-9 * points.cwiseAbs().maxCoeff()) << "the premise: within the band";
  expect_exact_and_certified(points, exact);
  const Result fast = quality(points, Algorithm::pqh_fast);
  EXPECT_GT(fast.stats.hyperplanes_created, 0) << "the hull decided";
  EXPECT_LT(fast.quality, 0.0);
}

// 16 points of a 4-D cube nudged by up to 1e-8 (s = 1), the origin 4.57e-9 outside, nearest to a
// facet's interior (support 0, 1, 4, 12, two of its weights about 1e-10). From the nearest point
// Wolfe reaches the edge 12-15 at 9.9e-9 and stalls: each most opposed point would enter with a
// weight near 1e-16 and leave again, and no probe finds the facet. Every algorithm answered
// -9.9e-9, uncertified, with the bracket [-9.9e-9, -4.57e-9] proved. Started on the hull's facet
// nearest the origin (min_norm_point's `start`), Wolfe ends on that facet with the exact distance.
TEST(WolfeRegression, OriginJustOutsideANudgedCubeIsReachedFromTheNearestFacet) {
  const Points points = decoded("corpus/lemmas/regression-nudged-4d-cube-origin-just-outside.bin");
  const double s = points.cwiseAbs().maxCoeff();
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok);
  ASSERT_LT(exact.quality, -1e-9 * s) << "the premise: a decision owed";
  ASSERT_GT(min_norm_point(points).error_bound, 1e-9 * s) << "the premise: from the nearest point Wolfe stalls";
  const MinNormResult from_facet = min_norm_point(points, {}, {12, 1, 0, 4});
  ASSERT_EQ(from_facet.status, Status::ok);
  EXPECT_LT(from_facet.error_bound, 1e-12 * s) << "the facet start had not reached the answer";
  EXPECT_NEAR(from_facet.distance, -exact.quality, 1e-15);
  expect_exact_and_certified(points, exact);
}

}  // namespace
}  // namespace pqh
