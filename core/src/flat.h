#pragma once
// The hyperplane a numerically flat point set lies in, for the certificate of a not_full_dimensional
// result (oracle::verify() checks it exactly).

#include <Eigen/Core>

#include "pqh/points.h"

namespace pqh {

/// normal . x = offset: the unit direction the centred points spread least along, through their
/// centroid. Every point lies within the smallest singular value of the centred matrix of it.
struct FlatPlane {
  bool valid{false};
  Eigen::VectorXd normal;
  double offset{0.0};
};

/// The least-spread plane of valid points; valid is false for invalid or all-zero points.
FlatPlane least_spread_plane(const Points& points);

}  // namespace pqh
