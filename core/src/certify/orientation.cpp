// The sign of det[v_0 ... v_{d-1}] for d points of the input (the side of the origin against the
// facet they span), for certify(): a floating-point filter with a rigorous error bound, and exact
// integer arithmetic (GMP) for the signs the filter cannot decide. docs/design.md, "The
// certificate", derives the filter's bound.
#include "orientation.h"

#include <gmp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "../dimension.h"
#include "rounding.h"

namespace pqh::certify_detail {
namespace {

// sqrt(d), rounded up (the bound's 1 + 1e-12 covers the rest).
constexpr double kRoot[9] = {0, 1, 1.4142135623730952, 1.7320508075688774, 2, 2.2360679774997899,
                             2.4494897427831783, 2.6457513110645907, 2.8284271247461903};

// Gaussian elimination with partial pivoting of the K matrices [a_0 .. a_{D-2}, a_{D-1+t}],
// t < K, held as one D x (D - 1 + K) matrix a ([row][column]) whose columns each have their largest
// entry in [2^-100, 2), every entry within 2^-1075 of the exact one times the column's power of two.
// A step chooses its pivot from its own column, so the K eliminations share their first D - 1
// steps, and each last column takes exactly the operations its own elimination would: each
// signs[t] is what eliminating that d x d matrix alone gives. Theorem 9.3 of Higham: L U = P A + E
// with |E| <= gamma_d |L| |U|. Every |l_ij| <= 1, so column k of |L| |U| is at most
// c_k = sum_{j<=k} |u_jk| entrywise, and Hadamard's inequality, applied to each of the 2^d - 1
// terms that multilinearity gives for det(LU - E) - det(LU), bounds |det(P A) - prod u_kk| by
// ((1 + gamma_d)^d - 1) d^(d/2) prod c_k. kTiny in c_k covers underflow. signs[t] is 0 where the
// filter cannot decide. D and K are template parameters, and each loop is unrolled in full, so that
// trip counts depending on k are constants; a is eliminated in place.
template <int D, int K>
void filtered_signs(std::array<std::array<double, D - 1 + K>, D>& a, int* signs) {
  constexpr int kColumns = D - 1 + K;
  int sign = 1;
  #pragma GCC unroll 8
  for (int k = 0; k + 1 < D; ++k) {
    int pivot = k;
    #pragma GCC unroll 8
    for (int r = k + 1; r < D; ++r) {
      if (std::abs(a[r][k]) > std::abs(a[pivot][k])) pivot = r;
    }
    if (a[pivot][k] == 0.0) {  // undecided: the exact signs decide
      #pragma GCC unroll 8
      for (int t = 0; t < K; ++t) signs[t] = 0;
      return;
    }
    if (pivot != k) std::swap(a[pivot], a[k]), sign = -sign;
    #pragma GCC unroll 8
    for (int r = k + 1; r < D; ++r) {
      const double l = a[r][k] / a[k][k];
      #pragma GCC unroll 8
      for (int c = k + 1; c < kColumns; ++c) a[r][c] -= l * a[k][c];
    }
  }
  const double g = gamma(D);
  // The bound's own rounding (fewer than 3d + 3 operations on positive terms, each within u) is
  // covered by the factor 1 + 1e-12 many times over; so is the product's below.
  double bound = D * g * (1.0 + D * g) * (1.0 + 1e-12);
  double product = 1.0;
  const double root_d = kRoot[D];
  #pragma GCC unroll 8
  for (int k = 0; k + 1 < D; ++k) {
    double column = kTiny;
    #pragma GCC unroll 8
    for (int j = 0; j <= k; ++j) column += std::abs(a[j][k]);
    bound *= column * root_d;
    product *= a[k][k];
  }
  #pragma GCC unroll 8
  for (int t = 0; t < K; ++t) {
    const int last = D - 1 + t;
    double column = kTiny;
    #pragma GCC unroll 8
    for (int j = 0; j < D; ++j) column += std::abs(a[j][last]);
    double full = bound * (column * root_d);
    const double value = product * a[D - 1][last];
#if PQH_MUTANT_certify_filter_unbounded  // mutant: the float filter trusts every nonzero product
    full = 0.0;
#endif
    const bool decided = a[D - 1][last] != 0.0 && std::abs(value) * (1.0 - 1e-12) > full;
    signs[t] = !decided ? 0 : value > 0.0 ? sign : -sign;
  }
}

// The filter's signs, 0 where it cannot decide; columns[c] are the columns filter_column() gave,
// the first D - 1 shared and then one last column per sign.
template <int K>
void filtered(const double* const* columns, int d, int* signs) {
  with_dimension(d, [&]<int D>() {
    std::array<std::array<double, D - 1 + K>, D> a;
    for (int c = 0; c < D - 1 + K; ++c) {
      for (int r = 0; r < D; ++r) a[r][c] = columns[c][r];
    }
    filtered_signs<D, K>(a, signs);
  });
}

// The integers of one exact sign, kept per thread so that their limbs are allocated once and grow
// only past the largest call so far.
struct Workspace {
  mpz_t m[8][8];
  mpz_t previous, t;
  Workspace() {
    for (auto& row : m) for (auto& x : row) mpz_init(x);
    mpz_init(previous), mpz_init(t);
  }
  ~Workspace() {
    for (auto& row : m) for (auto& x : row) mpz_clear(x);
    mpz_clear(previous), mpz_clear(t);
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
};

// The exact sign: each double is an integer times a power of two, so scaling column k by 2^-e_k
// (e_k its least exponent; positive, so the sign stays) makes every entry an integer, and Bareiss's
// fraction-free elimination divides exactly.
int exact_sign(const double* const* columns, int d) {
  thread_local Workspace work;
  auto& m = work.m;
  for (int c = 0; c < d; ++c) {
    int least = 0;
    bool any = false;
    for (int r = 0; r < d; ++r) {
      if (columns[c][r] == 0.0) continue;
      int e = 0;
      std::frexp(columns[c][r], &e);
      least = any ? std::min(least, e - 53) : e - 53;
      any = true;
    }
    for (int r = 0; r < d; ++r) {
      if (columns[c][r] == 0.0) {
        mpz_set_ui(m[r][c], 0);
        continue;
      }
      int e = 0;
      const double mantissa = std::ldexp(std::frexp(columns[c][r], &e), 53);  // an integer < 2^53
      mpz_set_d(m[r][c], mantissa);
      mpz_mul_2exp(m[r][c], m[r][c], static_cast<mp_bitcnt_t>(e - 53 - least));
    }
  }
  int sign = 1;
  auto& previous = work.previous;
  auto& t = work.t;
  mpz_set_ui(previous, 1);
  for (int k = 0; k < d && sign != 0; ++k) {
    int pivot = k;
    while (pivot < d && mpz_sgn(m[pivot][k]) == 0) ++pivot;
    if (pivot == d) {
      sign = 0;
      break;
    }
    if (pivot != k) {
      for (int c = 0; c < d; ++c) mpz_swap(m[pivot][c], m[k][c]);
      sign = -sign;
    }
    for (int r = k + 1; r < d; ++r) {
      for (int c = k + 1; c < d; ++c) {
        mpz_mul(t, m[r][c], m[k][k]);
        mpz_submul(t, m[r][k], m[k][c]);
        mpz_divexact(m[r][c], t, previous);
      }
    }
    mpz_set(previous, m[k][k]);
  }
  if (sign != 0) sign *= mpz_sgn(m[d - 1][d - 1]);
  return sign;
}

}  // namespace

bool filter_column(const double* scaled, const double* exact, int d, double* out) {
  double largest = 0.0;
  for (int r = 0; r < d; ++r) largest = std::max(largest, std::abs(scaled[r]));
  if (largest >= 0x1p-100) {  // |entries| < 2 and the bound's product cannot underflow
    std::copy(scaled, scaled + d, out);
    return true;
  }
  largest = 0.0;
  for (int r = 0; r < d; ++r) largest = std::max(largest, std::abs(exact[r]));
  if (largest == 0.0) return false;
  const int e = std::ilogb(largest);
  for (int r = 0; r < d; ++r) out[r] = std::ldexp(exact[r], -e);
  return true;
}

int orientation_sign(const double* const* filter, const double* const* columns, int d, bool& exact) {
  exact = false;
  for (int c = 0; c < d; ++c) {
    if (filter[c] == nullptr) return 0;  // a vertex at the origin
  }
  int sign = 0;
  filtered<1>(filter, d, &sign);
  exact = sign == 0;
  return exact ? exact_sign(columns, d) : sign;
}

void orientation_signs(const double* const* filter, const double* const* columns, int d, int* signs, int& exact) {
  exact = 0;
  const bool zero_column = std::find(filter, filter + d + 1, nullptr) != filter + d + 1;  // a vertex at the origin
  if (!zero_column) {
    filtered<2>(filter, d, signs);
    if (signs[0] != 0 && signs[1] != 0) return;
  }
  // The rest one at a time: the filter alone on [r, apex] would repeat the same operations, so an
  // undecided sign goes to exact arithmetic; a zero column gets orientation_sign()'s 0.
  std::array<const double*, 8> one_filter{}, one_columns{};
  std::copy(filter, filter + d - 1, one_filter.begin());
  std::copy(columns, columns + d - 1, one_columns.begin());
  for (int t = 0; t < 2; ++t) {
    if (!zero_column && signs[t] != 0) continue;
    one_filter[static_cast<std::size_t>(d - 1)] = filter[d - 1 + t];
    one_columns[static_cast<std::size_t>(d - 1)] = columns[d - 1 + t];
    bool one_exact = !zero_column;
    signs[t] = zero_column ? orientation_sign(one_filter.data(), one_columns.data(), d, one_exact) : exact_sign(one_columns.data(), d);
    exact += one_exact ? 1 : 0;
  }
}

}  // namespace pqh::certify_detail
