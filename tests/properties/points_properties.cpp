// Properties of the qhull text format: any finite point set survives write_qhull/parse_qhull.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "pqh/points.h"

namespace pqh {
namespace {

// Any finite double, drawn from its bit pattern so subnormals, extremes and -0 all occur.
rc::Gen<double> finite_double() {
  return rc::gen::suchThat(rc::gen::map(rc::gen::arbitrary<std::uint64_t>(),
                                        [](std::uint64_t bits) { return std::bit_cast<double>(bits); }),
                           [](double x) { return std::isfinite(x); });
}

RC_GTEST_PROP(QhullFormat, RoundTripIsBitExact, ()) {
  const int d = *rc::gen::inRange(kMinDimension, kMaxDimension + 1);
  const int n = *rc::gen::inRange(1, 40);
  const auto values = *rc::gen::container<std::vector<double>>(static_cast<std::size_t>(d * n), finite_double());
  const Points points = Eigen::Map<const Points>(values.data(), d, n);
  const PointFile file = parse_qhull(write_qhull(points, "property"));
  RC_ASSERT(file.outcome.status == Status::ok);
  RC_ASSERT(file.points.rows() == d);
  RC_ASSERT(file.points.cols() == n);
  for (int i = 0; i < d * n; ++i) {
    RC_ASSERT(std::bit_cast<std::uint64_t>(file.points.data()[i]) == std::bit_cast<std::uint64_t>(values[i]));
  }
}

}  // namespace
}  // namespace pqh
