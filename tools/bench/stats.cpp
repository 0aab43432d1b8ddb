#include "stats.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pqh::bench {
namespace {

std::vector<double> sorted_finite(std::vector<double> values) {
  std::erase_if(values, [](double value) { return !std::isfinite(value); });
  std::sort(values.begin(), values.end());
  return values;
}

// Type 7: h = (n - 1) p, interpolating between the order statistics around h.
double quantile_of_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto low = static_cast<std::size_t>(std::floor(h));
  const std::size_t high = std::min(low + 1, sorted.size() - 1);
  const double fraction = h - static_cast<double>(low);
  return sorted[low] + fraction * (sorted[high] - sorted[low]);
}

}  // namespace

double quantile(std::vector<double> values, double p) {
  return quantile_of_sorted(sorted_finite(std::move(values)), p);
}

double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }

Spread spread(std::vector<double> values) {
  const std::vector<double> sorted = sorted_finite(std::move(values));
  Spread result;
  result.count = static_cast<int>(sorted.size());
  if (sorted.empty()) return result;
  result.min = sorted.front();
  result.q1 = quantile_of_sorted(sorted, 0.25);
  result.median = quantile_of_sorted(sorted, 0.5);
  result.q3 = quantile_of_sorted(sorted, 0.75);
  result.max = sorted.back();
  return result;
}

double ratio(double peer, double ours) {
  const bool usable = std::isfinite(peer) && std::isfinite(ours) && peer > 0.0 && ours > 0.0;
  return usable ? peer / ours : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> ratios(const std::vector<double>& peer, const std::vector<double>& ours) {
  std::vector<double> result(peer.size());
  for (std::size_t i = 0; i < peer.size() && i < ours.size(); ++i) result[i] = ratio(peer[i], ours[i]);
  return result;
}

}  // namespace pqh::bench
