#pragma once
// Exact orientation tests and facet hyperplanes for the oracle's triangulation.
//
// Wrench sets are nearly degenerate by construction (a contact's cone edges span a 2-flat up to
// rounding, and contacts with equal normals share exact force parts), so about half of all
// orientation tests defeat a double filter. Three stages decide them: doubles with a rigorous
// bound, double-double (Joldes, Muller, Popescu 2017) with a rigorous bound, and GMP integers.
// FacetPlanes caches each facet's hyperplane, keyed by its sorted input indices, because the
// incremental triangulation tests the same facet against many new points; the facet scan of
// exact_quality() reuses the same cache.

#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "exact_number.h"
#include "hyperplane.h"
#include "pqh/points.h"

namespace pqh::oracle::detail {

/// How many tests each stage settled.
struct DeterminantCounts {
  std::int64_t calls{0};
  std::int64_t double_double{0};  ///< the double filter failed, double-double decided
  std::int64_t integer{0};        ///< needed GMP integers
};

/// A facet's hyperplane g(x) = det[[p_i^T 1] (sorted facet rows); x^T 1], at three precisions,
/// the last two computed on demand.
struct CachedPlane {
  FloatPlane plane;  ///< unit-scaled points
  bool has_double_double{false};
  double high[9]{};  ///< double-double coefficients: a_0..a_{d-1}, then a0 at index d
  double low[9]{};
  double error[9]{};
  bool has_exact{false};
  ExactPlane exact;  ///< integer points
};

/// Facet hyperplanes by input indices.
class FacetPlanes {
 public:
  /// @param unit the points scaled by a power of two into [-1, 1] (exact: see ScaledPoints)
  /// @param integers the same points as integers
  FacetPlanes(const Points& unit, const IntegerPoints& integers);

  /// Exact sign of det[[p_i^T 1]] over the d + 1 indices in the given order.
  int orientation(const std::int32_t* indices);
  /// The cached plane through the d facet vertices (any order; sorted internally), and whether the
  /// sorting permutation was odd (then g changes sign: callers compare signs of one g only).
  CachedPlane& plane(const std::int32_t* vertices);
  /// Exact sign of g(point) for a cached plane.
  int side(CachedPlane& plane, const std::int32_t* sorted_vertices, std::int32_t point);
  /// The exact coefficients, computed once.
  const ExactPlane& exact(CachedPlane& plane, const std::int32_t* sorted_vertices);
  /// Sorts d indices ascending. @return true when the permutation was odd.
  bool sort(const std::int32_t* vertices, std::int32_t* sorted) const;

  [[nodiscard]] const DeterminantCounts& counts() const { return counts_; }
  [[nodiscard]] std::int64_t exact_planes() const { return exact_planes_; }

 private:
  using Key = std::array<std::int32_t, 8>;
  struct KeyHash {
    std::size_t operator()(const Key& key) const;
  };
  CachedPlane& lookup(const std::int32_t* sorted);
  void compute_double_double(CachedPlane& plane, const std::int32_t* sorted);

  const Points& unit_;
  const IntegerPoints& integers_;
  int d_;
  FloatPlaneEngine float_engine_;
  ExactPlaneEngine exact_engine_;
  std::vector<double> value_high_;
  std::vector<double> value_low_;
  struct Split {  // Veltkamp halves of a minor's high part
    double high;
    double low;
  };
  std::vector<Split> split_high_;
  std::unordered_map<Key, CachedPlane, KeyHash> cache_;
  DeterminantCounts counts_;
  std::int64_t exact_planes_{0};
};

/// The same exact sign for points known only by their coordinates (CGAL calls with points that
/// are not input vertices): sign det[[p_0^T 1]; ...; [p_d^T 1]], uncached.
class LiftedDeterminant {
 public:
  explicit LiftedDeterminant(int d);
  /// rows[i] points to the d finite coordinates of point i, i = 0..d. @return -1, 0 or +1.
  int sign(const double* const* rows);
  [[nodiscard]] const DeterminantCounts& counts() const { return counts_; }

 private:
  int d_;
  IntegerPoints integers_;  // the d + 1 points of the current call
  Points unit_;
  DeterminantCounts counts_;
};

}  // namespace pqh::oracle::detail
