// Fuzz target `quality_diff`: bytes -> a small point set (codec.h: d in 2..6, n <= 24) -> every
// core algorithm (quickhull, pqh, pqh-heap, pqh-fast), checked as differential.h says.
// Every execution:
// - the statuses (invalid points refused, no iteration_limit or numerical_failure);
// - each result's own bracket [lower_bound, upper_bound] (proved by certify()): not empty, holding
//   the quality, lower_bound > 0 under force_closure, error_bound covering it, certified only
//   within the decision band;
// - the four brackets meeting (they all hold the same exact Q);
// - the four answers agreeing with each other (decision, quality within 1e-9 s);
// - one algorithm's certificate checked exactly by oracle::verify() (exact signs over the n points
//   and exact Wolfe, no exact hull), and the bracket verify() proves meeting that result's own;
//   check_hull() on the same algorithm's hull. A hash of the input bytes picks the algorithm.
// Sampled (sampled_checks()): on sets of n <= 8 and on one execution in 16 by the same hash, every
// algorithm's verify() and check_hull(), and the exact Q itself (oracle::exact_quality(), a CGAL
// triangulation, then compare(): DESIGN.md's agreement rule and each bracket against the exact Q),
// which cross-checks the certificate's theorem. The ctest replay checks everything on every input;
// fuzz_replay_quality_diff_without_exact_q replays the corpus as the sampled executions see it.
#include <cstdint>

#include "codec.h"
#include "differential.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pqh::Points points = pqh::fuzz::decode_points(data, size);
  if (points.cols() < 1) return 0;
  pqh::fuzz::check_against_oracle(points, "quality_diff", pqh::fuzz::sampled_checks(data, size, points));
  return 0;
}
