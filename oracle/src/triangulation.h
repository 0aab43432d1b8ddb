#pragma once
// The exact hull's combinatorics, from CGAL's d-dimensional triangulation. This header is CGAL-free so
// that only triangulation.cpp pays CGAL's compile time.

#include <cstdint>
#include <vector>

#include "determinant.h"
#include "pqh/points.h"

namespace pqh::oracle::detail {

/// One hull facet of the triangulation: a full cell incident to the infinite vertex.
struct HullFacet {
  std::vector<std::int32_t> vertices;  ///< its d input indices
  std::int32_t mirror{-1};             ///< a vertex of the neighbouring finite cell, strictly inside
};

/// The triangulation's view of conv(points).
struct Hull {
  int affine_dimension{-1};         ///< CGAL's current_dimension(): d when full-dimensional
  std::vector<HullFacet> facets;    ///< empty unless affine_dimension == d
  std::int64_t distinct_points{0};  ///< vertices of the triangulation (duplicates merged)
  std::int64_t fallback_tests{0};   ///< orientation tests on points CGAL did not pass as vertices
};

/// Triangulates the points with CGAL::Triangulation (Epick_d, with its full-dimensional orientation
/// test replaced by `planes`, which is exact) inserting them in index order, and lists the hull
/// facets. Duplicated points keep the index of their first insertion. @pre points valid (validate_points()).
Hull triangulate(const Points& points, FacetPlanes& planes);

/// The triangulation's orientation test on points given only by coordinates (the fallback path),
/// for tests: the sign CGAL's Orientation_d would report for the columns of `simplex`.
int fallback_orientation(const Points& simplex);

}  // namespace pqh::oracle::detail
