#pragma once
// Rigorous rounding for certify(), in the standard model of floating-point arithmetic
// (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed., Sec. 2.2 and 3.1): a
// correctly rounded operation on doubles errs by at most half an ulp, so the exact value of one
// operation lies between the neighbours of its computed value. docs/design.md, "The certificate",
// derives every bound built from these.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace pqh::certify_detail {

inline constexpr double kUnit = 0x1p-53;  // u, the unit roundoff
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Covers the absolute errors of underflow (at most 2^-1074 per product) and of scaling the
/// points by 2^-e (at most 2^-1075 per coordinate) in any one sum of at most 2^40 terms.
inline constexpr double kTiny = 0x1p-1000;

/// The exact value of one correctly rounded operation whose result is x lies in [down(x), up(x)]:
/// the neighbouring doubles (std::nextafter toward +-inf, inline).
inline double up(double x) {
  if (x != x || x == kInfinity) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0.0 ? bits + 1 : bits - 1);
}
inline double down(double x) { return -up(-x); }

/// a - b rounded up to a double. The rounding error of one subtraction is itself a double,
/// recovered exactly by Knuth's TwoSum, so the next double is taken only when the computed
/// difference lies below the exact one; a difference that is exact (every subnormal one is) stays.
inline double difference_up(double a, double b) {
  const double r = a - b;
  if (!std::isfinite(r)) return r;
  const double taken = r - a;
  const double error = (a - (r - taken)) + (-b - taken);
  return error > 0.0 ? up(r) : r;
}

/// At least gamma_k = k u / (1 - k u): |fl(sum of k products) - exact| <= gamma_k sum |terms|.
/// For k <= 2^30, k u is exact and k u (1 + 2^-20), rounded, still exceeds k u (1 + 2 k u).
inline double gamma(double k) {
  return k <= 0x1p30 ? k * kUnit * (1.0 + 0x1p-20) : up(k * kUnit / down(1.0 - k * kUnit));
}

/// 2^e v rounded outward: toward -inf (lower = true) or +inf. Exact unless the result leaves the
/// normal range; an end that overflows toward the inside of the bracket becomes the largest double.
/// A subnormal result is rounded to nearest first and stepped only when that went inward: scaled
/// back by 2^-e (exact) it is compared with v.
inline double unscale(double v, int e, bool lower) {
  if (e == 0 || !std::isfinite(v)) return v;
  double r = std::ldexp(v, e);
  if (std::isinf(r)) {
    const double largest = std::numeric_limits<double>::max();
    if (lower) return r > 0 ? largest : r;
    return r < 0 ? -largest : r;
  }
  const double back = std::ldexp(r, -e);
  if (lower ? back > v : back < v) r = lower ? down(r) : up(r);
  return r;
}

}  // namespace pqh::certify_detail
