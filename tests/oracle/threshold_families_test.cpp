// Threshold queries on corpus/families, the named degenerate families (the origin on or near a
// facet, flat sets, duplicates, cospherical points, tiny and huge magnitudes), every answer checked
// against the exact oracle: `above` on the exact Q's side of q, the bracket holding the exact Q,
// and an undecided answer only with q within DESIGN.md's agreement of Q.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "pqh/oracle.h"
#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh {
namespace {

// Sets up to this size: the exact oracle on the 1000-point cubes would take most of a minute.
constexpr Eigen::Index kMaxPoints = 200;

std::vector<std::filesystem::path> family_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(PQH_SOURCE_DIR) + "/corpus/families")) {
    if (entry.is_regular_file() && entry.path().extension() == ".txt") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Points read_points(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  const PointFile file = parse_qhull(text.str());
  EXPECT_TRUE(file.outcome.is_ok()) << path << ": " << file.outcome.message;
  return file.points;
}

TEST(ThresholdFamilies, EveryAnswerIsOnTheExactSide) {
  int files = 0;
  int decided = 0;
  int queries = 0;
  for (const std::filesystem::path& path : family_files()) {
    const Points points = read_points(path);
    if (points.cols() == 0 || points.cols() > kMaxPoints) continue;
    const oracle::ExactResult exact = oracle::exact_quality(points);
    ASSERT_TRUE(exact.status == Status::ok || exact.status == Status::not_full_dimensional) << path;
    ++files;
    const double s = points.cwiseAbs().maxCoeff();
    const double ulps = 4.0 * std::numeric_limits<double>::epsilon() * s;
    for (const double move : {0.0, 1e-12, -1e-12, 1e-6, -1e-6, 0.1, -0.1}) {
      const double q = exact.quality + move * s;
      for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
        Options options;
        options.threshold = q;
        const Result result = quality(points, algorithm, options);
        const std::string where = path.filename().string() + " " + std::string(to_string(algorithm)) +
                                  " q = Q + " + std::to_string(move) + " s";
        ASSERT_TRUE(result.status == Status::ok || result.status == Status::not_full_dimensional)
            << where << ": " << result.message;
        ++queries;
        EXPECT_LE(result.lower_bound, exact.quality + ulps) << where;
        EXPECT_GE(result.upper_bound, exact.quality - ulps) << where;
        if (result.above.has_value()) {
          ++decided;
          if (*result.above) {
            EXPECT_GT(exact.quality + ulps, q) << where;
          } else {
            EXPECT_LE(exact.quality - ulps, q) << where;
          }
        } else {
          EXPECT_LE(std::abs(exact.quality - q), 1e-9 * s) << where << ": undecided";
        }
        // q a tenth of s away from Q is always decided.
        if (std::abs(move) >= 0.1) {
          EXPECT_TRUE(result.above.has_value()) << where;
        }
      }
    }
  }
  EXPECT_GT(files, 100);
  EXPECT_GT(decided, queries / 2);
}

}  // namespace
}  // namespace pqh
