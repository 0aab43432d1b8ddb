#pragma once
// The byte encoding of a small point set shared by the fuzz targets and the degeneracy mutator.
// It is invertible (encode(decode(b)) keeps the points), which lets the mutator edit geometry and
// hand libFuzzer bytes again; FuzzedDataProvider's layout is not, hence an encoding of our own.
//
//   byte 0: d = 2 + byte % (max_dimension - 1)
//   byte 1: bit 0 set -> each coordinate is one signed byte / 16 (a grid: exact degeneracies);
//           clear -> each coordinate is 8 bytes, a little-endian IEEE double (NaN/Inf possible);
//           bits 1..7: a power-of-two exponent e = byte >> 1, the grid is scaled by 2^(e - 64)
//   then n = min(max_points, rest / bytes per point) points, coordinate by coordinate.
//
// grasp_diff's bytes are a grasp instead: object, contacts, k, mu, model, wrench set, torque-scale
// exponent, then a 64-bit seed for sample_grasp() (decode_grasp()).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pqh/points.h"
#include "pqh/wrench.h"

namespace pqh::fuzz {

struct CodecLimits {
  int max_dimension{6};  ///< quality_diff: d in 2..6 keeps the exact oracle fast
  int max_points{24};    ///< n <= 24, likewise
};

/// Decodes bytes into a d x n point set (n may be 0 when the bytes are too few).
Points decode_points(const std::uint8_t* data, std::size_t size, const CodecLimits& limits = {});

/// Encodes points as raw doubles (byte 1 = 0); the result decodes back to the same bits.
std::vector<std::uint8_t> encode_points(const Points& points, const CodecLimits& limits = {});

/// The most wrenches a grasp_diff Minkowski set may have: in 6-D the hulls, and so every check,
/// grow fast with n (two contacts of k <= 8 edges fit).
inline constexpr std::int64_t kMaxMinkowskiPoints = 64;

/// A grasp_diff input: whether the bytes name a grasp (at least the 7 header bytes), whether it is
/// a Minkowski set, and its wrenches from build_wrenches() (refused past kMaxMinkowskiPoints).
struct GraspInput {
  bool usable{false};
  bool minkowski{false};
  WrenchResult wrenches;
};
GraspInput decode_grasp(const std::uint8_t* data, std::size_t size);

}  // namespace pqh::fuzz
