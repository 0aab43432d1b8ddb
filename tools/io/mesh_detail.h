#pragma once
// The stages of read_mesh() (mesh.cpp), one file each, for the mesh reader's own files only. CGAL-free:
// the soup holds plain doubles, and CGAL stays inside mesh_read.cpp and mesh_surface.cpp.
//   mesh_records.cpp  what each format's header and records promise, checked on the bytes before CGAL
//   mesh_read.cpp     CGAL's readers fill bounded containers: the polygon soup      (CGAL)
//   mesh_soup.cpp     the soup's indices, close vertices, edges and fans into triangles
//   mesh_surface.cpp  orientation, closedness, bodies and self-intersection       (CGAL)
//   mesh_measure.cpp  volume, area and centre of mass

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh.h"

namespace pqh::io::detail {

/// Vertices as read (x, y, z) and polygons as vertex indices, before any check of the surface.
struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// A coordinate in messages: 7 significant digits.
std::string number(double value);

// ---- mesh_records.cpp ----
/// The index past blank space and '#' comment lines from i, as CGAL's OFF scanner skips them.
std::size_t skip_blanks_and_comments(std::string_view text, std::size_t i);
/// OFF's keyword ([ST][C][N][4][n]OFF), which may run into the first count as in "OFF8 6 12": the
/// first word past blanks and comments holds it. Sets [start, end) to it (end just past "OFF");
/// @return false when that word holds no "OFF".
bool find_off_keyword(std::string_view text, std::size_t& start, std::size_t& end);
/// OFF's keyword, counts and every record, as CGAL's scanner will read them.
Outcome check_off(std::string_view bytes, const MeshLimits& limits);
/// OBJ's face index 0, which CGAL's reader takes for "the next vertex".
Outcome check_obj(std::string_view bytes);
/// PLY's header: element counts, list count types, coordinate types.
Outcome check_ply(std::string_view bytes);
/// A file of exactly 84 + 50 n bytes, n the count at byte 80, is binary STL.
bool is_binary_stl(std::string_view bytes);

// ---- mesh_read.cpp ----
/// CGAL's reader for the format, into containers bounded by the limits; never throws TooMany.
Outcome read_soup(std::string_view bytes, MeshFormat format, const MeshLimits& limits, Soup& soup);

// ---- mesh_soup.cpp ----
/// Refuses an empty soup, NaN/Inf, bad indices, short or degenerate faces, open or non-manifold
/// edges; merges close vertices and fans polygons into triangles (notes say what changed).
Outcome check_soup(Soup& soup, std::vector<std::string>& notes);

// ---- mesh_surface.cpp ----
/// Orients the triangle soup, refuses pinched, open, several-body and self-intersecting surfaces,
/// and fills `result` (measured by measure()).
Outcome check_surface(Soup& soup, const MeshLimits& limits, Mesh& result);

// ---- mesh_measure.cpp ----
/// Volume, area and centre of mass of a closed mesh; reverses inward faces; refuses zero volume.
Outcome measure(Mesh& mesh);

}  // namespace pqh::io::detail
