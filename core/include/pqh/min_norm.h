#pragma once
/// @file min_norm.h
/// The point of conv(P) nearest the origin (the min-norm point), by Wolfe's algorithm
/// (P. Wolfe, "Finding the nearest point in a polytope", Math. Programming 11, 1976), and the
/// affine rank of a point set. Both work in any dimension and need no hull, so they serve the
/// outside case, flat inputs and the fast inside/outside decision alike.

#include <cstdint>
#include <vector>

#include "pqh/points.h"
#include "pqh/status.h"

namespace pqh {

/// Tolerances of Wolfe's algorithm; all relative to the data scale s = max |p_ij|.
struct MinNormOptions {
  /// Wolfe's Z1: stop when |x|^2 - min_j x.p_j <= z1 * s^2 (no point improves on x by more).
  double optimality_tolerance{1e-12};
  /// Wolfe's Z2/Z3: a barycentric weight below this is treated as zero when the corral shrinks.
  double weight_tolerance{1e-12};
  /// Safety cap on major cycles: Wolfe terminates in finitely many; past 50 * (n + d) + 1000 the
  /// run returns Status::iteration_limit.
  std::int64_t iteration_factor{50};
};

/// The min-norm point x* = sum weights[i] * p[indices[i]] of conv(P), with sum weights = 1.
struct MinNormResult {
  Status status{Status::ok};
  std::string message;
  double distance{0.0};                ///< |x*|
  Eigen::VectorXd point;               ///< x*
  std::vector<std::int32_t> indices;   ///< the support set (Wolfe's corral), at most d + 1 points
  std::vector<double> weights;         ///< positive barycentric weights, summing to 1
  /// Bound on |distance - exact distance| from the rounding in the final affine solve and the
  /// optimality gap: gap / |x*| + c * d * u * s.
  double error_bound{0.0};
  std::int64_t iterations{0};
  std::int64_t distance_tests{0};      ///< dot products x . p_j evaluated
};

/// Wolfe's algorithm on the columns of `points`. Works for any n >= 1 and flat sets.
/// @return status ok, invalid_input for a bad matrix, iteration_limit, or numerical_failure.
MinNormResult min_norm_point(const Points& points, const MinNormOptions& options = {});

/// The affine rank of the columns (dimension of their affine hull), from a rank-revealing
/// column-pivoting QR of the centred points with threshold c * max(n, d) * u * s
/// (LAPACK's xGELSY convention). @pre points is valid (see validate_points()).
int affine_rank(const Points& points);

}  // namespace pqh
