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

// The filter's copies of the columns, scaled by the power of two that brings the largest entry
// into [1, 2), as certify() makes them.
struct FilterColumns {
  std::vector<std::vector<double>> scaled, filter;
  std::array<const double*, 9> columns{}, filters{};
};

FilterColumns filter_columns(const std::vector<std::vector<double>>& columns, int d) {
  double largest = 0.0;
  for (const auto& column : columns) {
    for (const double value : column) largest = std::max(largest, std::abs(value));
  }
  const int e = largest > 0.0 ? std::ilogb(largest) : 0;
  FilterColumns out{columns, columns, {}, {}};
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (double& value : out.scaled[c]) value = std::ldexp(value, -e);
    out.columns[c] = columns[c].data();
    out.filters[c] = filter_column(out.scaled[c].data(), columns[c].data(), d, out.filter[c].data()) ? out.filter[c].data() : nullptr;
  }
  return out;
}

// The d x d matrix of a pair's ridge columns and its apex t.
std::vector<std::vector<double>> with_apex(const std::vector<std::vector<double>>& columns, int d, int t) {
  std::vector<std::vector<double>> own(columns.begin(), columns.begin() + d - 1);
  own.push_back(columns[static_cast<std::size_t>(d - 1 + t)]);
  return own;
}

int filtered(const std::vector<std::vector<double>>& columns, int d, bool& exact) {
  const FilterColumns prepared = filter_columns(columns, d);
  return orientation_sign(prepared.filters.data(), prepared.columns.data(), d, exact);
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

// Two facets across a ridge: d - 1 shared columns, then one apex each (orientation_signs()).
// Each sign must be the one of its own d x d matrix, nearly singular or not.
TEST(CertifyOrientation, PairedSignsAcrossARidgeMatchExactArithmetic) {
  std::mt19937_64 random(13);
  std::normal_distribution<double> normal;
  int exact_count = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int d = 2 + trial % 7;
    std::vector<std::vector<double>> columns(static_cast<std::size_t>(d + 1), std::vector<double>(static_cast<std::size_t>(d)));
    for (int c = 0; c + 1 < d; ++c) {
      for (int r = 0; r < d; ++r) columns[c][r] = normal(random);
    }
    for (int apex = d - 1; apex <= d; ++apex) {  // nearly in the ridge's hyperplane through the origin, or not
      const bool near = (trial + apex) % 4 != 0;
      for (int r = 0; r < d; ++r) {
        double value = 0.0;
        for (int c = 0; c + 1 < d; ++c) value += (0.3 + 0.1 * c) * columns[c][r];
        columns[apex][r] = near ? value + (trial % 3 == 0 ? 0.0 : 1e-16 * normal(random)) : normal(random);
      }
    }
    const FilterColumns prepared = filter_columns(columns, d);
    int signs[2] = {7, 7}, exact = -1;
    orientation_signs(prepared.filters.data(), prepared.columns.data(), d, signs, exact);
    exact_count += exact;
    for (int t = 0; t < 2; ++t) {
      ASSERT_EQ(signs[t], rational_sign(with_apex(columns, d, t), d)) << "trial " << trial << ", d = " << d << ", apex " << t;
    }
  }
  EXPECT_GT(exact_count, 100) << "the trials should reach the exact path";
}

TEST(CertifyOrientation, WellConditionedPairsNeedNoExactArithmetic) {
  std::mt19937_64 random(14);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 500; ++trial) {
    const int d = 2 + trial % 7;
    std::vector<std::vector<double>> columns(static_cast<std::size_t>(d + 1), std::vector<double>(static_cast<std::size_t>(d)));
    for (int c = 0; c <= d; ++c) {
      for (int r = 0; r < d; ++r) columns[c][r] = (r == std::min(c, d - 1) ? 4.0 : 0.0) + normal(random);
    }
    const FilterColumns prepared = filter_columns(columns, d);
    int signs[2] = {0, 0}, exact = -1;
    orientation_signs(prepared.filters.data(), prepared.columns.data(), d, signs, exact);
    EXPECT_EQ(exact, 0) << "trial " << trial;
    for (int t = 0; t < 2; ++t) {
      EXPECT_EQ(signs[t], rational_sign(with_apex(columns, d, t), d)) << "trial " << trial << ", apex " << t;
    }
  }
}

TEST(CertifyOrientation, PairWithAnApexAtTheOriginGivesThatSignZero) {
  const std::vector<std::vector<double>> columns = {{1.0, 0.5, 0.0}, {0.0, 1.0, 0.25}, {0.0, 0.0, 0.0}, {0.3, -0.2, 2.0}};
  const FilterColumns prepared = filter_columns(columns, 3);
  int signs[2] = {7, 7}, exact = -1;
  orientation_signs(prepared.filters.data(), prepared.columns.data(), 3, signs, exact);
  EXPECT_EQ(signs[0], 0);
  EXPECT_EQ(signs[1], rational_sign({columns[0], columns[1], columns[3]}, 3));
  EXPECT_NE(signs[1], 0);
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
