#include "degeneracy.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "pqh/quality.h"

namespace pqh::fuzz {
namespace {

Eigen::Index pick(Eigen::Index n, Random& random) {
  return static_cast<Eigen::Index>(random.next() % static_cast<std::uint64_t>(n));
}

// Unit normal and offset of the hyperplane through d points (columns), by the null space of the
// difference matrix. Returns false when they are affinely dependent.
bool hyperplane_through(const Points& through, Eigen::VectorXd& normal, double& offset) {
  const Eigen::Index d = through.rows();
  Eigen::MatrixXd differences(d - 1, d);
  for (Eigen::Index i = 1; i < d; ++i) differences.row(i - 1) = (through.col(i) - through.col(0)).transpose();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(differences);
  const Eigen::MatrixXd kernel = lu.kernel();
  if (kernel.cols() != 1 || !kernel.allFinite() || kernel.norm() == 0.0) return false;
  normal = kernel.col(0).normalized();
  offset = normal.dot(through.col(0));
  return std::isfinite(offset);
}

// A random facet of the current hull (the core's quickhull with keep_hull).
bool random_facet(const Points& points, Random& random, Eigen::VectorXd& normal, double& offset) {
  Options options;
  options.keep_hull = true;
  const Result result = quality(points, Algorithm::quickhull, options);
  if (result.status != Status::ok || result.hull.empty()) return false;
  const Facet& facet = result.hull[static_cast<std::size_t>(pick(static_cast<Eigen::Index>(result.hull.size()), random))];
  normal = facet.normal;
  offset = facet.offset;
  return normal.size() == points.rows();
}

void nudge(double& x, Random& random) {
  x = std::nextafter(x, (random.next() & 1) ? std::numeric_limits<double>::infinity()
                                            : -std::numeric_limits<double>::infinity());
}

}  // namespace

std::string_view to_string(Mutation mutation) {
  switch (mutation) {
    case Mutation::duplicate_point: return "duplicate_point";
    case Mutation::project_onto_hyperplane: return "project_onto_hyperplane";
    case Mutation::onto_facet: return "onto_facet";
    case Mutation::off_facet_by_ulp: return "off_facet_by_ulp";
    case Mutation::origin_onto_facet: return "origin_onto_facet";
    case Mutation::scale_by_power_of_two: return "scale_by_power_of_two";
    case Mutation::nudge_by_ulp: return "nudge_by_ulp";
    case Mutation::collapse_to_flat: return "collapse_to_flat";
    case Mutation::midpoint: return "midpoint";
    case Mutation::count: break;
  }
  return "unknown";
}

bool mutate(Points& points, Mutation mutation, Random& random) {
  const Eigen::Index d = points.rows();
  const Eigen::Index n = points.cols();
  if (n < 1 || !points.allFinite()) return false;
  switch (mutation) {
    case Mutation::duplicate_point: {
      if (n < 2) return false;
      points.col(pick(n, random)) = points.col(pick(n, random)).eval();
      return true;
    }
    case Mutation::project_onto_hyperplane: {
      if (n < d + 1) return false;
      const Eigen::Index target = pick(n, random);
      Points through(d, d);
      for (Eigen::Index i = 0; i < d; ++i) through.col(i) = points.col((target + 1 + i) % n);
      Eigen::VectorXd normal;
      double offset = 0.0;
      if (!hyperplane_through(through, normal, offset)) return false;
      points.col(target) -= (normal.dot(points.col(target)) - offset) * normal;
      return points.allFinite();
    }
    case Mutation::onto_facet:
    case Mutation::off_facet_by_ulp: {
      Eigen::VectorXd normal;
      double offset = 0.0;
      if (!random_facet(points, random, normal, offset)) return false;
      const Eigen::Index target = pick(n, random);
      points.col(target) -= (normal.dot(points.col(target)) - offset) * normal;
      if (mutation == Mutation::off_facet_by_ulp) nudge(points(pick(d, random), target), random);
      return points.allFinite();
    }
    case Mutation::origin_onto_facet: {
      Eigen::VectorXd normal;
      double offset = 0.0;
      if (!random_facet(points, random, normal, offset)) return false;
      points.colwise() -= offset * normal;  // the facet's hyperplane now passes through 0
      return points.allFinite();
    }
    case Mutation::scale_by_power_of_two: {
      const int k = static_cast<int>(random.next() % 17) - 8;
      for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = std::ldexp(points.data()[i], k);
      return points.allFinite();
    }
    case Mutation::nudge_by_ulp: {
      nudge(points(pick(d, random), pick(n, random)), random);
      return points.allFinite();
    }
    case Mutation::collapse_to_flat: {
      Eigen::VectorXd normal(d);
      for (Eigen::Index i = 0; i < d; ++i) normal[i] = random.normal();
      if (random.next() & 1) normal = Eigen::VectorXd::Unit(d, pick(d, random));  // exact: zero a coordinate
      normal.normalize();
      const double offset = normal.dot(points.col(pick(n, random)));
      for (Eigen::Index j = 0; j < n; ++j) points.col(j) -= (normal.dot(points.col(j)) - offset) * normal;
      return points.allFinite();
    }
    case Mutation::midpoint: {
      if (n < 3) return false;
      const Eigen::Index a = pick(n, random);
      const Eigen::Index b = pick(n, random);
      points.col(pick(n, random)) = (0.5 * (points.col(a) + points.col(b))).eval();
      return true;
    }
    case Mutation::count: break;
  }
  return false;
}

}  // namespace pqh::fuzz
