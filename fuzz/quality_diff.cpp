// Fuzz target `quality_diff`: bytes -> a small point set (codec.h: d in 2..6, n <= 24) -> every
// core algorithm (quickhull, pqh, pqh-heap, pqh-fast), checked as differential.h says:
// - every execution: the statuses; each algorithm's certificate checked exactly by oracle::verify()
//   (no exact hull: exact signs over the n points and exact Wolfe, which also prove a bracket on
//   the exact Q); the four algorithms agreeing with each other (decision, quality within 1e-9 s);
//   check_hull() on the hull of one algorithm, chosen by a hash of the input bytes;
// - on sets of n <= 8 and on one execution in 16 (by the same hash), also the exact oracle
//   (oracle::exact_quality(), a CGAL triangulation, then compare() against DESIGN.md's agreement
//   rule) and check_hull() on every hull (sampled_checks(); the ctest replay checks all, always).
#include <cstdint>

#include "codec.h"
#include "differential.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pqh::Points points = pqh::fuzz::decode_points(data, size);
  if (points.cols() < 1) return 0;
  pqh::fuzz::check_against_oracle(points, "quality_diff", pqh::fuzz::sampled_checks(data, size, points));
  return 0;
}
