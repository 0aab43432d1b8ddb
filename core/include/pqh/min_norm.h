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
  /// Wolfe's Z1, made a distance. For any direction n, every z in conv(P) has
  /// |z| >= min_j n.p_j / |n|, so with x in conv(P) the distance lies in
  /// [max(0, min_j n.p_j / |n|), |x|]. With n = x this is Wolfe's gap g = |x|^2 - min_j x.p_j
  /// (width min(|x|, g / |x|)); the run takes n = x minus its projection on the corral's tangent
  /// space, which stays accurate when |x| << s. Stop when the width is <= z1 * s: 1e-12 leaves
  /// three orders of magnitude under the project's agreement tolerance 1e-9 * s and stays some
  /// 1000 times above the rounding of the width.
  double optimality_tolerance{1e-12};
  /// Wolfe's Z2/Z3: a barycentric weight below this is treated as zero when the corral shrinks;
  /// dropping such a point moves x by at most 1e-12 * 2s, within the optimality tolerance.
  double weight_tolerance{1e-12};
  /// Safety cap on major cycles: Wolfe terminates in finitely many; past 50 * (n + d) + 1000 the
  /// run returns Status::iteration_limit.
  std::int64_t iteration_factor{50};
  /// c in the rounding part c * d * u * s of error_bound (u = 2^-53): x = sum w_i p_i carries
  /// about sqrt(d) * (d + 1) * u * s of error, the weights' sum (d + 1) * u, and min_j n.p_j / |n|
  /// 2 * d * u * s; their total is below 8 * d * u * s for every 2 <= d <= 8.
  double rounding_factor{8.0};
};

/// The min-norm point x* = sum weights[i] * p[indices[i]] of conv(P), with sum weights = 1.
struct MinNormResult {
  Status status{Status::ok};
  std::string message;
  double distance{0.0};                ///< |x*|
  Eigen::VectorXd point;               ///< x*
  std::vector<std::int32_t> indices;   ///< the support set (Wolfe's corral), at most d + 1 points
  std::vector<double> weights;         ///< positive barycentric weights, summing to 1
  /// The direction n of the certificate behind error_bound: min_j n.p_j / |n| bounds the distance
  /// from below (the run's x* less its projection on the corral's tangent space).
  Eigen::VectorXd separating;
  /// Bound on |distance - exact distance|: the certified width |x*| - max(0, min_j n.p_j / |n|)
  /// (see MinNormOptions::optimality_tolerance) plus the rounding c * d * u * s
  /// (MinNormOptions::rounding_factor). It covers 0 whenever the origin may lie in conv(P), so
  /// the caller decides inside/outside with its own tolerance.
  double error_bound{0.0};
  std::int64_t iterations{0};
  std::int64_t distance_tests{0};      ///< dot products x . p_j evaluated
};

/// Wolfe's algorithm on the columns of `points`. Works for any n >= 1 and flat sets. The first
/// corral is the point nearest the origin, or, when `start` names distinct points, their affine
/// minimiser brought into their hull by minor cycles (a hull facet near the min-norm point: the run
/// then begins on the face that holds it). A `start` that is affinely dependent or names no point
/// falls back to the nearest point. The points are
/// scaled internally by 2^-ilogb(s), so 1e+-150 inputs neither overflow nor underflow
/// and scaling the input by 2^k scales every output by exactly 2^k (while no entry is subnormal).
/// @return status ok, invalid_input for a bad matrix, iteration_limit (the cap was hit; the result
///         is the best point found, with an honest error_bound), or numerical_failure (the distance
///         overflows: s above about 6e307).
MinNormResult min_norm_point(const Points& points, const MinNormOptions& options = {},
                             const std::vector<std::int32_t>& start = {});

/// Tolerance of affine_rank().
struct AffineRankOptions {
  /// c in the threshold c * max(n, d) * u * s on the pivots of R: Householder QR of the n x d
  /// centred matrix is backward stable with an error about d * sqrt(n * d) * u * s <= d * max(n, d)
  /// * u * s (Higham, Thm 19.4), and centring adds about u * s per entry; 2 * kMaxDimension covers
  /// both. A set 1e-13 * s thick is therefore full rank (it is ~450 ulps thick, real extent).
  double rounding_factor{2.0 * kMaxDimension};
};

/// The affine rank of the columns (dimension of their affine hull), from a rank-revealing
/// column-pivoting QR of the centred points with threshold c * max(n, d) * u * s
/// (LAPACK's xGELSY convention). n = 1 and all-equal points give 0.
/// @return the rank in 0..d, or -1 when validate_points() fails.
int affine_rank(const Points& points);
/// The same, with an explicit tolerance.
int affine_rank(const Points& points, const AffineRankOptions& options);

}  // namespace pqh
