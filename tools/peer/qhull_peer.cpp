#include "qhull_peer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace pqh {
namespace {

// qhull writes its errors to a FILE*; capture them in memory to pass them through as text.
class MemoryStream {
 public:
  MemoryStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~MemoryStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  MemoryStream(const MemoryStream&) = delete;
  MemoryStream& operator=(const MemoryStream&) = delete;
  FILE* file() { return file_; }
  std::string text() {
    if (file_) std::fflush(file_);
    std::string all = buffer_ ? std::string(buffer_, size_) : std::string();
    // The first line of qhull's report carries its error code and reason; keep just that.
    const std::size_t end = all.find('\n');
    return all.substr(0, end);
  }

 private:
  char* buffer_{nullptr};
  std::size_t size_{0};
  FILE* file_;
};

}  // namespace

std::string qhull_version() { return qh_version; }

Result qhull_quality(const Points& points) {
  Result result;
  result.algorithm = Algorithm::qhull;
  result.dimension = static_cast<int>(points.rows());
  result.points = points.cols();
  const Outcome valid = validate_points(points);
  if (!valid.is_ok()) {
    result.status = valid.status;
    result.message = valid.message;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  // qhull may write to its point array when it transforms input; hand it a copy.
  std::vector<coordT> coordinates(points.data(), points.data() + points.size());
  MemoryStream errors;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors.file());
  char options[64];
  std::snprintf(options, sizeof options, "%s", kQhullOptions);
  const int code = qh_new_qhull(qh, result.dimension, static_cast<int>(result.points),
                                coordinates.data(), False, options, nullptr, errors.file());
  if (code != 0) {
    result.status = Status::numerical_failure;
    result.message = "qhull: " + errors.text();
  } else {
    // qhull's hyperplane is normal . x + offset = 0 with the normal outward, so the origin's signed
    // distance on the inner side (the paper's offset) is -offset.
    double best = std::numeric_limits<double>::infinity();
    facetT* nearest = nullptr;
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      const double offset = -facet->offset;
      if (offset < best) {
        best = offset;
        nearest = facet;
      }
    }
    result.quality = best;
    result.force_closure = best > 0.0;
    result.nearest_offset = best;
    result.definition4_distance = best < 0.0 ? -best : best;
    if (nearest) {
      result.nearest_normal = Eigen::Map<const Eigen::VectorXd>(nearest->normal, result.dimension);
      vertexT* vertex;
      vertexT** vertexp;
      FOREACHvertex_(nearest->vertices) {
        result.nearest_facet.push_back(static_cast<std::int32_t>(qh_pointid(qh, vertex->point)));
      }
    }
    result.stats.points_added = qh->num_vertices;
    result.stats.hyperplanes_created = qh->facet_id;
    result.stats.iterations = qh->num_vertices - (result.dimension + 1);
    // A qhull facet offset is rounded like any float hyperplane: bound it as qhull does.
    result.error_bound = qh->DISTround;
  }
  qh_freeqhull(qh, !qh_ALL);
  int current_long = 0;
  int total_long = 0;
  qh_memfreeshort(qh, &current_long, &total_long);
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pqh
