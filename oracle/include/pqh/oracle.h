#pragma once
/// @file oracle.h
/// The exact oracle: ground truth for the float core, computed with CGAL, GMP and MPFR.
/// This header includes no CGAL or GMP header (pimpl by value types): CGAL stays inside
/// oracle/src/triangulation.cpp, GMP inside oracle/src/*.cpp.
///
/// Every input double is an exact dyadic rational, and the oracle treats it as such: each decision
/// (inside, outside, boundary, flat) and each squared distance is exact. Only `quality`, the square
/// root, is rounded, to the nearest double.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pqh/points.h"
#include "pqh/quality.h"
#include "pqh/status.h"

namespace pqh::oracle {

/// Caps of the exact computation. Every field has a default and the reason for it.
struct ExactOptions {
  /// Exact Wolfe (the outside and flat distance) is finite but has no polynomial bound; past
  /// wolfe_cycle_factor * (n + d) + 1000 major cycles the run returns Status::iteration_limit,
  /// which is a bug to report (the float Wolfe of the core uses the same factor).
  std::int64_t wolfe_cycle_factor{50};
};

/// Where the time went, in seconds.
struct ExactTimings {
  double hull{0.0};      ///< CGAL triangulation (zero for flat inputs, which skip it)
  double facets{0.0};    ///< facet hyperplanes: float filter and exact evaluations
  double distance{0.0};  ///< exact Wolfe (outside and flat inputs)
  double total{0.0};
};

/// The exact quality of conv(P), with DESIGN.md's sign convention.
struct ExactResult {
  Status status{Status::ok};  ///< ok; not_full_dimensional (affine rank < d, quality still exact);
                              ///< invalid_input; iteration_limit or numerical_failure (oracle bugs)
  std::string message;        ///< why, when status is not ok or not_full_dimensional
  int dimension{0};
  std::int64_t points{0};
  int affine_dimension{0};    ///< dimension of aff(P), exactly

  int sign{0};                   ///< +1 origin in the interior, -1 outside, 0 on the boundary or flat hull
  std::string squared_distance;  ///< quality^2 as a canonical rational "num/den" ("1/4", "4", "0")
  double quality{0.0};           ///< sign * sqrt(squared_distance), the nearest double (ties to even)
  bool force_closure{false};     ///< sign > 0

  /// Inside or on the boundary: input indices (ascending) of the d vertices of a triangulation
  /// facet that attains the minimum distance (or the zero offset).
  std::vector<std::int32_t> nearest_facet;
  /// Outside or flat: the min-norm point x* = sum support_weights[i] * p[support[i]] (exact weights
  /// rounded to double), at most d + 1 affinely independent points with positive weights.
  std::vector<std::int32_t> support;
  std::vector<double> support_weights;

  std::int64_t orientation_tests{0};        ///< full-dimensional orientation tests in the triangulation
  std::int64_t double_double_tests{0};      ///< of which the double filter failed, double-double decided
  std::int64_t exact_orientation_tests{0};  ///< of which only GMP integers could decide
  std::int64_t fallback_orientation_tests{0};  ///< on points CGAL passed by copy (uncached)
  std::int64_t hull_facets{0};     ///< facets of the triangulation's hull
  std::int64_t exact_facets{0};    ///< facets the float filter could not settle alone
  std::int64_t wolfe_cycles{0};    ///< exact Wolfe major cycles
  ExactTimings seconds;
};

/// Computes the exact quality, independently of the core's hull algorithms.
/// @param points d x n, 2 <= d <= 8, n >= 1, every coordinate finite.
/// @return status ok, not_full_dimensional, invalid_input (a bad matrix, with validate_points()'s
///         message), iteration_limit or numerical_failure (oracle bugs: never expected).
/// @pre none: never throws or aborts on input (out of memory is reported as numerical_failure).
ExactResult exact_quality(const Points& points, const ExactOptions& options = {});

/// A named failure of a claim (a core Result) against an exact check.
enum class Failure {
  status_mismatch,           ///< invalid_input disagrees with the exact validity of the points
  core_failed,               ///< the core returned iteration_limit or numerical_failure
  invalid_claim,             ///< the certificate fields are malformed (indices, weights, sizes)
  force_closure_mismatch,    ///< force_closure does not match the sign of the claimed quality
  facet_degenerate,          ///< the claimed nearest facet's vertices are affinely dependent
  facet_not_supporting,      ///< some point lies beyond the claimed facet's hyperplane by > tolerance
  wrong_side,                ///< the origin is on the other side of the claim's certificate
  distance_mismatch,         ///< claimed quality vs the certificate's exact distance: > tolerance
  bound_exceeded,            ///< a proven error exceeds the core's own error_bound (the bound lied)
  witness_not_in_hull,       ///< a witness weight is negative or the weights sum to zero
  witness_not_optimal,       ///< Wolfe's criterion x*.p_j >= |x*|^2 fails by more than tolerance
  no_interior_certificate,   ///< force closure claimed, but no exact interior certificate was found
  no_separating_hyperplane,  ///< "not force closure" claimed, but no (near-)separating plane found
  quality_mismatch,          ///< |quality - exact quality| > tolerance (DESIGN.md agreement rule)
  decision_mismatch,         ///< force_closure differs from the exact sign while |exact| > tolerance
  bracket_excludes_exact,    ///< the exact quality lies outside [lower_bound, upper_bound]: certify() lied
};

/// The snake_case name of a failure, e.g. "facet_not_supporting".
std::string_view to_string(Failure failure);

/// One failure, with a message giving the numbers.
struct Finding {
  Failure failure;
  std::string message;
};

/// Tolerances of verify() and compare().
struct VerifyOptions {
  /// DESIGN.md's agreement rule: |quality - exact_quality| <= agreement_factor * s, s = max |p_ij|.
  /// verify() uses the same tolerance for every geometric test, so a claim fails only where the
  /// exact truth is farther than this from it.
  double agreement_factor{1e-9};
  /// Tries at the interior certificate, each with a target point 16x closer to the origin
  /// (see verify()); 4 tries reach 1/8192 of the claimed quality, far below any error bound.
  int interior_attempts{4};
  /// Exact Wolfe's major-cycle cap inside verify(), as in ExactOptions.
  std::int64_t wolfe_cycle_factor{50};
};

/// The result of verify(): ok when no finding was made.
struct Verdict {
  bool ok{true};
  std::vector<Finding> findings;
  /// What was proved, e.g. "facet+simplex", "facet+positive_combination", "witness",
  /// "witness+exact-wolfe", "witness-plane", "flat", "slab", "invalid_input", "none".
  std::string certificate;
  /// Exact bounds on the signed quality proved by the certificate, rounded outward
  /// (-inf / +inf when the certificate gives none).
  double lower_bound{0.0};
  double upper_bound{0.0};
  double tolerance{0.0};  ///< agreement_factor * s
};

/// Checks a core result's certificate exactly, without an exact hull, in O(n d) exact operations
/// per claim (plus exact Wolfe runs for the interior certificate). Every geometric test allows the
/// tolerance t = agreement_factor * s; comparisons with the claimed quality report
/// distance_mismatch beyond t and bound_exceeded beyond the claim's error_bound.
/// - inside (quality > 0): the plane of nearest_facet (through its d vertices; for a merged facet
///   with more vertices, the claim's nearest_normal . x = nearest_offset when given, else the d
///   best-spread vertices) supports every point within t, so Q <= its exact offset + the
///   violation; the offset must match quality. Force closure is proved by a simplex of input
///   points containing the origin strictly (exact Wolfe's corral) or, when none exists (the
///   diamond), by strictly positive weights on all points summing them to 0: exact Wolfe finds
///   y = -e c (c the centroid, e a power of two, |y| <= quality / 2) in conv(P), and
///   0 = (y + e c) / (1 + e) puts weight on every point. Either needs P full-dimensional (exact rank).
/// - outside (quality < 0): x* = sum w_i p_i / sum w_i is built exactly from the double weights; it
///   lies in conv(P), so dist <= |x*|, and min_j x*.p_j / |x*| <= dist (a separating plane). The claim
///   must lie in that bracket and the bracket be narrower than t; when it is not, exact Wolfe from
///   the witness's support gives the exact distance ("witness+exact-wolfe"). Without a witness, a separating
///   nearest_facet (the qhull peer's certificate) gives dist >= its offset, which the claim may not
///   undercut.
/// - zero: "not force closure" is proved by exact rank < d, or by the witness x* (|x*| <= t) when
///   every point lies within t beyond the plane x*.z = 0 ("witness-plane"), or by the
///   nearest_facet plane, moved out by its violation to support every point, passing within t
///   of the origin (Q <= offset + violation, the claim's upper end), or (a not_full_dimensional claim on
///   exactly full-dimensional points, no nearest_facet) by every point lying within t of the
///   claim's flat hyperplane nearest_normal . x = nearest_offset ("slab": Q <= its half-width).
/// @return the verdict; never throws (internal errors become an invalid_claim finding).
Verdict verify(const Points& points, const Result& claim, const VerifyOptions& options = {});

/// DESIGN.md's agreement rule between a core result and the exact quality.
struct Agreement {
  bool agree{true};
  std::vector<Finding> findings;  ///< status_mismatch, core_failed, quality_mismatch,
                                  ///< decision_mismatch, bound_exceeded, bracket_excludes_exact
  double error{0.0};              ///< |quality - exact quality|, rounded up
  double scale{0.0};              ///< s = max |p_ij|
  double tolerance{0.0};          ///< agreement_factor * s
};

/// Compares a claim with the exact result of the same points: DESIGN.md's agreement rule, the
/// claim's error_bound, and its proved bracket lower_bound <= exact Q <= upper_bound (decided
/// exactly, from the exact squared distance).
Agreement compare(const Points& points, const Result& claim, const ExactResult& exact,
                  const VerifyOptions& options = {});

/// The sign of the orientation determinant of d+1 points in R^d (columns of a d x (d+1) matrix),
/// decided exactly by CGAL's Epick_d kernel: +1, -1, or 0 when they are affinely dependent.
/// @pre points.rows() in 2..8, points.cols() == points.rows() + 1, all finite.
int exact_orientation(const Points& simplex);

/// The CGAL version the oracle was built with, e.g. "5.5.1".
std::string cgal_version();

}  // namespace pqh::oracle
