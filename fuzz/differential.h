#pragma once
// The differential check shared by quality_diff and grasp_diff: every core algorithm against the
// exact oracle, its certificate, its hull, and each other. A finding prints the points (qhull
// format) and what failed, then traps, so libFuzzer saves the input and the replay binary fails.

#include <vector>

#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh::fuzz {

/// The core algorithms every geometric fuzz target runs.
const std::vector<Algorithm>& fuzzed_algorithms();

/// Runs every algorithm and the oracle on `points` and traps on:
/// a decision that differs from the exact sign outside the band, |quality - exact| beyond the
/// DESIGN.md rule, the algorithms disagreeing, iteration_limit or numerical_failure, check_hull()
/// failures, and verify() failures.
void check_against_oracle(const Points& points, const char* target);

/// Prints `what` and the points to stderr, then traps.
[[noreturn]] void finding(const char* target, const std::string& what, const Points& points);

}  // namespace pqh::fuzz
