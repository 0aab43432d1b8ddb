#pragma once
// The true-cone bracket (pqh/cone_bracket.h) on the command line, shared by `pqh grasp
// --cone-bracket` and `pqh quality --cone-bracket`.

#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "pqh/cone_bracket.h"

namespace pqh::cli {

/// The grasp's bracket. @throws InputError, prefixed by `name`, for a grasp the core refuses.
inline ConeBracket checked_cone_bracket(const Grasp& grasp, Algorithm algorithm, const std::string& name) {
  ConeBracket bracket = cone_bracket(grasp, algorithm);
  if (bracket.outcome.status == Status::invalid_input) throw InputError(name + bracket.outcome.message);
  return bracket;
}

/// Ends a bracket whose run hit iteration_limit or numerical_failure: one line on stderr, exit 1.
/// @return the exit code for the bracket.
inline int report_cone_outcome(const ConeBracket& bracket, const std::string& name) {
  if (bracket.outcome.is_ok()) return kExitOk;
  std::cerr << "pqh: " << name << to_string(bracket.outcome.status) << ": " << bracket.outcome.message << '\n';
  return kExitDisagree;
}

/// One pyramid's end of the bracket.
inline nlohmann::json pyramid_json(const Result& result, double friction) {
  return {{"quality", result.quality},         {"lower_bound", result.lower_bound},
          {"upper_bound", result.upper_bound}, {"certified", result.certified},
          {"friction", friction},              {"status", std::string(to_string(result.status))},
          {"seconds", result.stats.seconds}};
}

/// `pqh grasp --cone-bracket`'s line.
inline nlohmann::json to_json(const ConeBracket& bracket, const Grasp& grasp) {
  nlohmann::json json;
  json["true_cone_lower"] = bracket.true_cone_lower;
  json["true_cone_upper"] = bracket.true_cone_upper;
  json["certified"] = bracket.certified;
  json["inscribed"] = pyramid_json(bracket.inscribed, bracket.inscribed_friction);
  json["circumscribed"] = pyramid_json(bracket.circumscribed, bracket.circumscribed_friction);
  json["edges"] = grasp.edges;
  json["friction"] = grasp.friction;
  json["status"] = std::string(to_string(bracket.outcome.status));
  if (!bracket.outcome.is_ok()) json["message"] = bracket.outcome.message;
  return json;
}

}  // namespace pqh::cli
