// check_hull(): named validity checks of a (partial) hull, after CGAL's is_strongly_convex_3 family.
#include "pqh/check_hull.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pqh {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;

std::string number(double value) {
  std::ostringstream text;
  text.precision(3);
  text << value;
  return text.str();
}

// The failures found, and the units the checks run in: the input's scaled by 2^-exponent, so that
// a length is reported in the input's units as 2^exponent times the checked one.
class Collector {
 public:
  Collector(HullCheck& check, std::size_t limit, int exponent = 0) : check_(check), limit_(limit), exponent_(exponent) {}
  void add(HullFailure failure, std::int32_t facet, std::int32_t other, const std::string& message) {
    if (check_.failures.size() < limit_) check_.failures.push_back({failure, facet, other, message});
  }
  [[nodiscard]] bool full() const { return check_.failures.size() >= limit_; }
  [[nodiscard]] std::string length(double value) const { return number(std::ldexp(value, exponent_)); }

 private:
  HullCheck& check_;
  std::size_t limit_;
  int exponent_;
};

double signed_distance(const Facet& facet, const Points& points, std::int32_t index) {
  return facet.normal.dot(points.col(index)) - facet.offset;
}

// The thinnest height of a simplex, whatever the order of its vertices: with E = QR the edges
// from vertex 0 (R invertible), vertex i's height over its opposite face is 1 / |row i of R^-1|
// (the gradient of its barycentric coordinate), and vertex 0's is 1 / |the sum of those rows|.
// 0 for a degenerate simplex. The smallest |R_kk| of one order is not it: |R_kk| is a vertex's
// distance from the span of the edges before it, never less than its height over all the others,
// and at the facets of tests/regressions/thin_height_test.cpp it is 1.05 to 9.2 times the
// thinnest height.
double thinnest_height(const Eigen::HouseholderQR<Eigen::MatrixXd>& qr) {
  const Eigen::Index m = qr.matrixQR().cols();
  const auto r = qr.matrixQR().topRows(m);
  if (!(r.diagonal().cwiseAbs().minCoeff() > 0.0)) return 0.0;
  const Eigen::MatrixXd inverse = r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(m, m));
  double gradient = inverse.colwise().sum().norm();
  for (Eigen::Index i = 0; i < m; ++i) gradient = std::max(gradient, inverse.row(i).norm());
  return gradient > 0.0 && std::isfinite(gradient) ? 1.0 / gradient : 0.0;
}

// A facet's own rounding: its normal tilts by about eps / h (h: the thinnest height of its vertex
// simplex), which moves a distance measured at a point q by eps * |q - c| / h, c being the vertex
// centroid the hyperplane pivots on; its offset moves by eps * L / h, L the vertices' distance
// from the origin's foot. Rounding-level non-convexity between nearly coplanar, thin facets (a
// grasp's ellipse of k coplanar wrenches makes many) stays within that, a real defect not. The
// lever is the point's own: a fixed L understated the far vertex of a neighbour of a 1e-10-thin
// facet on a nudged 4 x 4 grasp (0.054 beyond at a tolerance of 0.049 with lever L,
// corpus/quality_diff/regression-nudged-4x4-grasp.bin), whose answer is exact. The height is the
// simplex's, not the smallest |R_kk| of the vertex order the facet lists, which overstates it:
// with that, the eight hulls of tests/regressions/thin_height_test.cpp lie 1.003 to 3.1 times the
// tolerance beyond facets; with the true height, within it.
class FacetTolerance {
 public:
  FacetTolerance() = default;
  FacetTolerance(const Points& points, const Facet& facet, double eps, double factor, double extra)
      : scale_(factor * eps), extra_(extra) {
    const Eigen::Index d = points.rows();
    Eigen::MatrixXd edges(d, d - 1);
    centroid_ = Eigen::VectorXd::Zero(d);
    for (Eigen::Index c = 0; c < d; ++c) {
      const auto vertex = points.col(facet.vertices[static_cast<std::size_t>(c)]);
      lever_ = std::max(lever_, (vertex - facet.offset * facet.normal).norm());
      centroid_ += vertex;
      if (c > 0) edges.col(c - 1) = vertex - points.col(facet.vertices[0]);
    }
    centroid_ /= static_cast<double>(d);
    const double height = thinnest_height(Eigen::HouseholderQR<Eigen::MatrixXd>(edges));
    inverse_height_ = height > 0.0 ? 1.0 / height : std::numeric_limits<double>::infinity();
  }
  /// For the offset and for points near the facet's vertices.
  [[nodiscard]] double base() const { return scale_ * (1.0 + lever_ * inverse_height_) + extra_; }
  /// For a distance measured at q.
  template <typename Vector>
  [[nodiscard]] double at(const Vector& q) const {
    const double lever = std::max(lever_, (q - centroid_).norm());
    return scale_ * (1.0 + lever * inverse_height_) + extra_;
  }

 private:
  double scale_{0.0};
  double extra_{0.0};
  double lever_{0.0};
  double inverse_height_{0.0};
  Eigen::VectorXd centroid_;
};

// Vertex indices and normal: everything the geometric checks below rely on.
bool check_facet(const Points& points, const Facet& facet, std::int32_t k, double eps,
                 const CheckHullOptions& check, FacetTolerance& tolerance, Collector& out) {
  const auto d = static_cast<std::size_t>(points.rows());
  std::vector<std::int32_t> sorted = facet.vertices;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.size() != d || sorted.front() < 0 || sorted.back() >= points.cols() ||
      std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    out.add(HullFailure::bad_vertex_index, k, -1, "facet " + std::to_string(k) + " has a bad vertex list");
    return false;
  }
  if (static_cast<std::size_t>(facet.normal.size()) != d || !facet.normal.allFinite() ||
      !std::isfinite(facet.offset) || std::abs(facet.normal.norm() - 1.0) > check.unit_tolerance) {
    out.add(HullFailure::bad_normal, k, -1, "facet " + std::to_string(k) + " has a bad normal");
    return false;
  }
  tolerance = FacetTolerance(points, facet, eps, check.tolerance_factor, check.extra_tolerance);
  for (std::int32_t v : facet.vertices) {
    const double off = std::abs(signed_distance(facet, points, v));
    if (off > tolerance.at(points.col(v))) {
      out.add(HullFailure::vertex_off_hyperplane, k, v,
              "vertex " + std::to_string(v) + " of facet " + std::to_string(k) + " is " + out.length(off) +
                  " off its hyperplane (tolerance " + out.length(tolerance.at(points.col(v))) + ")");
    }
  }
  return true;
}

void check_links(const Points& points, const std::vector<Facet>& hull, const std::vector<bool>& valid,
                 const std::vector<FacetTolerance>& tolerances, Collector& out) {
  const auto size = static_cast<std::int32_t>(hull.size());
  for (std::int32_t k = 0; k < size && !out.full(); ++k) {
    if (!valid[static_cast<std::size_t>(k)]) continue;
    const Facet& facet = hull[static_cast<std::size_t>(k)];
    const FacetTolerance& tolerance = tolerances[static_cast<std::size_t>(k)];
    if (facet.neighbours.size() != facet.vertices.size()) {
      out.add(HullFailure::broken_neighbour_link, k, -1, "facet " + std::to_string(k) + " lacks neighbour links");
      continue;
    }
    for (std::size_t i = 0; i < facet.neighbours.size(); ++i) {
      const std::int32_t g = facet.neighbours[i];
      const std::string pair = "facet " + std::to_string(k) + " / " + std::to_string(g);
      if (g < 0 || g >= size || g == k || !valid[static_cast<std::size_t>(g)]) {
        out.add(HullFailure::broken_neighbour_link, k, g, pair + ": neighbour index out of range");
        continue;
      }
      const Facet& other = hull[static_cast<std::size_t>(g)];
      if (std::count(other.neighbours.begin(), other.neighbours.end(), k) != 1) {
        out.add(HullFailure::broken_neighbour_link, k, g, pair + ": the neighbour does not link back once");
        continue;
      }
      std::int32_t far = -1;
      int shared = 0;
      for (std::int32_t v : other.vertices) {
        const bool in_facet = std::find(facet.vertices.begin(), facet.vertices.end(), v) != facet.vertices.end();
        if (in_facet && v != facet.vertices[i]) ++shared;
        if (!in_facet) far = v;
      }
      if (shared != static_cast<int>(facet.vertices.size()) - 1 || far < 0) {
        out.add(HullFailure::broken_neighbour_link, k, g, pair + ": they do not share the ridge opposite vertex " +
                                                              std::to_string(facet.vertices[i]));
        continue;
      }
      const double beyond = signed_distance(facet, points, far);
      if (beyond > tolerance.at(points.col(far))) {
        out.add(HullFailure::non_convex_ridge, k, g,
                pair + ": far vertex " + std::to_string(far) + " lies " + out.length(beyond) +
                    " beyond (tolerance " + out.length(tolerance.at(points.col(far))) + ")");
      }
    }
  }
}

}  // namespace

std::string_view to_string(HullFailure failure) {
  switch (failure) {
    case HullFailure::empty_hull: return "empty_hull";
    case HullFailure::bad_vertex_index: return "bad_vertex_index";
    case HullFailure::bad_normal: return "bad_normal";
    case HullFailure::vertex_off_hyperplane: return "vertex_off_hyperplane";
    case HullFailure::broken_neighbour_link: return "broken_neighbour_link";
    case HullFailure::non_convex_ridge: return "non_convex_ridge";
    case HullFailure::wrong_orientation: return "wrong_orientation";
    case HullFailure::point_outside_facet: return "point_outside_facet";
    case HullFailure::lemma2_violation: return "lemma2_violation";
  }
  return "unknown";
}

std::string HullCheck::summary() const {
  if (failures.empty()) return "ok";
  std::string text;
  for (const HullIssue& issue : failures) {
    text += std::string(to_string(issue.failure)) + ": " + issue.message + "\n";
  }
  return text;
}

namespace {

HullCheck check_in_units(const Points& points, const std::vector<Facet>& hull, const Options& options,
                         const CheckHullOptions& check, int exponent) {
  HullCheck result;
  Collector out(result, check.max_failures, exponent);
  const auto d = static_cast<std::size_t>(points.rows());
  const double s = points.size() > 0 ? points.cwiseAbs().maxCoeff() : 0.0;
  const double eps = options.rounding_factor * static_cast<double>(d) * kUnitRoundoff * s;
  if (hull.size() < d + 1) {
    out.add(HullFailure::empty_hull, -1, -1, "a hull needs d + 1 facets, got " + std::to_string(hull.size()));
    return result;
  }
  std::vector<bool> valid(hull.size());
  std::vector<FacetTolerance> tolerances(hull.size());
  for (std::size_t k = 0; k < hull.size(); ++k) {
    valid[k] = check_facet(points, hull[k], static_cast<std::int32_t>(k), eps, check, tolerances[k], out);
  }
  check_links(points, hull, valid, tolerances, out);

  Eigen::VectorXd centroid = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d));
  std::vector<bool> is_vertex(static_cast<std::size_t>(points.cols()), false);
  std::vector<bool> waiting(static_cast<std::size_t>(points.cols()), false);
  std::int64_t vertices = 0;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    if (!valid[k]) continue;
    for (std::int32_t v : hull[k].vertices) {
      if (!is_vertex[static_cast<std::size_t>(v)]) centroid += points.col(v), ++vertices;
      is_vertex[static_cast<std::size_t>(v)] = true;
    }
    for (std::int32_t p : hull[k].outside_set) {
      if (p >= 0 && p < points.cols()) waiting[static_cast<std::size_t>(p)] = true;
    }
  }
  for (std::int32_t p : check.set_aside) {
    if (p >= 0 && p < points.cols()) waiting[static_cast<std::size_t>(p)] = true;
  }
  if (vertices > 0) centroid /= static_cast<double>(vertices);
  const auto count = static_cast<std::int32_t>(hull.size());
  for (std::int32_t k = 0; k < count && !out.full(); ++k) {
    const Facet& facet = hull[static_cast<std::size_t>(k)];
    if (!valid[static_cast<std::size_t>(k)]) continue;
    const double beyond = facet.normal.dot(centroid) - facet.offset;
    if (beyond > tolerances[static_cast<std::size_t>(k)].at(centroid)) {
      out.add(HullFailure::wrong_orientation, k, -1,
              "facet " + std::to_string(k) + " has the vertex centroid " + out.length(beyond) + " beyond it");
    }
  }
  if (static_cast<std::int64_t>(hull.size()) * points.cols() > check.max_point_tests) return result;
  for (std::int32_t k = 0; k < count && !out.full(); ++k) {
    const Facet& facet = hull[static_cast<std::size_t>(k)];
    if (!valid[static_cast<std::size_t>(k)]) continue;
    const FacetTolerance& tolerance = tolerances[static_cast<std::size_t>(k)];
    for (std::int32_t p = 0; p < points.cols(); ++p) {
      const double beyond = signed_distance(facet, points, p);
      if (beyond > tolerance.at(points.col(p)) && !waiting[static_cast<std::size_t>(p)]) {
        out.add(HullFailure::point_outside_facet, k, p,
                "point " + std::to_string(p) + " lies " + out.length(beyond) + " beyond facet " + std::to_string(k) +
                    " and in no outside set (tolerance " + out.length(tolerance.at(points.col(p))) + ")");
        break;
      }
    }
  }
  return result;
}

}  // namespace

// Checked in the input's units scaled by 2^-e, s 2^-e in [1, 2): exact for the points, the offsets
// and the tolerances, which all scale with s. A facet whose plane lies farther from the origin
// than the largest double is exported with the offset inf; in these units its offset is the
// mean of n . v over its vertices, as the engine's own was.
HullCheck check_hull(const Points& points, const std::vector<Facet>& hull, const Options& options,
                     const CheckHullOptions& check) {
  const double s = points.size() > 0 ? points.cwiseAbs().maxCoeff() : 0.0;
  const int e = s > 0.0 && std::isfinite(s) ? std::ilogb(s) : 0;
  if (e == 0) return check_in_units(points, hull, options, check, 0);
  const Points scaled = points.unaryExpr([e](double v) { return std::ldexp(v, -e); });
  std::vector<Facet> facets = hull;
  for (Facet& facet : facets) {
    facet.offset = std::ldexp(facet.offset, -e);
    const bool listed = std::all_of(facet.vertices.begin(), facet.vertices.end(),
                                    [&](std::int32_t v) { return v >= 0 && v < scaled.cols(); });
    if (std::isinf(facet.offset) && facet.normal.size() == scaled.rows() && facet.normal.allFinite() && listed &&
        !facet.vertices.empty()) {
      double sum = 0.0;
      for (const std::int32_t v : facet.vertices) sum += facet.normal.dot(scaled.col(v));
      facet.offset = sum / static_cast<double>(facet.vertices.size());
    }
  }
  CheckHullOptions units = check;
  units.extra_tolerance = std::ldexp(check.extra_tolerance, -e);
  return check_in_units(scaled, facets, options, units, e);
}

HullCheck check_hull(const Points& points, const Result& result, const Options& options,
                     const CheckHullOptions& check) {
  CheckHullOptions widened = check;
  widened.extra_tolerance += result.error_bound;
  widened.set_aside = result.skipped_points;
  HullCheck outcome = check_hull(points, result.hull, options, widened);
  if (result.status != Status::ok || result.quality <= 0.0 || result.hull.empty()) return outcome;
  const double s = points.cwiseAbs().maxCoeff();
  const double eps = options.rounding_factor * static_cast<double>(points.rows()) * kUnitRoundoff * s;
  // A merged facet (a refitted Lemma 2 facet, core/src/hull/refit.h) lists the hull facet's d
  // vertices first, and its hyperplane is the result's own.
  const auto d = static_cast<std::size_t>(points.rows());
  const bool merged = result.nearest_facet.size() > d && result.nearest_normal.size() == points.rows();
  std::vector<std::int32_t> wanted = result.nearest_facet;
  if (merged) wanted.resize(d);
  std::sort(wanted.begin(), wanted.end());
  double smallest = std::numeric_limits<double>::infinity();
  const Facet* nearest = nullptr;
  for (const Facet& facet : result.hull) {
    smallest = std::min(smallest, facet.offset);
    std::vector<std::int32_t> vertices = facet.vertices;
    std::sort(vertices.begin(), vertices.end());
    if (vertices == wanted) nearest = &facet;
  }
  Collector out(outcome, check.max_failures + 3);
  const FacetTolerance tolerance =
      nearest ? FacetTolerance(points, *nearest, eps, widened.tolerance_factor, widened.extra_tolerance) : FacetTolerance();
  if (nearest == nullptr) {
    out.add(HullFailure::lemma2_violation, -1, -1, "nearest_facet is not a facet of the hull");
  } else if (!nearest->outside_set.empty()) {
    out.add(HullFailure::lemma2_violation, -1, -1,
            "nearest_facet still has " + std::to_string(nearest->outside_set.size()) + " outside points");
  } else if (nearest->offset > smallest + tolerance.base()) {
    out.add(HullFailure::lemma2_violation, -1, -1,
            "nearest_facet's offset " + number(nearest->offset) + " exceeds the smallest " + number(smallest));
  } else {
    // Lemma 2 proper: no input point beyond the nearest facet, wherever it waits.
    Facet plane;
    if (merged) plane.normal = result.nearest_normal, plane.offset = result.nearest_offset;
    for (std::int32_t p = 0; p < points.cols(); ++p) {
      const double beyond = signed_distance(merged ? plane : *nearest, points, p);
      if (beyond > tolerance.at(points.col(p))) {
        out.add(HullFailure::lemma2_violation, -1, p,
                "point " + std::to_string(p) + " lies " + number(beyond) + " beyond nearest_facet");
        break;
      }
    }
  }
  return outcome;
}

}  // namespace pqh
