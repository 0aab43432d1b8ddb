#include "mesh_grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pqh/objects.h"

namespace pqh::io {
namespace {

Eigen::Vector3d corner(const Mesh& mesh, Eigen::Index triangle, int i) {
  return mesh.vertices.col(mesh.triangles(i, triangle));
}

// The inward unit normal: the faces are counter-clockwise seen from outside.
Eigen::Vector3d inward_normal(const Mesh& mesh, Eigen::Index t) {
  const Eigen::Vector3d a = corner(mesh, t, 0);
  return -(corner(mesh, t, 1) - a).cross(corner(mesh, t, 2) - a).normalized();
}

struct SurfacePoint {
  Eigen::Index triangle{0};
  Eigen::Vector3d position;
};

class AreaSampler {
 public:
  explicit AreaSampler(const Mesh& mesh) : mesh_(mesh) {
    cumulative_.reserve(static_cast<std::size_t>(mesh.triangles.cols()));
    double total = 0.0;
    for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
      const Eigen::Vector3d a = corner(mesh, t, 0);
      total += 0.5 * (corner(mesh, t, 1) - a).cross(corner(mesh, t, 2) - a).norm();
      cumulative_.push_back(total);
    }
  }

  // A triangle with probability proportional to its area, then a uniform point in it
  // (Osada et al. 2002: sqrt of the first draw makes the density uniform). Zero-area triangles
  // are never drawn: the first cumulative area above the draw belongs to a triangle of positive area.
  SurfacePoint draw(Random& random) const {
    const double pick = random.uniform() * cumulative_.back();
    const auto found = std::upper_bound(cumulative_.begin(), cumulative_.end(), pick);
    const auto t = static_cast<Eigen::Index>(std::min<std::ptrdiff_t>(found - cumulative_.begin(),
                                                                        static_cast<std::ptrdiff_t>(cumulative_.size()) - 1));
    const double s = std::sqrt(random.uniform());
    const double r = random.uniform();
    SurfacePoint point;
    point.triangle = t;
    point.position = (1.0 - s) * corner(mesh_, t, 0) + s * (1.0 - r) * corner(mesh_, t, 1) + s * r * corner(mesh_, t, 2);
    return point;
  }

 private:
  const Mesh& mesh_;
  std::vector<double> cumulative_;
};

// The last crossing of the ray origin + s direction (s > 0) with the surface, skipping the
// origin's own triangle (Moller & Trumbore 1997). @return false when the ray meets nothing.
bool far_crossing(const Mesh& mesh, const SurfacePoint& origin, const Eigen::Vector3d& direction, SurfacePoint& far) {
  // A crossing closer than this (relative to the mesh's size) is the origin itself, met again on
  // a neighbouring triangle through rounding.
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  const double near = 1e-9 * size;
  double best = -1.0;
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    if (t == origin.triangle) continue;
    const Eigen::Vector3d a = corner(mesh, t, 0);
    const Eigen::Vector3d e1 = corner(mesh, t, 1) - a;
    const Eigen::Vector3d e2 = corner(mesh, t, 2) - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double determinant = e1.dot(p);
    if (determinant == 0.0) continue;  // the ray is parallel to the triangle's plane
    const Eigen::Vector3d offset = origin.position - a;
    const double u = offset.dot(p) / determinant;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = offset.cross(e1);
    const double v = direction.dot(q) / determinant;
    if (v < 0.0 || u + v > 1.0) continue;
    const double s = e2.dot(q) / determinant;
    if (s > near && s > best) {
      best = s;
      far.triangle = t;
      far.position = origin.position + s * direction;
    }
  }
  return best > 0.0;
}

}  // namespace

bool parse_sampler(std::string_view name, ContactSampler& sampler) {
  if (name == "area") sampler = ContactSampler::area;
  else if (name == "antipodal") sampler = ContactSampler::antipodal;
  else return false;
  return true;
}

double default_torque_scale(const Mesh& mesh) {
  return (mesh.vertices.colwise() - mesh.centre_of_mass).colwise().norm().maxCoeff();
}

MeshGrasp sample_mesh_grasp(const Mesh& mesh, const MeshGraspOptions& options) {
  MeshGrasp result;
  Grasp& grasp = result.grasp;
  grasp.edges = options.edges;
  grasp.friction = options.friction;
  grasp.model = options.model;
  grasp.torsion = options.torsion;
  grasp.wrench_set = options.wrench_set;
  grasp.torque_scale = options.torque_scale > 0.0 ? options.torque_scale : default_torque_scale(mesh);
  if (mesh.triangles.cols() == 0) {
    result.outcome = Outcome::invalid("the mesh has no faces");
    return result;
  }
  if (options.contacts < 1 || options.contacts > WrenchLimits{}.max_contacts) {
    result.outcome = Outcome::invalid("contacts: " + std::to_string(options.contacts) + " is outside 1.." +
                                      std::to_string(WrenchLimits{}.max_contacts));
    return result;
  }
  const AreaSampler sampler(mesh);
  Random random(options.seed);
  const auto add = [&](const SurfacePoint& point) {
    Contact contact;
    contact.position = point.position - mesh.centre_of_mass;
    contact.normal = inward_normal(mesh, point.triangle);
    grasp.contacts.push_back(contact);
  };
  if (options.sampler == ContactSampler::area) {
    for (int i = 0; i < options.contacts; ++i) add(sampler.draw(random));
  } else {
    if (options.contacts % 2 != 0) {
      result.outcome = Outcome::invalid("antipodal sampling takes contacts in pairs: " +
                                        std::to_string(options.contacts) + " is odd");
      return result;
    }
    if (!(options.friction >= 0.0) || !std::isfinite(options.friction)) {
      result.outcome = Outcome::invalid("friction: mu must be finite and >= 0");
      return result;
    }
    // Within the cone of half-angle atan(mu): cos(angle) >= 1 / sqrt(1 + mu^2).
    const double cos_cone = 1.0 / std::sqrt(1.0 + options.friction * options.friction);
    for (int pair = 0; pair < options.contacts / 2; ++pair) {
      bool found = false;
      for (int attempt = 0; attempt < options.antipodal_attempts && !found; ++attempt) {
        const SurfacePoint first = sampler.draw(random);
        const Eigen::Vector3d n1 = inward_normal(mesh, first.triangle);
        SurfacePoint second;
        if (!far_crossing(mesh, first, n1, second)) continue;
        const Eigen::Vector3d line = (second.position - first.position).normalized();
        const Eigen::Vector3d n2 = inward_normal(mesh, second.triangle);
        if (n1.dot(line) >= cos_cone && n2.dot(-line) >= cos_cone) {
          add(first);
          add(second);
          found = true;
        }
      }
      if (!found) {
        result.outcome = Outcome::invalid("no antipodal pair found in " + std::to_string(options.antipodal_attempts) +
                                          " attempts at friction " + std::to_string(options.friction));
        return result;
      }
    }
  }
  result.outcome = validate_grasp(grasp);
  return result;
}

}  // namespace pqh::io
