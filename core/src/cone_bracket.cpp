#include "pqh/cone_bracket.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace pqh {
namespace {

std::string shortest(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

// quality() of one pyramid's wrench set; a status other than ok and not_full_dimensional (both
// carry a quality) becomes the bracket's outcome, naming the pyramid.
Result pyramid_quality(const Points& wrenches, const char* pyramid, Algorithm algorithm, const Options& options,
                       Outcome& outcome) {
  Result result = quality(wrenches, algorithm, options);
  if (result.status != Status::ok && result.status != Status::not_full_dimensional && outcome.is_ok()) {
    outcome = {result.status, std::string(pyramid) + " pyramid: " + std::string(to_string(result.status)) +
                                  (result.message.empty() ? "" : ": " + result.message)};
  }
  return result;
}

}  // namespace

double circumscribed_friction(double mu, int k) { return mu / std::cos(std::numbers::pi / k); }

ConeBracket cone_bracket(const Grasp& grasp, Algorithm algorithm, const Options& options) {
  ConeBracket bracket;
  if (algorithm == Algorithm::qhull) {
    bracket.outcome = Outcome::invalid("algorithm: qhull is the peer, not the core; the bracket needs the core's "
                                       "certified bounds (quickhull, pqh, pqh-heap or pqh-fast)");
    return bracket;
  }
  const WrenchResult inner = build_wrenches(grasp);
  if (!inner.outcome.is_ok()) {
    bracket.outcome = inner.outcome;
    return bracket;
  }
  bracket.inscribed_friction = grasp.friction;
  // The frictionless model has no cone to approximate: its wrench set is the true one.
  const bool has_cone = grasp.model != ContactModel::frictionless;
  WrenchResult outer;
  if (has_cone) {
    Grasp outer_grasp = grasp;
    outer_grasp.friction = circumscribed_friction(grasp.friction, grasp.edges);
    bracket.circumscribed_friction = outer_grasp.friction;
    if (!std::isfinite(outer_grasp.friction)) {
      bracket.outcome = Outcome::invalid("friction: the circumscribed pyramid's mu / cos(pi/k) overflows a double (mu = " +
                                         shortest(grasp.friction) + ", k = " + std::to_string(grasp.edges) + ")");
      return bracket;
    }
    outer = build_wrenches(outer_grasp);
    if (!outer.outcome.is_ok()) {
      bracket.outcome = Outcome::invalid("circumscribed pyramid (friction " + shortest(outer_grasp.friction) +
                                         "): " + outer.outcome.message);
      return bracket;
    }
  } else {
    bracket.circumscribed_friction = grasp.friction;
  }
  bracket.inscribed = pyramid_quality(inner.wrenches, "inscribed", algorithm, options, bracket.outcome);
  bracket.circumscribed = has_cone ? pyramid_quality(outer.wrenches, "circumscribed", algorithm, options, bracket.outcome)
                                   : bracket.inscribed;
  bracket.true_cone_lower = bracket.inscribed.lower_bound;
  bracket.true_cone_upper = bracket.circumscribed.upper_bound;
  bracket.certified = bracket.outcome.is_ok() && bracket.inscribed.certified && bracket.circumscribed.certified;
  return bracket;
}

}  // namespace pqh
