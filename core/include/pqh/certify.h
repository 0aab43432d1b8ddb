#pragma once
/// @file certify.h
/// The certificate checker (DESIGN.md, "Certificates"). certify() reads the input points and the
/// witnesses a Result hands it, and nothing of the engine's state, and proves
/// lower <= Q_exact <= upper, every rounding bounded (derivation: docs/design.md, "The certificate").
///
/// - Upper end: for every nonzero u, Q <= max_j u.p_j / |u|. The directions tried are the
///   result's nearest_normal, its negation, witness_normal, and minus the witness point.
/// - Lower end from a witness: x = sum w_i p_i / sum w_i with w_i >= 0 lies in conv(P), so
///   Q >= -|x|.
/// - Lower end from a surface: facets of d input points, paired across every ridge and coherently
///   oriented once each faces the origin positively, form a cycle whose winding number about the
///   origin is at least 1. Then every ray from the origin meets conv(P), the origin lies in it, and
///   so does the ball that no facet comes nearer than: Q >= max(0, min_f min_i n_f.v_i / |n_f|).

#include <cstdint>
#include <string>
#include <vector>

#include "pqh/points.h"

namespace pqh {

struct Result;

/// A closed surface of facets around the origin, as the engine's final (partial) hull hands it to
/// certify(): facet f has vertices vertices[d f .. d f + d) (input indices), neighbours[d f + i]
/// is the facet across the ridge opposite its vertex i, and normals[d f .. d f + d) is any direction
/// that the facet's vertices lie far along (its outward normal). Empty when there is no hull.
struct Surface {
  std::vector<std::int32_t> vertices;
  std::vector<std::int32_t> neighbours;
  std::vector<double> normals;
  [[nodiscard]] bool empty() const { return vertices.empty(); }
};

/// What certify() proved.
struct Bracket {
  double lower{0.0};  ///< exact Q >= lower (-inf when nothing bounds it from below)
  double upper{0.0};  ///< exact Q <= upper (+inf when nothing bounds it from above)
  /// Which witness gave each end: "surface", "witness", "direction" or "none".
  std::string lower_source;
  std::string upper_source;
  /// Why a witness the result carries was refused (empty when none was): the first defect found,
  /// e.g. "surface: facet 3's ridge opposite vertex 1 is not matched by facet 7".
  std::string refused;
  std::int64_t exact_signs{0};  ///< orientation signs the float filter left to exact arithmetic
};

/// Proves a bracket on the exact quality of conv(points) from `result`'s witnesses: surface,
/// witness_indices/witness_weights, witness_normal and nearest_normal. A malformed witness is refused (named in
/// Bracket::refused) and proves nothing; the others still count.
/// @param points d x n as given to quality(); invalid points give (-inf, +inf) and a reason.
/// @pre none: never throws, allocates O(n + facets * d).
Bracket certify(const Points& points, const Result& result);

}  // namespace pqh
