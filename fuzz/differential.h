#pragma once
// The differential check shared by quality_diff and grasp_diff: every core algorithm against the
// exact oracle, its certificate, its hull, and each other. A finding prints the points (qhull
// format) and what failed, then traps, so libFuzzer saves the input and the replay binary fails.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh::fuzz {

/// The core algorithms every geometric fuzz target runs.
const std::vector<Algorithm>& fuzzed_algorithms();

/// Which of the expensive checks an execution runs (check_against_oracle()).
struct Checks {
  /// The exact oracle: oracle::exact_quality() (a CGAL triangulation) and oracle::compare().
  bool exact{true};
  /// check_hull() on every algorithm's hull (true), or only on fuzzed_algorithms()[hull_algorithm].
  bool all_hulls{true};
  std::size_t hull_algorithm{0};
};

/// The checks of one execution. Replay builds (ctest, gcc): everything, always. libFuzzer builds:
/// the exact oracle and check_hull() on every hull for sets of n <= kAlwaysExactPoints and for one
/// execution in 16, chosen by an FNV-1a hash of the input bytes (the same input always gets the
/// same checks, so a finding replays); otherwise check_hull() on one algorithm's hull, the hash
/// choosing which. PQH_FUZZ_EXACT_EVERY=N in the environment samples one in N instead (1: every
/// execution gets everything).
Checks sampled_checks(const std::uint8_t* data, std::size_t size, const Points& points);

/// Sets of at most this many points always get every check (they cost little).
inline constexpr Eigen::Index kAlwaysExactPoints = 8;

/// Runs every algorithm on `points` and traps on, at every execution: invalid points accepted,
/// iteration_limit or numerical_failure, a certificate that fails the oracle's exact verify()
/// (which needs no exact hull and proves a bracket on the exact Q), the algorithms disagreeing
/// (decision, or quality beyond 1e-9 s), and check_hull() failures on the hulls `checks` names.
/// With checks.exact also: the oracle failing, and any algorithm outside DESIGN.md's agreement
/// rule against the exact quality (compare()).
void check_against_oracle(const Points& points, const char* target, const Checks& checks = {});

/// Prints `what` and the points to stderr, then traps.
[[noreturn]] void finding(const char* target, const std::string& what, const Points& points);

}  // namespace pqh::fuzz
