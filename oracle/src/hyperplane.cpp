#include "hyperplane.h"

#include <cmath>
#include <limits>

namespace pqh::oracle::detail {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;

int bits_set(unsigned mask) {
  int count = 0;
  for (; mask != 0; mask &= mask - 1) ++count;
  return count;
}

}  // namespace

MinorSchedule::MinorSchedule(int dimension, int highest_order) : d(dimension) {
  const int columns = d + 1;
  const unsigned full = (1U << columns) - 1U;
  for (unsigned mask = 1; mask <= full; ++mask) {
    const int order = bits_set(mask);
    if (order > highest_order) continue;
    Minor minor{static_cast<std::uint16_t>(mask), static_cast<std::uint8_t>(order - 1), false,
                static_cast<std::uint32_t>(terms.size()), 0};
    int position = 0;
    for (int column = 0; column < columns; ++column) {
      const unsigned bit = 1U << column;
      if ((mask & bit) == 0) continue;
      // The Laplace sign of entry (row, position) of an order x order minor.
      const bool negative = ((order - 1 + position) & 1) != 0;
      terms.push_back({static_cast<std::uint16_t>(mask ^ bit), static_cast<std::uint8_t>(column), negative});
      minor.has_one = column == d;
      ++position;
    }
    minor.last = static_cast<std::uint32_t>(terms.size());
    minors.push_back(minor);
  }
}

double FloatFilterBounds::relative_factor(int order) {
  const double roundings = order * (order + 1) / 2.0;
  return 4.0 * roundings * kUnitRoundoff;
}

FloatPlaneEngine::FloatPlaneEngine(int d)
    : schedule_(d, d), value_(std::size_t{1} << (d + 1)), magnitude_(std::size_t{1} << (d + 1)) {}

void FloatPlaneEngine::compute(const double* const* rows, FloatPlane& plane) {
  const int d = schedule_.d;
  value_[0] = 1.0;
  magnitude_[0] = 1.0;
  for (const MinorSchedule::Minor& minor : schedule_.minors) {
    const double* row = rows[minor.row];
    double value = 0.0;
    double magnitude = 0.0;
    const std::uint32_t last = minor.has_one ? minor.last - 1 : minor.last;
    for (std::uint32_t t = minor.first; t < last; ++t) {
      const MinorSchedule::Term& term = schedule_.terms[t];
      const double entry = row[term.column];
      const double product = entry * value_[term.below];
      value = term.negative ? value - product : value + product;
      magnitude += std::fabs(entry) * magnitude_[term.below];
    }
    if (minor.has_one) {
      const MinorSchedule::Term& term = schedule_.terms[last];
      value = term.negative ? value - value_[term.below] : value + value_[term.below];
      magnitude += magnitude_[term.below];
    }
    value_[minor.mask] = value;
    magnitude_[minor.mask] = magnitude;
  }
  const unsigned full = (1U << (d + 1)) - 1U;
  const double relative = FloatFilterBounds::relative_factor(d);
  for (int k = 0; k <= d; ++k) {
    const unsigned mask = full ^ (1U << k);
    const double error = relative * magnitude_[mask] + FloatFilterBounds::kAbsoluteSlack;
    plane.magnitude[k] = magnitude_[mask];
    if (k < d) {
      plane.normal[k] = ((d + k) & 1) ? -value_[mask] : value_[mask];
      plane.normal_error[k] = error;
    } else {
      plane.a0 = value_[mask];
      plane.a0_error = error;
    }
  }
}

ExactPlaneEngine::ExactPlaneEngine(int d) : schedule_(d, d), value_(std::size_t{1} << (d + 1)) {}

void ExactPlaneEngine::compute(const mpz_class* const* rows, ExactPlane& plane) {
  const int d = schedule_.d;
  value_[0] = 1;
  for (const MinorSchedule::Minor& minor : schedule_.minors) {
    const mpz_class* row = rows[minor.row];
    mpz_class& value = value_[minor.mask];
    value = 0;
    for (std::uint32_t t = minor.first; t < minor.last; ++t) {
      const MinorSchedule::Term& term = schedule_.terms[t];
      const mpz_class& below = value_[term.below];
      if (term.column < d) {
        if (term.negative) {
          mpz_submul(value.get_mpz_t(), row[term.column].get_mpz_t(), below.get_mpz_t());
        } else {
          mpz_addmul(value.get_mpz_t(), row[term.column].get_mpz_t(), below.get_mpz_t());
        }
      } else if (term.negative) {
        value -= below;
      } else {
        value += below;
      }
    }
  }
  const unsigned full = (1U << (d + 1)) - 1U;
  plane.normal.resize(static_cast<std::size_t>(d));
  for (int k = 0; k < d; ++k) {
    const mpz_class& minor = value_[full ^ (1U << k)];
    plane.normal[static_cast<std::size_t>(k)] = ((d + k) & 1) ? mpz_class(-minor) : minor;
  }
  plane.a0 = value_[full ^ (1U << d)];
}

mpz_class evaluate(const ExactPlane& plane, const mpz_class* q) {
  mpz_class sum = plane.a0;
  for (std::size_t k = 0; k < plane.normal.size(); ++k) {
    mpz_addmul(sum.get_mpz_t(), plane.normal[k].get_mpz_t(), q[k].get_mpz_t());
  }
  return sum;
}

mpq_class squared_offset(const ExactPlane& plane) {
  mpz_class norm = 0;
  for (const mpz_class& a : plane.normal) mpz_addmul(norm.get_mpz_t(), a.get_mpz_t(), a.get_mpz_t());
  mpq_class result(plane.a0 * plane.a0, norm);
  result.canonicalize();
  return result;
}

int affine_rank(const std::vector<const mpz_class*>& points, int d) {
  if (points.size() < 2) return 0;
  // Rows are the differences p_j - p_0; Bareiss keeps every entry an integer (exact division), and
  // after pivots in columns c_1..c_r entry (i, k) is the minor on rows {1..r, i}, columns {c_1..c_r, k}.
  const std::size_t count = points.size() - 1;
  const auto width = static_cast<std::size_t>(d);
  std::vector<mpz_class> rows(count * width);
  auto at = [&](std::size_t row, int column) -> mpz_class& { return rows[row * width + static_cast<std::size_t>(column)]; };
  for (std::size_t j = 0; j < count; ++j) {
    for (int k = 0; k < d; ++k) at(j, k) = points[j + 1][k] - points[0][k];
  }
  std::size_t rank = 0;
  mpz_class previous = 1;
  mpz_class updated;
  for (int column = 0; column < d && rank < count; ++column) {
    std::size_t pivot = rank;
    while (pivot < count && sgn(at(pivot, column)) == 0) ++pivot;
    if (pivot == count) continue;
    if (pivot != rank) {
      for (int k = 0; k < d; ++k) std::swap(at(pivot, k), at(rank, k));
    }
    for (std::size_t i = rank + 1; i < count; ++i) {
      for (int k = column + 1; k < d; ++k) {
        mpz_mul(updated.get_mpz_t(), at(rank, column).get_mpz_t(), at(i, k).get_mpz_t());
        mpz_submul(updated.get_mpz_t(), at(i, column).get_mpz_t(), at(rank, k).get_mpz_t());
        mpz_divexact(at(i, k).get_mpz_t(), updated.get_mpz_t(), previous.get_mpz_t());
      }
      at(i, column) = 0;
    }
    previous = at(rank, column);
    ++rank;
  }
  return static_cast<int>(rank);
}

}  // namespace pqh::oracle::detail
