#pragma once
// The side of the origin against d input points (orientation.cpp).

namespace pqh::certify_detail {

/// The exact sign of det[v_0 ... v_{d-1}], the columns `columns[c][0 .. d)`, 2 <= d <= 8: +1, -1,
/// or 0 when the points and the origin lie in one hyperplane. `scaled[c]` is column c times a
/// positive power of two common to all, each entry within 2^-1075 of that and below 2 in
/// magnitude: the float filter reads those. `exact` says whether the filter left the sign to
/// exact arithmetic.
int orientation_sign(const double* const* scaled, const double* const* columns, int d, bool& exact);

}  // namespace pqh::certify_detail
