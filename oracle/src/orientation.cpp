#include <CGAL/Epick_d.h>
#include <CGAL/version.h>

#include <vector>

#include "pqh/oracle.h"

namespace pqh::oracle {

int exact_orientation(const Points& simplex) {
  using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
  using Point = Kernel::Point_d;
  const Kernel kernel(static_cast<int>(simplex.rows()));
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(simplex.cols()));
  for (Eigen::Index j = 0; j < simplex.cols(); ++j) {
    points.emplace_back(simplex.col(j).data(), simplex.col(j).data() + simplex.rows());
  }
  const auto sign = kernel.orientation_d_object()(points.begin(), points.end());
  return static_cast<int>(sign);
}

std::string cgal_version() { return CGAL_VERSION_STR; }

}  // namespace pqh::oracle
