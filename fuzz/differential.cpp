#include "differential.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pqh/check_hull.h"
#include "pqh/oracle.h"

namespace pqh::fuzz {

const std::vector<Algorithm>& fuzzed_algorithms() {
  static const std::vector<Algorithm> algorithms = {Algorithm::quickhull, Algorithm::pqh, Algorithm::pqh_heap,
                                                      Algorithm::pqh_fast};
  return algorithms;
}

namespace {

// One execution in this many runs the exact oracle (libFuzzer builds; replay builds check all).
std::uint64_t exact_every() {
#ifdef PQH_FUZZ_SAMPLE_EXACT
  static const std::uint64_t every = [] {
    const char* text = std::getenv("PQH_FUZZ_EXACT_EVERY");
    const long long value = text ? std::atoll(text) : 16;
    return value >= 1 ? static_cast<std::uint64_t>(value) : std::uint64_t{16};
  }();
  return every;
#else
  return 1;
#endif
}

}  // namespace

Checks sampled_checks(const std::uint8_t* data, std::size_t size, const Points& points) {
  Checks checks;
  if (points.cols() <= kAlwaysExactPoints || exact_every() == 1) return checks;
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bit
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 1099511628211ull;
  if (hash % exact_every() == 0) return checks;
  checks.exact = false;
  checks.all_hulls = false;
  checks.hull_algorithm = static_cast<std::size_t>((hash / exact_every()) % fuzzed_algorithms().size());
  return checks;
}

void finding(const char* target, const std::string& what, const Points& points) {
  std::fprintf(stderr, "%s finding: %s\n%s", target, what.c_str(), write_qhull(points, "finding").c_str());
  std::fflush(stderr);
  __builtin_trap();
}

void check_against_oracle(const Points& points, const char* target, const Checks& checks) {
  const bool exact_check = checks.exact;
  const bool valid = validate_points(points).is_ok();
  Options options;
  options.keep_hull = true;
  if (!valid) {
    for (Algorithm algorithm : fuzzed_algorithms()) {
      const Result result = quality(points, algorithm, options);
      if (result.status != Status::invalid_input) {
        finding(target, std::string(to_string(algorithm)) + " accepted invalid points", points);
      }
    }
    return;
  }
  oracle::ExactResult exact;
  if (exact_check) {
    exact = oracle::exact_quality(points);
    if (exact.status != Status::ok && exact.status != Status::not_full_dimensional) {
      finding(target, "oracle failed: " + std::string(to_string(exact.status)) + " " + exact.message, points);
    }
  }
  const double tolerance = 1e-9 * points.cwiseAbs().maxCoeff();
  const Result* first = nullptr;
  std::vector<Result> results;
  results.reserve(fuzzed_algorithms().size());
  for (Algorithm algorithm : fuzzed_algorithms()) {
    results.push_back(quality(points, algorithm, options));
    const Result& result = results.back();
    const std::string name(to_string(algorithm));
    if (result.status != Status::ok && result.status != Status::not_full_dimensional) {
      finding(target, name + " returned " + std::string(to_string(result.status)) + ": " + result.message, points);
    }
    if (exact_check) {
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      if (!agreement.agree) {
        finding(target, name + " disagrees with the oracle: " + std::string(oracle::to_string(agreement.findings[0].failure)) +
                            ": " + agreement.findings[0].message,
                points);
      }
    }
    const oracle::Verdict verdict = oracle::verify(points, result);
    if (!verdict.ok) {
      finding(target, name + " certificate fails: " + std::string(oracle::to_string(verdict.findings[0].failure)) +
                          ": " + verdict.findings[0].message,
              points);
    }
    // A flat set has no d-dimensional hull to check, and pqh-fast's outside path builds none.
    const bool hull_free = result.algorithm == Algorithm::pqh_fast && result.stats.hyperplanes_created == 0;
    const bool hull_sampled = checks.all_hulls || results.size() - 1 == checks.hull_algorithm;
    if (result.status == Status::ok && !hull_free && hull_sampled) {
      const HullCheck hull = check_hull(points, result, options);
      if (!hull.ok()) finding(target, name + " check_hull: " + hull.summary(), points);
    }
    if (!first) {
      first = &result;
    } else if (result.force_closure != first->force_closure ||
               std::abs(result.quality - first->quality) > tolerance) {
      finding(target, name + " and " + std::string(to_string(first->algorithm)) + " disagree: " +
                          std::to_string(result.quality) + " vs " + std::to_string(first->quality),
              points);
    }
  }
}

}  // namespace pqh::fuzz
