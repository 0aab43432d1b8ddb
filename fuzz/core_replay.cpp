// fuzz_core_replay [--grasp] PATH...: decodes each quality_diff or lemmas corpus file (codec.h; with
// --grasp, each grasp_diff file into its wrenches) and runs the four core algorithms on it, nothing
// else: no oracle, no checks. Its main() is replay_main.cpp's, which walks the files in sorted
// order. One line a run: the input's hash (differential.h), the algorithm, the status, certified,
// and the quality and bracket as hexadecimal doubles, so two builds' lines compare bit for bit.
// `ci/profile --corpus-ab` counts its instructions inside pqh::quality() under callgrind, which
// cannot run the exact oracle (CGAL sets the rounding mode).
#include <cinttypes>
#include <cstdio>
#include <string_view>

#include "codec.h"
#include "differential.h"
#include "pqh/quality.h"

namespace {
bool grasp = false;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  if (*argc > 1 && std::string_view((*argv)[1]) == "--grasp") {
    grasp = true;
    (*argv)[1] = (*argv)[0];  // the program name one slot on: argv[1..] are the paths
    --*argc, ++*argv;
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pqh::Points points;
  if (grasp) {
    const pqh::fuzz::GraspInput input = pqh::fuzz::decode_grasp(data, size);
    if (!input.usable || !input.wrenches.outcome.is_ok()) return 0;
    points = input.wrenches.wrenches;
  } else {
    points = pqh::fuzz::decode_points(data, size);
  }
  if (points.cols() == 0) return 0;
  const std::uint64_t hash = pqh::fuzz::input_hash(data, size);
  for (const pqh::Algorithm algorithm : pqh::fuzz::fuzzed_algorithms()) {
    const pqh::Result r = pqh::quality(points, algorithm);
    const std::string_view name = pqh::to_string(algorithm), status = pqh::to_string(r.status);
    std::printf("%016" PRIx64 " %.*s %.*s %d %a %a %a %a\n", hash, static_cast<int>(name.size()), name.data(),
                static_cast<int>(status.size()), status.data(), r.certified ? 1 : 0, r.quality, r.lower_bound,
                r.upper_bound, r.error_bound);
  }
  return 0;
}
