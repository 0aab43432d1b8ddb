#include "determinant.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pqh::oracle::detail {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// Veltkamp's splitter 2^27 + 1 for Dekker's exact product (no FMA assumed; the oracle is compiled
// with -ffp-contract=off so that these error-free transformations stay exact).
constexpr double kSplitter = 134217729.0;
// Every double-double operation below errs by at most 4u^2 relative: Joldes, Muller, Popescu,
// "Tight and rigorous error bounds for basic building blocks of double-word arithmetic", ACM TOMS
// 44(2), 2017, prove 1.5u^2 + 4u^3 for DWTimesFP1 (Alg. 4) and 3u^2 + 13u^3 for AccurateDWPlusDW
// (Alg. 6), without underflow (which the absolute slack covers, as for the double filter).
constexpr double kDoubleDoubleUnit = 4.0 * kUnitRoundoff * kUnitRoundoff;

struct Pair {
  double high;
  double low;
};

inline Pair two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

inline Pair fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

inline Pair split(double a) {
  const double c = kSplitter * a;
  const double high = c - (c - a);
  return {high, a - high};
}

inline Pair two_product(double a, double b) {
  const double p = a * b;
  const Pair x = split(a);
  const Pair y = split(b);
  return {p, ((x.high * y.high - p) + x.high * y.low + x.low * y.high) + x.low * y.low};
}

inline Pair times(Pair x, double y) {  // DWTimesFP1
  const Pair c = two_product(x.high, y);
  const double c2 = x.low * y;
  const Pair t = fast_two_sum(c.high, c2);
  return fast_two_sum(t.high, t.low + c.low);
}

inline Pair plus(Pair x, Pair y) {  // AccurateDWPlusDW
  const Pair s = two_sum(x.high, y.high);
  const Pair t = two_sum(x.low, y.low);
  const Pair v = fast_two_sum(s.high, s.low + t.high);
  return fast_two_sum(v.high, t.low + v.low);
}

// Roundings a term of an order-r minor goes through (see FloatFilterBounds in hyperplane.h).
inline double roundings(int order) { return order * (order + 1) / 2.0; }

// Rounding of the bound computations themselves (a sum of 2d + 2 non-negative terms).
inline double bound_fudge(int d) { return 1.0 + 4.0 * (d + 2) * kUnitRoundoff; }

}  // namespace

std::size_t FacetPlanes::KeyHash::operator()(const Key& key) const {
  std::uint64_t hash = 0x9E3779B97F4A7C15ULL;
  for (const std::int32_t v : key) hash = (hash ^ static_cast<std::uint32_t>(v)) * 0x100000001B3ULL;
  return static_cast<std::size_t>(hash ^ (hash >> 29));
}

FacetPlanes::FacetPlanes(const Points& unit, const IntegerPoints& integers)
    : unit_(unit), integers_(integers), d_(static_cast<int>(unit.rows())), float_engine_(d_),
      exact_engine_(d_), value_high_(std::size_t{1} << (d_ + 1)), value_low_(std::size_t{1} << (d_ + 1)),
      split_high_(std::size_t{1} << (d_ + 1)) {}

bool FacetPlanes::sort(const std::int32_t* vertices, std::int32_t* sorted) const {
  std::copy(vertices, vertices + d_, sorted);
  bool odd = false;
  for (int i = 1; i < d_; ++i) {  // insertion sort: d <= 8, and each swap flips the parity
    for (int j = i; j > 0 && sorted[j - 1] > sorted[j]; --j) {
      std::swap(sorted[j - 1], sorted[j]);
      odd = !odd;
    }
  }
  return odd;
}

CachedPlane& FacetPlanes::lookup(const std::int32_t* sorted) {
  Key key;
  key.fill(-1);
  std::copy(sorted, sorted + d_, key.begin());
  auto [entry, inserted] = cache_.try_emplace(key);
  if (inserted) {
    const double* rows[kMaxDimension];
    for (int i = 0; i < d_; ++i) rows[i] = unit_.col(sorted[i]).data();
    float_engine_.compute(rows, entry->second.plane);
  }
  return entry->second;
}

CachedPlane& FacetPlanes::plane(const std::int32_t* vertices) {
  std::int32_t sorted[kMaxDimension];
  sort(vertices, sorted);
  return lookup(sorted);
}

void FacetPlanes::compute_double_double(CachedPlane& cached, const std::int32_t* sorted) {
  const MinorSchedule& schedule = float_engine_.schedule();
  // Dekker's product splits both factors; each entry and each minor's high part is split once.
  Pair entry_split[kMaxDimension][kMaxDimension];
  for (int i = 0; i < d_; ++i) {
    const double* row = unit_.col(sorted[i]).data();
    for (int k = 0; k < d_; ++k) entry_split[i][k] = split(row[k]);
  }
  value_high_[0] = 1.0;
  value_low_[0] = 0.0;
  split_high_[0] = {1.0, 0.0};  // 1 splits exactly as 1 + 0
  for (const MinorSchedule::Minor& minor : schedule.minors) {
    const double* row = unit_.col(sorted[minor.row]).data();
    Pair sum{0.0, 0.0};
    for (std::uint32_t t = minor.first; t < minor.last; ++t) {
      const MinorSchedule::Term& term = schedule.terms[t];
      const Pair below{value_high_[term.below], value_low_[term.below]};
      Pair product = below;
      if (term.column < d_) {
        const double entry = row[term.column];
        const Split& x = split_high_[term.below];
        const Pair& y = entry_split[minor.row][term.column];
        const double p = below.high * entry;
        const Pair c{p, ((x.high * y.high - p) + x.high * y.low + x.low * y.high) + x.low * y.low};
        const Pair t2 = fast_two_sum(c.high, below.low * entry);  // DWTimesFP1, as times()
        product = fast_two_sum(t2.high, t2.low + c.low);
      }
      if (term.negative) product = {-product.high, -product.low};
      sum = plus(sum, product);
    }
    value_high_[minor.mask] = sum.high;
    value_low_[minor.mask] = sum.low;
    const Pair parts = split(sum.high);
    split_high_[minor.mask] = {parts.high, parts.low};
  }
  const unsigned full = (1U << (d_ + 1)) - 1U;
  // Higham's bound with u' = 4u^2: gamma'_K * (absolute recursion); 16 K u^2 covers it twice over.
  const double relative = 4.0 * roundings(d_) * kDoubleDoubleUnit;
  for (int k = 0; k <= d_; ++k) {
    const unsigned mask = full ^ (1U << k);
    const bool negate = k < d_ && ((d_ + k) & 1);
    cached.high[k] = negate ? -value_high_[mask] : value_high_[mask];
    cached.low[k] = negate ? -value_low_[mask] : value_low_[mask];
    cached.error[k] = relative * cached.plane.magnitude[k] + FloatFilterBounds::kAbsoluteSlack;
  }
  cached.has_double_double = true;
}

const ExactPlane& FacetPlanes::exact(CachedPlane& cached, const std::int32_t* sorted) {
  if (!cached.has_exact) {
    const mpz_class* rows[kMaxDimension];
    for (int i = 0; i < d_; ++i) rows[i] = integers_.column(sorted[i]);
    exact_engine_.compute(rows, cached.exact);
    cached.has_exact = true;
    ++exact_planes_;
  }
  return cached.exact;
}

int FacetPlanes::side(CachedPlane& cached, const std::int32_t* sorted, std::int32_t point) {
  const double* p = unit_.col(point).data();
  const FloatPlane& plane = cached.plane;
  // Doubles: g = a0 + sum a_k p_k with coefficient errors e_k, plus the evaluation's own rounding
  // gamma_{d+1} * sum |a_k p_k| (taken twice).
  double value = plane.a0;
  double magnitude = std::fabs(plane.a0) + plane.a0_error;
  double error = plane.a0_error;
  for (int k = 0; k < d_; ++k) {
    value += plane.normal[k] * p[k];
    magnitude += (std::fabs(plane.normal[k]) + plane.normal_error[k]) * std::fabs(p[k]);
    error += plane.normal_error[k] * std::fabs(p[k]);
  }
  const double float_bound =
      (error + 4.0 * (d_ + 1) * kUnitRoundoff * magnitude) * bound_fudge(d_) + FloatFilterBounds::kAbsoluteSlack;
  int sign = certain_sign(value, float_bound);
  if (sign != kUnknownSign) return sign;
  // Double-double: the same evaluation, two operations of relative error 4u^2 per term.
  if (!cached.has_double_double) compute_double_double(cached, sorted);
  Pair sum{cached.high[d_], cached.low[d_]};
  double dd_error = cached.error[d_];
  for (int k = 0; k < d_; ++k) {
    sum = plus(sum, times({cached.high[k], cached.low[k]}, p[k]));
    dd_error += cached.error[k] * std::fabs(p[k]);
  }
  const double dd_bound = (dd_error + 4.0 * (d_ + 1) * kDoubleDoubleUnit * magnitude) * bound_fudge(d_) +
                          FloatFilterBounds::kAbsoluteSlack;
  if (std::fabs(sum.high) - std::fabs(sum.low) > dd_bound) {
    ++counts_.double_double;
    return sum.high > 0.0 ? 1 : -1;
  }
  ++counts_.integer;
  return sgn(evaluate(exact(cached, sorted), integers_.column(point)));
}

int FacetPlanes::orientation(const std::int32_t* indices) {
  ++counts_.calls;
  std::int32_t sorted[kMaxDimension + 1];
  std::copy(indices, indices + d_ + 1, sorted);
  bool odd = false;
  for (int i = 1; i <= d_; ++i) {
    for (int j = i; j > 0 && sorted[j - 1] > sorted[j]; --j) {
      std::swap(sorted[j - 1], sorted[j]);
      odd = !odd;
    }
  }
  for (int i = 1; i <= d_; ++i) {
    if (sorted[i - 1] == sorted[i]) return 0;  // a repeated row
  }
  // det over the sorted rows = g_F(p_max) for the facet F of the d smallest: the incremental
  // triangulation inserts in index order, so F is an existing facet and p_max the new point.
  const int sign = side(lookup(sorted), sorted, sorted[d_]);
  return odd ? -sign : sign;
}

LiftedDeterminant::LiftedDeterminant(int d) : d_(d), unit_(d, d + 1) {}

int LiftedDeterminant::sign(const double* const* rows) {
  Points points(d_, d_ + 1);
  for (int i = 0; i <= d_; ++i) {
    for (int k = 0; k < d_; ++k) points(k, i) = rows[i][k];
  }
  integers_ = to_integers(points);
  unit_ = to_unit_scale(points).points;
  FacetPlanes planes(unit_, integers_);
  std::int32_t indices[kMaxDimension + 1];
  for (int i = 0; i <= d_; ++i) indices[i] = i;
  const int result = planes.orientation(indices);
  counts_.calls += 1;
  counts_.double_double += planes.counts().double_double;
  counts_.integer += planes.counts().integer;
  return result;
}

}  // namespace pqh::oracle::detail
