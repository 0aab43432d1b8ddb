#pragma once
/// @file status.h
/// Statuses every entry point of pqh returns instead of throwing or aborting on input.

#include <string>
#include <string_view>

namespace pqh {

/// The outcome of a call into the core (DESIGN.md, "Statuses, not crashes").
enum class Status {
  ok,                    ///< the result is valid
  invalid_input,         ///< NaN, Inf, too few points, dimension out of range, malformed text, ...
  not_full_dimensional,  ///< the points span an affine flat of rank < d; quality is still defined
  iteration_limit,       ///< a documented safety cap was hit: a bug, reported by the gate
  numerical_failure,     ///< the floating-point computation could not be completed reliably
};

/// The DESIGN.md spelling of a status, e.g. "invalid_input".
std::string_view to_string(Status status);

/// A status with a human-readable message naming the offending item (empty when ok).
struct Outcome {
  Status status{Status::ok};
  std::string message;

  [[nodiscard]] bool is_ok() const { return status == Status::ok; }
  static Outcome success() { return {}; }
  static Outcome invalid(std::string message) { return {Status::invalid_input, std::move(message)}; }
};

}  // namespace pqh
