#include "exact_plane.h"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace pqh::hull {

namespace {

constexpr double kU = 0x1p-53;

// The integers of one call, kept per thread so that their limbs are allocated once and grow only
// past the largest call so far: reallocation was a third of the call's instructions.
struct Workspace {
  mpz_t coordinate[8][8];  // [vertex][row], row r as integers times 2^least[r]
  mpz_t u[7][8];           // u[k][p]: row k of E, column perm[p], eliminated in place
  mpz_t y[8], previous, t;
  Workspace() {
    for (auto& row : coordinate) for (auto& x : row) mpz_init(x);
    for (auto& row : u) for (auto& x : row) mpz_init(x);
    for (auto& x : y) mpz_init(x);
    mpz_init(previous), mpz_init(t);
  }
  ~Workspace() {
    for (auto& row : coordinate) for (auto& x : row) mpz_clear(x);
    for (auto& row : u) for (auto& x : row) mpz_clear(x);
    for (auto& x : y) mpz_clear(x);
    mpz_clear(previous), mpz_clear(t);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
};

}  // namespace

// Each double is an integer times a power of two, so with 2^least[r] the smallest unit among the
// vertices' coordinates r, coordinate r of every edge v_c - v_0 is an integer times 2^least[r]. The
// normal is the generalised cross product of the (d-1) x d edge matrix E: component i is (-1)^i det(E without
// column i), orthogonal to every edge, zero only when the edges are dependent. All d components
// come from one fraction-free elimination (Bareiss) of E. A step whose column has no pivot left
// swaps it with the next; of rank d - 1, E has one such column, and it stays without a pivot, so it
// moves on to the end: the columns stand in an order perm with f = perm[d-1] left over and
// perm[0..d-2] increasing. U y = 0 has the integer solution y_{d-1} = M = U[d-2][d-2] =
// (-1)^r det(E without column f) (r row swaps), y_k = -(sum_{j > k} U[k][j] y_j) / U[k][k]: each
// row of U is a combination of E's rows, and by Cramer each y_k is a minor of E, so the division
// is exact. The kernel of E is one line, so the cross product is y (at perm) times (-1)^(f + r),
// its component f being (-1)^f det(E without column f). With E's columns as integers (column r
// times 2^-least[r]), component i comes out 2^(least[i] - sum_r least[r]) times too large, a
// power of two put back in its exponent: the integers stay as short as each coordinate allows.
// Rounding: mpz_get_d_2exp truncates, so each component carries a relative error below 2u, and
// |m - n*| <= 2u |n*| for the rounded vector m (components far below the largest may underflow:
// an absolute error of d 2^-1074 at most after scaling the largest into [0.5, 1)). Then
// |m/|m| - n*/|n*|| <= 2 |m - n*| / |n*| <= 4u, and computing m / |m| in doubles adds gamma_{d+2}
// per component, (d + 2) u sqrt(d) in norm at most. The tilt returned bounds the sum.
bool exact_unit_normal(const double* const* vertices, int d, double* normal, double& tilt) {
  int least[8] = {};  // least[r]: the smallest unit among coordinate r of the vertices
  bool any = false;
  for (int r = 0; r < d; ++r) {
    bool column = false;
    for (int i = 0; i < d; ++i) {
      const double x = vertices[i][r];
      if (!std::isfinite(x)) return false;
      if (x == 0.0) continue;
      int e = 0;
      std::frexp(x, &e);
      least[r] = column ? std::min(least[r], e - 53) : e - 53;
      column = true;
    }
    any = any || column;
  }
  if (!any) return false;
  thread_local Workspace work;
  auto& coordinate = work.coordinate;
  auto& u = work.u;
  auto& y = work.y;
  auto& previous = work.previous;
  auto& t = work.t;
  for (int i = 0; i < d; ++i) {
    for (int r = 0; r < d; ++r) {
      const double x = vertices[i][r];
      if (x == 0.0) {
        mpz_set_ui(coordinate[i][r], 0);
        continue;
      }
      int e = 0;
      const double mantissa = std::ldexp(std::frexp(x, &e), 53);  // an integer below 2^53
      mpz_set_d(coordinate[i][r], mantissa);
      mpz_mul_2exp(coordinate[i][r], coordinate[i][r], static_cast<mp_bitcnt_t>(e - 53 - least[r]));
    }
  }
  int perm[8];
  for (int p = 0; p < d; ++p) perm[p] = p;
  for (int k = 0; k + 1 < d; ++k) {
    for (int p = 0; p < d; ++p) mpz_sub(u[k][p], coordinate[k + 1][p], coordinate[0][p]);
  }
  mpz_set_ui(previous, 1);
  int sign = 1;
  bool dependent = false;
  for (int k = 0; k + 1 < d; ++k) {
    int row = -1, column = -1;
    for (int p = k; p <= k + 1 && row < 0; ++p) {  // a second column without a pivot: rank < d - 1
      for (int r = k; r + 1 < d; ++r) {
        if (mpz_sgn(u[r][p]) != 0) {
          row = r, column = p;
          break;
        }
      }
    }
    if (row < 0) {
      dependent = true;  // the edges span less than d - 1 dimensions
      break;
    }
    if (column != k) {
      for (int r = 0; r + 1 < d; ++r) mpz_swap(u[r][k], u[r][column]);
      std::swap(perm[k], perm[column]);
    }
    if (row != k) {
      for (int p = 0; p < d; ++p) mpz_swap(u[row][p], u[k][p]);
#if !PQH_MUTANT_exact_plane_swap_sign  // mutant: a row swap leaves the cross product's sign as it was
      sign = -sign;
#endif
    }
    for (int r = k + 1; r + 1 < d; ++r) {
      for (int p = k + 1; p < d; ++p) {
        mpz_mul(t, u[r][p], u[k][k]);
        mpz_submul(t, u[r][k], u[k][p]);
        mpz_divexact(u[r][p], t, previous);
      }
    }
    mpz_set(previous, u[k][k]);
  }
  double mantissa[8] = {};
  long exponent[8] = {};
  long largest = 0;
  bool nonzero = false;
  if (!dependent) {
    long scale = 0;  // E's column r is an integer vector times 2^least[r]
    for (int r = 0; r < d; ++r) scale += least[r];
    mpz_set(y[d - 1], u[d - 2][d - 2]);
    for (int k = d - 2; k >= 0; --k) {
      mpz_set_ui(t, 0);
      for (int p = k + 1; p < d; ++p) mpz_submul(t, u[k][p], y[p]);
      mpz_divexact(y[k], t, u[k][k]);
    }
    if (perm[d - 1] % 2 == 1) sign = -sign;
    for (int p = 0; p < d; ++p) {
      const int i = perm[p];
      if (mpz_sgn(y[p]) == 0) continue;
      mantissa[i] = sign * mpz_get_d_2exp(&exponent[i], y[p]);  // truncation is odd: -y gives -m
      exponent[i] += scale - least[i];  // component i's minor omits coordinate i
      largest = nonzero ? std::max(largest, exponent[i]) : exponent[i];
      nonzero = true;
    }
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
