#pragma once
// Exact numbers for the oracle. Every finite double is a dyadic rational m * 2^e, so a point set
// scaled by one power of two becomes an integer matrix, and hyperplanes and min-norm points through
// its points are exact in GMP integers and rationals. MPFR rounds the final square roots.

#include <gmpxx.h>
#include <mpfr.h>

#include <cstdint>
#include <string>
#include <vector>

#include "pqh/points.h"

namespace pqh::oracle::detail {

/// A finite double as mantissa * 2^exponent with an odd mantissa (zero: mantissa 0).
struct Dyadic {
  std::int64_t mantissa{0};
  long exponent{0};
};
Dyadic decompose(double x);

/// The exact value of a finite double.
mpq_class to_rational(double x);

/// The points as integers: p_ij = coordinate(i, j) * 2^exponent exactly, with one exponent for all.
struct IntegerPoints {
  int d{0};
  std::int64_t n{0};
  long exponent{0};
  std::vector<mpz_class> coordinates;  ///< column-major, d x n

  [[nodiscard]] const mpz_class* column(std::int64_t j) const {
    return coordinates.data() + j * static_cast<std::int64_t>(d);
  }
};

/// Scales every coordinate by 2^-exponent, the smallest power of two that makes all of them integers.
/// @pre every coordinate finite.
IntegerPoints to_integers(const Points& points);

/// The points scaled by the power of two that brings max |p_ij| into [1/2, 1), rounded to double
/// (exact unless a coordinate underflows, which the float filters absorb in their slack), and that
/// power: p = scaled * 2^exponent.
struct ScaledPoints {
  Points points;
  int exponent{0};
};
ScaledPoints to_unit_scale(const Points& points);

/// A rational written as GMP writes it in lowest terms: "1/4", "-3", "0".
std::string canonical(mpq_class value);

/// value * 4^exponent, exactly: rescales a squared length from integer units back to input units.
mpq_class scale_squared(const mpq_class& value, long exponent);

/// The double nearest to sqrt(value) (ties to even), proved by exact comparison with the midpoints
/// of neighbouring doubles. Overflows to +infinity only when sqrt(value) > DBL_MAX. @pre value >= 0.
double sqrt_nearest(const mpq_class& value);

/// sqrt(value) rounded down or up to a double (for outward-rounded bounds). @pre value >= 0.
double sqrt_directed(const mpq_class& value, bool upward);

/// The double nearest to a rational.
double to_nearest_double(const mpq_class& value);

/// |a - sqrt(b)| for a double a and rational b >= 0, rounded up to a double: a measured error.
double distance_to_sqrt(double a, const mpq_class& b);

/// a + b rounded up to a double, decided exactly: the computed sum, or its next double when the
/// sum rounded down. A sum that is exact (every subnormal one is) gains no spacing.
double sum_up(double a, double b);

/// Sign of an mpz/mpq as -1, 0, +1.
inline int sign_of(const mpz_class& x) { return sgn(x); }
inline int sign_of(const mpq_class& x) { return sgn(x); }

}  // namespace pqh::oracle::detail
