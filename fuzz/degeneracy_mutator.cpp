// libFuzzer's custom mutator for the geometric targets: decode the bytes into points, apply one
// degeneracy mutation chosen by the seed, encode again. One call in five, and whenever the bytes do
// not decode to a usable set, libFuzzer's own byte-level mutation runs instead.
#include <cstring>

#include "codec.h"
#include "degeneracy.h"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  using namespace pqh;
  Random random(seed);
  pqh::Points points = fuzz::decode_points(data, size);
  if (random.next() % 5 == 0 || points.cols() < 1 || !points.allFinite()) {
    return LLVMFuzzerMutate(data, size, max_size);
  }
  const auto mutation = static_cast<fuzz::Mutation>(random.next() % static_cast<std::uint64_t>(fuzz::Mutation::count));
  if (!fuzz::mutate(points, mutation, random)) return LLVMFuzzerMutate(data, size, max_size);
  const std::vector<std::uint8_t> bytes = fuzz::encode_points(points);
  if (bytes.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, bytes.data(), bytes.size());
  return bytes.size();
}
