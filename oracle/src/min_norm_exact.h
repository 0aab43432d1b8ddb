#pragma once
// The min-norm point of conv(P) in exact arithmetic: Wolfe's algorithm (Math. Programming 11, 1976)
// run on integer points with rational weights. In exact arithmetic Wolfe terminates and its corral
// stays affinely independent, and its stopping rule x.p_j >= |x|^2 for all j is exactly the KKT
// condition, so the answer is proved, not estimated. A double-precision Wolfe run supplies the
// starting corral, so the exact run usually needs one affine solve and one pass over the points.

#include <gmpxx.h>

#include <cstdint>
#include <string>
#include <vector>

#include "exact_number.h"
#include "pqh/points.h"
#include "pqh/status.h"

namespace pqh::oracle::detail {

/// x* = sum weights[i] * q[corral[i]], the exact min-norm point of the integer points' hull.
struct ExactMinNorm {
  Status status{Status::ok};       ///< ok, or iteration_limit (a bug: Wolfe is finite)
  std::string message;
  mpq_class squared_norm;          ///< |x*|^2 in integer units
  std::vector<std::int32_t> corral;
  std::vector<mpq_class> weights;  ///< positive, summing to 1
  std::int64_t major_cycles{0};
  std::int64_t affine_solves{0};
  bool warm_start_used{false};     ///< the float corral was affinely independent and was used
};

/// Wolfe's algorithm in doubles: only a guess of the final corral (input indices) for the exact run.
/// @param points unit-scaled (|p_ij| <= 1).
std::vector<std::int32_t> float_corral(const Points& points);

/// x = X / D with X integer and D > 0 the least common denominator of the rational weights.
void common_denominator(const IntegerPoints& points, const std::vector<std::int32_t>& indices,
                        const std::vector<mpq_class>& weights, std::vector<mpz_class>& numerator,
                        mpz_class& denominator);

/// Exact Wolfe on the integer points, starting from `warm_corral` when it is affinely independent
/// (otherwise from the point of least norm). Stops with status iteration_limit after `cycle_cap`
/// major cycles.
ExactMinNorm exact_min_norm(const IntegerPoints& points, const std::vector<std::int32_t>& warm_corral,
                            std::int64_t cycle_cap);

}  // namespace pqh::oracle::detail
