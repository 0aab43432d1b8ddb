#pragma once
// The differential check shared by quality_diff and grasp_diff: every core algorithm against the
// exact checks of its certificate, its hull, the exact oracle, and each other. A finding prints the
// points (qhull format) and what failed, then traps, so libFuzzer saves the input and the replay
// binary fails.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh::fuzz {

/// The core algorithms every geometric fuzz target runs.
const std::vector<Algorithm>& fuzzed_algorithms();

/// FNV-1a (64 bit) of the input bytes: the same input always makes the same sampled choices, so a
/// finding replays.
std::uint64_t input_hash(const std::uint8_t* data, std::size_t size);

/// Which of the expensive checks an execution runs (check_against_oracle()).
struct Checks {
  /// The exact oracle: oracle::exact_quality() (a CGAL triangulation) and oracle::compare().
  bool exact{true};
  /// oracle::verify() and check_hull() on every algorithm's result (true), or only on
  /// fuzzed_algorithms()[sampled_algorithm].
  bool every_algorithm{true};
  std::size_t sampled_algorithm{0};
};

/// The checks of one execution: everything, unless sampling is on. Sampling is on in libFuzzer
/// builds (one in 16) and wherever PQH_FUZZ_EXACT_EVERY=N is set (one in N; 1: everything always),
/// so the ctest replay checks everything unless told otherwise. With sampling, sets of
/// n <= kAlwaysExactPoints and one execution in N, chosen by an FNV-1a hash of the input bytes (the
/// same input always gets the same checks, so a finding replays), get everything; the others get
/// verify() and check_hull() on one algorithm, the hash choosing which, and no exact oracle.
Checks sampled_checks(const std::uint8_t* data, std::size_t size, const Points& points);

/// Sets of at most this many points always get every check (they cost little).
inline constexpr Eigen::Index kAlwaysExactPoints = 8;

/// Runs every algorithm on `points` and traps on, at every execution:
/// - invalid points accepted, or a status other than ok / not_full_dimensional;
/// - a result's own bracket inconsistent: lower_bound > upper_bound, quality outside it,
///   force_closure without lower_bound > 0, error_bound below the bracket's half-widths around
///   quality, or certified with error_bound above the decision band (1e-9 s);
/// - the four proved brackets [lower_bound, upper_bound] with an empty intersection (they all hold
///   the same exact Q);
/// - the algorithms' qualities more than 1e-9 s apart (their decisions may differ within that
///   band, as DESIGN.md allows);
/// - oracle::verify() (exact, no exact hull) failing on the certificate of the algorithms `checks`
///   names, or the bracket verify() proves missing the result's own bracket;
/// - check_hull() failures on the hulls `checks` names.
/// With checks.exact also: the oracle failing, and any algorithm outside DESIGN.md's agreement
/// rule or with a bracket that excludes the exact quality (compare()).
void check_against_oracle(const Points& points, const char* target, const Checks& checks = {});

/// The decision band as the core applies it (quality.cpp): 1e-9 s, and at least one spacing of
/// the doubles (denorm_min), since below s = 2^-1044 the product underflows while every answer
/// and bracket end stays a double.
double decision_band(const Points& points);

/// Whether |Q| exceeds the largest double, proved by the exact oracle: then no double holds the
/// answer, and numerical_failure is the status DESIGN.md asks for.
bool quality_overflows(const Points& points);

/// Prints `what` and the points to stderr, then traps.
[[noreturn]] void finding(const char* target, const std::string& what, const Points& points);

}  // namespace pqh::fuzz
