#pragma once
// The peer to beat: the real qhull (libqhull_r, reentrant), full hull, quality = min facet offset,
// exactly as grasp planners use it. qhull's own error text is passed through as the message.

#include <string>

#include "pqh/quality.h"

namespace pqh {

/// qhull's options for the peer run. "qhull" alone is what qh_new_qhull users call: pre-merged
/// (C-0, Qx in d >= 5) facets, which is what qconvex computes by default.
inline constexpr const char* kQhullOptions = "qhull";

/// Computes conv(points) with qhull and reports min over facets of the offset from the origin.
/// Outside the hull that is the most negative facet offset, not the Euclidean distance: the
/// number qhull users get. @return status ok, invalid_input (bad matrix), or numerical_failure
/// with qhull's error text (e.g. QH6154 for flat input, QH6271 for nearly adjacent points).
/// Stats: points_added = hull vertices, hyperplanes_created = facets qhull created (facet ids).
Result qhull_quality(const Points& points);

/// The libqhull_r version string, e.g. "2020.2.r 2020/08/31".
std::string qhull_version();

}  // namespace pqh
