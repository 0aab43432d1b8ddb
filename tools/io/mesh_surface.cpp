// The triangle soup as a surface: CGAL's Polygon_mesh_processing orients it and refuses pinched,
// open, several-body and self-intersecting surfaces. A CGAL translation unit.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include "mesh_detail.h"

namespace pqh::io::detail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// True when the bounding boxes of at most `limit` pairs of triangles overlap.
bool overlapping_pairs_within(const SurfaceMesh& mesh, std::int64_t limit) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(mesh.number_of_faces());
  for (const auto face : mesh.faces()) {
    CGAL::Bbox_3 box;
    for (const auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) box += mesh.point(vertex).bbox();
    boxes.emplace_back(box, static_cast<std::size_t>(face));
  }
  struct OverBudget {};
  std::int64_t pairs = 0;
  try {
    CGAL::box_self_intersection_d<CGAL::Sequential_tag>(boxes.begin(), boxes.end(), [&](const Box&, const Box&) {
      if (++pairs > limit) throw OverBudget{};
    });
  } catch (const OverBudget&) {
    return false;
  }
  return true;
}

}  // namespace

Outcome check_surface(Soup& soup, const MeshLimits& limits, Mesh& result) {
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for (const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons)) {
    // Orienting may duplicate a pinched vertex; the copy tells.
    std::vector<Point> oriented = points;
    if (!PMP::orient_polygon_soup(oriented, soup.polygons)) {
      return Outcome::invalid("non-manifold surface: a vertex joins faces that do not form one fan");
    }
    if (oriented.size() != points.size()) return Outcome::invalid("non-manifold surface: a vertex is pinched");
    result.notes.push_back("faces were not consistently oriented; reoriented them consistently");
  }
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
  if (!CGAL::is_closed(mesh)) return Outcome::invalid("open surface: the mesh has border edges");
  auto component = mesh.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
  const std::size_t bodies = PMP::connected_components(mesh, component);
  if (bodies > 1) {
    return Outcome::invalid("several bodies: the file holds " + std::to_string(bodies) + " separate surfaces");
  }

  // Unused vertices are dropped: indices follow the mesh's vertex order.
  std::vector<int> index(mesh.number_of_vertices(), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  for (const auto face : mesh.faces()) {
    Eigen::Vector3i triangle;
    int corner = 0;
    for (const auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) {
      int& id = index[static_cast<std::size_t>(vertex)];
      if (id < 0) {
        id = static_cast<int>(vertices.size());
        const Point& p = mesh.point(vertex);
        vertices.emplace_back(p.x(), p.y(), p.z());
      }
      triangle[corner++] = id;
    }
    triangles.push_back(triangle);
  }
  result.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t v = 0; v < vertices.size(); ++v) result.vertices.col(static_cast<Eigen::Index>(v)) = vertices[v];
  result.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) result.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  // A flat closed surface also intersects itself; its volume names the problem better.
  const Outcome measured = measure(result);
  if (!measured.is_ok()) return measured;
  if (!overlapping_pairs_within(mesh, limits.max_overlapping_pairs)) {
    return Outcome::invalid("too many overlapping triangles for the self-intersection test (more than " +
                            std::to_string(limits.max_overlapping_pairs) + " pairs of bounding boxes)");
  }
  if (PMP::does_self_intersect(mesh)) return Outcome::invalid("the surface intersects itself");
  return Outcome::success();
}

}  // namespace pqh::io::detail
