// Fuzz target `grasp_diff`: bytes -> a grasp (2-5 contacts on a bar, box, cylinder or sphere, mu,
// k <= 12, model, union or a Minkowski set of at most 64 wrenches) -> its wrenches, checked as in
// quality_diff: on every execution the statuses, each result's bracket and their meeting, the
// algorithms' agreement, and verify() (exact) and check_hull() on one algorithm chosen by a hash of
// the input bytes; on n <= 8 wrenches and on one execution in 16 by the same hash, also the exact
// oracle, verify() and check_hull() on every algorithm.
// This is where the real degeneracy lives: each contact's k wrenches lie on an ellipse in a 2-flat.
#include <cstdint>

#include "codec.h"
#include "differential.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pqh;
  const fuzz::GraspInput input = fuzz::decode_grasp(data, size);
  if (!input.usable) return 0;
  const WrenchResult& wrenches = input.wrenches;
  if (!wrenches.outcome.is_ok()) {
    // Only a Minkowski set past the fuzz cap may be refused; anything else is a finding.
    if (!input.minkowski) fuzz::finding("grasp_diff", "build_wrenches refused a union set: " + wrenches.outcome.message, Points(6, 0));
    return 0;
  }
  fuzz::check_against_oracle(wrenches.wrenches, "grasp_diff", fuzz::sampled_checks(data, size, wrenches.wrenches));
  return 0;
}
