#pragma once
// Geometric mutations that push a point set toward the degeneracies real grasps produce. The
// custom mutator (degeneracy_mutator.cpp) applies one per call, deterministically in its seed.

#include <string_view>

#include "pqh/objects.h"
#include "pqh/points.h"

namespace pqh::fuzz {

enum class Mutation {
  duplicate_point,         ///< copy one point over another
  project_onto_hyperplane, ///< put a point on the hyperplane through d others
  onto_facet,              ///< move a point onto a facet of the current hull
  off_facet_by_ulp,        ///< ... then 1 ulp off it, either side
  origin_onto_facet,       ///< translate the set so a facet passes through the origin
  scale_by_power_of_two,   ///< multiply everything by 2^k, k in [-8, 8]: Q scales exactly
  nudge_by_ulp,            ///< move one coordinate by +-1 ulp
  collapse_to_flat,        ///< project every point onto a hyperplane: affine rank < d
  midpoint,                ///< replace a point by the midpoint of two others
  count,
};

std::string_view to_string(Mutation mutation);

/// Applies `mutation` to `points` (d x n, n >= 1). Mutations that need more points than there are,
/// or a hull that cannot be built, leave the points unchanged and return false.
bool mutate(Points& points, Mutation mutation, Random& random);

}  // namespace pqh::fuzz
