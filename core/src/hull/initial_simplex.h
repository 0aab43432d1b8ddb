#pragma once
// The initial simplex (Algorithm 1, line 1) and the first partition of the points into outside
// sets. Included by engine.cpp only.

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine.h"
#include "pqh/min_norm.h"

namespace pqh::hull {

// QuickHull's start: the two most distant of the axis-extreme points, then greedily the point
// furthest from the affine hull of those chosen so far (a pivoted Gram-Schmidt over all points).
// A big first simplex swallows most of a cube set at once and, being centred on the data, usually
// contains the origin of a force-closure set, so pqh reaches Lemma 1 after few expansions.
template <int D>
bool Engine<D>::build_initial_simplex(EngineOutput& output) {
  std::array<std::int32_t, 2 * D> extremes{};
  for (int axis = 0; axis < D; ++axis) {
    std::int32_t low = 0;
    std::int32_t high = 0;
    for (std::int32_t i = 1; i < n_; ++i) {
      if (point(i)[axis] < point(low)[axis]) low = i;
      if (point(i)[axis] > point(high)[axis]) high = i;
    }
    extremes[2 * axis] = low;
    extremes[2 * axis + 1] = high;
  }
  std::array<std::int32_t, D + 1> chosen{};
  double best = -1.0;
  for (std::size_t a = 0; a < extremes.size(); ++a) {
    for (std::size_t b = a + 1; b < extremes.size(); ++b) {
      double length2 = 0.0;
      for (int r = 0; r < D; ++r) {
        const double e = point(extremes[b])[r] - point(extremes[a])[r];
        length2 += e * e;
      }
      if (length2 > best) {
        best = length2;
        chosen[0] = extremes[a];
        chosen[1] = extremes[b];
      }
    }
  }
  const auto flat = [&output](int rank) {
    output.ending = EngineOutput::Ending::flat;
    output.status = Status::not_full_dimensional;
    output.simplex_rank = rank;
    return false;
  };
  if (std::sqrt(best) <= eps_) return flat(0);
  std::array<Vector<D>, D> basis{};
  double min_height = std::sqrt(best);
  const double* origin = point(chosen[0]);
  const auto residual = [&](const double* p, int rank, Vector<D>& r) {
    for (int c = 0; c < D; ++c) r[c] = p[c] - origin[c];
    // Two passes of modified Gram-Schmidt keep r orthogonal to the basis to rounding.
    for (int pass = 0; pass < 2; ++pass) {
      for (int b = 0; b < rank; ++b) {
        const double projection = dot<D>(basis[b].data(), r.data());
        for (int c = 0; c < D; ++c) r[c] -= projection * basis[b][c];
      }
    }
  };
  Vector<D> r;
  for (int k = 1; k <= D; ++k) {
    if (k > 1) {
      double best_height2 = -1.0;
      for (std::int32_t i = 0; i < n_; ++i) {
        residual(point(i), k - 1, r);
        const double height2 = dot<D>(r.data(), r.data());
        if (height2 > best_height2) {
          best_height2 = height2;
          chosen[k] = i;
        }
      }
      const double height = std::sqrt(best_height2);
      if (height <= eps_) return flat(k - 1);
      min_height = std::min(min_height, height);
    }
    if (k < D) {
      residual(point(chosen[k]), k - 1, r);
      const double length = std::sqrt(dot<D>(r.data(), r.data()));
      for (int c = 0; c < D; ++c) basis[k - 1][c] = r[c] / length;
    }
  }
  // The greedy heights only estimate the affine rank; below the threshold of affine_rank() (the
  // contract's definition of flat) let it decide.
  if (min_height < input_.tolerances.flat_check) {
    const int rank = affine_rank(*input_.scaled);
    if (rank < D) return flat(rank);
  }

  interior_.fill(0.0);
  for (std::int32_t vertex : chosen) {
    for (int c = 0; c < D; ++c) interior_[c] += point(vertex)[c] / (D + 1);
  }
  std::array<std::int32_t, D + 1> slots{};
  for (int j = 0; j <= D; ++j) slots[j] = arena_.allocate();
  for (int j = 0; j <= D; ++j) {
    FacetRecord<D>& facet = arena_[slots[j]];
    std::array<const double*, D> corners{};
    int m = 0;
    for (int c = 0; c <= D; ++c) {
      if (c == j) continue;
      facet.vertices[m] = chosen[c];
      facet.neighbours[m] = slots[c];  // the ridge without chosen[c] is shared with facet c
      corners[m] = point(chosen[c]);
      ++m;
    }
    set_plane(facet, facet_plane<D>(corners, interior_.data(), refine_aspect_, input_.options.exact_thin_planes), D - 1);  // as listed
  }
  // Too thin to orient (Options::orientation_factor): a 3-D slab 6.4e-14 s thick, about 3 eps, had
  // its centroid within rounding of the facets through the origin; one came out inside-out and the
  // answer was 7.2e-6 s against the exact 0 (corpus/quality_diff/regression-too-thin-to-orient.bin).
  double inradius = std::numeric_limits<double>::infinity();
  for (const std::int32_t slot : slots) {
    const FacetRecord<D>& facet = arena_[slot];
    inradius = std::min(inradius, facet.offset - dot<D>(facet.normal.data(), interior_.data()));
  }
  // (A guard for the bound: flat only when the greedy heights show the points in a slab that thin
  // too, so the width the bound adds stays far inside the band.)
  // The floors of the inside bound (Engine::distance_floor) by separation need c robustly inside.
  interior_certain_ = inradius > kInteriorMargin * eps_;
  const double margin = input_.options.orientation_factor * eps_;
  if (!(inradius > margin) && min_height <= (D + 1) * margin) {
    output.flat_width = std::ldexp(min_height, input_.exponent);
    return flat(D - 1);
  }
  stats_.points_added = D + 1;
  stats_.hyperplanes_created = D + 1;
  cone_.assign(slots.begin(), slots.end());
  return true;
}

// Every point goes to the outside set of the first simplex facet it lies beyond; the rest are
// coplanar (kept, see keep_if_coplanar) or inside and never looked at again.
template <int D>
void Engine<D>::partition_all() {
  // The simplex's own vertices lie on d facets each: they are neither outside nor coplanar points.
  // Facets 0 and 1 hold all d + 1 of them between them.
  const auto is_vertex = [&](std::int32_t index) {
    for (int f = 0; f < 2; ++f) {
      const auto& vertices = arena_[cone_[static_cast<std::size_t>(f)]].vertices;
      if (std::find(vertices.begin(), vertices.end(), index) != vertices.end()) return true;
    }
    return false;
  };
  for (std::int32_t i = 0; i < n_; ++i) {
    if (!is_vertex(i)) assign(i, cone_);
  }
  for (std::int32_t slot : cone_) add_facet_counts(slot);
}

}  // namespace pqh::hull
