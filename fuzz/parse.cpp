// Fuzz target `parse`: any bytes, read as a qhull point file and as a grasp JSON file, give `ok` or
// `invalid_input` and never crash; an accepted file round-trips bit for bit.
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "grasp_json.h"
#include "pqh/points.h"
#include "pqh/wrench.h"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "parse finding: %s\n", what);
  __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pqh;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // A small point cap keeps every execution fast; the limit logic itself is what is exercised.
  const ParseLimits limits{std::int64_t{1} << 14};
  const PointFile file = parse_qhull(text, limits);
  if (file.outcome.status == Status::ok) {
    if (!validate_points(file.points).is_ok()) finding("parse_qhull accepted points validate_points rejects");
    const PointFile again = parse_qhull(write_qhull(file.points, file.comment), limits);
    if (again.outcome.status != Status::ok) finding("written points do not parse");
    if (!(again.points.rows() == file.points.rows() && again.points.cols() == file.points.cols() &&
          (again.points.array() == file.points.array()).all())) {
      finding("points do not round-trip bit for bit");
    }
  } else if (file.outcome.status != Status::invalid_input || file.outcome.message.empty()) {
    finding("parse_qhull gave a status other than ok/invalid_input, or no message");
  }

  const io::GraspFile grasp = io::parse_grasp_json(text);
  if (grasp.outcome.status == Status::ok) {
    const WrenchLimits small{std::int64_t{1} << 14, 256, 64};
    const WrenchResult wrenches = build_wrenches(grasp.grasp, small);
    if (wrenches.outcome.status == Status::ok) {
      if (!wrenches.wrenches.allFinite()) finding("build_wrenches returned non-finite wrenches");
    } else if (wrenches.outcome.status != Status::invalid_input) {
      finding("build_wrenches gave a status other than ok/invalid_input");
    }
  } else if (grasp.outcome.status != Status::invalid_input || grasp.outcome.message.empty()) {
    finding("parse_grasp_json gave a status other than ok/invalid_input, or no message");
  }
  return 0;
}
