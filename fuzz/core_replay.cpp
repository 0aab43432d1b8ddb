// fuzz_core_replay [--grasp] PATH...: decodes each quality_diff or lemmas corpus file (codec.h; with
// --grasp, each grasp_diff file into its wrenches) and runs the four core algorithms on it, nothing
// else: no oracle, no checks. One line a run: the file, the
// algorithm, the status, certified, and the quality and bracket as hexadecimal doubles, so two
// builds' lines compare bit for bit. `ci/profile --corpus-ab` counts its instructions inside
// pqh::quality() under callgrind, which cannot run the exact oracle (CGAL sets the rounding mode).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <vector>

#include "codec.h"
#include "differential.h"
#include "pqh/quality.h"

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  const bool grasp = argc > 1 && std::string_view(argv[1]) == "--grasp";
  for (int i = grasp ? 2 : 1; i < argc; ++i) {
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
    } else if (std::filesystem::is_regular_file(path)) {
      files.push_back(path);
    } else {
      std::fprintf(stderr, "fuzz_core_replay: %s does not exist\n", argv[i]);
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: fuzz_core_replay [--grasp] FILE_OR_FOLDER...\n");
    return 2;
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    std::ifstream stream(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    pqh::Points points;
    if (grasp) {
      const pqh::fuzz::GraspInput input = pqh::fuzz::decode_grasp(data, bytes.size());
      if (!input.usable || !input.wrenches.outcome.is_ok()) continue;
      points = input.wrenches.wrenches;
    } else {
      points = pqh::fuzz::decode_points(data, bytes.size());
    }
    if (points.cols() == 0) continue;
    for (const pqh::Algorithm algorithm : pqh::fuzz::fuzzed_algorithms()) {
      const pqh::Result r = pqh::quality(points, algorithm);
      const std::string_view name = pqh::to_string(algorithm), status = pqh::to_string(r.status);
      std::printf("%s %.*s %.*s %d %a %a %a %a\n", file.filename().c_str(), static_cast<int>(name.size()), name.data(),
                  static_cast<int>(status.size()), status.data(), r.certified ? 1 : 0, r.quality, r.lower_bound,
                  r.upper_bound, r.error_bound);
    }
  }
  return 0;
}
