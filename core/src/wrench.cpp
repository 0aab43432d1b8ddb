#include "pqh/wrench.h"

#include <cmath>
#include <numbers>
#include <string>

namespace pqh {
namespace {

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string contact_field(std::size_t i, const char* field) {
  return "contacts[" + std::to_string(i) + "]." + field;
}

// Wrenches per contact under each model.
std::int64_t wrenches_per_contact(const Grasp& grasp) {
  switch (grasp.model) {
    case ContactModel::frictionless: return 1;
    case ContactModel::hard: return grasp.edges;
    case ContactModel::soft: return 2 * static_cast<std::int64_t>(grasp.edges);
  }
  return grasp.edges;
}

// The wrenches one contact contributes, 6 x m, torque already divided by the torque scale.
Eigen::Matrix<double, 6, Eigen::Dynamic> contact_wrenches(const Grasp& grasp, const Contact& contact) {
  const Eigen::Vector3d n = contact.normal.stableNormalized();
  const double inverse_scale = 1.0 / grasp.torque_scale;
  const std::int64_t m = wrenches_per_contact(grasp);
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, m);
  if (grasp.model == ContactModel::frictionless) {
    w.col(0).head<3>() = n;
    w.col(0).tail<3>() = contact.position.cross(n) * inverse_scale;
    return w;
  }
  const Eigen::Matrix3Xd edges = cone_edges(n, grasp.friction, grasp.edges);
  for (int j = 0; j < grasp.edges; ++j) {
    const Eigen::Vector3d f = edges.col(j);
    const Eigen::Vector3d torque = contact.position.cross(f);
    if (grasp.model == ContactModel::hard) {
      w.col(j).head<3>() = f;
      w.col(j).tail<3>() = torque * inverse_scale;
    } else {
      // Soft finger: the normal force n.f = 1 allows a torsional moment up to torsion * 1 about n.
      const Eigen::Vector3d twist = grasp.torsion * n;
      w.col(2 * j).head<3>() = f;
      w.col(2 * j).tail<3>() = (torque + twist) * inverse_scale;
      w.col(2 * j + 1).head<3>() = f;
      w.col(2 * j + 1).tail<3>() = (torque - twist) * inverse_scale;
    }
  }
  return w;
}

}  // namespace

void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& o, Eigen::Vector3d& t) {
  // Duff et al. 2017, Listing 3: continuous except on the plane z = 0's sign flip, where copysign
  // keeps both branches exact; no division by a small number for any unit n.
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  o = Eigen::Vector3d(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  t = Eigen::Vector3d(b, sign + n.y() * n.y() * a, -n.y());
}

Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d& n, double mu, int k) {
  Eigen::Vector3d o;
  Eigen::Vector3d t;
  tangent_basis(n, o, t);
  Eigen::Matrix3Xd edges(3, k);
  for (int j = 0; j < k; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / k;
    edges.col(j) = n + mu * (std::cos(theta) * o + std::sin(theta) * t);
  }
  return edges;
}

Outcome validate_grasp(const Grasp& grasp, const WrenchLimits& limits) {
  if (grasp.contacts.empty()) return Outcome::invalid("contacts: a grasp needs at least one contact");
  if (grasp.contacts.size() > static_cast<std::size_t>(limits.max_contacts)) {
    return Outcome::invalid("contacts: " + std::to_string(grasp.contacts.size()) +
                            " contacts exceed the limit of " + std::to_string(limits.max_contacts));
  }
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Contact& c = grasp.contacts[i];
    if (!finite3(c.position)) return Outcome::invalid(contact_field(i, "position") + ": not finite");
    if (!finite3(c.normal)) return Outcome::invalid(contact_field(i, "normal") + ": not finite");
    const double norm = c.normal.stableNorm();  // no underflow for tiny normals
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      return Outcome::invalid(contact_field(i, "normal") + ": zero normal");
    }
  }
  if (!std::isfinite(grasp.friction) || grasp.friction < 0.0) {
    return Outcome::invalid("friction: mu must be finite and >= 0");
  }
  if (grasp.model != ContactModel::frictionless) {
    if (grasp.edges < 3) return Outcome::invalid("edges: k must be >= 3");
    if (grasp.edges > limits.max_edges) {
      return Outcome::invalid("edges: k = " + std::to_string(grasp.edges) + " exceeds the limit of " +
                              std::to_string(limits.max_edges));
    }
  }
  if (!std::isfinite(grasp.torsion) || grasp.torsion < 0.0) {
    return Outcome::invalid("torsion: must be finite and >= 0");
  }
  if (!std::isfinite(grasp.torque_scale) || !(grasp.torque_scale > 0.0)) {
    return Outcome::invalid("torque_scale: must be finite and > 0");
  }
  if (grasp.wrench_set == WrenchSet::minkowski) {
    // (wrenches per contact)^n, computed without overflow.
    const std::int64_t per_contact = wrenches_per_contact(grasp);
    std::int64_t total = 1;
    for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
      if (total > limits.max_minkowski_points / per_contact) {
        return Outcome::invalid("wrench_set: minkowski needs " + std::to_string(per_contact) + "^" +
                                std::to_string(grasp.contacts.size()) +
                                " points, more than the limit of " +
                                std::to_string(limits.max_minkowski_points));
      }
      total *= per_contact;
    }
  }
  return Outcome::success();
}

WrenchResult build_wrenches(const Grasp& grasp, const WrenchLimits& limits) {
  WrenchResult result;
  result.outcome = validate_grasp(grasp, limits);
  if (!result.outcome.is_ok()) return result;

  const std::int64_t m = wrenches_per_contact(grasp);
  const auto contacts = static_cast<std::int64_t>(grasp.contacts.size());
  if (grasp.wrench_set == WrenchSet::union_of_edges) {
    result.wrenches.resize(6, m * contacts);
    for (std::int64_t i = 0; i < contacts; ++i) {
      result.wrenches.middleCols(i * m, m) = contact_wrenches(grasp, grasp.contacts[i]);
    }
  } else {
    std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> per_contact;
    per_contact.reserve(grasp.contacts.size());
    std::int64_t total = 1;
    for (const Contact& c : grasp.contacts) {
      per_contact.push_back(contact_wrenches(grasp, c));
      total *= m;
    }
    result.wrenches.resize(6, total);
    for (std::int64_t index = 0; index < total; ++index) {
      // index = sum_i j_i m^i: contact 0 varies fastest.
      Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
      std::int64_t rest = index;
      for (std::int64_t i = 0; i < contacts; ++i) {
        sum += per_contact[i].col(rest % m);
        rest /= m;
      }
      result.wrenches.col(index) = sum;
    }
  }
  if (!result.wrenches.allFinite()) {
    result.outcome = Outcome::invalid("contacts: a wrench overflows a double (positions too large)");
    result.wrenches.resize(6, 0);
  }
  return result;
}

}  // namespace pqh
