// Checks of the polygon soup before it becomes a surface: indices, NaN/Inf, repeated corners, and
// edges that bound one face (holes) or more than two (fins); close vertices are merged and
// polygons fanned into triangles.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mesh_detail.h"

namespace pqh::io::detail {
namespace {

using Point = std::array<double, 3>;

// CAD exporters write one corner with different float roundings in neighbouring triangles, which
// leaves hairline cracks; vertices within 2^-20 (about 1e-6) of the largest coordinate are one.
// Each grid cell of that size keeps one representative, so merging costs O(n log n) on any input.
void merge_close_vertices(Soup& soup, std::vector<std::string>& notes) {
  constexpr double kMergeTolerance = 0x1p-20;
  double scale = 0.0;
  for (const Point& p : soup.points) scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  const double tolerance = kMergeTolerance * scale;
  const bool exact = !(tolerance >= std::numeric_limits<double>::min());
  using Cell = std::array<std::int64_t, 3>;
  std::map<Cell, std::vector<std::size_t>> representatives;  // one per cell, more only through rounding
  std::vector<Point> kept;
  std::vector<std::size_t> new_index(soup.points.size());
  std::size_t close = 0;
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const Point& p = soup.points[i];
    // Below the normal range the tolerance underflows: cells are then single doubles, so only
    // equal points merge and no cell collects many points.
    Cell cell{};
    for (std::size_t k = 0; k < 3; ++k) {
      cell[k] = exact ? std::bit_cast<std::int64_t>(p[k] + 0.0) : static_cast<std::int64_t>(std::floor(p[k] / tolerance));
    }
    bool merged = false;
    for (int dx = -1; dx <= 1 && !merged; ++dx) {
      for (int dy = -1; dy <= 1 && !merged; ++dy) {
        for (int dz = -1; dz <= 1 && !merged; ++dz) {
          const auto found = representatives.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (found == representatives.end()) continue;
          for (const std::size_t k : found->second) {
            const Point& q = kept[k];
            if (std::abs(p[0] - q[0]) <= tolerance && std::abs(p[1] - q[1]) <= tolerance &&
                std::abs(p[2] - q[2]) <= tolerance) {
              new_index[i] = k;
              close += p == q ? 0 : 1;
              merged = true;
              break;
            }
          }
        }
      }
    }
    if (merged) continue;
    new_index[i] = kept.size();
    representatives[cell].push_back(kept.size());
    kept.push_back(p);
  }
  for (auto& polygon : soup.polygons) {
    for (std::size_t& index : polygon) index = new_index[index];
  }
  soup.points = std::move(kept);
  if (close > 0) {
    notes.push_back("merged " + std::to_string(close) + " vertices lying within " + number(tolerance) +
                    " of another (hairline cracks between faces)");
  }
}

// Polygons become triangle fans from a corner whose fan triangles all turn the polygon's way
// (its Newell normal): any corner of a convex polygon, a reflex corner of a non-convex quad. A
// polygon no corner fans is refused rather than handed to a general triangulator, whose cost and
// robustness on hostile polygons are not bounded.
Outcome triangulate(Soup& soup) {
  std::vector<std::vector<std::size_t>> triangles;
  triangles.reserve(soup.polygons.size());
  const auto at = [&](std::size_t index) {
    const Point& p = soup.points[index];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    const std::size_t k = polygon.size();
    if (k == 3) {
      triangles.push_back(polygon);
      continue;
    }
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's method
    for (std::size_t i = 0; i < k; ++i) normal += at(polygon[i]).cross(at(polygon[(i + 1) % k]));
    if (!(normal.squaredNorm() > 0.0)) {
      return Outcome::invalid("face " + std::to_string(f) + " is degenerate: its " + std::to_string(k) +
                              " corners enclose no area");
    }
    bool done = false;
    for (std::size_t root = 0; root < k && !done; ++root) {
      const Eigen::Vector3d origin = at(polygon[root]);
      bool turns = true;
      for (std::size_t i = 1; i + 1 < k && turns; ++i) {
        const Eigen::Vector3d b = at(polygon[(root + i) % k]) - origin;
        const Eigen::Vector3d c = at(polygon[(root + i + 1) % k]) - origin;
        turns = b.cross(c).dot(normal) > 0.0;
      }
      if (!turns) continue;
      for (std::size_t i = 1; i + 1 < k; ++i) {
        triangles.push_back({polygon[root], polygon[(root + i) % k], polygon[(root + i + 1) % k]});
      }
      done = true;
    }
    if (!done) {
      return Outcome::invalid("face " + std::to_string(f) + ": a polygon of " + std::to_string(k) +
                              " corners that no corner fans into triangles (split it into convex faces)");
    }
  }
  soup.polygons = std::move(triangles);
  return Outcome::success();
}

}  // namespace

Outcome check_soup(Soup& soup, std::vector<std::string>& notes) {
  if (soup.polygons.empty()) {
    return Outcome::invalid(soup.points.empty() ? "empty: the file holds no vertices and no faces"
                                                : "empty: the file holds " + std::to_string(soup.points.size()) +
                                                      " vertices but no faces");
  }
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const Point& p = soup.points[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return Outcome::invalid("vertex " + std::to_string(v) + " has a coordinate that is NaN or Inf (" +
                              number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + ")");
    }
  }
  const std::size_t n = soup.points.size();
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    if (polygon.size() < 3) {
      return Outcome::invalid("face " + std::to_string(f) + " has " + std::to_string(polygon.size()) +
                              (polygon.size() == 1 ? " vertex" : " vertices") + "; a face needs at least 3");
    }
    for (const std::size_t index : polygon) {
      if (index >= n) {
        const auto signed_index = static_cast<std::int64_t>(index);
        return Outcome::invalid(signed_index < 0 ? "face " + std::to_string(f) +
                                                       " refers to a vertex before the first (a negative index)"
                                                 : "face " + std::to_string(f) + " refers to vertex " +
                                                       std::to_string(index) + ", but the file has " +
                                                       std::to_string(n) + " vertices");
      }
    }
  }
  merge_close_vertices(soup, notes);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    std::vector<std::size_t> corners = soup.polygons[f];
    std::sort(corners.begin(), corners.end());
    const auto repeated = std::adjacent_find(corners.begin(), corners.end());
    if (repeated != corners.end()) {
      return Outcome::invalid("face " + std::to_string(f) + " uses one vertex twice (at " + number(soup.points[*repeated][0]) +
                              " " + number(soup.points[*repeated][1]) + " " + number(soup.points[*repeated][2]) +
                              "): a degenerate face");
    }
  }
  // Each undirected edge must bound exactly two faces: one means a hole, three or more a fin.
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  for (const auto& polygon : soup.polygons) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const std::size_t a = polygon[i];
      const std::size_t b = polygon[(i + 1) % polygon.size()];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::size_t border = 0;
  for (const auto& [edge, faces] : edges) {
    if (faces > 2) {
      const Point& p = soup.points[edge.first];
      return Outcome::invalid("non-manifold surface: an edge at " + number(p[0]) + " " + number(p[1]) + " " +
                              number(p[2]) + " bounds " + std::to_string(faces) + " faces");
    }
    border += faces == 1 ? 1 : 0;
  }
  if (border > 0) {
    return Outcome::invalid("open surface: " + std::to_string(border) + " edges bound only one face (holes)");
  }
  return triangulate(soup);
}

}  // namespace pqh::io::detail
