#include "grasp_json.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

namespace pqh::io {
namespace {

using nlohmann::json;

// Reads a 3-vector of finite numbers at `where`.
bool read_vector3(const json& value, const std::string& where, Eigen::Vector3d& out, Outcome& outcome) {
  if (!value.is_array() || value.size() != 3) {
    outcome = Outcome::invalid(where + ": expected an array of 3 numbers");
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) {
      outcome = Outcome::invalid(where + "[" + std::to_string(i) + "]: not a number");
      return false;
    }
    out[i] = value[i].get<double>();
    if (!std::isfinite(out[i])) {
      outcome = Outcome::invalid(where + "[" + std::to_string(i) + "]: not finite");
      return false;
    }
  }
  return true;
}

bool read_number(const json& document, const char* key, double& out, Outcome& outcome) {
  if (!document.contains(key)) return true;
  const json& value = document[key];
  if (!value.is_number()) {
    outcome = Outcome::invalid(std::string(key) + ": not a number");
    return false;
  }
  out = value.get<double>();
  return true;
}

}  // namespace

bool looks_like_json(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '{';
}

GraspFile parse_grasp_json(std::string_view text) {
  GraspFile file;
  // nlohmann's parser keeps its own stack and (since 3.10) destroys values iteratively, so deep
  // nesting cannot exhaust the call stack; parse errors come back as a discarded value.
  json document = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) {
    file.outcome = Outcome::invalid("grasp JSON: not valid JSON");
    return file;
  }
  if (!document.is_object()) {
    file.outcome = Outcome::invalid("grasp JSON: the top level must be an object");
    return file;
  }
  static const std::set<std::string> known = {"contacts", "friction", "edges", "model",
                                              "torque_scale", "wrench_set", "torsion", "scale"};
  for (const auto& item : document.items()) {
    if (!known.count(item.key())) {
      file.outcome = Outcome::invalid("grasp JSON: unknown field '" + item.key() + "'");
      return file;
    }
  }
  // "scale" says which units a mesh grasp's lengths are in (pqh grasp --mesh); it is not used.
  if (document.contains("scale") && !document["scale"].is_string()) {
    file.outcome = Outcome::invalid("scale: expected a string such as \"as in the file\"");
    return file;
  }
  Grasp& grasp = file.grasp;
  if (!document.contains("contacts") || !document["contacts"].is_array()) {
    file.outcome = Outcome::invalid("contacts: expected an array of contacts");
    return file;
  }
  const json& contacts = document["contacts"];
  if (contacts.size() > static_cast<std::size_t>(WrenchLimits{}.max_contacts)) {
    file.outcome = Outcome::invalid("contacts: " + std::to_string(contacts.size()) +
                                    " contacts exceed the limit of " +
                                    std::to_string(WrenchLimits{}.max_contacts));
    return file;
  }
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string where = "contacts[" + std::to_string(i) + "]";
    const json& c = contacts[i];
    if (!c.is_object() || !c.contains("position") || !c.contains("normal") || c.size() != 2) {
      file.outcome = Outcome::invalid(where + ": expected {\"position\":[x,y,z],\"normal\":[x,y,z]}");
      return file;
    }
    Contact contact;
    if (!read_vector3(c["position"], where + ".position", contact.position, file.outcome)) return file;
    if (!read_vector3(c["normal"], where + ".normal", contact.normal, file.outcome)) return file;
    grasp.contacts.push_back(contact);
  }
  if (!read_number(document, "friction", grasp.friction, file.outcome)) return file;
  if (!read_number(document, "torque_scale", grasp.torque_scale, file.outcome)) return file;
  if (!read_number(document, "torsion", grasp.torsion, file.outcome)) return file;
  if (document.contains("edges")) {
    const json& edges = document["edges"];
    if (!edges.is_number_integer() || edges.get<std::int64_t>() < -(1 << 30) ||
        edges.get<std::int64_t>() > (1 << 30)) {
      file.outcome = Outcome::invalid("edges: expected an integer");
      return file;
    }
    grasp.edges = static_cast<int>(edges.get<std::int64_t>());
  }
  if (document.contains("model")) {
    const json& model = document["model"];
    const std::string name = model.is_string() ? model.get<std::string>() : "";
    if (name == "hard") grasp.model = ContactModel::hard;
    else if (name == "frictionless") grasp.model = ContactModel::frictionless;
    else if (name == "soft") grasp.model = ContactModel::soft;
    else {
      file.outcome = Outcome::invalid("model: expected \"hard\", \"frictionless\" or \"soft\"");
      return file;
    }
  }
  if (document.contains("wrench_set")) {
    const json& set = document["wrench_set"];
    const std::string name = set.is_string() ? set.get<std::string>() : "";
    if (name == "union") grasp.wrench_set = WrenchSet::union_of_edges;
    else if (name == "minkowski") grasp.wrench_set = WrenchSet::minkowski;
    else {
      file.outcome = Outcome::invalid("wrench_set: expected \"union\" or \"minkowski\"");
      return file;
    }
  }
  file.outcome = validate_grasp(grasp);
  return file;
}

std::string write_grasp_json(const Grasp& grasp) {
  json document;
  document["contacts"] = json::array();
  for (const Contact& c : grasp.contacts) {
    document["contacts"].push_back({{"position", {c.position.x(), c.position.y(), c.position.z()}},
                                    {"normal", {c.normal.x(), c.normal.y(), c.normal.z()}}});
  }
  document["friction"] = grasp.friction;
  document["edges"] = grasp.edges;
  document["model"] = grasp.model == ContactModel::hard           ? "hard"
                      : grasp.model == ContactModel::frictionless ? "frictionless"
                                                                  : "soft";
  document["torsion"] = grasp.torsion;
  document["torque_scale"] = grasp.torque_scale;
  document["wrench_set"] = grasp.wrench_set == WrenchSet::minkowski ? "minkowski" : "union";
  return document.dump(2) + "\n";
}

}  // namespace pqh::io
