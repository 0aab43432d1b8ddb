// Fuzz target `grasp_diff`: bytes -> a grasp (2-5 contacts on a bar, box, cylinder or sphere, mu,
// k <= 12, model, union or a Minkowski set of at most 64 wrenches) -> its wrenches, checked as in
// quality_diff: on every execution the statuses, each result's bracket and their meeting, the
// algorithms' agreement, and verify() (exact) and check_hull() on one algorithm chosen by a hash of
// the input bytes; on n <= 8 wrenches and on one execution in 16 by the same hash, also the exact
// oracle, verify() and check_hull() on every algorithm.
// This is where the real degeneracy lives: each contact's k wrenches lie on an ellipse in a 2-flat.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "differential.h"
#include "pqh/objects.h"
#include "pqh/wrench.h"

namespace {

// Bytes: object, contacts, k, mu, model, wrench set, torque-scale exponent, then a 64-bit seed.
constexpr std::size_t kHeader = 7;
// The cost of every check grows with the set: Minkowski sets are kept to at most this many points
// (two contacts of k <= 8 edges): in 6-D the hulls, and so every check, grow fast with n.
constexpr std::int64_t kMaxMinkowskiPoints = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pqh;
  if (size < kHeader) return 0;
  const Object objects[] = {Object::bar, Object::box, Object::cylinder, Object::sphere};
  const Object object = objects[data[0] % 4];
  const int contacts = 2 + data[1] % 4;
  const int edges = 3 + data[2] % 10;
  const double friction = data[3] / 128.0;  // 0 .. ~2, with 0 (frictionless edges) possible
  const ContactModel models[] = {ContactModel::hard, ContactModel::frictionless, ContactModel::soft};
  const ContactModel model = models[data[4] % 3];
  const bool minkowski = (data[5] & 1) != 0;
  const double torque_scale = std::ldexp(1.0, static_cast<int>(data[6] % 9) - 4);
  std::uint64_t seed = 0;
  std::memcpy(&seed, data + kHeader, std::min<std::size_t>(8, size - kHeader));

  Grasp grasp = sample_grasp(object, contacts, edges, friction, seed,
                             minkowski ? WrenchSet::minkowski : WrenchSet::union_of_edges);
  grasp.model = model;
  grasp.torque_scale = torque_scale;
  const WrenchLimits limits{kMaxMinkowskiPoints};
  const WrenchResult wrenches = build_wrenches(grasp, limits);
  if (!wrenches.outcome.is_ok()) {
    // Only a Minkowski set past the fuzz cap may be refused; anything else is a finding.
    if (!minkowski) fuzz::finding("grasp_diff", "build_wrenches refused a union set: " + wrenches.outcome.message, Points(6, 0));
    return 0;
  }
  fuzz::check_against_oracle(wrenches.wrenches, "grasp_diff", fuzz::sampled_checks(data, size, wrenches.wrenches));
  return 0;
}
