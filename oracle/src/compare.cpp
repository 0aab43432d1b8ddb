// compare(): DESIGN.md's agreement rule between a core result and exact_quality() of the same
// points: |quality - exact| <= 1e-9 s, the decision matching the exact sign beyond that, and the
// measured error within the core's own error_bound.
#include <cmath>
#include <cstdio>
#include <limits>

#include "exact_number.h"
#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// Whether the exact quality, sign * sqrt(squared), is at least (at_least) or at most the double b.
bool exact_beyond(int sign, const mpq_class& squared, double b, bool at_least) {
  if (std::isinf(b)) return at_least ? b < 0 : b > 0;
  const mpq_class b_squared = detail::to_rational(b) * detail::to_rational(b);
  if (at_least) {  // sign sqrt(r) >= b
    if (sign > 0) return b <= 0 || squared >= b_squared;
    if (sign == 0) return b <= 0;
    return b < 0 && squared <= b_squared;
  }
  if (sign > 0) return b > 0 && squared <= b_squared;  // sign sqrt(r) <= b
  if (sign == 0) return b >= 0;
  return b >= 0 || squared >= b_squared;
}

}  // namespace

Agreement compare(const Points& points, const Result& claim, const ExactResult& exact, const VerifyOptions& options) {
  Agreement agreement;
  auto fail = [&](Failure failure, std::string message) {
    agreement.agree = false;
    agreement.findings.push_back({failure, std::move(message)});
  };
  const bool claim_invalid = claim.status == Status::invalid_input;
  const bool exact_invalid = exact.status == Status::invalid_input;
  if (claim_invalid || exact_invalid) {
    if (claim_invalid != exact_invalid) {
      fail(Failure::status_mismatch, std::string("core ") + std::string(to_string(claim.status)) + ", oracle " +
                                         std::string(to_string(exact.status)) + ": " +
                                         (claim_invalid ? claim.message : exact.message));
    }
    return agreement;
  }
  if (exact.status != Status::ok && exact.status != Status::not_full_dimensional) {
    fail(Failure::status_mismatch, "oracle failed: " + exact.message);
    return agreement;
  }
  if (claim.status == Status::iteration_limit || claim.status == Status::numerical_failure) {
    fail(Failure::core_failed, std::string(to_string(claim.status)) + ": " + claim.message);
    return agreement;
  }
  agreement.scale = points.size() == 0 ? 0.0 : points.cwiseAbs().maxCoeff();
  agreement.tolerance = options.agreement_factor * agreement.scale;
  // At s < 5e-315 that product is 0, while no double answer can be closer than a subnormal
  // spacing to an exact value that is not a double (quality_diff: s ~ 1e-319, the answer one
  // spacing, 4.9e-324, from the exact one; corpus/quality_diff/regression-subnormal-agreement.bin).
  // The rule keeps one spacing, the resolution of the answer's own type, as the core's bound does.
  if (agreement.scale > 0.0) agreement.tolerance = std::max(agreement.tolerance, std::numeric_limits<double>::denorm_min());
  try {
    const mpq_class squared(exact.squared_distance);
    agreement.error = exact.sign == 0 ? std::fabs(claim.quality)
                                      : detail::distance_to_sqrt(exact.sign * claim.quality, squared);
    if (!std::isfinite(claim.quality)) agreement.error = std::numeric_limits<double>::infinity();
    const std::string text = "quality " + number(claim.quality) + " vs exact " + number(exact.quality) +
                             ": error " + number(agreement.error);
    if (!(agreement.error <= agreement.tolerance)) {
      fail(Failure::quality_mismatch, text + " > tolerance " + number(agreement.tolerance));
    }
    const mpq_class tolerance = detail::to_rational(agreement.tolerance);
    if (claim.force_closure != (exact.sign > 0) && squared > tolerance * tolerance) {
      fail(Failure::decision_mismatch, std::string("force_closure ") + (claim.force_closure ? "true" : "false") +
                                           " but the exact quality is " + number(exact.quality));
    }
    if (!(agreement.error <= claim.error_bound)) {
      fail(Failure::bound_exceeded, text + " > error_bound " + number(claim.error_bound));
    }
    if (std::isnan(claim.lower_bound) || std::isnan(claim.upper_bound) ||
        !exact_beyond(exact.sign, squared, claim.lower_bound, true) ||
        !exact_beyond(exact.sign, squared, claim.upper_bound, false)) {
      fail(Failure::bracket_excludes_exact, "exact " + number(exact.quality) + " outside the proved bracket [" +
                                                number(claim.lower_bound) + ", " + number(claim.upper_bound) + "]");
    }
  } catch (const std::exception& error) {
    fail(Failure::status_mismatch, std::string("oracle: internal error: ") + error.what());
  }
  return agreement;
}

}  // namespace pqh::oracle
