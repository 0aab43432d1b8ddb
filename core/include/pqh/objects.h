#pragma once
/// @file objects.h
/// Random grasps on simple objects, for `pqh grasp`, the benchmarks (paper Sec. V: the bar) and
/// the grasp fuzzer. Every sample is a pure function of its seed, on every compiler.

#include <cstdint>
#include <string_view>

#include "pqh/wrench.h"

namespace pqh {

/// Objects centred at their centre of mass, which is the torque origin.
enum class Object {
  bar,       ///< 1 x 0.1 x 0.1 box along x (the paper's bar)
  box,       ///< 0.3 x 0.2 x 0.1 box
  cylinder,  ///< radius 0.05, height 0.2, axis z, with caps
  sphere,    ///< radius 0.1
};

/// Parses "bar", "box", "cylinder" or "sphere". @return false for any other text.
bool parse_object(std::string_view name, Object& object);

/// Samples `contacts` points uniformly by area on the object's surface, each with its inward unit
/// normal, and fills the rest of the grasp from the arguments. Deterministic in `seed`.
Grasp sample_grasp(Object object, int contacts, int edges, double friction, std::uint64_t seed,
                   WrenchSet wrench_set = WrenchSet::union_of_edges);

/// A small deterministic generator (SplitMix64) with a uniform double in [0, 1) built from the top
/// 53 bits, so samples are identical across standard libraries (std:: distributions are not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();                            ///< in [0, 1)
  double uniform(double low, double high);     ///< in [low, high)
  double normal();                             ///< standard normal (Box-Muller)

 private:
  std::uint64_t state_;
};

}  // namespace pqh
