#pragma once
/// @file check_hull.h
/// A validity checker for the (partial) hulls quality() builds, after CGAL's convex hull checks:
/// each failure has a name, so tests and fuzzers can say what broke.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pqh/quality.h"

namespace pqh {

/// What check_hull() can find wrong.
enum class HullFailure {
  empty_hull,              ///< fewer than d + 1 facets
  bad_vertex_index,        ///< not d vertices, an index out of range, or a repeated vertex
  bad_normal,              ///< not d finite coordinates, or not of unit length
  vertex_off_hyperplane,   ///< a facet's own vertex lies off its hyperplane beyond tolerance
  broken_neighbour_link,   ///< a neighbour index out of range, not linking back, or not sharing the ridge
  non_convex_ridge,        ///< a neighbour's far vertex lies beyond the facet's hyperplane
  wrong_orientation,       ///< the centroid of the hull's vertices lies beyond a facet
  point_outside_facet,     ///< an input point beyond a facet, and in no facet's outside set
  lemma2_violation,        ///< the reported nearest facet is missing, has outside points, or is not nearest
};

/// "non_convex_ridge" and so on.
std::string_view to_string(HullFailure failure);

/// One failure: which facet (index into the checked list), the other facet or point involved
/// (-1 when none), and a sentence with the numbers.
struct HullIssue {
  HullFailure failure;
  std::int32_t facet{-1};
  std::int32_t other{-1};
  std::string message;
};

/// Tolerances of the check, relative to the data scale s = max |p_ij|.
struct CheckHullOptions {
  /// Distances at a facet are allowed tolerance_factor * eps * (1 + L / h) of error, with eps =
  /// Options::rounding_factor * d * u * s, h the facet simplex's thinnest height and L its vertices'
  /// distance from the origin's foot (the tilt the rounding gives a thin facet's normal), eps
  /// being the engine's coplanar tolerance: a point within eps is never added, and an offset carries
  /// a few eps of rounding, so 8 separates rounding from a real defect.
  double tolerance_factor{8.0};
  /// Added to the tolerance: the check_hull(points, result) overload adds the result's error_bound,
  /// which covers the absorption of ill-conditioned facets.
  double extra_tolerance{0.0};
  /// |normal| may differ from 1 by this much: the QR normal is unit to a few ulps.
  double unit_tolerance{1e-12};
  /// Stop collecting after this many failures (the first ones say what broke).
  std::size_t max_failures{32};
  /// point_outside_facet costs facets x points distance tests; skip it above this product.
  std::int64_t max_point_tests{std::int64_t{1} << 26};
  /// Points the run set aside (Result::skipped_points): like those of an outside set, they may
  /// lie beyond facets. The check_hull(points, result) overload fills it.
  std::vector<std::int32_t> set_aside;
};

/// The check's result: empty failures means valid.
struct HullCheck {
  std::vector<HullIssue> failures;
  [[nodiscard]] bool ok() const { return failures.empty(); }
  /// The failures, one per line ("non_convex_ridge: facet 3 / 7: ..."), or "ok".
  [[nodiscard]] std::string summary() const;
};

/// Checks a list of facets (Result::hull or PartialHull::facets()) against its points: vertex
/// indices, unit normals, vertices on their hyperplanes, neighbour links sharing their ridges,
/// local convexity at every ridge, orientation, and that every point beyond a facet waits in some
/// facet's outside set (for a complete hull: no point beyond any facet).
/// @pre `options` and `check` hold finite tolerances; points as accepted by quality().
HullCheck check_hull(const Points& points, const std::vector<Facet>& hull, const Options& options = {},
                     const CheckHullOptions& check = {});

/// Checks Result::hull (run with Options::keep_hull), with the tolerance widened by error_bound,
/// and, when the result is inside, that nearest_facet is in the hull with an empty outside set
/// and an offset within tolerance of the smallest (Lemma 2).
HullCheck check_hull(const Points& points, const Result& result, const Options& options = {},
                     const CheckHullOptions& check = {});

}  // namespace pqh
