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
  /// The simplex's thinnest height, whatever the order of its vertices (thinnest_height below),
  /// when plane_through is asked for it (else 0): the offset error (Engine::nearest_error) takes
  /// the normal's tilt as eps / min_height.
  double min_height{0.0};
  /// A lower bound on min_height from the same QR at no cost: the simplex's volume is
  /// prod |R_kk| / m!, a face's at most L^(m-1) / (m-1)! (Hadamard; L <= 2 max_edge the longest
  /// edge), and a height is m volume / its face's, so min_height >= prod |R_kk| / L^(m-1); halved
  /// for rounding. Engine::lowest_offset skips facets by it.
  double height_floor{0.0};
  /// Smallest |R_kk| of the QR below: never less than min_height, and it can be far more. The
  /// heuristics take it as the height: the thickness (coplanar points, whose loss reach()
  /// measures) and the refinement gate. With min_height there instead, thicker facets dropped
  /// points 1.5 times check_hull()'s tolerance beyond them (corpus/quality_diff/regression-dent-4.bin).
  double qr_height{0.0};
  /// Longest edge from the first point, for the normal's error estimate.
  double max_edge{0.0};
  /// Set by refine_thin_plane (refined_plane.h): a bound on |normal - the exact unit normal|.
  /// 0 when the QR normal stands, whose tilt Engine::thickness estimates from the two above.
  double tilt{0.0};
};

/// The thinnest height of a simplex from the R of its edges' QR (r[k][k] the diagonal, r[c][k]
/// for k < c above it: column-major, as plane_through holds it): vertex i + 1's height over its
/// opposite face is 1 / |row i of R^-1| (the gradient of its barycentric coordinate), and vertex
/// 0's is 1 / |the sum of those rows|; 0 for a degenerate simplex. The smallest |R_kk| is not it:
/// |R_kk| is a vertex's distance from the span of the edges before it, not of all the others, so
/// it depends on the order and can be far more. On the nudged cube of
/// corpus/lemmas/regression-sliver-outside-ending.bin the order a facet was built in and the
/// order it lists its vertices in gave offset errors 1.8e-5 and 245 (scaled units).
template <int M>
double thinnest_height(const double (&r)[M][M + 1], const double (&diagonal)[M]) {
  double inverse[M][M] = {};  // inverse[c][i]: row i, column c of R^-1 (upper triangular)
  for (int c = 0; c < M; ++c) {
    if (!(diagonal[c] != 0.0)) return 0.0;
    inverse[c][c] = 1.0 / diagonal[c];
    for (int i = c - 1; i >= 0; --i) {
      double s = 0.0;
      for (int k = i + 1; k <= c; ++k) s += r[k][i] * inverse[c][k];
      inverse[c][i] = -s / diagonal[i];
    }
  }
  double gradient2 = 0.0;
  for (int i = 0; i < M; ++i) {
    double row2 = 0.0;
    for (int c = i; c < M; ++c) row2 += inverse[c][i] * inverse[c][i];
    gradient2 = row2 > gradient2 ? row2 : gradient2;
  }
  double sum2 = 0.0;
  for (int c = 0; c < M; ++c) {
    double column = 0.0;
    for (int i = 0; i <= c; ++i) column += inverse[c][i];
    sum2 += column * column;
  }
  gradient2 = sum2 > gradient2 ? sum2 : gradient2;
  const double gradient = std::sqrt(gradient2);
  return gradient > 0.0 && std::isfinite(gradient) ? 1.0 / gradient : 0.0;
}

/// Sets plane.normal to the unit `normal` and plane.offset to the mean of normal . v over the
/// vertices, flipping both so that `interior` lies on the negative side.
template <int D>
void orient_plane(const std::array<const double*, D>& vertices, const double* interior, Vector<D> normal,
                  Plane<D>& plane) {
  double offset = 0.0;
  for (int i = 0; i < D; ++i) offset += dot<D>(normal.data(), vertices[i]);
  offset /= D;
  if (dot<D>(normal.data(), interior) > offset) {
    for (double& value : normal) value = -value;
    offset = -offset;
  }
  plane.normal = normal;
  plane.offset = offset;
}

// Householder step k of plane_through's QR (column-major, rows k..D-1): column k becomes its
// reflector v = x - alpha e_k, beta = 2 / |v|^2 (0 for v = 0); returns |x|, and alpha in `alpha`.
template <int D>
inline double make_reflector(double* column, int k, double& beta, double& alpha) {
  double norm2 = 0.0;
  #pragma GCC unroll 8
  for (int r = k; r < D; ++r) norm2 += column[r] * column[r];
  const double norm = std::sqrt(norm2);
  alpha = column[k] >= 0.0 ? -norm : norm;
  column[k] -= alpha;
  double v2 = 0.0;
  #pragma GCC unroll 8
  for (int r = k; r < D; ++r) v2 += column[r] * column[r];
  beta = v2 > 0.0 ? 2.0 / v2 : 0.0;
  return norm;
}

// x <- H_k x for the reflector in column k (rows k..D-1).
template <int D>
inline void reflect(const double* reflector, double beta, int k, double* x) {
  double s = 0.0;
  #pragma GCC unroll 8
  for (int r = k; r < D; ++r) s += reflector[r] * x[r];
  s *= beta;
  #pragma GCC unroll 8
  for (int r = k; r < D; ++r) x[r] -= s * reflector[r];
}

// The last column of Q, H_0 H_1 ... H_{D-2} e_{D-1}: the unit normal to the edges.
template <int D>
inline Vector<D> last_column_of_q(const double (&reflectors)[D - 1][D], const double (&beta)[D - 1]) {
  Vector<D> x{};
  x[D - 1] = 1.0;
  #pragma GCC unroll 8
  for (int k = D - 2; k >= 0; --k) reflect<D>(reflectors[k], beta[k], k, x.data());
  return x;
}

/// The hyperplane through vertices[0..D-1] (the apex last), from a Householder QR of the d x (d-1)
/// edge matrix [v_1 - v_0, ..., v_{d-1} - v_0]. The last column of Q is the unit normal, exactly
/// orthogonal to the edges up to rounding whatever the conditioning (a Gaussian solve is not), and
/// with the apex column last, |R_{d-2,d-2}| is the apex's height over the ridge. The normal is
/// oriented so that `interior` lies on its negative side. Every loop is unrolled in full
/// (`#pragma GCC unroll`), so the trip counts that depend on k become constants: the same
/// operations in the same order, a third fewer instructions (docs/benchmarks.md, "levers").
template <int D>
Plane<D> plane_through(const std::array<const double*, D>& vertices, const double* interior, bool thinnest = false) {
  constexpr int kColumns = D - 1;
  double columns[kColumns][D];
  double beta[kColumns];
  double diagonal[kColumns];
  Plane<D> plane;
  #pragma GCC unroll 8
  for (int c = 0; c < kColumns; ++c) {
    double length2 = 0.0;
    #pragma GCC unroll 8
    for (int r = 0; r < D; ++r) {
      columns[c][r] = vertices[c + 1][r] - vertices[0][r];
      length2 += columns[c][r] * columns[c][r];
    }
    plane.max_edge = length2 > plane.max_edge ? length2 : plane.max_edge;
  }
  plane.max_edge = std::sqrt(plane.max_edge);  // it held the squared length until here
  #pragma GCC unroll 8
  for (int k = 0; k < kColumns; ++k) {
    const double norm = make_reflector<D>(columns[k], k, beta[k], diagonal[k]);
    #pragma GCC unroll 8
    for (int c = k + 1; c < kColumns; ++c) reflect<D>(columns[k], beta[k], k, columns[c]);
    plane.qr_height = k == 0 || norm < plane.qr_height ? norm : plane.qr_height;
    plane.height_floor = (k == 0 ? 0.5 : plane.height_floor / (2.0 * plane.max_edge)) * norm;
    if (k == kColumns - 1) plane.apex_height = norm;
  }
  if (thinnest) plane.min_height = thinnest_height<kColumns>(columns, diagonal);
  orient_plane<D>(vertices, interior, last_column_of_q<D>(columns, beta), plane);
  return plane;
}

/// plane_through()'s unit normals for many apexes over one ridge vertices[0..D-2]: the ridge's
/// D - 2 reflectors are made once (fix()), and each apex's last column is reflected by them and
/// then by its own. A reflector acts on a column the same way whenever it is applied, so each
/// normal is plane_through's bit for bit (PlaneThrough.RidgeSweepIsPlaneThroughBitForBit).
template <int D>
class RidgeSweep {
 public:
  void fix(const std::array<const double*, D>& vertices) {
    flat_ = false;
    #pragma GCC unroll 8
    for (int c = 0; c + 2 < D; ++c) {
      #pragma GCC unroll 8
      for (int r = 0; r < D; ++r) columns_[c][r] = vertices[c + 1][r] - vertices[0][r];
    }
    #pragma GCC unroll 8
    for (int k = 0; k + 2 < D; ++k) {
      double alpha = 0.0;
      flat_ = !(make_reflector<D>(columns_[k], k, beta_[k], alpha) > 0.0) || flat_;
      #pragma GCC unroll 8
      for (int c = k + 1; c + 2 < D; ++c) reflect<D>(columns_[k], beta_[k], k, columns_[c]);
    }
  }
  /// plane_through(vertices, interior)'s oriented unit normal, vertices[0..D-2] being the ridge
  /// fix() was given; false where that plane's qr_height is 0.
  bool normal(const std::array<const double*, D>& vertices, const double* interior, Vector<D>& out) {
    if (flat_) return false;
    double* last = columns_[D - 2];
    #pragma GCC unroll 8
    for (int r = 0; r < D; ++r) last[r] = vertices[D - 1][r] - vertices[0][r];
    #pragma GCC unroll 8
    for (int k = 0; k + 2 < D; ++k) reflect<D>(columns_[k], beta_[k], k, last);
    double alpha = 0.0;
    if (!(make_reflector<D>(last, D - 2, beta_[D - 2], alpha) > 0.0)) return false;
    Plane<D> plane;
    orient_plane<D>(vertices, interior, last_column_of_q<D>(columns_, beta_), plane);
    out = plane.normal;
    return true;
  }

 private:
  double columns_[D - 1][D]{};
  double beta_[D - 1]{};
  bool flat_{false};
};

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
