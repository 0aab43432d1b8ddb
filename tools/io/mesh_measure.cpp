// What a closed mesh measures: volume, area and centre of mass by the divergence theorem, and the
// same scaled.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "mesh_detail.h"

namespace pqh::io {
namespace detail {

// Volume and centre of mass by the divergence theorem: signed tetrahedra from a reference point
// inside the bounding box (which keeps the determinants' terms small), summed face by face.
Outcome measure(Mesh& mesh) {
  const Eigen::Vector3d low = mesh.vertices.rowwise().minCoeff();
  const Eigen::Vector3d high = mesh.vertices.rowwise().maxCoeff();
  const Eigen::Vector3d reference = 0.5 * (low + high);
  double six_volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t)) - reference;
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t)) - reference;
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t)) - reference;
    const double determinant = a.dot(b.cross(c));
    six_volume += determinant;
    moment += determinant * (a + b + c);  // tetrahedron (0, a, b, c): centroid (a + b + c) / 4
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  // Each determinant carries a rounding error below 8 u r^3 (r: the largest distance from the
  // reference), so a sum below that times the face count cannot be told from zero.
  const double radius = (mesh.vertices.colwise() - reference).colwise().norm().maxCoeff();
  const double floor = 8.0 * std::numeric_limits<double>::epsilon() * static_cast<double>(mesh.triangles.cols()) *
                       radius * radius * radius;
  if (!(std::abs(six_volume) > floor)) {
    return Outcome::invalid("zero volume: the closed surface encloses no solid (6 V = " + number(six_volume) + ")");
  }
  if (six_volume < 0.0) {
    mesh.triangles.row(1).swap(mesh.triangles.row(2));
    six_volume = -six_volume;
    moment = -moment;
    mesh.notes.push_back("faces pointed inward; reversed them to face outward");
  }
  mesh.volume = six_volume / 6.0;
  mesh.centre_of_mass = reference + moment / (4.0 * six_volume);
  mesh.area = area;
  return Outcome::success();
}

}  // namespace detail

void scale_mesh(Mesh& mesh, double factor) {
  mesh.vertices *= factor;
  mesh.centre_of_mass *= factor;
  mesh.area *= factor * factor;
  mesh.volume *= factor * factor * factor;
}

}  // namespace pqh::io
