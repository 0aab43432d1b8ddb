// exact_quality(): CGAL's triangulation gives the hull facets; GMP integers decide every sign and
// give every distance exactly; a float filter with rigorous error bounds only chooses which facets
// need the exact arithmetic.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>

#include "exact_number.h"
#include "hyperplane.h"
#include "min_norm_exact.h"
#include "pqh/oracle.h"
#include "triangulation.h"

namespace pqh::oracle {
namespace {

using Clock = std::chrono::steady_clock;
using detail::FloatPlane;
using detail::HullFacet;

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// Below this a float distance bound is treated as zero: the filter's slack (2^-500) makes smaller
// bounds meaningless, and zero only sends the facet to the exact path.
constexpr double kTinyDistance = 0x1p-400;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Rigorous bounds [low, high] on the unit-scaled distance |a0| / |a| from a float plane. The sums
// of d + 1 squares, the square root and the division add at most d + 4 roundings; 4(d + 4)u covers
// them. Squares cannot underflow because every error bound is at least 2^-500.
struct DistanceBounds {
  double low{0.0};
  double high{std::numeric_limits<double>::infinity()};
};

DistanceBounds distance_bounds(const FloatPlane& plane, int d) {
  const double fudge = 4.0 * (d + 4) * kUnitRoundoff;
  double norm_high = 0.0;
  double norm_low = 0.0;
  for (int k = 0; k < d; ++k) {
    const double magnitude = std::fabs(plane.normal[k]);
    const double high = magnitude + plane.normal_error[k];
    const double low = std::max(0.0, magnitude - plane.normal_error[k]);
    norm_high += high * high;
    norm_low += low * low;
  }
  norm_high *= 1.0 + fudge;
  norm_low *= 1.0 - fudge;
  const double magnitude = std::fabs(plane.a0);
  DistanceBounds bounds;
  bounds.low = std::max(0.0, magnitude - plane.a0_error) / std::sqrt(norm_high) * (1.0 - fudge);
  if (bounds.low < kTinyDistance) bounds.low = 0.0;
  if (norm_low > 0.0) bounds.high = (magnitude + plane.a0_error) / std::sqrt(norm_low) * (1.0 + fudge);
  return bounds;
}

// One facet during classification: its sorted vertices and cached plane.
struct FacetState {
  const HullFacet* facet{nullptr};
  std::int32_t sorted[kMaxDimension]{};
  detail::CachedPlane* plane{nullptr};
};

// The sign of the facet's offset (Definition 3): +1 when the origin is strictly on the inner side,
// decided by comparing g(0) = a0 with g(mirror), the mirror vertex being strictly inside.
int offset_sign(detail::FacetPlanes& planes, FacetState& state) {
  planes.sort(state.facet->vertices.data(), state.sorted);
  state.plane = &planes.plane(state.sorted);
  int origin = detail::certain_sign(state.plane->plane.a0, state.plane->plane.a0_error);
  if (origin == detail::kUnknownSign) origin = sgn(planes.exact(*state.plane, state.sorted).a0);
  return origin * planes.side(*state.plane, state.sorted, state.facet->mirror);
}

// The insertion order: d + 1 points that span R^d well (greedy farthest-from-the-affine-hull in
// doubles), then the rest by index. CGAL's lower-dimensional phase uses Epick_d's own predicates,
// slow on near-degenerate input (a contact's cone edges all lie near one 2-flat), so reaching full
// dimension at once keeps every later test on our cached full-dimensional path. A poor float choice
// costs time only: every predicate stays exact.
std::vector<std::int32_t> insertion_order(const Points& unit) {
  const Eigen::Index n = unit.cols();
  const Eigen::Index d = unit.rows();
  std::vector<std::int32_t> chosen;
  Eigen::Index first = 0;
  (unit.colwise() - unit.rowwise().mean()).colwise().squaredNorm().maxCoeff(&first);
  chosen.push_back(static_cast<std::int32_t>(first));
  Eigen::MatrixXd residual = unit.colwise() - unit.col(first);
  for (Eigen::Index step = 0; step < d; ++step) {
    Eigen::Index best = 0;
    const double height = residual.colwise().squaredNorm().maxCoeff(&best);
    if (!(height > 0.0)) break;
    // A flat set leaves only rounding noise in the residuals, and the noisiest column can be one
    // already chosen: the order is a heuristic, so stop rather than list a point twice (a repeat
    // made `order` longer than n; corpus/families/grasp-bar/grasp-bar-009.txt, rank 5 in 6-D).
    if (std::find(chosen.begin(), chosen.end(), static_cast<std::int32_t>(best)) != chosen.end()) break;
    const Eigen::VectorXd direction = residual.col(best) / std::sqrt(height);
    residual -= direction * (direction.transpose() * residual);
    chosen.push_back(static_cast<std::int32_t>(best));
  }
  std::vector<bool> taken(static_cast<std::size_t>(n), false);
  for (const std::int32_t j : chosen) taken[static_cast<std::size_t>(j)] = true;
  std::vector<std::int32_t> order = chosen;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!taken[static_cast<std::size_t>(j)]) order.push_back(static_cast<std::int32_t>(j));
  }
  return order;
}

Points permuted(const Points& points, const std::vector<std::int32_t>& order) {
  Points result(points.rows(), points.cols());
  for (std::size_t j = 0; j < order.size(); ++j) result.col(static_cast<Eigen::Index>(j)) = points.col(order[j]);
  return result;
}

detail::IntegerPoints permuted(const detail::IntegerPoints& points, const std::vector<std::int32_t>& order) {
  detail::IntegerPoints result;
  result.d = points.d;
  result.n = points.n;
  result.exponent = points.exponent;
  result.coordinates.reserve(points.coordinates.size());
  for (const std::int32_t j : order) {
    result.coordinates.insert(result.coordinates.end(), points.column(j), points.column(j) + points.d);
  }
  return result;
}

std::vector<std::int32_t> input_indices(const std::vector<std::int32_t>& inserted,
                                        const std::vector<std::int32_t>& order) {
  std::vector<std::int32_t> indices;
  for (const std::int32_t i : inserted) indices.push_back(order[static_cast<std::size_t>(i)]);
  std::sort(indices.begin(), indices.end());
  return indices;
}

// Outside or flat: the exact min-norm point; its squared norm in input units.
bool min_norm(const detail::IntegerPoints& integers, const Points& unit, const ExactOptions& options,
              ExactResult& result, mpq_class& squared) {
  const Clock::time_point start = Clock::now();
  const std::int64_t cap = options.wolfe_cycle_factor * (integers.n + integers.d) + 1000;
  const detail::ExactMinNorm wolfe = detail::exact_min_norm(integers, detail::float_corral(unit), cap);
  result.wolfe_cycles = wolfe.major_cycles;
  result.seconds.distance = seconds_since(start);
  if (wolfe.status != Status::ok) {
    result.status = wolfe.status;
    result.message = wolfe.message;
    return false;
  }
  squared = detail::scale_squared(wolfe.squared_norm, integers.exponent);
  result.support = wolfe.corral;
  result.support_weights.clear();
  for (const mpq_class& w : wolfe.weights) result.support_weights.push_back(detail::to_nearest_double(w));
  return true;
}

void finish(ExactResult& result, int sign, const mpq_class& squared) {
  result.sign = sign;
  result.squared_distance = detail::canonical(squared);
  result.quality = sign * detail::sqrt_nearest(squared);
  result.force_closure = sign > 0;
}

ExactResult compute(const Points& points, const ExactOptions& options) {
  const Clock::time_point start = Clock::now();
  ExactResult result;
  result.dimension = static_cast<int>(points.rows());
  result.points = points.cols();
  const Outcome valid = validate_points(points);
  if (!valid.is_ok()) {
    result.status = valid.status;
    result.message = valid.message;
    return result;
  }
  const int d = result.dimension;
  const detail::IntegerPoints integers = detail::to_integers(points);
  const detail::ScaledPoints unit = detail::to_unit_scale(points);

  mpq_class squared;
  // Flat inputs skip the triangulation, whose lower-dimensional predicates are CGAL's slow ones.
  std::vector<const mpz_class*> columns;
  for (std::int64_t j = 0; j < integers.n; ++j) columns.push_back(integers.column(j));
  result.affine_dimension = detail::affine_rank(columns, d);
  if (result.affine_dimension < d) {
    result.status = Status::not_full_dimensional;
    result.message = "the points span an affine flat of dimension " + std::to_string(result.affine_dimension) +
                     " < " + std::to_string(d);
    if (min_norm(integers, unit.points, options, result, squared)) finish(result, sgn(squared) == 0 ? 0 : -1, squared);
    result.seconds.total = seconds_since(start);
    return result;
  }

  // The triangulation and the facet scan work on the points in insertion order; `order` maps back.
  Clock::time_point phase = Clock::now();
  const std::vector<std::int32_t> order = insertion_order(unit.points);
  const Points unit_inserted = permuted(unit.points, order);
  const detail::IntegerPoints integers_inserted = permuted(integers, order);
  detail::FacetPlanes planes(unit_inserted, integers_inserted);
  const detail::Hull hull = detail::triangulate(permuted(points, order), planes);
  result.seconds.hull = seconds_since(phase);
  result.hull_facets = static_cast<std::int64_t>(hull.facets.size());
  result.orientation_tests = planes.counts().calls + hull.fallback_tests;
  result.double_double_tests = planes.counts().double_double;
  result.exact_orientation_tests = planes.counts().integer;
  result.fallback_orientation_tests = hull.fallback_tests;
  if (hull.affine_dimension != d) {
    result.status = Status::numerical_failure;
    result.message = "oracle: the triangulation's dimension disagrees with the exact rank (internal error)";
    return result;
  }

  // Lemma 1 (Sec. IV-B), exactly: inside iff every facet's offset is positive.
  phase = Clock::now();
  const std::int64_t exact_before = planes.exact_planes();
  std::vector<FacetState> states(hull.facets.size());
  const FacetState* boundary = nullptr;
  bool outside = false;
  for (std::size_t f = 0; f < hull.facets.size() && !outside; ++f) {
    states[f].facet = &hull.facets[f];
    const int sign = offset_sign(planes, states[f]);
    if (sign < 0) outside = true;
    if (sign == 0 && !boundary) boundary = &states[f];
  }
  if (outside) {
    result.exact_facets = planes.exact_planes() - exact_before;
    result.seconds.facets = seconds_since(phase);
    if (min_norm(integers, unit.points, options, result, squared)) {
      if (sgn(squared) == 0) {
        result.status = Status::numerical_failure;
        result.message = "oracle: a facet separates the origin but the exact min-norm point is 0 (internal error)";
      } else {
        finish(result, -1, squared);
      }
    }
    result.seconds.total = seconds_since(start);
    return result;
  }
  if (boundary) {
    result.nearest_facet = input_indices(boundary->facet->vertices, order);
    result.exact_facets = planes.exact_planes() - exact_before;
    result.seconds.facets = seconds_since(phase);
    finish(result, 0, mpq_class(0));
    result.seconds.total = seconds_since(start);
    return result;
  }

  // Inside: Q^2 = min over facets of a0^2 / |a|^2 (Lemma 2). Only facets whose float lower bound
  // reaches the smallest float upper bound can attain it; they alone are evaluated exactly.
  std::vector<DistanceBounds> bounds(states.size());
  double best_high = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < states.size(); ++f) {
    bounds[f] = distance_bounds(states[f].plane->plane, d);
    best_high = std::min(best_high, bounds[f].high);
  }
  const FacetState* nearest = nullptr;
  for (std::size_t f = 0; f < states.size(); ++f) {
    if (bounds[f].low > best_high) continue;
    const mpq_class candidate = detail::squared_offset(planes.exact(*states[f].plane, states[f].sorted));
    if (!nearest || candidate < squared) {
      squared = candidate;
      nearest = &states[f];
    }
  }
  result.nearest_facet = input_indices(nearest->facet->vertices, order);
  result.exact_facets = planes.exact_planes() - exact_before;
  result.seconds.facets = seconds_since(phase);
  finish(result, 1, detail::scale_squared(squared, integers.exponent));
  result.seconds.total = seconds_since(start);
  return result;
}

}  // namespace

ExactResult exact_quality(const Points& points, const ExactOptions& options) {
  try {
    return compute(points, options);
  } catch (const std::bad_alloc&) {
    ExactResult result;
    result.status = Status::numerical_failure;
    result.message = "oracle: out of memory";
    return result;
  } catch (const std::exception& error) {
    ExactResult result;
    result.status = Status::numerical_failure;
    result.message = std::string("oracle: internal error: ") + error.what();
    return result;
  }
}

}  // namespace pqh::oracle
