#pragma once
/// @file wrench.h
/// Grasps and their wrench sets (paper Sec. III): each contact's friction cone is approximated by k
/// edges, and each edge f gives the wrench [f; (p x f) / torque_scale].

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pqh/points.h"
#include "pqh/status.h"

namespace pqh {

/// How a contact transmits force (paper Sec. III; Prattichizzo & Trinkle, Handbook ch. 28).
enum class ContactModel {
  hard,          ///< point contact with friction, k cone edges: the paper's model
  frictionless,  ///< the normal force only: one wrench per contact
  soft,          ///< hard edges, each with +/- torsional moment torsion * n about the normal: 2k
};

/// Which wrench set's hull is taken (Ferrari & Canny 1992, paper Sec. III).
enum class WrenchSet {
  union_of_edges,  ///< W2 = CH(union of every contact's edge wrenches): n*k points (paper's W2)
  minkowski,       ///< W1 = CH(Minkowski sum of the contacts' edge-wrench sets): k^n points (W1)
};

/// One contact: position on the object (relative to the torque origin) and inward normal.
struct Contact {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};  ///< inward; normalised; must not be zero
};

/// A grasp as the grasp JSON file describes it (DESIGN.md, "Files and the command line").
struct Grasp {
  std::vector<Contact> contacts;
  double friction{0.5};      ///< Coulomb coefficient mu >= 0
  int edges{8};              ///< k >= 3 cone edges (ignored by the frictionless model)
  ContactModel model{ContactModel::hard};
  double torsion{0.1};       ///< soft model: torsional friction coefficient (a length), >= 0
  double torque_scale{1.0};  ///< lambda > 0: torques are divided by it
  WrenchSet wrench_set{WrenchSet::union_of_edges};
};

/// Limits on grasp sizes, checked before anything is allocated.
struct WrenchLimits {
  /// The Minkowski set W1 has (wrenches per contact)^n points; past 2^22 (32 MiB of wrenches, and a
  /// hull no algorithm here finishes in interactive time) it is refused.
  std::int64_t max_minkowski_points{std::int64_t{1} << 22};
  /// k above 4096 approximates the cone to 3e-7 relative error, beyond double-precision usefulness.
  int max_edges{4096};
  /// A grasp with more contacts than this is not a hand; 2^16 keeps n*k*2 inside int32 indices.
  int max_contacts{1 << 16};
};

/// A wrench set: 6 x N points, or a status saying why it could not be built.
struct WrenchResult {
  Outcome outcome;
  Points wrenches;
};

/// An orthonormal tangent basis (o, t) of a unit normal n, stable for every direction
/// (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017): no NaN, no branch on a
/// near-zero component. @pre n has unit length.
void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& o, Eigen::Vector3d& t);

/// The k edge vectors of a contact's friction pyramid, f_j = n + mu (cos theta_j o + sin theta_j t)
/// with theta_j = 2 pi j / k, as the columns of a 3 x k matrix. @pre n has unit length, k >= 1.
Eigen::Matrix3Xd cone_edges(const Eigen::Vector3d& n, double mu, int k);

/// Checks a grasp: at least one contact, finite positions, non-zero finite normals, mu >= 0, k >= 3,
/// torsion >= 0, torque_scale > 0, and the size limits. @return `ok` or `invalid_input` naming the field.
Outcome validate_grasp(const Grasp& grasp, const WrenchLimits& limits = {});

/// Builds the grasp's wrench set (W2 for union, W1 for minkowski). Columns are ordered contact by
/// contact, edge by edge (soft: +torsion then -torsion per edge); Minkowski index = sum_i j_i k^i.
/// @return `invalid_input` for a grasp validate_grasp() rejects, or when a wrench overflows.
WrenchResult build_wrenches(const Grasp& grasp, const WrenchLimits& limits = {});

}  // namespace pqh
