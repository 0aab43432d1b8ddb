// Fuzz target `quality_diff`: bytes -> a small point set (codec.h: d in 2..6, n <= 24) -> every
// core algorithm against the exact oracle (differential.h says what traps).
#include <cstdint>

#include "codec.h"
#include "differential.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pqh::Points points = pqh::fuzz::decode_points(data, size);
  if (points.cols() < 1) return 0;
  pqh::fuzz::check_against_oracle(points, "quality_diff");
  return 0;
}
