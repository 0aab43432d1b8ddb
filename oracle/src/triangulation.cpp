// The only CGAL translation unit of the oracle: CGAL's d-dimensional triangulation gives the hull's
// facets. Its full-dimensional orientation test is ours (determinant.h): Epick_d's own exact
// fallback (mpq Gaussian elimination) dominated on wrench sets, whose orientations are nearly or
// exactly zero by construction, and ours caches facet planes across tests.
#include <CGAL/Epick_d.h>
#include <CGAL/Triangulation.h>
#include <CGAL/version.h>

#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "pqh/oracle.h"
#include "triangulation.h"

namespace pqh::oracle {
namespace {

using EpickKernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
using Point = EpickKernel::Point_d;

// The index's hash: of the coordinates at the address, not of the address. std::hash of a pointer
// is the pointer, so the buckets, and how far each lookup walks its chain, would change with ASLR
// from run to run, and so would the fuzz targets' coverage for the same input, which a
// deterministic smoke (-seed=1 -runs=200) needs to be the same. Equality stays the address's.
struct CoordinateHash {
  int d{0};
  std::size_t operator()(const void* key) const {
    const Point& point = *static_cast<const Point*>(key);
    std::uint64_t hash = 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < d; ++k) {
      const double value = point[k];
      std::uint64_t bits = 0;
      std::memcpy(&bits, &value, sizeof bits);
      hash = (hash ^ bits) * 0xff51afd7ed558ccdULL;
      hash ^= hash >> 32;
    }
    return static_cast<std::size_t>(hash);
  }
};

// What the orientation test needs to turn CGAL's points back into input indices: CGAL passes
// references to vertex points (stable: vertices live in a compact container), to the point being
// inserted, and to the infinite vertex's point, which it sets to the point being inserted.
struct IndexContext {
  explicit IndexContext(int d, std::size_t buckets = 0) : index(buckets, CoordinateHash{d}) {}
  detail::FacetPlanes* planes{nullptr};
  detail::LiftedDeterminant* fallback{nullptr};
  std::unordered_map<const void*, std::int32_t, CoordinateHash> index;
  const void* infinite_point{nullptr};
  std::int32_t current{-1};
  std::int64_t fallback_tests{0};
};

class Traits : public EpickKernel {
 public:
  Traits(int d, IndexContext* context) : EpickKernel(d), d_(d), context_(context) {}

  class Orientation_d {
   public:
    Orientation_d(int d, IndexContext* context) : d_(d), context_(context) {}
    template <class Iterator>
    CGAL::Orientation operator()(Iterator first, Iterator last) const {
      std::int32_t indices[kMaxDimension + 1];
      double coordinates[(kMaxDimension + 1) * kMaxDimension];
      const double* rows[kMaxDimension + 1];
      bool known = true;
      int i = 0;
      for (; first != last && i <= d_; ++first, ++i) {
        const Point& point = *first;
        for (int k = 0; k < d_; ++k) coordinates[i * d_ + k] = point[k];
        rows[i] = coordinates + i * d_;
        const void* address = &point;
        if (address == context_->infinite_point) {
          indices[i] = context_->current;
        } else {
          const auto found = context_->index.find(address);
          if (found == context_->index.end()) {
            known = false;
          } else {
            indices[i] = found->second;
          }
        }
      }
      CGAL_assertion(i == d_ + 1 && first == last);
      int sign = 0;
      if (known) {
        sign = context_->planes->orientation(indices);
      } else {
        ++context_->fallback_tests;
        sign = context_->fallback->sign(rows);
      }
      // CGAL's orientation is sign det(p_1 - p_0, ..., p_d - p_0) = (-1)^d sign det[p_i^T 1].
      return static_cast<CGAL::Orientation>((d_ & 1) ? -sign : sign);
    }

   private:
    int d_;
    IndexContext* context_;
  };

  [[nodiscard]] Orientation_d orientation_d_object() const { return Orientation_d(d_, context_); }

 private:
  int d_;
  IndexContext* context_;
};

// Vertex data: the input index, -1 until the first insertion of that point claims the vertex.
struct InputIndex {
  std::int32_t value{-1};
};
using Vertex = CGAL::Triangulation_vertex<Traits, InputIndex>;
using FullCell = CGAL::Triangulation_full_cell<Traits>;
using DataStructure = CGAL::Triangulation_data_structure<CGAL::Dynamic_dimension_tag, Vertex, FullCell>;
using Triangulation = CGAL::Triangulation<Traits, DataStructure>;

Point column_point(const Points& points, Eigen::Index j) {
  const double* begin = points.col(j).data();
  return Point(begin, begin + points.rows());
}

}  // namespace

int exact_orientation(const Points& simplex) {
  const EpickKernel kernel(static_cast<int>(simplex.rows()));
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(simplex.cols()));
  for (Eigen::Index j = 0; j < simplex.cols(); ++j) points.push_back(column_point(simplex, j));
  const auto sign = kernel.orientation_d_object()(points.begin(), points.end());
  return static_cast<int>(sign);
}

std::string cgal_version() { return CGAL_VERSION_STR; }

namespace detail {

int fallback_orientation(const Points& simplex) {
  const int d = static_cast<int>(simplex.rows());
  LiftedDeterminant fallback(d);
  IndexContext context(d);
  context.fallback = &fallback;
  const Traits traits(d, &context);
  std::vector<Point> points;
  for (Eigen::Index j = 0; j < simplex.cols(); ++j) points.push_back(column_point(simplex, j));
  return static_cast<int>(traits.orientation_d_object()(points.begin(), points.end()));
}

Hull triangulate(const Points& points, FacetPlanes& planes) {
  const int d = static_cast<int>(points.rows());
  LiftedDeterminant fallback(d);
  IndexContext context(d, static_cast<std::size_t>(points.cols()) * 2);
  context.planes = &planes;
  context.fallback = &fallback;
  Triangulation triangulation(d, Traits(d, &context));
  context.infinite_point = &triangulation.infinite_vertex()->point();
  Hull hull;
  Triangulation::Full_cell_handle hint;
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    const Point query = column_point(points, j);
    context.current = static_cast<std::int32_t>(j);
    context.index[&query] = context.current;
    // Inserting an existing point returns its vertex: the first index keeps it.
    const auto vertex = hint == Triangulation::Full_cell_handle() ? triangulation.insert(query)
                                                                  : triangulation.insert(query, hint);
    context.index.erase(&query);
    if (vertex->data().value < 0) {
      vertex->data().value = context.current;
      context.index[&vertex->point()] = context.current;
    }
    hint = vertex->full_cell();
  }
  hull.affine_dimension = triangulation.current_dimension();
  hull.distinct_points = static_cast<std::int64_t>(triangulation.number_of_vertices());
  hull.fallback_tests = context.fallback_tests;
  if (hull.affine_dimension != d) return hull;
  const auto infinite = triangulation.infinite_vertex();
  for (auto cell = triangulation.full_cells_begin(); cell != triangulation.full_cells_end(); ++cell) {
    if (!triangulation.is_infinite(cell)) continue;
    HullFacet facet;
    facet.vertices.reserve(static_cast<std::size_t>(d));
    // Only vertices 0..current_dimension() are meaningful (CGAL issue 8967).
    int infinite_slot = -1;
    for (int i = 0; i <= d; ++i) {
      const auto vertex = cell->vertex(i);
      if (vertex == infinite) {
        infinite_slot = i;
      } else {
        facet.vertices.push_back(vertex->data().value);
      }
    }
    const auto neighbour = cell->neighbor(infinite_slot);
    facet.mirror = neighbour->vertex(cell->mirror_index(infinite_slot))->data().value;
    hull.facets.push_back(std::move(facet));
  }
  return hull;
}

}  // namespace detail
}  // namespace pqh::oracle
