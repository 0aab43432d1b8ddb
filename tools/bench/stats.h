#pragma once
// Order statistics of benchmark samples, and the per-input ratio against the peer.

#include <limits>
#include <vector>

namespace pqh::bench {

/// Min, quartiles and max of the finite values of a sample (NaN values are left out). Quartiles
/// interpolate linearly between order statistics (R's type 7, numpy's default), so the median of
/// an even count is the mean of the two middle values. All NaN, with count 0, for an empty sample.
struct Spread {
  double min{std::numeric_limits<double>::quiet_NaN()};
  double q1{std::numeric_limits<double>::quiet_NaN()};
  double median{std::numeric_limits<double>::quiet_NaN()};
  double q3{std::numeric_limits<double>::quiet_NaN()};
  double max{std::numeric_limits<double>::quiet_NaN()};
  int count{0};
};

/// The p-quantile (0 <= p <= 1) of the finite values, type 7; NaN when there are none.
double quantile(std::vector<double> values, double p);

/// quantile(values, 0.5).
double median(std::vector<double> values);

/// The spread of the finite values.
Spread spread(std::vector<double> values);

/// peer / ours, the paper's ratio (how many times ours is faster or leaner). NaN when either is
/// not a positive finite number, so a failed or unmeasured run never becomes a ratio.
double ratio(double peer, double ours);

/// ratio(peer[i], ours[i]) for each input i. @pre peer.size() == ours.size().
std::vector<double> ratios(const std::vector<double>& peer, const std::vector<double>& ours);

}  // namespace pqh::bench
