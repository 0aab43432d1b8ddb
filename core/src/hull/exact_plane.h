#pragma once
// The exact normal of the hyperplane through d points, for the thin facets whose refinement in
// double-double cannot certify a tilt (refined_plane.h): GMP integers, rounded once.

namespace pqh::hull {

/// The unit normal of the hyperplane through vertices[0 .. d) (each d doubles, 2 <= d <= 8), up to
/// sign, from the exact generalised cross product of the edges rounded to doubles; `tilt` bounds
/// its distance from the exact unit normal (exact_plane.cpp derives it). Returns false, leaving
/// the outputs unset, when the points span less than a hyperplane exactly.
bool exact_unit_normal(const double* const* vertices, int d, double* normal, double& tilt);

}  // namespace pqh::hull
