// certify(): proves lower <= Q_exact <= upper from the input points and a result's witnesses
// (pqh/certify.h). It reads nothing of the engine's state. docs/design.md, "The certificate",
// derives each bound; the comments name the claim each function proves.
#include "pqh/certify.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "../dimension.h"
#include "orientation.h"
#include "pqh/quality.h"
#include "rounding.h"

namespace pqh {
namespace {

using namespace certify_detail;
using Direction = std::array<double, 8>;

// kParity[m]: the parity of the number of bits set in m < 256.
constexpr std::array<unsigned char, 256> kParity = [] {
  std::array<unsigned char, 256> table{};
  for (unsigned m = 1; m < 256; ++m) table[m] = static_cast<unsigned char>(table[m >> 1] ^ (m & 1U));
  return table;
}();

// A folded surface gets at most this many test directions (each costs d + 1 signs per facet of
// the other sign), so a fold costs a bounded multiple of the surface's own signs.
constexpr int kFoldCandidates = 16;

// The points times 2^-e, with s = max |p'| in [1, 2); e = 0 when every point is 0. filter holds
// each point's column for the orientation filter (filter_column()), null for a point at the origin.
struct Scaled {
  Points points;
  int e{0};
  double s{0.0};
  Points filter_points;
  std::vector<const double*> filter;
  [[nodiscard]] const double* point(Eigen::Index j) const { return points.data() + points.rows() * j; }
};

// v scaled by a power of two so that its largest entry lies in [1, 2) (or left as it is when that
// entry lies in [1/2, 2)). Every bound below holds for whichever vector it is given, so this
// rounding needs no accounting. false: zero or not finite.
template <int d>
bool normalise(const double* v, Direction& out) {
  double largest = 0.0;
  for (int c = 0; c < d; ++c) {
    if (!std::isfinite(v[c])) return false;
    largest = std::max(largest, std::abs(v[c]));
  }
  if (largest == 0.0) return false;
  const int e = largest >= 0.5 && largest < 2.0 ? 0 : std::ilogb(largest);  // unit normals stay as given
  for (int c = 0; c < d; ++c) out[static_cast<std::size_t>(c)] = e == 0 ? v[c] : std::ldexp(v[c], -e);
  return true;
}

template <int d>
double dot(const double* a, const double* b) {
  double sum = 0.0;
  for (int c = 0; c < d; ++c) sum += a[c] * b[c];
  return sum;
}

// Claim: |fl(u . p) - u . p| <= dot_error(u) for every scaled point p (|p_c| <= s). Higham (3.2):
// the error is at most gamma_d sum_c |u_c p_c| <= gamma_d s |u|_1; gamma_2d leaves room for the
// rounding of |u|_1 and of this product, and kTiny for underflow and for the scaling of the points.
template <int d>
double dot_error(const Direction& u, double s) {
  double l1 = 0.0;
  for (int c = 0; c < d; ++c) l1 += std::abs(u[static_cast<std::size_t>(c)]);
#if PQH_MUTANT_certify_dot_rounding  // mutant: the dot products' rounding left out of the bounds
  return 0.0 * l1 * s;
#endif
  return up(up(gamma(2 * d) * l1) * s) + kTiny;
}

// Claim: the result bounds |v| from above (toward_zero false) or below. Each entry is scaled by
// 2^-k (k = ilogb of the largest, each scaled entry rounded outward), the sum of squares errs by
// at most gamma_d of itself, and gamma_2d covers that and the factor's own rounding.
template <int d>
double norm(const double* v, bool toward_zero) {
  double largest = 0.0;
  for (int c = 0; c < d; ++c) largest = std::max(largest, std::abs(v[c]));
  if (largest == 0.0) return 0.0;
  const int k = largest >= 0.5 && largest < 2.0 ? 0 : std::ilogb(largest);  // 0: exact as they are
  double sum = 0.0;
  for (int c = 0; c < d; ++c) {
    double entry = std::abs(v[c]);
    if (k != 0) entry = toward_zero ? std::max(0.0, down(std::ldexp(entry, -k))) : up(std::ldexp(entry, -k));
    sum += entry * entry;
  }
  const double g = gamma(2 * d);
  const double root = toward_zero ? down(std::sqrt(down(sum * (1.0 - g)))) : up(std::sqrt(up(sum * (1.0 + g))));
  return unscale(root, k, toward_zero);
}

// Claim: Q <= max_j u . p_j / |u| (the half-space u . x <= max_j u . p_j holds conv(P), and the
// ball of radius Q about the origin lies in conv(P); outside, -Q = |x*| >= -u . x* / |u|).
template <int d>
double upper_support(const Scaled& scaled, const Direction& u) {
  double highest = -kInfinity;
  for (Eigen::Index j = 0; j < scaled.points.cols(); ++j) highest = std::max(highest, dot<d>(u.data(), scaled.point(j)));
  const double h = up(highest + dot_error<d>(u, scaled.s));
  return h >= 0.0 ? up(h / norm<d>(u.data(), true)) : up(h / norm<d>(u.data(), false));
}

// Claim: with w_i >= 0 not all 0, x = sum w_i p_i / sum w_i lies in conv(P), so Q >= -|x|. Each
// coordinate of fl(sum w_i p_i) errs by at most gamma_k s W (W = sum w_i, itself within gamma_k of
// fl(W)); gamma_2k covers both, kTiny underflow and the scaling. Returns -inf with `refused` set
// for a malformed witness; `y` gets fl(sum w_i p_i), a direction for upper_support().
template <int d>
double witness_lower(const Scaled& scaled, const Result& result, Direction& y, bool& have_y,
                     std::string& refused) {
  const auto& indices = result.witness_indices;
  const auto& weights = result.witness_weights;
  have_y = false;
  if (indices.empty() && weights.empty()) return -kInfinity;
  if (indices.size() != weights.size()) return refused = "witness: indices and weights differ in length", -kInfinity;
  double largest = 0.0;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] < 0 || indices[i] >= scaled.points.cols()) {
      return refused = "witness: index " + std::to_string(indices[i]) + " is not a point", -kInfinity;
    }
    if (!(weights[i] >= 0.0) || !std::isfinite(weights[i])) {
      return refused = "witness: weight " + std::to_string(i) + " is negative or not finite", -kInfinity;
    }
    largest = std::max(largest, weights[i]);
  }
  if (largest == 0.0) return refused = "witness: every weight is 0", -kInfinity;
  const int e = std::ilogb(largest);
  Direction sum{};
  double total = 0.0;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const double w = std::ldexp(weights[i], -e);
    total += w;
    const double* p = scaled.point(indices[i]);
    for (int c = 0; c < d; ++c) sum[static_cast<std::size_t>(c)] += w * p[c];
  }
  const double g = gamma(2.0 * static_cast<double>(indices.size()));
#if PQH_MUTANT_certify_witness_rounding  // mutant: the witness combination's rounding left out
  const double coordinate_error = 0.0;
#else
  const double coordinate_error = up(up(g * total) * scaled.s) + kTiny;
#endif
  const double length = up(norm<d>(sum.data(), false) + up(coordinate_error * std::sqrt(static_cast<double>(d)) * (1.0 + g)));
  y = sum;
  have_y = true;
  return -up(length / down(total * (1.0 - g)));
}

// Claim (the winding argument, docs/design.md): let the facets, paired across every ridge by the
// neighbours they name and coherently oriented, form a cycle S, and let sigma_f be the sign of the
// origin against facet f in that orientation (none 0). The winding number of S about the origin is
// the sum of sigma_f over the facets whose cone from the origin holds a generic direction z. So it
// is at least 1 when every sigma_f is +1, or when z lies inside one positive facet's cone and
// outside every negative one's. Then every ray from the origin meets conv(P), so the origin lies
// in it (Q >= 0), and so does the ball that no facet comes nearer than: the winding number is
// constant on it. Q >= max(0, min_f min_i n_f . v_i / |n_f|).
template <int d>
double surface_lower(const Points& points, const Scaled& scaled, const Surface& surface,
                     std::string& refused, std::int64_t& exact_signs) {
  const std::size_t size = surface.vertices.size();
  if (size == 0) return -kInfinity;
  if (size % static_cast<std::size_t>(d) != 0 || surface.neighbours.size() != size || surface.normals.size() != size) {
    return refused = "surface: the vertex, neighbour and normal lists do not hold d entries per facet", -kInfinity;
  }
  const auto facets = static_cast<std::int32_t>(size / static_cast<std::size_t>(d));
  const auto at = [](std::int32_t f, int i) { return static_cast<std::size_t>(f) * static_cast<std::size_t>(d) + static_cast<std::size_t>(i); };
  const auto vertex = [&](std::int32_t f, int i) { return points.data() + static_cast<Eigen::Index>(d) * surface.vertices[at(f, i)]; };
  // The sign of det[v_0 .. v_{d-1}] with column `slot` replaced by z (none: the facet's own);
  // z_filter is z's filter column.
  const auto side = [&](std::int32_t f, int slot, const double* z, const double* z_filter) {
    std::array<const double*, 8> columns{}, filter{};
    for (int i = 0; i < d; ++i) {
      columns[static_cast<std::size_t>(i)] = i == slot ? z : vertex(f, i);
      filter[static_cast<std::size_t>(i)] = i == slot ? z_filter : scaled.filter[static_cast<std::size_t>(surface.vertices[at(f, i)])];
    }
    bool exact = false;
    const int sign = certify_detail::orientation_sign(filter.data(), columns.data(), d, exact);
    exact_signs += exact ? 1 : 0;
    return sign;
  };
  double nearest = kInfinity;
  for (std::int32_t f = 0; f < facets; ++f) {
    for (int i = 0; i < d; ++i) {
      const std::int32_t v = surface.vertices[at(f, i)];
      const std::int32_t g = surface.neighbours[at(f, i)];
      if (v < 0 || v >= points.cols() || g < 0 || g >= facets) {
        return refused = "surface: facet " + std::to_string(f) + " names a vertex or neighbour that does not exist", -kInfinity;
      }
    }
    Direction n{};
    double distance = 0.0;  // a facet whose normal gives no distance still counts for the winding
    if (normalise<d>(&surface.normals[at(f, 0)], n)) {
      double lowest = kInfinity;
      for (int i = 0; i < d; ++i) lowest = std::min(lowest, dot<d>(n.data(), scaled.point(surface.vertices[at(f, i)])));
      const double low = down(lowest - dot_error<d>(n, scaled.s));
      if (low > 0.0) distance = down(low / norm<d>(n.data(), false));
    }
    nearest = std::min(nearest, distance);
  }
  // Match each ridge once per pair of facets: the ridge opposite vertex i of f must be the ridge
  // opposite the one vertex j of g off it, and g must name f across it. The ridge inherits (-1)^i
  // times f's orientation and (-1)^j times g's, in orders a permutation pi apart; the two must
  // cancel, so g's orientation is f's times (-1)^(i + j + inversions of pi + 1). same[f, i] keeps
  // whether that sign is +.
  // A ridge whose two facets have no sign yet gives both: with R the ridge in f's order,
  // det_f = (-1)^(d-1-i) det[R, v_i] and det_g = (-1)^(d-1-j + inversions of pi) det[R, w_j], and
  // the filter eliminates R once for the two (orientation_signs()).
  constexpr int kNoSign = 2;
  std::vector<int> sigma(static_cast<std::size_t>(facets), kNoSign);
  const auto ridge_signs = [&](std::int32_t f, int i, std::int32_t g, int j, unsigned inversions) {
    std::array<const double*, 9> columns{}, filter{};
    int c = 0;
    for (int a = 0; a < d; ++a) {
      if (a == i) continue;
      columns[static_cast<std::size_t>(c)] = vertex(f, a);
      filter[static_cast<std::size_t>(c++)] = scaled.filter[static_cast<std::size_t>(surface.vertices[at(f, a)])];
    }
    columns[static_cast<std::size_t>(d - 1)] = vertex(f, i);
    filter[static_cast<std::size_t>(d - 1)] = scaled.filter[static_cast<std::size_t>(surface.vertices[at(f, i)])];
    columns[static_cast<std::size_t>(d)] = vertex(g, j);
    filter[static_cast<std::size_t>(d)] = scaled.filter[static_cast<std::size_t>(surface.vertices[at(g, j)])];
    int signs[2] = {0, 0}, exact = 0;
    certify_detail::orientation_signs(filter.data(), columns.data(), d, signs, exact);
    exact_signs += exact;
    sigma[static_cast<std::size_t>(f)] = (d - 1 - i) % 2 == 0 ? signs[0] : -signs[0];
#if PQH_MUTANT_certify_pair_parity  // mutant: g's sign taken without moving w_j to the end
    inversions ^= static_cast<unsigned>(d - 1 - j);
#endif
    sigma[static_cast<std::size_t>(g)] = (static_cast<unsigned>(d - 1 - j) ^ inversions) % 2 == 0 ? signs[1] : -signs[1];
  };
  std::vector<std::int8_t> same(size, -1);
  // where[v]: the position of input point v among f's vertices (the last, were one listed twice), or -1.
  std::vector<std::int8_t> where(static_cast<std::size_t>(points.cols()), -1);
  for (std::int32_t f = 0; f < facets; ++f) {
    for (int a = 0; a < d; ++a) where[static_cast<std::size_t>(surface.vertices[at(f, a)])] = static_cast<std::int8_t>(a);
    for (int i = 0; i < d; ++i) {
      if (same[at(f, i)] >= 0) continue;  // matched from the other side
      const std::int32_t g = surface.neighbours[at(f, i)];
      // g's ridge vertices in g's order stand at positions p in f; pi's inversions are, for each,
      // the positions seen before it that are greater (bits of `seen` above p): their parity.
      unsigned seen = 0, inversions = 0;
      int j = -1, q = 0;
      for (int b = 0; b < d; ++b) {
        const int p = where[static_cast<std::size_t>(surface.vertices[at(g, b)])];
        if (p >= 0 && p != i) {
          inversions ^= kParity[seen >> (p + 1)];
          seen |= 1U << p, ++q;
        } else {
          j = j < 0 ? b : d;  // d: a second vertex of g off the ridge
        }
      }
      if (g == f || j < 0 || j == d || q != d - 1 || surface.neighbours[at(g, j)] != f || same[at(g, j)] >= 0) {
        return refused = "surface: the ridge opposite vertex " + std::to_string(i) + " of facet " + std::to_string(f) +
                         " is not matched by facet " + std::to_string(g), -kInfinity;
      }
      const int parity = static_cast<int>((static_cast<unsigned>(i + j) ^ inversions) & 1U);
      same[at(f, i)] = same[at(g, j)] = static_cast<std::int8_t>(parity);
      if (sigma[static_cast<std::size_t>(f)] == kNoSign && sigma[static_cast<std::size_t>(g)] == kNoSign) ridge_signs(f, i, g, j, inversions);
    }
    for (int a = 0; a < d; ++a) where[static_cast<std::size_t>(surface.vertices[at(f, a)])] = -1;
  }
  for (std::int32_t f = 0; f < facets; ++f) {
    int& sign = sigma[static_cast<std::size_t>(f)];
    if (sign == kNoSign) sign = side(f, -1, nullptr, nullptr);
    if (sign == 0) return refused = "surface: facet " + std::to_string(f) + " and the origin lie in one hyperplane", -kInfinity;
  }
  // Orient the facets coherently, from facet 0 across the matched ridges.
  std::vector<int> orientation(static_cast<std::size_t>(facets), 0);
  std::vector<std::int32_t> queue{0};
  orientation[0] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t f = queue[head];
    for (int i = 0; i < d; ++i) {
      const int wanted = same[at(f, i)] ? orientation[static_cast<std::size_t>(f)] : -orientation[static_cast<std::size_t>(f)];
      int& mine = orientation[static_cast<std::size_t>(surface.neighbours[at(f, i)])];
      if (mine == 0) mine = wanted, queue.push_back(surface.neighbours[at(f, i)]);
      if (mine != wanted) return refused = "surface: the facets cannot be oriented coherently", -kInfinity;
    }
  }
  if (queue.size() != static_cast<std::size_t>(facets)) return refused = "surface: the facets are not connected", -kInfinity;
  int positive = 0;
  for (std::int32_t f = 0; f < facets; ++f) {
    sigma[static_cast<std::size_t>(f)] *= orientation[static_cast<std::size_t>(f)];
    positive += sigma[static_cast<std::size_t>(f)] > 0 ? 1 : 0;
  }
  if (positive == 0 || positive == facets) return nearest;
  // A fold: z, the sum of the vertices of a facet, must lie strictly inside that facet's cone and
  // strictly outside the cone of every facet of the other sign. Facets of the majority sign are
  // tried first, then the others, up to kFoldCandidates of them.
  const int majority = 2 * positive >= facets ? 1 : -1;
  const auto cone_signs = [&](std::int32_t f, const Direction& z, const double* z_column, bool& inside, bool& outside) {
    const int own = side(f, -1, nullptr, nullptr);
    inside = true, outside = false;
    for (int i = 0; i < d; ++i) {
      const int sign = side(f, i, z.data(), z_column) * own;
      inside = inside && sign > 0;
      outside = outside || sign < 0;
    }
  };
  const auto proves = [&](std::int32_t chosen) {
    Direction z{};
    for (int i = 0; i < d; ++i) {
      for (int c = 0; c < d; ++c) z[static_cast<std::size_t>(c)] += scaled.point(surface.vertices[at(chosen, i)])[c];
    }
    // z scaled by a power of two (its cones' signs stay) to entries below 2, and its filter column.
    Direction z_filter{};
    const double* z_column = normalise<d>(z.data(), z) && filter_column(z.data(), z.data(), d, z_filter.data()) ? z_filter.data() : nullptr;
    bool inside = false, outside = false;
    cone_signs(chosen, z, z_column, inside, outside);
    if (!inside) return false;
    for (std::int32_t f = 0; f < facets; ++f) {
      if (sigma[static_cast<std::size_t>(f)] == sigma[static_cast<std::size_t>(chosen)]) continue;
      cone_signs(f, z, z_column, inside, outside);
      if (!outside) return false;
    }
    return true;
  };
  int tried = 0;
  for (const int sign : {majority, -majority}) {
    for (std::int32_t f = 0; f < facets && tried < kFoldCandidates; ++f) {
      if (sigma[static_cast<std::size_t>(f)] != sign) continue;
      ++tried;
      if (proves(f)) return nearest;
    }
  }
  return refused = "surface: folded, and none of " + std::to_string(tried) +
                   " test directions lies inside one facet's cone and outside every cone of the other sign", -kInfinity;
  return nearest;
}

// The lower and upper ends in the scaled points' units; d is a template parameter so that the
// loops over coordinates unroll.
template <int d>
void prove(const Points& points, const Scaled& scaled, const Result& result, Bracket& bracket, double& lower, double& upper) {
  Direction y{};
  bool have_y = false;
  lower = witness_lower<d>(scaled, result, y, have_y, bracket.refused);
  if (lower > -kInfinity) bracket.lower_source = "witness";
  std::string surface_refused;
  const double enclosed = surface_lower<d>(points, scaled, result.surface, surface_refused, bracket.exact_signs);
  if (enclosed > lower) lower = enclosed, bracket.lower_source = "surface";
  if (bracket.refused.empty()) bracket.refused = surface_refused;

  upper = kInfinity;
  Direction u{};
  const auto try_direction = [&](const Direction& direction) {
    const double value = upper_support<d>(scaled, direction);
    if (value < upper) upper = value, bracket.upper_source = "direction";
  };
  if (result.nearest_normal.size() == d && normalise<d>(result.nearest_normal.data(), u)) {
    try_direction(u);
    for (int c = 0; c < d; ++c) u[static_cast<std::size_t>(c)] = -u[static_cast<std::size_t>(c)];
    try_direction(u);
  }
  if (result.witness_normal.size() == d && normalise<d>(result.witness_normal.data(), u)) try_direction(u);
  if (have_y) {
    for (int c = 0; c < d; ++c) y[static_cast<std::size_t>(c)] = -y[static_cast<std::size_t>(c)];
    if (normalise<d>(y.data(), u)) try_direction(u);
  }
}

}  // namespace

Bracket certify(const Points& points, const Result& result) {
  Bracket bracket{-kInfinity, kInfinity, "none", "none", {}, 0};
  if (!validate_points(points).is_ok()) {
    bracket.refused = "points: not a valid point matrix";
    return bracket;
  }
  const int d = static_cast<int>(points.rows());
  Scaled scaled;
  const double s = points.cwiseAbs().maxCoeff();
  scaled.e = s > 0.0 ? std::ilogb(s) : 0;
  scaled.points = points.unaryExpr([e = scaled.e](double v) { return std::ldexp(v, -e); });
  scaled.s = scaled.points.cwiseAbs().maxCoeff();
  scaled.filter_points.resize(points.rows(), points.cols());
  scaled.filter.resize(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    double* out = scaled.filter_points.data() + d * j;
    scaled.filter[static_cast<std::size_t>(j)] = filter_column(scaled.point(j), points.data() + d * j, d, out) ? out : nullptr;
  }

  double lower = -kInfinity, upper = kInfinity;
  with_dimension(d, [&]<int D>() { prove<D>(points, scaled, result, bracket, lower, upper); });
#if PQH_MUTANT_certify_unscale_exponent  // mutant: the bracket scaled back to input units one binade too far
  scaled.e += 1;
#endif
  bracket.lower = unscale(lower, scaled.e, true);
  bracket.upper = unscale(upper, scaled.e, false);
  return bracket;
}

}  // namespace pqh
