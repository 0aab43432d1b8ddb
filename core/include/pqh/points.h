#pragma once
/// @file points.h
/// Point sets and the qhull text format (`rbox 100 D6 | pqh quality -`).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "pqh/status.h"

namespace pqh {

/// A finite point set in R^d: one column per point, so each point's coordinates are contiguous.
using Points = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;

/// Dimensions the toolkit supports (DESIGN.md: 2 <= d <= 8).
inline constexpr int kMinDimension = 2;
inline constexpr int kMaxDimension = 8;

/// Limits that keep a hostile or mistaken file from making the parser allocate absurd memory.
struct ParseLimits {
  /// Largest point count accepted: 2^26 points of d = 8 take 4 GiB, beyond any grasp's wrench set.
  std::int64_t max_points{std::int64_t{1} << 26};
};

/// A parsed point file: the points, and the comment that followed the dimension on line 1.
struct PointFile {
  Outcome outcome;
  Points points;
  std::string comment;
};

/// Parses qhull's point format: line 1 holds the dimension (the rest of the line is a comment, as
/// rbox writes it), the next non-blank line the count, then one point per line. Blank lines are
/// skipped; exponents and hex floats are accepted; "nan", "inf" and out-of-range values are rejected.
/// @return outcome `ok`, or `invalid_input` with a message naming the line and the field.
/// @pre none: any bytes are acceptable input.
PointFile parse_qhull(std::string_view text, const ParseLimits& limits = {});

/// Writes points in qhull's format with 17 significant digits, so parse_qhull() reads them back
/// bit for bit. `comment` goes after the dimension on line 1 (newlines in it are replaced by spaces).
std::string write_qhull(const Points& points, std::string_view comment = {});

/// Checks a point matrix for the conditions every algorithm needs: 2 <= rows <= 8, at least one
/// column, every coordinate finite. @return `ok` or `invalid_input` naming the offending entry.
Outcome validate_points(const Points& points);

}  // namespace pqh
