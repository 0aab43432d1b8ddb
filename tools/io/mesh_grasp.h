#pragma once
// Random grasps on a closed triangle mesh (mesh.h): contacts uniform by area, or antipodal pairs
// as Dex-Net samples them. Every sample is a pure function of its seed (pqh::Random, SplitMix64).

#include <cstdint>
#include <string_view>

#include "mesh.h"
#include "pqh/wrench.h"

namespace pqh::io {

enum class ContactSampler {
  area,       ///< each contact uniform by area on the surface
  antipodal,  ///< pairs: a point uniform by area, and the far point on the ray along its inward normal
};

/// Parses "area" or "antipodal". @return false for any other text.
bool parse_sampler(std::string_view name, ContactSampler& sampler);

struct MeshGraspOptions {
  int contacts{4};
  int edges{8};
  double friction{0.5};
  ContactModel model{ContactModel::hard};
  double torsion{0.1};
  /// <= 0: the largest distance from the centre of mass to a vertex (as GraspIt! scales torque).
  double torque_scale{0.0};
  WrenchSet wrench_set{WrenchSet::union_of_edges};
  std::uint64_t seed{1};
  ContactSampler sampler{ContactSampler::area};
  /// Candidate points per antipodal pair before giving up: a pair whose far normal leaves the
  /// friction cone is drawn again.
  int antipodal_attempts{1000};
};

struct MeshGrasp {
  Outcome outcome;
  Grasp grasp;
};

/// The largest distance from the mesh's centre of mass to one of its vertices.
double default_torque_scale(const Mesh& mesh);

/// Samples a grasp on the mesh: each contact's position relative to the centre of mass (the torque
/// origin) and the inward unit normal of its face. Antipodal sampling takes pairs, so `contacts`
/// must be even; both normals of a pair lie within the friction cone (half-angle atan mu) of the
/// line joining the pair.
/// @return invalid_input for an odd antipodal contact count, or when no antipodal pair is found
/// within `antipodal_attempts` candidates; otherwise validate_grasp()'s outcome.
MeshGrasp sample_mesh_grasp(const Mesh& mesh, const MeshGraspOptions& options);

}  // namespace pqh::io
