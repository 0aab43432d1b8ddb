// The experiments' inputs (paper Sec. V), each a pure function of its seed.
#include "bench.h"
#include "pqh/objects.h"
#include "pqh/wrench.h"

namespace pqh::bench {

std::uint64_t case_seed(std::uint64_t base, std::string_view experiment, std::int64_t index) {
  // FNV-1a of the name, then two SplitMix64 steps, so that neighbouring indices and experiments
  // get unrelated streams while staying printable and reproducible.
  std::uint64_t name_hash = 0xcbf29ce484222325ULL;
  for (const char c : experiment) {
    name_hash ^= static_cast<unsigned char>(c);
    name_hash *= 0x100000001b3ULL;
  }
  Random mix(base ^ name_hash);
  Random stream(mix.next() ^ static_cast<std::uint64_t>(index));
  return stream.next();
}

Points cube_points(int d, int n, std::uint64_t seed) {
  Random random(seed);
  Points points(d, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) points(i, j) = random.uniform(-0.5, 0.5);
  }
  return points;
}

Points shifted_cube_points(int d, int n, double shift_half_width, std::uint64_t seed) {
  Points points = cube_points(d, n, seed);
  // The shift comes from its own stream so the cube's points equal cube_points(d, n, seed).
  Random random(seed ^ 0x5bd1e995ULL);
  for (int i = 0; i < d; ++i) points.row(i).array() += random.uniform(-shift_half_width, shift_half_width);
  return points;
}

Points bar_grasp_points(int contacts, int edges, double friction, std::uint64_t seed) {
  WrenchResult wrenches = build_wrenches(sample_grasp(Object::bar, contacts, edges, friction, seed));
  if (!wrenches.outcome.is_ok()) return {};
  return std::move(wrenches.wrenches);
}

}  // namespace pqh::bench
