// Tests for the mesh reader (tools/io/mesh*.cpp): every broken file of corpus/meshes/ is refused
// with its reason, and every good object's volume and centre of mass match an independent
// computation written here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "mesh.h"

namespace pqh::io {
namespace {

std::string corpus(const std::string& name) { return std::string(PQH_SOURCE_DIR) + "/corpus/meshes/" + name; }

std::string bytes_of(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// A file name as a test name: letters and digits, the rest '_'.
std::string test_name(std::string file) {
  for (char& c : file) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return file;
}

// ---- refusals -----------------------------------------------------------------------------------

struct Broken {
  const char* file;
  const char* reason;  // a substring of the one-line message
};

class BrokenFile : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenFile, IsRefusedWithItsReason) {
  const MeshFile file = read_mesh_file(corpus(GetParam().file));
  ASSERT_EQ(file.outcome.status, Status::invalid_input) << GetParam().file;
  EXPECT_NE(file.outcome.message.find(GetParam().reason), std::string::npos)
      << GetParam().file << ": " << file.outcome.message;
  EXPECT_EQ(file.outcome.message.find('\n'), std::string::npos) << "one line";
  EXPECT_EQ(file.mesh.triangles.cols(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BrokenFile,
    ::testing::Values(
        Broken{"empty.obj", "empty: the file holds no vertices and no faces"},
        Broken{"empty.stl", "empty: the file holds no vertices and no faces"},
        Broken{"soup.stl", "open surface: 300 edges bound only one face"},
        Broken{"teapot.stl", "open surface: 64 edges bound only one face"},
        Broken{"multibody.stl", "several bodies: the file holds 2 separate surfaces"},
        Broken{"rabbit.obj", "several bodies: the file holds 9 separate surfaces"},
        Broken{"not_convex.obj", "non-manifold surface: an edge at"},
        Broken{"notenoughindices.obj", "face 0 has 2 vertices; a face needs at least 3"},
        Broken{"zero_index.obj", "line 9: face index 0 (OBJ indices start at 1)"},
        Broken{"index_out_of_range.obj", "face 11 refers to vertex 8, but the file has 8 vertices"},
        Broken{"negative_index_before_first.obj", "face 11 refers to a vertex before the first (a negative index)"},
        Broken{"degenerate_face.obj", "face 5 uses one vertex twice"},
        Broken{"index_out_of_range.off", "line 16: face refers to vertex 9, but the file has 8 vertices"},
        Broken{"negative_index.off", "line 10: face with a negative vertex index -1"},
        Broken{"inf_vertex.off", "line 6: the number '1e999' overflows a double (Inf)"},
        Broken{"huge_count.off", "the file asks for 2000000000 vertices, more than the limit of 15"},
        Broken{"binary.off", "binary OFF is not supported"},
        Broken{"self_intersecting.off", "the surface intersects itself"},
        Broken{"zero_volume.off", "zero volume"},
        Broken{"nan_vertex.stl", "vertex 3 has a coordinate that is NaN or Inf (0 0 nan)"},
        Broken{"truncated.stl", "neither ASCII STL (no 'solid') nor binary STL (1000 triangles need 50084 bytes"},
        Broken{"wide_list_count.ply", "list count type 'uint' is not supported"},
        Broken{"property_before_element.ply", "PLY header line 3: a property before any element"},
        Broken{"unknown_format.ply", "unreadable or damaged PLY file: CGAL's reader failed"},
        Broken{"huge_element.ply", "element 'vertex' claims 99999999999 items, more than the file's 116 bytes"}),
    [](const auto& test) { return test_name(test.param.file); });

TEST(ReadMeshFile, RefusesAnUnknownExtensionAndAMissingFile) {
  EXPECT_NE(read_mesh_file(corpus("README.md")).outcome.message.find("unknown mesh format"), std::string::npos);
  EXPECT_EQ(read_mesh_file(corpus("no-such-file.stl")).outcome.message, "cannot open file");
}

TEST(ReadMesh, RefusesBlankBytesInEveryFormat) {
  for (const MeshFormat format : {MeshFormat::off, MeshFormat::obj, MeshFormat::stl, MeshFormat::ply}) {
    EXPECT_EQ(read_mesh("", format).outcome.message, "empty: the file holds no data") << to_string(format);
    EXPECT_EQ(read_mesh(" \n\t\n", format).outcome.message, "empty: the file holds no data") << to_string(format);
  }
}

TEST(ReadMesh, ChecksOffHeaderCountsBeforeCgalReadsThem) {
  const std::string faces = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_TRUE(read_mesh("OFF\n4 4 6\n" + faces, MeshFormat::off).outcome.is_ok());
  EXPECT_NE(read_mesh("OFF\n4 4 2000000000\n" + faces, MeshFormat::off).outcome.message.find("asks for 2000000000 edges"),
            std::string::npos);
  EXPECT_EQ(read_mesh("OFF\n-4 4 0\n" + faces, MeshFormat::off).outcome.message, "OFF header: a negative count of vertices");
  EXPECT_EQ(read_mesh("OFF\n4 4\n0\n" + faces, MeshFormat::off).outcome.message,
            "OFF header: expected the vertex, face and edge counts on one line");
  EXPECT_EQ(read_mesh("COFF\x0e" "4 4 0\n" + faces, MeshFormat::off).outcome.message,
            "OFF header: expected the vertex, face and edge counts on one line");
  EXPECT_TRUE(read_mesh("OFF\n# counts next\n\n4 4 0 # and a comment\n" + faces, MeshFormat::off).outcome.is_ok());
  EXPECT_EQ(read_mesh("nOFF\n3 4 4 0\n" + faces, MeshFormat::off).outcome.message,
            "n-dimensional OFF (nOFF) is not supported");
  // CGAL casts entries to size_t and unsigned char: what would not fit is refused first.
  const std::string tetrahedron = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n";
  EXPECT_EQ(read_mesh("OFF\n4 4 0\n" + tetrahedron + "3 1 2 1e30\n", MeshFormat::off).outcome.message,
            "line 10: face refers to vertex 1e+30, but the file has 4 vertices");
  EXPECT_EQ(read_mesh("OFF\n4 4 0\n" + tetrahedron + "3 1 2 2.5\n", MeshFormat::off).outcome.message,
            "line 10: a face index is not an integer");
  EXPECT_EQ(read_mesh("OFF\n4 4 0\n" + tetrahedron + "3 1 2 3 255 0 0\n", MeshFormat::off).outcome.message, "");
  EXPECT_EQ(read_mesh("OFF\n4 4 0\n" + tetrahedron + "3 1 2 3 256 0 0\n", MeshFormat::off).outcome.message,
            "line 10: a face colour must be 3 or 4 integers in 0..255 or fractions in 0..1");
  EXPECT_EQ(read_mesh("OFF\n4 4 0\n" + tetrahedron + "3 1 2 3 0.5 1.5 0\n", MeshFormat::off).outcome.message,
            "line 10: a face colour must be 3 or 4 integers in 0..255 or fractions in 0..1");
  // A vertex line shorter than its keyword announces (COFF: a colour) is refused before CGAL's
  // scanner reads past it; with its colour it is read.
  EXPECT_EQ(read_mesh("COFF\n4 4 0\n0 0 0050\n", MeshFormat::off).outcome.message,
            "line 3: a vertex needs 6 entries for its keyword's coordinates, normal, texture and colour");
  EXPECT_EQ(read_mesh("NOFF\n4 4 0\n0 0 0\n", MeshFormat::off).outcome.message,
            "line 3: a vertex needs 6 entries for its keyword's coordinates, normal, texture and colour");
  EXPECT_TRUE(read_mesh("COFF\n4 4 0\n0 0 0 9 9 9\n1 0 0 9 9 9\n0 1 0 9 9 9\n0 0 1 9 9 9\n"
                        "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", MeshFormat::off).outcome.is_ok());
  // Homogeneous 4OFF: each vertex carries w, here 2, so the tetrahedron is half the size.
  const MeshFile homogeneous = read_mesh(
      "4OFF\n4 4 0\n0 0 0 2\n1 0 0 2\n0 1 0 2\n0 0 1 2\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", MeshFormat::off);
  ASSERT_TRUE(homogeneous.outcome.is_ok()) << homogeneous.outcome.message;
  EXPECT_DOUBLE_EQ(homogeneous.mesh.volume, 1.0 / 48.0);
}

// CGAL's OFF scanner reads every record the header announces; past the end of the file it reads
// the colour of a COFF vertex line it never read, from an empty vector. The records' end is
// checked first.
TEST(ReadMesh, RefusesAnOffFileThatEndsBeforeTheRecordsItsHeaderAnnounces) {
  const std::string seed =
      bytes_of(std::string(PQH_SOURCE_DIR) + "/corpus/mesh_parse/coff-ends-before-its-vertices.off");
  EXPECT_EQ(seed, "COFF4 4 0");
  EXPECT_EQ(read_mesh(seed, MeshFormat::off).outcome.message,
            "the file ends after 0 of the 4 vertices its OFF header announces");
  EXPECT_EQ(read_mesh("COFF\n4 4 0\n0 0 0 9 9 9\n1 0 0 9 9 9\n", MeshFormat::off).outcome.message,
            "the file ends after 2 of the 4 vertices its OFF header announces");
  EXPECT_EQ(read_mesh("NOFF\n4 4 0\n# only a comment\n\n", MeshFormat::off).outcome.message,
            "the file ends after 0 of the 4 vertices its OFF header announces");
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  EXPECT_EQ(read_mesh("OFF\n4 4 0\n" + vertices + "3 0 2 1\n3 0 1 3\n", MeshFormat::off).outcome.message,
            "the file ends after 2 of the 4 faces its OFF header announces");
  EXPECT_TRUE(read_mesh("OFF\n4 4 0\n" + vertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3", MeshFormat::off)
                  .outcome.is_ok())
      << "the last record needs no newline";
}

// CGAL's OFF header reader takes the character after the keyword as the keyword's end: left as it
// is, a '#' there starts no comment for it, and it reads the comment's numbers as the counts, past
// the records the checks before CGAL read (here a face count of -1, cast to size_t). The reader
// hands CGAL a space before the '#', so both read a comment.
TEST(ReadMesh, TakesACommentRightAfterTheOffKeywordForAComment) {
  const std::string seed =
      bytes_of(std::string(PQH_SOURCE_DIR) + "/corpus/mesh_parse/off-comment-right-after-the-keyword.off");
  EXPECT_EQ(seed, "OFF#4 4 0\n0 0 0\n1 0 1\n3 0 1\n3 0 1\n-1");
  EXPECT_EQ(read_mesh(seed, MeshFormat::off).outcome.message, "empty: the file holds no vertices and no faces")
      << "the counts are the line after the comment: 0 0 0";
  const std::string tetrahedron = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (const std::string header : {"OFF# a tetrahedron\n4 4 0\n", "# made by hand\nOFF#\n4 4 0\n"}) {
    const MeshFile file = read_mesh(header + tetrahedron, MeshFormat::off);
    ASSERT_TRUE(file.outcome.is_ok()) << header << file.outcome.message;
    EXPECT_DOUBLE_EQ(file.mesh.volume, 1.0 / 6.0);
  }
}

TEST(ReadMesh, TakesPlyCoordinatesOfTypeFloatOrDoubleOnly) {
  std::string cube = bytes_of(corpus("cube_ascii.ply"));
  EXPECT_TRUE(read_mesh(cube, MeshFormat::ply).outcome.is_ok());
  cube.replace(cube.find("property float z"), 16, "property int z");
  EXPECT_EQ(read_mesh(cube, MeshFormat::ply).outcome.message,
            "PLY header line 7: vertex coordinate z has type 'int' (float or double needed)");
}

// CGAL reads a vertex coordinate from the first property of its name as a number, through a null
// pointer when that property is a list; such a header is refused first.
TEST(ReadMesh, RefusesAPlyVertexCoordinateThatIsAList) {
  const std::string seed =
      bytes_of(std::string(PQH_SOURCE_DIR) + "/corpus/mesh_parse/ply-vertex-coordinate-list.ply");
  EXPECT_EQ(read_mesh(seed, MeshFormat::ply).outcome.message,
            "PLY header line 6: vertex coordinate z is a list (a scalar float or double needed)");
  std::string cube = bytes_of(corpus("cube_ascii.ply"));
  cube.replace(cube.find("property float z"), 16, "property list uchar float z\nproperty float z");
  EXPECT_EQ(read_mesh(cube, MeshFormat::ply).outcome.message,
            "PLY header line 7: vertex coordinate z is a list (a scalar float or double needed)");
  cube = bytes_of(corpus("cube_ascii.ply"));
  cube.replace(cube.find("property list"), 13, "property list uchar int z\nproperty list");
  EXPECT_EQ(read_mesh(cube, MeshFormat::ply).outcome.message.find("is a list"), std::string::npos)
      << "a list named z in the face element is not a vertex coordinate";
}

// CGAL's scanner reads a colour after the normal, whose entries are as many as the coordinates' (4
// for CN4OFF), and texture coordinates from after the colour, or from an index it never set when
// there is no colour. Colours are checked where CGAL reads them, and texture coordinates refused.
TEST(ReadMesh, ChecksOffColoursWhereCgalReadsThemAndRefusesTextures) {
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_EQ(read_mesh("STCOFF\n4 4 0\n0 0 0 300 1 1 0.5 0.5\n", MeshFormat::off).outcome.message,
            "OFF with texture coordinates (STCOFF) is not supported");
  EXPECT_EQ(read_mesh("STOFF\n4 4 0\n0 0 0 0.5 0.5\n", MeshFormat::off).outcome.message,
            "OFF with texture coordinates (STOFF) is not supported");
  // CN4OFF: x y z w, nx ny nz nw, r g b.
  EXPECT_EQ(read_mesh("CN4OFF\n4 4 0\n0 0 0 1 0 0 1 1 300 1 1\n", MeshFormat::off).outcome.message,
            "line 3: a vertex colour must be 3 or 4 integers in 0..255 or fractions in 0..1");
  const std::string v = " 0 0 1 1 9 9 9\n";
  const MeshFile file = read_mesh("CN4OFF\n4 4 0\n0 0 0 1" + v + "1 0 0 1" + v + "0 1 0 1" + v + "0 0 1 1" + v + faces,
                                  MeshFormat::off);
  ASSERT_TRUE(file.outcome.is_ok()) << file.outcome.message;
  EXPECT_DOUBLE_EQ(file.mesh.volume, 1.0 / 6.0);
}

// CGAL reads line 2 as the format line whatever it holds: an end_header there ends no header for
// it, and it reads the properties after it. They are checked as CGAL reads them (here a property
// before any element, which CGAL would attach to an element that does not exist).
TEST(ReadMesh, ReadsAPlyEndHeaderOnTheFormatLineAsCgalDoes) {
  const std::string seed =
      bytes_of(std::string(PQH_SOURCE_DIR) + "/corpus/mesh_parse/ply-end-header-on-the-format-line.ply");
  EXPECT_EQ(seed, "ply\nend_header ascii 8\nproperty double n");
  EXPECT_EQ(read_mesh(seed, MeshFormat::ply).outcome.message, "PLY header line 3: a property before any element");
}

// CGAL reads vertex and face colours when each channel has a uchar under its long or short name,
// and then all three under red's naming: here green is a float and g a uchar, and CGAL would read
// green as a uchar through a null pointer. A colour's name must hold a uchar.
TEST(ReadMesh, RefusesAPlyColourChannelThatIsNotAUchar) {
  const std::string seed =
      bytes_of(std::string(PQH_SOURCE_DIR) + "/corpus/mesh_parse/ply-colour-channel-not-uchar.ply");
  EXPECT_EQ(read_mesh(seed, MeshFormat::ply).outcome.message,
            "PLY header line 8: colour green has type 'float' (uchar needed)");
  std::string mixed = seed;
  mixed.replace(mixed.find("property float green"), 20, "property list uchar uchar green");
  EXPECT_EQ(read_mesh(mixed, MeshFormat::ply).outcome.message, "PLY header line 8: colour green is a list (a uchar needed)");
  std::string uchar = seed;  // every channel a uchar: read, colours and all
  uchar.replace(uchar.find("property float green"), 20, "property uchar green");
  const MeshFile file = read_mesh(uchar, MeshFormat::ply);
  ASSERT_TRUE(file.outcome.is_ok()) << file.outcome.message;
  EXPECT_DOUBLE_EQ(file.mesh.volume, 1.0 / 6.0);
}

TEST(MeshFormatOf, ReadsTheExtensionInAnyCase) {
  MeshFormat format{};
  ASSERT_TRUE(mesh_format_of("parts/featuretype.STL", format));
  EXPECT_EQ(format, MeshFormat::stl);
  ASSERT_TRUE(mesh_format_of("a.b/box.Obj", format));
  EXPECT_EQ(format, MeshFormat::obj);
  EXPECT_FALSE(mesh_format_of("box", format));
  EXPECT_FALSE(mesh_format_of("box.gltf", format));
}

// ---- limits, each on both sides -----------------------------------------------------------------

TEST(MeshLimits, BoundTheBytesTheFacesAndTheOverlappingPairs) {
  const std::string cube = bytes_of(corpus("cube_ascii.ply"));
  MeshLimits limits;
  limits.max_bytes = static_cast<std::int64_t>(cube.size());
  EXPECT_TRUE(read_mesh(cube, MeshFormat::ply, limits).outcome.is_ok());
  limits.max_bytes -= 1;
  EXPECT_NE(read_mesh(cube, MeshFormat::ply, limits).outcome.message.find("more than the limit of"), std::string::npos);

  limits = MeshLimits{};
  limits.max_faces = 6;  // the PLY cube has 6 quadrilaterals
  EXPECT_TRUE(read_mesh(cube, MeshFormat::ply, limits).outcome.is_ok());
  limits.max_faces = 5;
  EXPECT_NE(read_mesh(cube, MeshFormat::ply, limits).outcome.message.find("asks for 6 faces, more than the limit of 5"),
            std::string::npos);

  // The cube's 12 triangles: each overlaps the boxes of its neighbours, 42 pairs in all.
  limits = MeshLimits{};
  limits.max_overlapping_pairs = 1000;
  EXPECT_TRUE(read_mesh(cube, MeshFormat::ply, limits).outcome.is_ok());
  limits.max_overlapping_pairs = 10;
  EXPECT_NE(read_mesh(cube, MeshFormat::ply, limits).outcome.message.find("too many overlapping triangles"),
            std::string::npos);
}

// A tetrahedron whose last face names a copy of vertex 3 moved by `offset` along x.
std::string tetrahedron_with_copy(double offset) {
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" << offset << " 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 4\n";
  return off.str();
}

TEST(MergeTolerance, JoinsCopiesWithinTwoToTheMinus20OfTheSizeAndNoFarther) {
  constexpr double kTolerance = 0x1p-20;  // of the largest coordinate, 1 here
  const MeshFile near = read_mesh(tetrahedron_with_copy(0.5 * kTolerance), MeshFormat::off);
  ASSERT_TRUE(near.outcome.is_ok()) << near.outcome.message;
  EXPECT_EQ(near.mesh.vertices.cols(), 4);
  ASSERT_EQ(near.mesh.notes.size(), 1u);
  EXPECT_NE(near.mesh.notes[0].find("merged 1 vertices"), std::string::npos);
  const MeshFile far = read_mesh(tetrahedron_with_copy(2.0 * kTolerance), MeshFormat::off);
  EXPECT_NE(far.outcome.message.find("open surface"), std::string::npos) << far.outcome.message;
  const MeshFile exact = read_mesh(tetrahedron_with_copy(0.0), MeshFormat::off);
  ASSERT_TRUE(exact.outcome.is_ok());
  EXPECT_TRUE(exact.mesh.notes.empty()) << "an exact copy is merged silently";
}

// A closed prism over a polygon of `corners` corners alternating between radius 1 and `inner`:
// its two caps are that polygon, its sides rectangles.
std::string prism(int corners, double inner) {
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << 2 * corners << ' ' << corners + 2 << " 0\n";
  for (int z = 0; z < 2; ++z) {
    for (int i = 0; i < corners; ++i) {
      const double radius = i % 2 == 0 ? 1.0 : inner;
      const double angle = 2.0 * M_PI * i / corners;
      off << radius * std::cos(angle) << ' ' << radius * std::sin(angle) << ' ' << z << '\n';
    }
  }
  off << corners;
  for (int i = corners - 1; i >= 0; --i) off << ' ' << i;  // the bottom, seen from below
  off << '\n' << corners;
  for (int i = 0; i < corners; ++i) off << ' ' << corners + i;
  off << '\n';
  for (int i = 0; i < corners; ++i) {
    const int j = (i + 1) % corners;
    off << "4 " << i << ' ' << j << ' ' << corners + j << ' ' << corners + i << '\n';
  }
  return off.str();
}

TEST(Triangulate, FansConvexAndStarShapedCapsAndRefusesAStar) {
  // inner 0.95: a convex 10-gon; 0.7: non-convex, but an inner corner sees every other; 0.3: a star
  // that no corner fans.
  const MeshFile convex = read_mesh(prism(10, 0.95), MeshFormat::off);
  ASSERT_TRUE(convex.outcome.is_ok()) << convex.outcome.message;
  EXPECT_EQ(convex.mesh.triangles.cols(), 2 * 8 + 2 * 10);
  const MeshFile fanned = read_mesh(prism(10, 0.7), MeshFormat::off);
  ASSERT_TRUE(fanned.outcome.is_ok()) << fanned.outcome.message;
  const MeshFile star = read_mesh(prism(10, 0.3), MeshFormat::off);
  EXPECT_NE(star.outcome.message.find("face 0: a polygon of 10 corners that no corner fans into triangles"),
            std::string::npos)
      << star.outcome.message;
}

// ---- good objects -------------------------------------------------------------------------------

// Volume and centre of mass by the divergence theorem in another form than the reader's
// tetrahedra: V = sum over faces of the flux of (x, 0, 0), and c_i = (1 / 2V) times the flux of
// x_i^2 e_i. On a triangle of area A a quadratic integrates exactly as
// A/6 (x1^2 + x2^2 + x3^2 + x1 x2 + x2 x3 + x3 x1). Positive only for outward faces.
struct Moments {
  double volume{0.0};
  Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
};

Moments flux_moments(const Mesh& mesh) {
  Moments m;
  Eigen::Vector3d second = Eigen::Vector3d::Zero();
  for (Eigen::Index t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t));
    const Eigen::Vector3d area_normal = 0.5 * (b - a).cross(c - a);  // A n
    m.volume += area_normal.x() * (a.x() + b.x() + c.x()) / 3.0;
    for (int i = 0; i < 3; ++i) {
      const double quadratic = a[i] * a[i] + b[i] * b[i] + c[i] * c[i] + a[i] * b[i] + b[i] * c[i] + c[i] * a[i];
      second[i] += area_normal[i] * quadratic / 6.0;
    }
  }
  m.centre = second / (2.0 * m.volume);
  return m;
}

struct Good {
  const char* file;
  std::int64_t triangles;
  const char* note;  // a substring of the only note, or "" for none
};

class GoodObject : public ::testing::TestWithParam<Good> {};

TEST_P(GoodObject, VolumeAndCentreMatchTheDivergenceTheorem) {
  const MeshFile file = read_mesh_file(corpus(GetParam().file));
  ASSERT_TRUE(file.outcome.is_ok()) << file.outcome.message;
  const Mesh& mesh = file.mesh;
  EXPECT_EQ(mesh.triangles.cols(), GetParam().triangles);
  const Moments expected = flux_moments(mesh);
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  // Both sums round each face's term by a few ulps of size^3: 1e-12 of size^3 leaves three orders
  // of magnitude of room for the largest mesh here (3878 faces). The centre divides moments of
  // that accuracy by the volume, which scales the error by size^3 / V.
  constexpr double kRelative = 1e-12;
  const double cube = size * size * size;
  EXPECT_GT(expected.volume, 0.0) << "faces must face outward";
  EXPECT_NEAR(mesh.volume, expected.volume, kRelative * cube);
  EXPECT_LT((mesh.centre_of_mass - expected.centre).norm(), kRelative * size * cube / expected.volume)
      << mesh.centre_of_mass.transpose() << " vs " << expected.centre.transpose();
  if (std::strlen(GetParam().note) == 0) {
    EXPECT_TRUE(mesh.notes.empty()) << mesh.notes.front();
  } else {
    ASSERT_EQ(mesh.notes.size(), 1u);
    EXPECT_NE(mesh.notes[0].find(GetParam().note), std::string::npos) << mesh.notes[0];
  }
  EXPECT_GT(mesh.area, 0.0);
  // Every vertex is used and every index is in range.
  EXPECT_GE(mesh.triangles.minCoeff(), 0);
  EXPECT_EQ(mesh.triangles.maxCoeff(), mesh.vertices.cols() - 1);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, GoodObject,
    ::testing::Values(Good{"20mm-xyz-cube.stl", 260, ""}, Good{"cylinder.stl", 416, ""},
                      Good{"busted.STL", 3878, ""}, Good{"angle_block.STL", 704, "merged 46 vertices"},
                      Good{"featuretype.STL", 3476, "merged 288 vertices"},
                      Good{"idler_riser.STL", 1572, "merged 21 vertices"}, Good{"tetrahedron.stl", 4, ""},
                      Good{"box.obj", 12, ""}, Good{"negative_indices.obj", 12, ""}, Good{"tube.obj", 120, ""},
                      Good{"comments.off", 12, ""}, Good{"whitespace.off", 12, ""},
                      Good{"cube_inward.off", 12, "faces pointed inward; reversed them to face outward"},
                      Good{"cube_mixed_orientation.off", 12, "faces were not consistently oriented"},
                      Good{"cube_ascii.ply", 12, ""}, Good{"cube_binary.ply", 12, ""}),
    [](const auto& test) { return test_name(test.param.file); });

// Exact values for the solids whose shape is known.
TEST(GoodObject, CubesAndTheTetrahedronHaveTheirExactVolumeAndCentre) {
  constexpr double kTolerance = 1e-12;
  for (const char* name : {"box.obj", "negative_indices.obj", "cube_ascii.ply", "cube_binary.ply", "cube_inward.off",
                           "cube_mixed_orientation.off"}) {
    const MeshFile file = read_mesh_file(corpus(name));
    ASSERT_TRUE(file.outcome.is_ok()) << name << ": " << file.outcome.message;
    EXPECT_NEAR(file.mesh.volume, 8.0, kTolerance) << name;  // the cube [-1, 1]^3
    EXPECT_NEAR(file.mesh.area, 24.0, kTolerance) << name;
    EXPECT_LT(file.mesh.centre_of_mass.norm(), kTolerance) << name;
  }
  // comments.off and whitespace.off: a cube of edge 2 * 1.154701 turned 45 degrees about z.
  const double edge = 2.0 * 1.154701;
  for (const char* name : {"comments.off", "whitespace.off"}) {
    const MeshFile file = read_mesh_file(corpus(name));
    ASSERT_TRUE(file.outcome.is_ok()) << name;
    EXPECT_NEAR(file.mesh.volume, edge * edge * edge, 1e-4) << name;  // the file's 7 digits
    EXPECT_LT(file.mesh.centre_of_mass.norm(), kTolerance) << name;
  }
  const MeshFile tetrahedron = read_mesh_file(corpus("tetrahedron.stl"));
  ASSERT_TRUE(tetrahedron.outcome.is_ok());
  EXPECT_NEAR(tetrahedron.mesh.volume, 1.0 / 6.0, kTolerance);
  EXPECT_LT((tetrahedron.mesh.centre_of_mass - Eigen::Vector3d::Constant(0.25)).norm(), kTolerance);
}

TEST(ScaleMesh, ScalesLengthsAreasAndVolume) {
  MeshFile file = read_mesh_file(corpus("tetrahedron.stl"));
  ASSERT_TRUE(file.outcome.is_ok());
  const Mesh before = file.mesh;
  scale_mesh(file.mesh, 0.001);
  EXPECT_DOUBLE_EQ(file.mesh.volume, before.volume * 1e-9);
  EXPECT_DOUBLE_EQ(file.mesh.area, before.area * 1e-6);
  EXPECT_DOUBLE_EQ(file.mesh.vertices(2, 3), before.vertices(2, 3) * 0.001);
  EXPECT_DOUBLE_EQ(file.mesh.centre_of_mass.x(), 0.25 * 0.001);
}

}  // namespace
}  // namespace pqh::io
