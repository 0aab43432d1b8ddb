#include "exact_number.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace pqh::oracle::detail {
namespace {

// MPFR precision for intermediate square roots: far beyond double so that the first guess is
// almost always right; correctness never depends on it, because the result is checked exactly.
constexpr mpfr_prec_t kWorkingPrecision = 256;

// RAII for one mpfr_t.
class Real {
 public:
  explicit Real(mpfr_prec_t precision) { mpfr_init2(value_, precision); }
  ~Real() { mpfr_clear(value_); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  mpfr_ptr get() { return value_; }

 private:
  mpfr_t value_;
};

mpz_class from_int64(std::int64_t value) {
  mpz_class result;
  mpz_set_si(result.get_mpz_t(), static_cast<long>(value));
  return result;
}

// Is a the nearest double to sqrt(q)? Returns -1 if sqrt(q) lies below a's rounding interval, +1
// above, 0 inside (ties at a midpoint resolved to the even neighbour).
int compare_rounding_interval(double a, const mpq_class& q) {
  const double below = std::nextafter(a, 0.0);
  const double above = std::nextafter(a, std::numeric_limits<double>::infinity());
  const bool a_even = (std::bit_cast<std::uint64_t>(a) & 1U) == 0;
  if (a > 0.0) {
    const mpq_class low = (to_rational(a) + to_rational(below)) / 2;
    const int c = cmp(q, low * low);
    if (c < 0 || (c == 0 && !a_even)) return -1;
  }
  if (std::isfinite(above)) {
    const mpq_class high = (to_rational(a) + to_rational(above)) / 2;
    const int c = cmp(q, high * high);
    if (c > 0 || (c == 0 && !a_even)) return +1;
  }
  return 0;
}

}  // namespace

Dyadic decompose(double x) {
  if (x == 0.0) return {};
  int e = 0;
  const double fraction = std::frexp(x, &e);  // x = fraction * 2^e, 0.5 <= |fraction| < 1
  auto mantissa = static_cast<std::int64_t>(std::ldexp(fraction, 53));
  long exponent = static_cast<long>(e) - 53;
  const int zeros = std::countr_zero(static_cast<std::uint64_t>(mantissa < 0 ? -mantissa : mantissa));
  mantissa /= (std::int64_t{1} << zeros);
  exponent += zeros;
  return {mantissa, exponent};
}

mpq_class to_rational(double x) {
  const Dyadic dyadic = decompose(x);
  mpq_class result(from_int64(dyadic.mantissa));
  if (dyadic.exponent >= 0) {
    mpq_mul_2exp(result.get_mpq_t(), result.get_mpq_t(), static_cast<mp_bitcnt_t>(dyadic.exponent));
  } else {
    mpq_div_2exp(result.get_mpq_t(), result.get_mpq_t(), static_cast<mp_bitcnt_t>(-dyadic.exponent));
  }
  return result;
}

IntegerPoints to_integers(const Points& points) {
  IntegerPoints result;
  result.d = static_cast<int>(points.rows());
  result.n = points.cols();
  const Eigen::Index size = points.size();
  std::vector<Dyadic> dyadics(static_cast<std::size_t>(size));
  bool any = false;
  long lowest = 0;
  for (Eigen::Index i = 0; i < size; ++i) {
    dyadics[static_cast<std::size_t>(i)] = decompose(points.data()[i]);
    if (dyadics[static_cast<std::size_t>(i)].mantissa != 0) {
      lowest = any ? std::min(lowest, dyadics[static_cast<std::size_t>(i)].exponent)
                   : dyadics[static_cast<std::size_t>(i)].exponent;
      any = true;
    }
  }
  result.exponent = lowest;
  result.coordinates.resize(static_cast<std::size_t>(size));
  for (Eigen::Index i = 0; i < size; ++i) {
    const Dyadic& dyadic = dyadics[static_cast<std::size_t>(i)];
    mpz_class& target = result.coordinates[static_cast<std::size_t>(i)];
    target = from_int64(dyadic.mantissa);
    if (dyadic.mantissa != 0) {
      mpz_mul_2exp(target.get_mpz_t(), target.get_mpz_t(),
                   static_cast<mp_bitcnt_t>(dyadic.exponent - lowest));
    }
  }
  return result;
}

ScaledPoints to_unit_scale(const Points& points) {
  ScaledPoints result;
  const double scale = points.size() == 0 ? 0.0 : points.cwiseAbs().maxCoeff();
  if (scale > 0.0) std::frexp(scale, &result.exponent);
  result.points = points;
  for (Eigen::Index i = 0; i < result.points.size(); ++i) {
    result.points.data()[i] = std::ldexp(result.points.data()[i], -result.exponent);
  }
  return result;
}

std::string canonical(mpq_class value) {
  value.canonicalize();
  return value.get_str();
}

mpq_class scale_squared(const mpq_class& value, long exponent) {
  mpq_class result = value;
  if (exponent >= 0) {
    mpq_mul_2exp(result.get_mpq_t(), result.get_mpq_t(), static_cast<mp_bitcnt_t>(2 * exponent));
  } else {
    mpq_div_2exp(result.get_mpq_t(), result.get_mpq_t(), static_cast<mp_bitcnt_t>(-2 * exponent));
  }
  return result;
}

double sqrt_nearest(const mpq_class& value) {
  if (sgn(value) == 0) return 0.0;
  Real q(kWorkingPrecision);
  mpfr_set_q(q.get(), value.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(q.get(), q.get(), MPFR_RNDN);
  double guess = mpfr_get_d(q.get(), MPFR_RNDN);
  if (!std::isfinite(guess)) return guess;
  // Two roundings (to 256 bits, then to 53) can miss the nearest double by one step; walk to it.
  for (;;) {
    const int side = compare_rounding_interval(guess, value);
    if (side == 0) return guess;
    guess = std::nextafter(guess, side < 0 ? 0.0 : std::numeric_limits<double>::infinity());
    if (!std::isfinite(guess)) return guess;
  }
}

double sqrt_directed(const mpq_class& value, bool upward) {
  if (sgn(value) == 0) return 0.0;
  const double nearest = sqrt_nearest(value);
  if (!std::isfinite(nearest)) return upward ? nearest : std::numeric_limits<double>::max();
  const int c = cmp(to_rational(nearest) * to_rational(nearest), value);
  if (upward && c < 0) return std::nextafter(nearest, std::numeric_limits<double>::infinity());
  if (!upward && c > 0) return std::nextafter(nearest, 0.0);
  return nearest;
}

double to_nearest_double(const mpq_class& value) {
  Real q(53);
  mpfr_set_q(q.get(), value.get_mpq_t(), MPFR_RNDN);
  return mpfr_get_d(q.get(), MPFR_RNDN);
}

double sum_up(double a, double b) {
  const double r = a + b;
  if (!std::isfinite(r) || !std::isfinite(a) || !std::isfinite(b)) return r;
  return to_rational(r) < to_rational(a) + to_rational(b) ? std::nextafter(r, std::numeric_limits<double>::infinity()) : r;
}

double distance_to_sqrt(double a, const mpq_class& b) {
  Real root(kWorkingPrecision);
  mpfr_set_q(root.get(), b.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(root.get(), root.get(), MPFR_RNDN);
  Real difference(kWorkingPrecision);
  mpfr_set_d(difference.get(), a, MPFR_RNDN);
  mpfr_sub(difference.get(), difference.get(), root.get(), MPFR_RNDN);
  mpfr_abs(difference.get(), difference.get(), MPFR_RNDN);
  return mpfr_get_d(difference.get(), MPFR_RNDU);
}

}  // namespace pqh::oracle::detail
