#pragma once
// Small fixed-dimension geometry for the hull engine: dot products and the hyperplane through d
// points. D is a template parameter so that every loop below is unrolled for the dimension at hand.

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pqh::hull {

template <int D>
using Vector = std::array<double, D>;

template <int D>
inline double dot(const double* a, const double* b) {
  double sum = 0.0;
  for (int i = 0; i < D; ++i) sum += a[i] * b[i];
  return sum;
}

/// An oriented hyperplane normal . x = offset through d points, with the conditioning numbers the
/// engine's rules need.
template <int D>
struct Plane {
  Vector<D> normal{};
  double offset{0.0};
  /// Distance of the last point (the apex) from the affine hull of the other d - 1 (the ridge).
  double apex_height{0.0};
  /// Smallest |R_kk| of the QR below: never less than the simplex's thinnest height, and it can be
  /// far more. The thickness and the refinement gate take it as the height; with the thinnest
  /// height there instead, thicker facets dropped points 1.5 times check_hull()'s tolerance beyond
  /// them (corpus/quality_diff/regression-dent-4.bin).
  double qr_height{0.0};
  /// Longest edge from the first point, for the normal's error estimate.
  double max_edge{0.0};
  /// Set by refine_thin_plane (refined_plane.h): a bound on |normal - the exact unit normal|.
  /// 0 when the QR normal stands, whose tilt Engine::thickness estimates from the two above.
  double tilt{0.0};
};

/// The hyperplane through vertices[0..D-1] (the apex last), from a Householder QR of the d x (d-1)
/// edge matrix [v_1 - v_0, ..., v_{d-1} - v_0]. The last column of Q is the unit normal, exactly
/// orthogonal to the edges up to rounding whatever the conditioning (a Gaussian solve is not), and
/// with the apex column last, |R_{d-2,d-2}| is the apex's height over the ridge. The normal is
/// oriented so that `interior` lies on its negative side.
template <int D>
Plane<D> plane_through(const std::array<const double*, D>& vertices, const double* interior) {
  constexpr int kColumns = D - 1;
  double columns[kColumns][D];
  double beta[kColumns];
  Plane<D> plane;
  for (int c = 0; c < kColumns; ++c) {
    double length2 = 0.0;
    for (int r = 0; r < D; ++r) {
      columns[c][r] = vertices[c + 1][r] - vertices[0][r];
      length2 += columns[c][r] * columns[c][r];
    }
    plane.max_edge = length2 > plane.max_edge ? length2 : plane.max_edge;
  }
  plane.max_edge = std::sqrt(plane.max_edge);  // it held the squared length until here
  for (int k = 0; k < kColumns; ++k) {
    double norm2 = 0.0;
    for (int r = k; r < D; ++r) norm2 += columns[k][r] * columns[k][r];
    const double norm = std::sqrt(norm2);
    const double alpha = columns[k][k] >= 0.0 ? -norm : norm;
    // Householder vector v = x - alpha e_k, stored in place of column k (rows k..D-1).
    columns[k][k] -= alpha;
    double v2 = 0.0;
    for (int r = k; r < D; ++r) v2 += columns[k][r] * columns[k][r];
    beta[k] = v2 > 0.0 ? 2.0 / v2 : 0.0;
    for (int c = k + 1; c < kColumns; ++c) {
      double s = 0.0;
      for (int r = k; r < D; ++r) s += columns[k][r] * columns[c][r];
      s *= beta[k];
      for (int r = k; r < D; ++r) columns[c][r] -= s * columns[k][r];
    }
    plane.qr_height = k == 0 || norm < plane.qr_height ? norm : plane.qr_height;
    if (k == kColumns - 1) plane.apex_height = norm;
  }
  // normal = H_0 H_1 ... H_{d-2} e_{d-1}
  Vector<D> x{};
  x[D - 1] = 1.0;
  for (int k = kColumns - 1; k >= 0; --k) {
    double s = 0.0;
    for (int r = k; r < D; ++r) s += columns[k][r] * x[r];
    s *= beta[k];
    for (int r = k; r < D; ++r) x[r] -= s * columns[k][r];
  }
  double offset = 0.0;
  for (int i = 0; i < D; ++i) offset += dot<D>(x.data(), vertices[i]);
  offset /= D;
  if (dot<D>(x.data(), interior) > offset) {
    for (double& value : x) value = -value;
    offset = -offset;
  }
  plane.normal = x;
  plane.offset = offset;
  return plane;
}

/// Solves the M x M system a x = b in place (b becomes x) by Gaussian elimination with partial
/// pivoting. @return false when a pivot vanishes.
template <int M>
bool solve_in_place(double (&a)[M][M], double (&b)[M]) {
  for (int k = 0; k < M; ++k) {
    int pivot = k;
    for (int r = k + 1; r < M; ++r) {
      if (std::fabs(a[r][k]) > std::fabs(a[pivot][k])) pivot = r;
    }
    if (a[pivot][k] == 0.0) return false;
    if (pivot != k) {
      for (int c = 0; c < M; ++c) std::swap(a[k][c], a[pivot][c]);
      std::swap(b[k], b[pivot]);
    }
    for (int r = k + 1; r < M; ++r) {
      const double factor = a[r][k] / a[k][k];
      for (int c = k; c < M; ++c) a[r][c] -= factor * a[k][c];
      b[r] -= factor * b[k];
    }
  }
  for (int k = M - 1; k >= 0; --k) {
    for (int c = k + 1; c < M; ++c) b[k] -= a[k][c] * b[c];
    b[k] /= a[k][k];
  }
  return true;
}

}  // namespace pqh::hull
