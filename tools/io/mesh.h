#pragma once
// Closed triangle meshes from OFF, OBJ, STL (ASCII and binary) and PLY files, for grasps on real
// objects (DESIGN.md, "Files and the command line"). CGAL reads and checks them inside
// mesh_read.cpp and mesh_surface.cpp; this header is CGAL-free. A file is refused with one line
// naming the problem when it is empty, damaged, open, non-manifold, several bodies,
// self-intersecting or of zero volume.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "pqh/status.h"

namespace pqh::io {

enum class MeshFormat { off, obj, stl, ply };

/// "off", "obj", "stl" or "ply".
std::string_view to_string(MeshFormat format);

/// The format named by a path's extension, in any letter case (".STL" is STL).
/// @return false for any other extension.
bool mesh_format_of(std::string_view path, MeshFormat& format);

/// Bounds on the work a file may ask for, checked before anything is allocated for it, so that a
/// hostile header or count cannot make the reader allocate without bound or run for long.
struct MeshLimits {
  /// 256 MiB: a binary STL of 5 million triangles.
  std::int64_t max_bytes{std::int64_t{1} << 28};
  /// Vertices and faces the file may hold; each is also bounded by half the file's size, since no
  /// supported format stores a vertex or a face in fewer than two bytes.
  std::int64_t max_vertices{std::int64_t{1} << 23};
  std::int64_t max_faces{std::int64_t{1} << 23};
  /// A polygon with more corners than this is not a face of an object mesh (and finding the
  /// corner to fan it from costs up to corners^2).
  std::int64_t max_face_vertices{256};
  /// Pairs of triangles whose bounding boxes overlap, each of which the self-intersection test
  /// examines: a real mesh has a few per triangle, a hostile fan of thin triangles has n^2 / 2.
  std::int64_t max_overlapping_pairs{std::int64_t{1} << 26};
};

/// A closed, oriented, 2-manifold triangle mesh bounding one solid.
struct Mesh {
  Eigen::Matrix3Xd vertices;   ///< the vertices the faces use, in the file's units
  Eigen::Matrix3Xi triangles;  ///< vertex indices, counter-clockwise seen from outside
  double volume{0.0};          ///< > 0
  double area{0.0};
  Eigen::Vector3d centre_of_mass{Eigen::Vector3d::Zero()};  ///< of the solid, uniform density
  /// What the reader changed on the way, for stderr: e.g. faces reoriented to face outward.
  std::vector<std::string> notes;
};

struct MeshFile {
  Outcome outcome;
  Mesh mesh;
};

/// Reads a mesh from the bytes of a file of the given format; never throws. Exact duplicate
/// vertices are merged (STL stores each triangle's corners separately), and so are vertices within
/// 2^-20 of the largest coordinate (a note says how many); unused vertices are dropped, polygons
/// fanned into triangles, and the faces oriented consistently and outward (a note says so).
/// @return invalid_input with a one-line reason for an empty, damaged, non-manifold, open,
/// several-body, self-intersecting or zero-volume mesh, NaN/Inf coordinates, bad indices, or a
/// file beyond the limits.
MeshFile read_mesh(std::string_view bytes, MeshFormat format, const MeshLimits& limits = {});

/// Reads the file at `path` (the format from its extension) with read_mesh(); never throws.
/// The message does not repeat the path.
MeshFile read_mesh_file(const std::string& path, const MeshLimits& limits = {});

/// Multiplies every coordinate by `factor` (> 0), with volume, area and centre to match.
void scale_mesh(Mesh& mesh, double factor);

}  // namespace pqh::io
