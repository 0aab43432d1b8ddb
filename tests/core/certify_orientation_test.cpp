// The side of the origin against d points (core/src/certify/orientation.cpp): the float filter's
// sign, or the exact one where the filter cannot tell, against signs computed here in rationals.
#include "certify/orientation.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace pqh::certify_detail {
namespace {

int rational_sign(std::vector<std::vector<double>> columns, int d) {  // Gaussian elimination in Q
  std::vector<std::vector<mpq_class>> a(static_cast<std::size_t>(d), std::vector<mpq_class>(static_cast<std::size_t>(d)));
  for (int r = 0; r < d; ++r) {
    for (int c = 0; c < d; ++c) a[r][c] = mpq_class(columns[c][r]);
  }
  int sign = 1;
  for (int k = 0; k < d; ++k) {
    int pivot = k;
    while (pivot < d && a[pivot][k] == 0) ++pivot;
    if (pivot == d) return 0;
    if (pivot != k) std::swap(a[pivot], a[k]), sign = -sign;
    if (a[k][k] < 0) sign = -sign;
    for (int r = k + 1; r < d; ++r) {
      const mpq_class l = a[r][k] / a[k][k];
      for (int c = k; c < d; ++c) a[r][c] -= l * a[k][c];
    }
  }
  return sign;
}

int filtered(const std::vector<std::vector<double>>& columns, int d, bool& exact) {
  std::array<const double*, 8> pointers{};
  for (int c = 0; c < d; ++c) pointers[static_cast<std::size_t>(c)] = columns[static_cast<std::size_t>(c)].data();
  // The filter's copy, scaled by the power of two that brings the largest entry into [1, 2).
  double largest = 0.0;
  for (int c = 0; c < d; ++c) {
    for (const double value : columns[static_cast<std::size_t>(c)]) largest = std::max(largest, std::abs(value));
  }
  const int e = largest > 0.0 ? std::ilogb(largest) : 0;
  std::vector<std::vector<double>> scaled = columns, filter = columns;
  std::array<const double*, 8> filter_pointers{};
  for (int c = 0; c < d; ++c) {
    for (double& value : scaled[static_cast<std::size_t>(c)]) value = std::ldexp(value, -e);
    const bool nonzero = filter_column(scaled[static_cast<std::size_t>(c)].data(), columns[static_cast<std::size_t>(c)].data(), d,
                                       filter[static_cast<std::size_t>(c)].data());
    filter_pointers[static_cast<std::size_t>(c)] = nonzero ? filter[static_cast<std::size_t>(c)].data() : nullptr;
  }
  return orientation_sign(filter_pointers.data(), pointers.data(), d, exact);
}

// Nearly singular matrices (the last column a rounded combination of the others, nudged by an ulp
// or so) make Gaussian elimination in doubles get the sign wrong; the filter must notice.
TEST(CertifyOrientation, NearlySingularSignsMatchExactArithmetic) {
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal;
  int exact_count = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int d = 2 + trial % 7;
    std::vector<std::vector<double>> columns(static_cast<std::size_t>(d), std::vector<double>(static_cast<std::size_t>(d)));
    for (int c = 0; c + 1 < d; ++c) {
      for (int r = 0; r < d; ++r) columns[c][r] = normal(random);
    }
    for (int r = 0; r < d; ++r) {
      double value = 0.0;
      for (int c = 0; c + 1 < d; ++c) value += (0.3 + 0.1 * c) * columns[c][r];
      columns[d - 1][r] = value + (trial % 3 == 0 ? 0.0 : 1e-16 * normal(random));
    }
    bool exact = false;
    const int sign = filtered(columns, d, exact);
    exact_count += exact ? 1 : 0;
    ASSERT_EQ(sign, rational_sign(columns, d)) << "trial " << trial << ", d = " << d;
  }
  EXPECT_GT(exact_count, 100) << "the trials should reach the exact path";
}

TEST(CertifyOrientation, WellConditionedSignsNeedNoExactArithmetic) {
  std::mt19937_64 random(12);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 500; ++trial) {
    const int d = 2 + trial % 7;
    std::vector<std::vector<double>> columns(static_cast<std::size_t>(d), std::vector<double>(static_cast<std::size_t>(d)));
    for (int c = 0; c < d; ++c) {
      for (int r = 0; r < d; ++r) columns[c][r] = (r == c ? 4.0 : 0.0) + normal(random);
    }
    bool exact = true;
    const int sign = filtered(columns, d, exact);
    EXPECT_FALSE(exact) << "trial " << trial;
    EXPECT_EQ(sign, rational_sign(columns, d)) << "trial " << trial;
  }
}

TEST(CertifyOrientation, MixedMagnitudesAndSubnormalsAreExact) {
  // Columns from 1e-310 to 1e300: scaling each column to [1, 2) keeps the sign.
  std::vector<std::vector<double>> columns = {{1e-310, 3e-311, 0.0}, {2e300, -1e300, 5e299}, {0.5, 0.25, -1.0}};
  bool exact = false;
  EXPECT_EQ(filtered(columns, 3, exact), rational_sign(columns, 3));
  columns[2] = {columns[0][0] * 0.0 + 1e-310, 3e-311, 0.0};  // equal to the first column: 0
  EXPECT_EQ(filtered(columns, 3, exact), 0);
}

}  // namespace
}  // namespace pqh::certify_detail
