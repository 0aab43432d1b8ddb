#pragma once
/// @file oracle.h
/// The exact oracle: ground truth for the float core, computed with CGAL and GMP.
/// This header includes no CGAL header (pimpl): CGAL stays inside oracle/src/*.cpp.

#include <string>

#include "pqh/points.h"

namespace pqh::oracle {

/// The sign of the orientation determinant of d+1 points in R^d (columns of a d x (d+1) matrix),
/// decided exactly by CGAL's Epick_d kernel: +1, -1, or 0 when they are affinely dependent.
/// @pre points.rows() in 2..8, points.cols() == points.rows() + 1, all finite.
int exact_orientation(const Points& simplex);

/// The CGAL version the oracle was built with, e.g. "5.5.1".
std::string cgal_version();

}  // namespace pqh::oracle
