#pragma once
// The side of the origin against d input points (orientation.cpp).

namespace pqh::certify_detail {

/// The float filter's copy of a column of d entries: `scaled` (the exact column times a positive
/// power of two common to all columns, each entry within 2^-1075 of that and below 2 in magnitude)
/// when its largest entry is at least 2^-100, else the exact column scaled by a power of two into
/// [1, 2). Written to out[0 .. d); false (and out untouched) for a zero column.
bool filter_column(const double* scaled, const double* exact, int d, double* out);

/// The exact sign of det[v_0 ... v_{d-1}], the columns `columns[c][0 .. d)`, 2 <= d <= 8: +1, -1,
/// or 0 when the points and the origin lie in one hyperplane. `filter[c]` is filter_column()'s
/// copy of column c, or null for a zero column (the sign is then 0). `exact` says whether the
/// filter left the sign to exact arithmetic.
int orientation_sign(const double* const* filter, const double* const* columns, int d, bool& exact);

/// The exact signs of det[r_0 ... r_{d-2}, a] (signs[0]) and det[r_0 ... r_{d-2}, b] (signs[1]),
/// the two facets across a ridge: `columns` and `filter` hold d + 1 columns, r_0 ... r_{d-2}, a, b,
/// as for orientation_sign(), and the filter eliminates the shared columns once. `exact` counts
/// the signs left to exact arithmetic.
void orientation_signs(const double* const* filter, const double* const* columns, int d, int* signs, int& exact);

}  // namespace pqh::certify_detail
