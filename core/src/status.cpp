#include "pqh/status.h"

namespace pqh {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::ok: return "ok";
    case Status::invalid_input: return "invalid_input";
    case Status::not_full_dimensional: return "not_full_dimensional";
    case Status::iteration_limit: return "iteration_limit";
    case Status::numerical_failure: return "numerical_failure";
  }
  return "unknown";
}

}  // namespace pqh
