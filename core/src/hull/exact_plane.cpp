#include "exact_plane.h"

#include <gmp.h>

#include <algorithm>
#include <cmath>

namespace pqh::hull {

namespace {

constexpr double kU = 0x1p-53;

// det of the m x m integer matrix a (rows, m <= 7) by Bareiss's fraction-free elimination, which
// divides exactly; a is destroyed. certify()'s exact sign (certify/orientation.cpp) does the same
// elimination on its own copy on purpose: the checker shares no arithmetic with the engine it checks.
void bareiss_determinant(mpz_t (&a)[7][7], int m, mpz_t result) {
  int sign = 1;
  mpz_t previous, t;
  mpz_init_set_ui(previous, 1);
  mpz_init(t);
  mpz_set_ui(result, 0);
  for (int k = 0; k < m; ++k) {
    int pivot = k;
    while (pivot < m && mpz_sgn(a[pivot][k]) == 0) ++pivot;
    if (pivot == m) {
      mpz_clears(previous, t, nullptr);
      return;  // singular: 0
    }
    if (pivot != k) {
      for (int c = 0; c < m; ++c) mpz_swap(a[pivot][c], a[k][c]);
      sign = -sign;
    }
    for (int r = k + 1; r < m; ++r) {
      for (int c = k + 1; c < m; ++c) {
        mpz_mul(t, a[r][c], a[k][k]);
        mpz_submul(t, a[r][k], a[k][c]);
        mpz_divexact(a[r][c], t, previous);
      }
    }
    mpz_set(previous, a[k][k]);
  }
  mpz_set(result, a[m - 1][m - 1]);
  if (sign < 0) mpz_neg(result, result);
  mpz_clears(previous, t, nullptr);
}

}  // namespace

// Each double is an integer times a power of two, so with 2^least the smallest unit among all
// coordinates, v * 2^-least is an integer vector and so is every edge v_c - v_0. The normal's
// component i is (-1)^i times the minor of the (d-1) x d edge matrix without column i (the
// generalised cross product: orthogonal to every edge, zero only when the edges are dependent).
// Rounding: mpz_get_d_2exp truncates, so each component carries a relative error below 2u, and
// |m - n*| <= 2u |n*| for the rounded vector m (components far below the largest may underflow:
// an absolute error of d 2^-1074 at most after scaling the largest into [0.5, 1)). Then
// |m/|m| - n*/|n*|| <= 2 |m - n*| / |n*| <= 4u, and computing m / |m| in doubles adds gamma_{d+2}
// per component, (d + 2) u sqrt(d) in norm at most. The tilt returned bounds the sum.
bool exact_unit_normal(const double* const* vertices, int d, double* normal, double& tilt) {
  int least = 0;
  bool any = false;
  for (int i = 0; i < d; ++i) {
    for (int r = 0; r < d; ++r) {
      const double x = vertices[i][r];
      if (!std::isfinite(x)) return false;
      if (x == 0.0) continue;
      int e = 0;
      std::frexp(x, &e);
      least = any ? std::min(least, e - 53) : e - 53;
      any = true;
    }
  }
  if (!any) return false;
  mpz_t coordinate[8][8];  // [vertex][row], as integers times 2^least
  for (int i = 0; i < d; ++i) {
    for (int r = 0; r < d; ++r) {
      mpz_init(coordinate[i][r]);
      const double x = vertices[i][r];
      if (x == 0.0) continue;
      int e = 0;
      const double mantissa = std::ldexp(std::frexp(x, &e), 53);  // an integer below 2^53
      mpz_set_d(coordinate[i][r], mantissa);
      mpz_mul_2exp(coordinate[i][r], coordinate[i][r], static_cast<mp_bitcnt_t>(e - 53 - least));
    }
  }
  mpz_t minor[7][7];
  for (auto& row : minor) {
    for (auto& entry : row) mpz_init(entry);
  }
  mpz_t component[8];
  double mantissa[8] = {};
  long exponent[8] = {};
  long largest = 0;
  bool nonzero = false;
  for (int i = 0; i < d; ++i) {
    mpz_init(component[i]);
    for (int c = 0; c + 1 < d; ++c) {
      int k = 0;
      for (int r = 0; r < d; ++r) {
        if (r == i) continue;
        mpz_sub(minor[c][k++], coordinate[c + 1][r], coordinate[0][r]);
      }
    }
    bareiss_determinant(minor, d - 1, component[i]);
    if (i % 2 == 1) mpz_neg(component[i], component[i]);
    if (mpz_sgn(component[i]) == 0) continue;
    mantissa[i] = mpz_get_d_2exp(&exponent[i], component[i]);
    largest = nonzero ? std::max(largest, exponent[i]) : exponent[i];
    nonzero = true;
  }
  for (int i = 0; i < d; ++i) mpz_clear(component[i]);
  for (auto& row : minor) {
    for (auto& entry : row) mpz_clear(entry);
  }
  for (int i = 0; i < d; ++i) {
    for (int r = 0; r < d; ++r) mpz_clear(coordinate[i][r]);
  }
  if (!nonzero) return false;  // the points span less than a hyperplane
  double length2 = 0.0;
  for (int i = 0; i < d; ++i) {
    const long shift = exponent[i] - largest;  // <= 0
    normal[i] = mantissa[i] == 0.0 || shift < -1100 ? 0.0 : std::ldexp(mantissa[i], static_cast<int>(shift));
    length2 += normal[i] * normal[i];
  }
  const double length = std::sqrt(length2);
  for (int i = 0; i < d; ++i) normal[i] /= length;
  tilt = (4.0 + (d + 2) * std::sqrt(static_cast<double>(d))) * kU * 1.01 + 4.0 * d * 0x1p-1074;
  return true;
}

}  // namespace pqh::hull
