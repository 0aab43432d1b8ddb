#pragma once
// What the regression tests share: a corpus file's points, the oracle's findings as text, the
// check that every algorithm is exact and certified on a set, that every hull is valid, that the
// partial hull's inscribed-ball bound never falls, and that Wolfe's certificate is sharp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../ball_bound.h"
#include "codec.h"
#include "pqh/check_hull.h"
#include "pqh/min_norm.h"
#include "pqh/oracle.h"
#include "pqh/points.h"
#include "pqh/quality.h"

namespace pqh {

inline std::string read_file(const std::string& relative) {
  std::ifstream in(std::string(PQH_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline Points decoded(const std::string& relative) {
  const std::string bytes = read_file(relative);
  return fuzz::decode_points(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

// A grasp_diff file's wrenches, as the fuzz target builds them.
inline Points grasp_wrenches(const std::string& relative) {
  const std::string bytes = read_file(relative);
  const fuzz::GraspInput input = fuzz::decode_grasp(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return input.usable && input.wrenches.outcome.is_ok() ? input.wrenches.wrenches : Points(6, 0);
}

inline std::string failures(const std::vector<oracle::Finding>& findings) {
  std::string text;
  for (const oracle::Finding& finding : findings) text += std::string(to_string(finding.failure)) + ": " + finding.message + "\n";
  return text;
}

// Every algorithm agrees with the exact oracle (DESIGN.md's rule), is certified, and its proved
// bracket holds the exact quality (compare()), and it passes verify().
inline void expect_exact_and_certified(const Points& points, const oracle::ExactResult& exact,
                                       const Options& options = {}) {
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    const Result result = quality(points, algorithm, options);
    ASSERT_EQ(result.status == Status::ok || result.status == Status::not_full_dimensional, true)
        << to_string(algorithm) << ": " << result.message;
    EXPECT_LE(std::abs(result.quality - exact.quality), result.error_bound) << to_string(algorithm);
    EXPECT_TRUE(result.certified) << to_string(algorithm) << ": proved [" << result.lower_bound << ", "
                                  << result.upper_bound << "] around " << result.quality;
    const oracle::Agreement agreement = oracle::compare(points, result, exact);
    EXPECT_TRUE(agreement.agree) << to_string(algorithm) << "\n" << failures(agreement.findings);
    const oracle::Verdict verdict = oracle::verify(points, result);
    EXPECT_TRUE(verdict.ok) << to_string(algorithm) << "\n" << failures(verdict.findings);
  }
}

// Every hull-building algorithm's hull passes check_hull() with `check`.
inline void expect_hulls_pass(const std::string& file, const Points& points, const CheckHullOptions& check = {},
                              const Options& base = {}) {
  Options options = base;
  options.keep_hull = true;
  for (const Algorithm algorithm : {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap}) {
    const Result result = quality(points, algorithm, options);
    ASSERT_EQ(result.status, Status::ok) << file << " " << to_string(algorithm) << ": " << result.message;
    const HullCheck outcome = check_hull(points, result, options, check);
    EXPECT_TRUE(outcome.ok()) << file << " " << to_string(algorithm) << ": " << outcome.summary();
  }
}

// Every hull-building algorithm's hull passes check_hull(), and every algorithm is exact and
// certified.
inline void expect_valid_hulls(const std::string& file) {
  const Points points = decoded(file);
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok) << file;
  expect_hulls_pass(file, points);
  expect_exact_and_certified(points, exact);
}

// From the Lemma 1 switch on, the partial hull's inscribed-ball bound never falls by more than the
// answer's error bound in pqh and pqh-heap, and every algorithm is exact and certified.
inline void expect_ball_bound_never_decreases(const std::string& file) {
  const Points points = decoded(file);
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_EQ(exact.status, Status::ok) << file;
  for (const Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap}) {
    BallBound watcher;
    const Result result = quality(points, algorithm, {}, &watcher);
    ASSERT_EQ(result.status, Status::ok) << file << " " << to_string(algorithm);
    ASSERT_FALSE(watcher.bounds.empty()) << file << " " << to_string(algorithm) << ": the premise, a Lemma 1 switch";
    for (std::size_t i = 1; i < watcher.bounds.size(); ++i) {
      EXPECT_GE(watcher.bounds[i], watcher.bounds[i - 1] - result.error_bound)
          << file << " " << to_string(algorithm) << " step " << i;
    }
  }
  expect_exact_and_certified(points, exact);
}

// Wolfe's certificate on a file is narrower than `width` (times s), and every algorithm is exact
// and certified.
inline void expect_sharp_wolfe(const std::string& file, double width, const std::string& before) {
  const Points points = decoded(file);
  const double s = points.cwiseAbs().maxCoeff();
  const MinNormResult wolfe = min_norm_point(points);
  ASSERT_EQ(wolfe.status, Status::ok) << file;
  EXPECT_LT(wolfe.error_bound, width * s) << file << ": " << before;
  const oracle::ExactResult exact = oracle::exact_quality(points);
  ASSERT_TRUE(exact.status == Status::ok || exact.status == Status::not_full_dimensional) << file;
  expect_exact_and_certified(points, exact);
}

}  // namespace pqh
