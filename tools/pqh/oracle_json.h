#pragma once
// JSON for the oracle's results, shared by `pqh exact` and `pqh check`: DESIGN.md's keys plus
// details (nlohmann::json writes keys in sorted order).

#include <string>

#include <nlohmann/json.hpp>

#include "pqh/oracle.h"

namespace pqh::cli {

inline nlohmann::json to_json(const oracle::ExactResult& exact) {
  nlohmann::json json;
  json["quality"] = exact.quality;
  json["sign"] = exact.sign;
  json["squared_distance"] = exact.squared_distance;
  json["force_closure"] = exact.force_closure;
  json["seconds"] = exact.seconds.total;
  json["status"] = std::string(to_string(exact.status));
  json["dimension"] = exact.dimension;
  json["points"] = exact.points;
  json["affine_dimension"] = exact.affine_dimension;
  if (!exact.nearest_facet.empty()) json["nearest_facet"] = exact.nearest_facet;
  if (!exact.support.empty()) {
    json["support"] = exact.support;
    json["support_weights"] = exact.support_weights;
  }
  json["hull_facets"] = exact.hull_facets;
  json["exact_facets"] = exact.exact_facets;
  json["orientation_tests"] = exact.orientation_tests;
  json["seconds_hull"] = exact.seconds.hull;
  json["seconds_facets"] = exact.seconds.facets;
  json["seconds_distance"] = exact.seconds.distance;
  if (!exact.message.empty()) json["message"] = exact.message;
  return json;
}

inline nlohmann::json to_json(const std::vector<oracle::Finding>& findings) {
  nlohmann::json list = nlohmann::json::array();
  for (const oracle::Finding& finding : findings) {
    list.push_back({{"failure", std::string(to_string(finding.failure))}, {"message", finding.message}});
  }
  return list;
}

}  // namespace pqh::cli
