#include "differential.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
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

// One execution in this many gets every check: PQH_FUZZ_EXACT_EVERY, else 16 in libFuzzer builds
// and 1 (everything, always) in replay builds.
std::uint64_t exact_every() {
#ifdef PQH_FUZZ_SAMPLE_EXACT
  constexpr long long kDefault = 16;
#else
  constexpr long long kDefault = 1;
#endif
  static const std::uint64_t every = [] {
    const char* text = std::getenv("PQH_FUZZ_EXACT_EVERY");
    const long long value = text ? std::atoll(text) : kDefault;
    return static_cast<std::uint64_t>(value >= 1 ? value : kDefault);
  }();
  return every;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string bracket(const Result& result) {
  return "[" + number(result.lower_bound) + ", " + number(result.upper_bound) + "]";
}

// A result's own bracket, read as certify() and settle() (core/src/quality.cpp) promise it: it
// proves lower_bound <= Q <= upper_bound, so it is not empty; quality lies in it; force_closure
// needs lower_bound > 0; error_bound covers the bracket's reach from quality; certified means
// error_bound within the decision band.
void check_own_bracket(const Points& points, const char* target, const Result& result, double band) {
  const std::string name(to_string(result.algorithm));
  const double lower = result.lower_bound, upper = result.upper_bound, q = result.quality;
  if (std::isnan(lower) || std::isnan(upper) || !(lower <= upper)) {
    finding(target, name + " proved an empty bracket " + bracket(result), points);
  }
  if (!(lower <= q && q <= upper)) {
    finding(target, name + " quality " + number(q) + " lies outside its bracket " + bracket(result), points);
  }
  if (result.force_closure && !(lower > 0.0)) {
    finding(target, name + " claims force closure on the bracket " + bracket(result), points);
  }
  if (!(result.error_bound >= q - lower && result.error_bound >= upper - q)) {
    finding(target, name + " error_bound " + number(result.error_bound) + " is narrower than its bracket " +
                        bracket(result) + " around " + number(q),
            points);
  }
  if (result.certified && !(result.error_bound <= band)) {
    finding(target, name + " certified with error_bound " + number(result.error_bound) + " above " + number(band),
            points);
  }
}

}  // namespace

double decision_band(const Points& points) {
  return std::max(Options{}.decision_band_factor * points.cwiseAbs().maxCoeff(), std::numeric_limits<double>::denorm_min());
}

std::uint64_t input_hash(const std::uint8_t* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 1099511628211ull;
  return hash;
}

Checks sampled_checks(const std::uint8_t* data, std::size_t size, const Points& points) {
  Checks checks;
  if (points.cols() <= kAlwaysExactPoints || exact_every() == 1) return checks;
  const std::uint64_t hash = input_hash(data, size);
  if (hash % exact_every() == 0) return checks;
  checks.exact = false;
  checks.every_algorithm = false;
  checks.sampled_algorithm = static_cast<std::size_t>((hash / exact_every()) % fuzzed_algorithms().size());
  return checks;
}

void finding(const char* target, const std::string& what, const Points& points) {
  std::fprintf(stderr, "%s finding: %s\n%s", target, what.c_str(), write_qhull(points, "finding").c_str());
  std::fflush(stderr);
  __builtin_trap();
}

bool quality_overflows(const Points& points) {
  const oracle::ExactResult exact = oracle::exact_quality(points);
  return (exact.status == Status::ok || exact.status == Status::not_full_dimensional) && std::isinf(exact.quality);
}

void check_against_oracle(const Points& points, const char* target, const Checks& checks) {
  const bool exact_check = checks.exact;
  const bool valid = validate_points(points).is_ok();
  if (!valid) {
    for (Algorithm algorithm : fuzzed_algorithms()) {
      const Result result = quality(points, algorithm);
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
  const double s = points.cwiseAbs().maxCoeff();
  const double tolerance = 1e-9 * s;
  const double band = decision_band(points);
  const Result* first = nullptr;
  std::vector<Result> results;
  results.reserve(fuzzed_algorithms().size());
  double highest_lower = -std::numeric_limits<double>::infinity();
  double lowest_upper = std::numeric_limits<double>::infinity();
  const Result* highest_lower_of = nullptr;
  const Result* lowest_upper_of = nullptr;
  for (Algorithm algorithm : fuzzed_algorithms()) {
    const bool sampled = checks.every_algorithm || results.size() == checks.sampled_algorithm;
    Options options;
    options.keep_hull = sampled;  // check_hull() reads it
    results.push_back(quality(points, algorithm, options));
    const Result& result = results.back();
    const std::string name(to_string(algorithm));
    if (result.status == Status::numerical_failure && quality_overflows(points)) continue;
    if (result.status != Status::ok && result.status != Status::not_full_dimensional) {
      finding(target, name + " returned " + std::string(to_string(result.status)) + ": " + result.message, points);
    }
    check_own_bracket(points, target, result, band);
    if (result.lower_bound > highest_lower) highest_lower = result.lower_bound, highest_lower_of = &result;
    if (result.upper_bound < lowest_upper) lowest_upper = result.upper_bound, lowest_upper_of = &result;
    if (highest_lower_of && lowest_upper_of && highest_lower > lowest_upper) {
      finding(target, "the proved brackets do not meet: " + std::string(to_string(highest_lower_of->algorithm)) + " " +
                          bracket(*highest_lower_of) + ", " + std::string(to_string(lowest_upper_of->algorithm)) + " " +
                          bracket(*lowest_upper_of),
              points);
    }
    if (exact_check) {
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      if (!agreement.agree) {
        finding(target, name + " disagrees with the oracle: " + std::string(oracle::to_string(agreement.findings[0].failure)) +
                            ": " + agreement.findings[0].message,
                points);
      }
    }
    if (sampled) {
      const oracle::Verdict verdict = oracle::verify(points, result);
      if (!verdict.ok) {
        finding(target, name + " certificate fails: " + std::string(oracle::to_string(verdict.findings[0].failure)) +
                            ": " + verdict.findings[0].message,
                points);
      }
      // Both brackets hold the exact Q (each rounded outward), so they meet.
      if (verdict.lower_bound > result.upper_bound || result.lower_bound > verdict.upper_bound) {
        finding(target, name + " bracket " + bracket(result) + " misses the one verify() proves exactly [" +
                            number(verdict.lower_bound) + ", " + number(verdict.upper_bound) + "] (" +
                            verdict.certificate + ")",
                points);
      }
      // A flat set has no d-dimensional hull to check, and pqh-fast's outside path builds none.
      const bool hull_free = result.algorithm == Algorithm::pqh_fast && result.stats.hyperplanes_created == 0;
      if (result.status == Status::ok && !hull_free) {
        const HullCheck hull = check_hull(points, result, options);
        if (!hull.ok()) finding(target, name + " check_hull: " + hull.summary(), points);
      }
    }
    // The answers agree within 1e-9 s. Their decisions are not compared: DESIGN.md asks a
    // decision to match the exact sign only where |Q| > 1e-9 s, and within that band two proved
    // answers may decide either way. Beyond it, a decision against another result's bracket puts
    // the two answers more than 1e-9 s apart; each answer's own sign is judged by its bracket,
    // verify() and, where sampled, the exact Q.
    if (!first) {
      first = &result;
    } else if (!(std::abs(result.quality - first->quality) <= tolerance)) {
      finding(target, name + " and " + std::string(to_string(first->algorithm)) + " disagree: " +
                          number(result.quality) + " vs " + number(first->quality),
              points);
    }
  }
}

}  // namespace pqh::fuzz
