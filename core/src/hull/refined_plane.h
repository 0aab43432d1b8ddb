#pragma once
// The hyperplane through d points, refined when the simplex is thin. plane_through()'s QR normal is
// orthogonal to the rounded edges, so it tilts from the exact plane's normal by about
// u * edge / height: 1e-8 for a simplex 1e8 times thinner than long, which puts a point 1e-8 s
// beyond the exact plane within the facet's thickness, so the hull never takes it. Here the
// normal is corrected by iterative refinement with residuals in double-double (Dot2, Ogita, Rump
// and Oishi 2005): the edges v_i - v_0 are held exactly as sums of two doubles, the residuals
// r_i = n . e_i are accurate to about u^2, and the min-norm correction solves E^T delta = -r with
// the edges' QR; one step usually leaves a tilt below u. The error of the result is then
// bounded, not estimated: the exact normal is n - E (E^T E)^-1 r, so |n - n*| <= |r| / sigma_min(E),
// with sigma_min bounded below from the computed R (its inverse's Frobenius norm, less the QR's
// backward error). Rounded to double, the unit normal is within `tilt` of the exact one.

#include <array>
#include <cmath>

#include "exact_plane.h"
#include "geometry.h"

namespace pqh::hull {

namespace detail {

constexpr double kU = 0x1p-53;

struct TwoDouble {
  double hi;
  double lo;
};

inline TwoDouble two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

/// Veltkamp's split: a = hi + lo exactly, each half with 26 significant bits.
inline TwoDouble split(double a) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double hi = c - (c - a);
  return {hi, a - hi};
}

/// Dekker's TwoProduct: a * b = p + e exactly (barring underflow), without an fma, which is a
/// library call unless the build targets FMA hardware. x and y are split(a) and split(b), made
/// once by a caller that multiplies each factor many times.
inline TwoDouble two_product(double a, double b, TwoDouble x, TwoDouble y) {
  const double p = a * b;
  return {p, x.lo * y.lo - (((p - x.hi * y.hi) - x.lo * y.hi) - x.hi * y.lo)};
}
inline TwoDouble two_product(double a, double b) { return two_product(a, b, split(a), split(b)); }

/// Dot2's accumulator: the sum of exact products kept as hi + lo, with the sum of |terms| for its
/// error bound u |result| + gamma_{2m}^2 sum |terms| (m terms), plus an underflow allowance.
struct Dot2 {
  double hi{0.0};
  double lo{0.0};
  double magnitude{0.0};
  int terms{0};
  void add_product(double a, double b) { add_product(a, b, split(a), split(b)); }
  /// The same with the factors' splits given.
  void add_product(double a, double b, TwoDouble a_split, TwoDouble b_split) {
    const auto [p, e] = two_product(a, b, a_split, b_split);
    const TwoDouble t = two_sum(hi, p);
    hi = t.hi;
    lo += t.lo + e;
    magnitude += std::fabs(p);
    ++terms;
  }
  [[nodiscard]] double value() const { return hi + lo; }
  [[nodiscard]] double error() const {
    const double gamma = 2.0 * terms * kU / (1.0 - 2.0 * terms * kU);
    return kU * std::fabs(value()) + gamma * gamma * magnitude * 1.01 + terms * 0x1p-1000;
  }
};

}  // namespace detail

/// Refines plane (plane_through's result for `vertices`) in place when the refinement's certified
/// tilt beats the QR's own. Returns whether it did; plane.tilt (> 0), the normal, offset and
/// orientation (interior on the negative side) are then the refined plane's.
template <int D>
bool refine_thin_plane(const std::array<const double*, D>& vertices, const double* interior, Plane<D>& plane) {
  constexpr int kColumns = D - 1;
  using detail::kU;
  // The edges, exactly: e = eh + el.
  // Each factor of the residuals' exact products is split once (detail::split), not per product.
  double eh[kColumns][D];
  double el[kColumns][D];
  detail::TwoDouble eh_split[kColumns][D];
  detail::TwoDouble el_split[kColumns][D];
  double edge_norm2 = 0.0;
  for (int c = 0; c < kColumns; ++c) {
    for (int r = 0; r < D; ++r) {
      const detail::TwoDouble t = detail::two_sum(vertices[c + 1][r], -vertices[0][r]);
      eh[c][r] = t.hi;
      el[c][r] = t.lo;
      eh_split[c][r] = detail::split(t.hi);
      el_split[c][r] = detail::split(t.lo);
      edge_norm2 += t.hi * t.hi;
    }
  }
  // Householder QR of the rounded edges (columns), as in plane_through.
  double q[kColumns][D];
  double beta[kColumns];
  double rr[kColumns][kColumns] = {};
  for (int c = 0; c < kColumns; ++c) {
    for (int r = 0; r < D; ++r) q[c][r] = eh[c][r];
  }
  for (int k = 0; k < kColumns; ++k) {
    double norm2 = 0.0;
    for (int r = k; r < D; ++r) norm2 += q[k][r] * q[k][r];
    const double norm = std::sqrt(norm2);
    const double alpha = q[k][k] >= 0.0 ? -norm : norm;
    rr[k][k] = alpha;
    q[k][k] -= alpha;
    double v2 = 0.0;
    for (int r = k; r < D; ++r) v2 += q[k][r] * q[k][r];
    beta[k] = v2 > 0.0 ? 2.0 / v2 : 0.0;
    for (int c = k + 1; c < kColumns; ++c) {
      double s = 0.0;
      for (int r = k; r < D; ++r) s += q[k][r] * q[c][r];
      s *= beta[k];
      for (int r = k; r < D; ++r) q[c][r] -= s * q[k][r];
      rr[k][c] = q[c][k];
    }
  }
  for (int k = 0; k < kColumns; ++k) {
    if (rr[k][k] == 0.0) return false;
  }
  // sigma_min(E) >= 1 / |R^-1|_F - |E - Q R|_2. R^-1 by back substitution; its forward error is
  // relative (d - 1) u cond(R) at most (Higham, Accuracy and Stability, 8.3), so with cond(R) d u
  // below 1e-2 (else no refinement) a factor 1 + 2 cond d u covers it. A tighter gate leaves needle
  // facets with their QR planes, whose thickness can swallow the answer.
  double inverse[kColumns][kColumns] = {};
  double inverse_norm2 = 0.0;
  for (int j = 0; j < kColumns; ++j) {
    for (int i = j; i >= 0; --i) {
      double s = i == j ? 1.0 : 0.0;
      for (int k = i + 1; k <= j; ++k) s -= rr[i][k] * inverse[k][j];
      inverse[i][j] = s / rr[i][i];
      inverse_norm2 += inverse[i][j] * inverse[i][j];
    }
  }
  const double edge_norm = std::sqrt(edge_norm2);
  const double cond = std::sqrt(inverse_norm2) * edge_norm;
  if (!(cond * D * kU < 1e-2)) return false;
  const double inverse_norm = (1.0 + 2.0 * cond * D * kU) * std::sqrt(inverse_norm2);
  const double qr_error = 8.0 * D * D * kU * edge_norm;
  const double sigma_low = 1.0 / inverse_norm - qr_error;
  if (!(sigma_low > 0.0)) return false;

  // n = nh + nl, from the QR normal.
  double nh[D];
  double nl[D] = {};
  for (int r = 0; r < D; ++r) nh[r] = plane.normal[static_cast<std::size_t>(r)];
  double residual[kColumns];
  double residual_bound = 0.0;
  bool corrected = false;
  const auto residuals = [&]() {
    double bound2 = 0.0;
    detail::TwoDouble nh_split[D], nl_split[D];
    for (int r = 0; r < D; ++r) nh_split[r] = detail::split(nh[r]), nl_split[r] = detail::split(nl[r]);
    for (int c = 0; c < kColumns; ++c) {
      detail::Dot2 sum;
      for (int r = 0; r < D; ++r) {
        sum.add_product(nh[r], eh[c][r], nh_split[r], eh_split[c][r]);
        sum.add_product(nh[r], el[c][r], nh_split[r], el_split[c][r]);
        if (corrected) {  // nl is 0 before the first step
          sum.add_product(nl[r], eh[c][r], nl_split[r], eh_split[c][r]);
          sum.add_product(nl[r], el[c][r], nl_split[r], el_split[c][r]);
        }
      }
      residual[c] = sum.value();
      const double bound = std::fabs(residual[c]) + sum.error();
      bound2 += bound * bound;
    }
    residual_bound = std::sqrt(bound2) * (1.0 + 4.0 * kU);
  };
  residuals();
  // Each step multiplies the residual by about cond(E) u; it stops once the tilt it leaves is
  // below the rounding of the unit normal to doubles (u), usually after one.
  for (int step = 0; step < 4 && 2.0 * residual_bound > kU * sigma_low; ++step) {
    // R^T y = -r, then delta = Q [y; 0].
    double x[D] = {};
    for (int i = 0; i < kColumns; ++i) {
      double s = -residual[i];
      for (int k = 0; k < i; ++k) s -= rr[k][i] * x[k];
      x[i] = s / rr[i][i];
    }
    for (int k = kColumns - 1; k >= 0; --k) {
      double s = 0.0;
      for (int r = k; r < D; ++r) s += q[k][r] * x[r];
      s *= beta[k];
      for (int r = k; r < D; ++r) x[r] -= s * q[k][r];
    }
    double saved_h[D];
    double saved_l[D];
    for (int r = 0; r < D; ++r) {
      saved_h[r] = nh[r];
      saved_l[r] = nl[r];
      const detail::TwoDouble t = detail::two_sum(nh[r], x[r]);
      const detail::TwoDouble u = detail::two_sum(t.hi, t.lo + nl[r]);
      nh[r] = u.hi;
      nl[r] = u.lo;
    }
    const double previous = residual_bound;
    corrected = true;
    residuals();
    if (!(residual_bound < 0.5 * previous)) {
      if (!(residual_bound < previous)) {  // no progress: keep the better normal
        for (int r = 0; r < D; ++r) nh[r] = saved_h[r], nl[r] = saved_l[r];
        residuals();
      }
      break;
    }
  }

  // Unit normal in double and its distance from the exact unit normal:
  // |m - n*/|n*|| <= |m - n/|n|| + 2 |n - n*| / |n|, the first term a few roundings.
  detail::Dot2 length2;
  for (int r = 0; r < D; ++r) {
    length2.add_product(nh[r], nh[r]);
    length2.add_product(2.0 * nh[r], nl[r]);
  }
  const double length = std::sqrt(length2.value());
  if (!(length > 0.5)) return false;
  const double tilt = 2.0 * residual_bound / sigma_low / length + 4.0 * kU;
  // The QR normal's own tilt, as Engine::thickness counts it (u per unit of aspect, at least).
  if (!(tilt < kU * plane.max_edge / plane.qr_height)) return false;
  Vector<D> normal{};
  for (int r = 0; r < D; ++r) normal[static_cast<std::size_t>(r)] = (nh[r] + nl[r]) / length;
  orient_plane<D>(vertices, interior, normal, plane);
  plane.tilt = tilt;
  return true;
}

/// The exact plane (exact_plane.h) of a simplex so thin that double-double cannot refine its normal:
/// the edge matrix's condition exceeds about 1/u, as for a facet through two pairs of near-duplicate
/// points, whose QR normal can tilt far enough to make the cone's ridges fold by more than any
/// thickness (corpus/quality_diff/regression-two-near-duplicate-pairs.bin).
template <int D>
void exact_plane(const std::array<const double*, D>& vertices, const double* interior, Plane<D>& plane) {
  Vector<D> normal{};
  double tilt = 0.0;
  if (!exact_unit_normal(vertices.data(), D, normal.data(), tilt)) return;  // exactly flat: QR stands
  orient_plane<D>(vertices, interior, normal, plane);
  plane.tilt = tilt;
}

/// The hyperplane of a facet: plane_through(), refined when its longest edge exceeds `aspect`
/// times its QR height, and exact when refinement cannot certify it and `exact` (else the QR plane
/// stands, with the thickness its conditioning gives it).
template <int D>
Plane<D> facet_plane(const std::array<const double*, D>& vertices, const double* interior, double aspect,
                     bool exact) {
  Plane<D> plane = plane_through<D>(vertices, interior);
  const bool thin = !(plane.qr_height > 0.0) || plane.max_edge > aspect * plane.qr_height;
  if (thin && !refine_thin_plane<D>(vertices, interior, plane) && exact) exact_plane<D>(vertices, interior, plane);
  return plane;
}

}  // namespace pqh::hull
