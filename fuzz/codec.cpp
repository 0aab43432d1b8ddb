#include "codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pqh/objects.h"

namespace pqh::fuzz {

Points decode_points(const std::uint8_t* data, std::size_t size, const CodecLimits& limits) {
  if (size < 2) return Points(kMinDimension, 0);
  const int d = kMinDimension + data[0] % (limits.max_dimension - kMinDimension + 1);
  const bool grid = (data[1] & 1) != 0;
  const int exponent = (data[1] >> 1) - 64;
  const std::size_t width = grid ? 1 : 8;
  const std::size_t rest = size - 2;
  const auto n = static_cast<Eigen::Index>(
      std::min<std::size_t>(static_cast<std::size_t>(limits.max_points), rest / (width * d)));
  Points points(d, n);
  const std::uint8_t* cursor = data + 2;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) {
      if (grid) {
        points(i, j) = std::ldexp(static_cast<double>(static_cast<std::int8_t>(*cursor)) / 16.0, exponent);
        cursor += 1;
      } else {
        double value;
        std::memcpy(&value, cursor, sizeof value);
        points(i, j) = value;
        cursor += 8;
      }
    }
  }
  return points;
}

std::vector<std::uint8_t> encode_points(const Points& points, const CodecLimits& limits) {
  std::vector<std::uint8_t> bytes(2 + 8 * static_cast<std::size_t>(points.size()));
  bytes[0] = static_cast<std::uint8_t>(points.rows() - kMinDimension);
  (void)limits;
  bytes[1] = 0;
  std::memcpy(bytes.data() + 2, points.data(), 8 * static_cast<std::size_t>(points.size()));
  return bytes;
}

GraspInput decode_grasp(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kHeader = 7;
  GraspInput input;
  if (size < kHeader) return input;
  const Object objects[] = {Object::bar, Object::box, Object::cylinder, Object::sphere};
  const Object object = objects[data[0] % 4];
  const int contacts = 2 + data[1] % 4;
  const int edges = 3 + data[2] % 10;
  const double friction = data[3] / 128.0;  // 0 .. ~2, with 0 (frictionless edges) possible
  const ContactModel models[] = {ContactModel::hard, ContactModel::frictionless, ContactModel::soft};
  const ContactModel model = models[data[4] % 3];
  input.minkowski = (data[5] & 1) != 0;
  const double torque_scale = std::ldexp(1.0, static_cast<int>(data[6] % 9) - 4);
  std::uint64_t seed = 0;
  std::memcpy(&seed, data + kHeader, std::min<std::size_t>(8, size - kHeader));
  Grasp grasp = sample_grasp(object, contacts, edges, friction, seed,
                             input.minkowski ? WrenchSet::minkowski : WrenchSet::union_of_edges);
  grasp.model = model;
  grasp.torque_scale = torque_scale;
  input.usable = true;
  input.wrenches = build_wrenches(grasp, WrenchLimits{kMaxMinkowskiPoints});
  return input;
}

}  // namespace pqh::fuzz
