#pragma once
// RapidCheck generators of small point sets for the property tests: d in 2..6, n in d+1..24, drawn
// either on a coarse grid (k/16: exact coplanarities and duplicates, the degeneracies grasps have)
// or uniformly, and shifted so that the origin is sometimes inside, sometimes outside.

#include <rapidcheck.h>

#include <cmath>

#include "pqh/points.h"

namespace pqh::properties {

inline rc::Gen<Points> small_point_set() {
  return rc::gen::exec([] {
    const int d = *rc::gen::inRange(2, 7);
    const int n = *rc::gen::inRange(d + 1, 25);
    const bool grid = *rc::gen::arbitrary<bool>();
    Points points(d, n);
    for (Eigen::Index i = 0; i < points.size(); ++i) {
      points.data()[i] = grid ? *rc::gen::inRange(-16, 17) / 16.0 : *rc::gen::inRange(-1000000, 1000001) / 1e6;
    }
    const double shift = *rc::gen::inRange(-8, 9) / 16.0;
    points.row(0).array() += shift;
    return points;
  });
}

/// DESIGN.md's agreement rule: |quality - exact| <= 1e-9 * s, s = max |p_ij|.
inline double agreement_tolerance(const Points& points) { return 1e-9 * points.cwiseAbs().maxCoeff(); }

}  // namespace pqh::properties
