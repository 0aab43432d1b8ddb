#pragma once
// The refit of a run's final facet that does not support the points (inside: the Lemma 2 facet;
// outside: the most negative one): Engine::refit_nearest. Part of Engine<D>; included by
// engine.cpp only.
//
// A facet built over nearly coplanar points (a degenerate new facet whose beyond-facet was not
// absorbed, see build_horizon) has a badly tilted hyperplane, whose answer can lie within its
// honest bound but far beyond the 1e-9 s contract (docs/design.md 5.12). qhull merges such facets
// into their coplanar neighbours; here the nearest one alone is refitted, after the run, as a merged facet:
// - the cloud: every point within the facet's width (thickness, reach, offset rounding) of it;
// - the candidate normals n': the cloud's least-spread direction (least_spread_plane: the last
//   right singular vector of its centred matrix) and the hyperplane through every d of its points
//   (while affordable);
// - every z in conv(P) has n'.z <= U = max_j n'.p_j, so the ball of radius Q, inside conv(P),
//   gives Q <= U: the merged facet's normal is the direction certify() bounds Q from above with.
// An outside ending whose facets' floors all lie above eps (`crossed`: a sliver's negative offset
// was rounding) is refitted the same way, as an inside one.
// The best n' is kept when it supports the points more tightly than the facet's own plane can.
// An inside facet that supports the points is refitted too when its bracket leaves the sign open
// and it lies beyond the band (`open`): the answer is then 0, and its plane cannot certify that;
// the cloud then takes every point within the facet's offset too.

#include <algorithm>
#include <cmath>
#include <limits>

#include "../flat.h"
#include "engine.h"

namespace pqh::hull {

// Dot products the refit may spend on hyperplanes through d cloud points (a few ms).
constexpr double kRefitBudget = 1 << 22;

template <int D>
double Engine<D>::lowest_offset(std::int32_t skip, double start) const {
  double lowest = start;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
    const FacetRecord<D>& facet = arena_[slot];
    if (!facet.live || slot == skip) continue;
    if (facet.offset - nearest_error(slot, false) >= lowest) continue;  // distance_floor is at least that
    lowest = std::min(lowest, distance_floor(slot));
  }
  return lowest;
}

template <int D>
bool Engine<D>::refit_nearest(std::int32_t nearest, double nearest_reach, EngineOutput& output, bool open,
                              bool crossed) {
  using Column = Eigen::Matrix<double, D, 1>;
  const auto at = [this](std::int32_t index) { return Eigen::Map<const Column>(point(index)); };
  const FacetRecord<D>& facet = arena_[nearest];
  if (!(nearest_reach > eps_) && !open) return false;  // the facet supports the points within rounding
  // Algorithm 1 as printed (verify_lemma2 false) may stop on a facet with points far beyond it;
  // that study mode keeps its literal answer.
  if (!input_.options.verify_lemma2) return false;
  const double width = std::max({facet.thickness, nearest_reach, nearest_error(nearest), open ? facet.offset : 0.0});
  std::vector<std::int32_t> cloud;
  for (std::int32_t index = 0; index < n_; ++index) {
    if (distance(facet, index) >= -width) cloud.push_back(index);
  }
  if (cloud.size() <= static_cast<std::size_t>(D)) return false;

  // Candidate normals: the cloud's least-spread direction, and the hyperplane through every d of
  // its points while that costs at most kRefitBudget dot products. Each gives Q <= U_n.
  std::vector<Column> candidates;
  {
    Points scaled(D, static_cast<Eigen::Index>(cloud.size()));
    for (std::size_t j = 0; j < cloud.size(); ++j) scaled.col(static_cast<Eigen::Index>(j)) = at(cloud[j]);
    const FlatPlane flat = least_spread_plane(scaled);
    if (flat.valid) {
      Column normal = flat.normal;
      if (normal.dot(Eigen::Map<const Column>(facet.normal.data())) < 0.0) normal = -normal;
      candidates.push_back(normal);
    }
  }
  double subsets = 1.0;
  for (int i = 0; i < D; ++i) subsets = subsets * static_cast<double>(cloud.size() - static_cast<std::size_t>(i)) / (i + 1);
  if (subsets * static_cast<double>(n_) <= kRefitBudget) {
    // The subsets in lexicographic order: the first D - 1 points change once every few subsets, so
    // their reflectors are made once for all the last points after them (RidgeSweep).
    std::array<std::size_t, D> pick{};
    for (int i = 0; i < D; ++i) pick[static_cast<std::size_t>(i)] = static_cast<std::size_t>(i);
    RidgeSweep<D> sweep;
    bool fixed = false;
    for (;;) {
      std::array<const double*, D> corners{};
      for (int i = 0; i < D; ++i) corners[static_cast<std::size_t>(i)] = point(cloud[pick[static_cast<std::size_t>(i)]]);
      if (!fixed) sweep.fix(corners), fixed = true;
      Vector<D> normal{};
      if (sweep.normal(corners, interior_.data(), normal)) candidates.push_back(Eigen::Map<const Column>(normal.data()));
      int i = D - 1;
      while (i >= 0 && pick[static_cast<std::size_t>(i)] == cloud.size() - D + static_cast<std::size_t>(i)) --i;
      if (i < 0) break;
      fixed = fixed && i == D - 1;
      ++pick[static_cast<std::size_t>(i)];
      for (int j = i + 1; j < D; ++j) pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
    }
  }

  // The best upper bound U over the candidates (a scan stops once it passes the best so far).
  double upper = std::numeric_limits<double>::infinity();
  Column best = Column::Zero();
  for (Column normal : candidates) {
    const double length = normal.norm();
    if (!(length > 0.0) || !normal.allFinite()) continue;
    normal /= length;
    double highest = -std::numeric_limits<double>::infinity();
    for (std::int32_t index = 0; index < n_ && highest < upper; ++index) {
      ++stats_.distance_tests;
      highest = std::max(highest, normal.dot(at(index)));
    }
    if (highest < upper) upper = highest, best = normal;
  }
  // Kept when n' supports the points more tightly than the facet's own plane moved out by its
  // reach (offset + reach, the old upper end): the lower end can only have risen.
  // An inside ending needs U > 0 (else n' itself says the origin is not inside, and the
  // facet's own answer, which quality() checks against Wolfe, stands).
  const bool inside = crossed || facet.offset > 0.0;
  if ((inside && !(upper > 0.0)) || !std::isfinite(upper) || !(upper + eps_ < facet.offset + nearest_reach)) return false;

  // The merged facet: the run's d vertices first, then the rest of the cloud n' was fitted to.
  Facet merged;
  merged.vertices.assign(facet.vertices.begin(), facet.vertices.end());
  for (const std::int32_t index : cloud) {
    if (std::find(merged.vertices.begin(), merged.vertices.end(), index) == merged.vertices.end()) {
      merged.vertices.push_back(index);
    }
  }
  merged.normal = Eigen::VectorXd(best);
  merged.offset = unscale(upper);
  output.nearest = std::move(merged);
  return true;
}

}  // namespace pqh::hull

