// Fuzz target `mesh_parse`: any bytes, read as OFF, OBJ, STL and PLY, give `ok` or `invalid_input`
// with a one-line message, and never crash, hang or allocate without bound; an accepted mesh is a
// closed outward surface of positive volume, and grasps sampled on it build finite wrenches.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "mesh.h"
#include "mesh_grasp.h"
#include "pqh/wrench.h"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "mesh_parse finding: %s\n", what);
  __builtin_trap();
}

void check_mesh(const pqh::io::Mesh& mesh, std::uint64_t seed) {
  using namespace pqh;
  if (mesh.triangles.cols() < 4 || mesh.vertices.cols() < 4) finding("a closed surface has at least 4 faces");
  if (!mesh.vertices.allFinite()) finding("accepted a non-finite vertex");
  if (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= mesh.vertices.cols()) {
    finding("a triangle index is out of range");
  }
  if (!(mesh.volume > 0.0) || !std::isfinite(mesh.volume)) finding("accepted a mesh whose volume is not positive");
  if (!mesh.centre_of_mass.allFinite()) finding("the centre of mass is not finite");
  for (const auto sampler : {io::ContactSampler::area, io::ContactSampler::antipodal}) {
    io::MeshGraspOptions options;
    options.sampler = sampler;
    options.seed = seed;
    options.antipodal_attempts = 20;  // each attempt casts a ray against every triangle
    const io::MeshGrasp grasp = io::sample_mesh_grasp(mesh, options);
    if (grasp.outcome.status != Status::ok) {
      if (grasp.outcome.status != Status::invalid_input || grasp.outcome.message.empty()) {
        finding("sample_mesh_grasp gave a status other than ok/invalid_input, or no message");
      }
      if (sampler == io::ContactSampler::area) finding("area sampling failed on an accepted mesh");
      continue;
    }
    const WrenchResult wrenches = build_wrenches(grasp.grasp);
    if (wrenches.outcome.status == Status::ok && !wrenches.wrenches.allFinite()) {
      finding("build_wrenches returned non-finite wrenches");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pqh;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Small limits keep every execution fast; the limit logic itself is what is exercised.
  io::MeshLimits limits;
  limits.max_bytes = std::int64_t{1} << 20;
  limits.max_vertices = std::int64_t{1} << 16;
  limits.max_faces = std::int64_t{1} << 16;
  limits.max_overlapping_pairs = std::int64_t{1} << 18;
  std::uint64_t seed = size;
  for (std::size_t i = 0; i < size && i < 16; ++i) seed = seed * 131 + data[i];
  for (const auto format : {io::MeshFormat::off, io::MeshFormat::obj, io::MeshFormat::stl, io::MeshFormat::ply}) {
    const io::MeshFile file = io::read_mesh(bytes, format, limits);
    if (file.outcome.status == Status::ok) {
      check_mesh(file.mesh, seed);
    } else if (file.outcome.status != Status::invalid_input || file.outcome.message.empty() ||
               file.outcome.message.find('\n') != std::string::npos) {
      finding("read_mesh gave a status other than ok/invalid_input, or not one line of message");
    }
  }
  return 0;
}
