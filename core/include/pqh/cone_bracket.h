#pragma once
/// @file cone_bracket.h
/// The quality of the true Coulomb cones, bracketed by two k-edge pyramids (docs/design.md, "The
/// true-cone bracket"). The pyramid of cone_edges() is inscribed in each contact's cone, so its
/// wrench set W- lies inside the true one; the pyramid with the same edge angles and friction
/// mu / cos(pi / k) is circumscribed about it (its side midpoints touch the circle of radius mu), so
/// its W+ holds the true set. Q is monotone under containment, hence Q(W-) <= Q_true <= Q(W+), and
/// each end carries its own certified bound. The bounds are proved for the pyramids' edges as
/// doubles; those lie within a few u * s of the exact edges (u = 2^-53), and Q moves by no more than
/// the points do, so the bracket of the true cones holds to that rounding, far inside DESIGN.md's
/// 1e-9 s.

#include <limits>

#include "pqh/quality.h"
#include "pqh/status.h"
#include "pqh/wrench.h"

namespace pqh {

/// Both pyramids' results and the bracket they prove for the true cones' quality.
struct ConeBracket {
  /// ok; invalid_input for a grasp build_wrenches() refuses (its message) or whose circumscribed
  /// friction or wrenches overflow a double; invalid_input for Algorithm::qhull (not the core's);
  /// iteration_limit or numerical_failure when either pyramid's quality() ended so (the message
  /// names which); the bounds are then still the proved ones (a result's bracket always holds),
  /// and certified is false.
  Outcome outcome;
  double inscribed_friction{0.0};      ///< mu: the grasp's own pyramid
  double circumscribed_friction{0.0};  ///< mu / cos(pi / k); mu for the frictionless model (no cone)
  Result inscribed;                    ///< quality() of the grasp as given (W-)
  Result circumscribed;                ///< quality() with circumscribed_friction (W+)
  /// Proved: the true cones' Q >= true_cone_lower (the inscribed result's certified lower_bound).
  double true_cone_lower{-std::numeric_limits<double>::infinity()};
  /// Proved: the true cones' Q <= true_cone_upper (the circumscribed result's certified upper_bound).
  double true_cone_upper{std::numeric_limits<double>::infinity()};
  /// Both results certified (each within DESIGN.md's agreement of its pyramid's exact Q).
  bool certified{false};
};

/// The friction of the k-edge pyramid circumscribed about a cone of friction mu: mu / cos(pi / k).
/// @pre k >= 3 (cos(pi / k) >= 1/2). Returns +Inf when the quotient overflows.
double circumscribed_friction(double mu, int k);

/// Brackets the quality of the grasp's true friction cones between its inscribed and circumscribed
/// k-edge pyramids. The frictionless model has no cone: both ends are the same run. The soft model's
/// true set is the disk times the torsion interval, which the two pyramids times that interval hold
/// and contain in the same way. @pre none: never throws on input; see ConeBracket::outcome.
ConeBracket cone_bracket(const Grasp& grasp, Algorithm algorithm = Algorithm::pqh_fast, const Options& options = {});

}  // namespace pqh
