// The main loop of Algorithm 1 and its three facet-selection policies, the results a run hands
// back, and the instantiations Engine<2> .. Engine<8>.
#include "engine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "anytime.h"
#include "expand.h"
#include "initial_simplex.h"
#include "refit.h"
#include "pqh/min_norm.h"

namespace pqh::hull {
namespace {

// Definition 4 asks whether the origin's projection lies in the facet; barycentric coordinates down
// to -1e-12 (relative, far above their rounding of ~d * u * condition) count as inside.
constexpr double kBarycentricTolerance = 1e-12;

}  // namespace

template <int D>
Engine<D>::Engine(const EngineInput& input)
    : input_(input),
      points_(input.scaled->data()),
      n_(static_cast<std::int32_t>(input.scaled->cols())),
#if PQH_MUTANT_invert_tolerance  // mutant: the coplanar tolerance with the wrong sign
      eps_(-input.tolerances.coplanar),
#else
      eps_(input.tolerances.coplanar),
#endif
      lever_factor_(2.0 * std::sqrt(static_cast<double>(D))),
      refine_aspect_((input.options.refine_thickness_factor * input.tolerances.scale / input.tolerances.coplanar - 1.0) /
                     lever_factor_) {}

// A facet's thickness. A backward-stable QR leaves the normal tilted by about eps * l / (s * h)
// (l: its longest edge, h: its thinnest height, here Plane::qr_height), which moves the distance
// of a point at lever L <= 2 sqrt(d) s by eps * 2 sqrt(d) * l / h. The case that forced it: bar grasp 52 of
// tests/core/hull_policies_test.cpp (sample_grasp(bar, 4, 8, 0.5, 52)), where three contacts on one
// face put 24 wrenches in one hyperplane; a triangle of it 1e4 times thinner than long tilted enough
// (1e-9) to put a coplanar wrench "beyond" it by more than eps, and its expansion from that point
// found no horizon to speak of, losing the point.
// A refined plane (refined_plane.h) carries a bound on its tilt instead, which moves a point's
// distance by at most tilt times its distance from the facet's vertices (the diameter, at most
// lever_factor s).
template <int D>
double Engine<D>::thickness(const Plane<D>& plane) const {
  if (plane.tilt > 0.0) return eps_ + lever_factor_ * input_.tolerances.scale * plane.tilt;
  return plane.qr_height > 0.0 ? eps_ * (1.0 + lever_factor_ * plane.max_edge / plane.qr_height)
                               : std::numeric_limits<double>::infinity();
}

template <int D>
void Engine<D>::set_plane(FacetRecord<D>& facet, const Plane<D>& plane, int apex_slot) const {
  facet.normal = plane.normal;
  facet.offset = plane.offset;
  facet.thickness = thickness(plane);
  facet.height_floor = plane.height_floor;
  facet.tilt = plane.tilt;
  facet.apex_slot = static_cast<std::int8_t>(apex_slot);
}

template <int D>
template <typename Targets>
void Engine<D>::assign(std::int32_t index, const Targets& targets) {
  std::int32_t nearest = -1;
  double nearest_height = -std::numeric_limits<double>::infinity();
  for (std::int32_t target : targets) {
    FacetRecord<D>& facet = arena_[target];
    const double height = distance(facet, index);
    if (height > facet.thickness) {
      add_outside(facet, index, height);
      return;
    }
    if (height > nearest_height) nearest_height = height, nearest = target;
  }
  keep_if_coplanar(index, nearest, nearest_height);
}

template <int D>
EngineOutput Engine<D>::run() {
  EngineOutput output;
  if (!build_initial_simplex(output)) {
    output.stats = stats_;
    return output;
  }
  // Warm the arena and the scratch for a typical run, so early expansions do not reallocate.
  arena_.reserve_for(static_cast<std::size_t>(std::min<std::int64_t>(4 * std::int64_t{n_} + 1024, 1 << 16)));
  partition_all();
  anytime_ = !std::isnan(input_.options.threshold) || input_.options.max_expansions >= 0 ||
             (input_.observer != nullptr && input_.observer->wants_bounds());
  const bool lemma_policy = input_.algorithm != Algorithm::quickhull;
  const bool use_heap = input_.algorithm == Algorithm::pqh_heap;
  Observer* observer = input_.observer;
  const std::int64_t cap = input_.options.iteration_factor * static_cast<std::int64_t>(n_) + 1000;
  bool lemma2_phase = false;
  std::int32_t nearest = -1;
  for (;;) {
    if (stats_.iterations >= cap) {
      output.ending = EngineOutput::Ending::failure;
      output.status = Status::iteration_limit;
      output.message = "the expansion cap of " + std::to_string(cap) + " was reached";
      output.stats = stats_;
      return output;
    }
    if (anytime_ && probe(output)) {
      output.stats = stats_;
      return output;
    }
    std::int32_t chosen;
    // Algorithm 1, lines 4-8: QuickHull's selection while some facet has a non-positive offset.
    // The paper writes `o < 0`, but a zero offset puts the origin on that facet's hyperplane, not
    // inside, and Lemma 1 needs every offset > 0. In floating point "> 0" means beyond the facet's
    // thickness (its rounding), since an offset within it can be <= 0 exactly. The count is kept as
    // facets come and go, which decides exactly what the loop over all facets would.
#if PQH_MUTANT_lemma1_sign  // mutant: the Lemma 1 test inverted (switch while the origin is outside)
    if (!lemma_policy || nonpositive_facets_ == 0) {
#else
    if (!lemma_policy || nonpositive_facets_ > 0) {
#endif
      lemma2_phase = false;
      chosen = quickhull_select();
      if (chosen < 0 && rescue_coplanar()) continue;
      if (chosen < 0) break;  // no outside set left: the full hull
    } else {
      if (!lemma2_phase) {
        lemma2_phase = true;
        if (use_heap && !heap_active_) {
          heap_active_ = true;
          for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
            if (arena_[slot].live) heap_.push_back({arena_[slot].offset, slot, arena_[slot].generation});
          }
          std::make_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) {
            return a.offset > b.offset || (a.offset == b.offset && a.slot > b.slot);
          });
        }
        if (observer) observer->on_lemma1_switch(*this);
      }
      // Lines 10-13: the facet nearest the origin; Lemma 2 when its outside set is empty.
      chosen = use_heap ? nearest_by_heap() : nearest_by_scan();
#if PQH_MUTANT_stop_nonempty  // mutant: Lemma 2 ignored, stop on the nearest facet at once
      if (true) {
#elif PQH_MUTANT_lemma2_as_printed  // mutant: Algorithm 1's line 11 alone, no look beyond the set
      if (arena_[chosen].outside_set.empty()) {
#else
      if (arena_[chosen].outside_set.empty() &&
          !(input_.options.verify_lemma2 && collect_beyond(chosen))) {
#endif
        if (input_.options.verify_lemma2 && rescue_coplanar()) continue;
        nearest = chosen;
        break;
      }
    }
    if (observer) observer->on_expand(*this, export_facet(chosen), arena_[chosen].furthest);
    if (!expand(chosen, output)) {
      output.stats = stats_;
      return output;
    }
  }
  if (nearest < 0) nearest = nearest_by_scan();
  stats_.terminated_early = outside_facets_ > 0;
  output.ending = arena_[nearest].offset > 0.0 ? EngineOutput::Ending::inside : EngineOutput::Ending::outside;
  output.nearest = export_facet(nearest);
  if (output.ending == EngineOutput::Ending::inside) {
    const double nearest_reach = reach(nearest);
    const double nearest_shortfall = shortfall(nearest);
    // The engine's own estimate of this facet's bracket: when it leaves the sign open and the
    // facet lies beyond the band, its plane cannot certify the answer 0, and a plane fitted
    // nearer may.
    const double bracket = std::max(nearest_reach + eps_ + nearest_error(nearest), nearest_shortfall);
    const double band = input_.options.decision_band_factor * input_.tolerances.scale;
    const bool open = arena_[nearest].offset <= bracket && arena_[nearest].offset > band;
    refit_nearest(nearest, nearest_reach, output, open);
  }
  output.skipped = skipped_;
  output.coned_dents = coned_dents_;
  // An outside ending on a facet whose negative offset is rounding, while every facet's floor
  // certifies the origin inside: the inside bracket of the refitted facet (a sliver whose negative
  // offset lies well within its error bound would otherwise answer 0 where force closure is owed).
  // (The nearest facet's floor first: on a clearly outside ending it ends the test.)
  const double nearest_floor = output.ending == EngineOutput::Ending::outside && interior_certain_
                                   ? distance_floor(nearest)
                                   : -std::numeric_limits<double>::infinity();
  if (nearest_floor > eps_ && lowest_offset(nearest, nearest_floor) > eps_) {
    const double nearest_reach = reach(nearest);
    if (refit_nearest(nearest, nearest_reach, output, false, true)) output.ending = EngineOutput::Ending::inside;
  }
  if (output.ending == EngineOutput::Ending::outside) {
    // A refitted plane that supports the points more tightly bounds Q from above more tightly.
    refit_nearest(nearest, reach(nearest), output);
  }
  if (output.ending == EngineOutput::Ending::outside) {
    std::int32_t facet = -1;
    const double value = definition4(facet);
    // No facet with a negative offset: the origin is on the hull's boundary (offset 0).
    output.definition4_distance = std::isfinite(value) ? unscale(value) : std::abs(output.nearest.offset);
  } else {
    output.definition4_distance = output.nearest.offset;
  }
  if (input_.options.keep_hull) output.hull = export_hull(true);
  if (output.ending == EngineOutput::Ending::inside) export_surface(output.surface);
  if (observer) observer->on_terminate(*this, &output.nearest);
  output.stats = stats_;
  return output;
}

// QuickHull's selection (QuickHullSelectFacet): the oldest facet with a non-empty outside set.
template <int D>
std::int32_t Engine<D>::quickhull_select() {
  while (queue_head_ < queue_.size()) {
    const auto [slot, generation] = queue_[queue_head_++];
    // A facet whose points all moved to a Lemma 2 candidate (collect_beyond) waits for nothing.
    if (arena_[slot].live && arena_[slot].generation == generation && !arena_[slot].outside_set.empty()) {
      return slot;
    }
  }
  queue_.clear();
  queue_head_ = 0;
  return -1;
}

// pqh, line 10 as printed: a brute-force scan of every live facet. Ties go to the lower slot, the
// same order the heap uses, so pqh and pqh-heap expand the same facets.
template <int D>
std::int32_t Engine<D>::nearest_by_scan() const {
  std::int32_t best = -1;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
#if PQH_MUTANT_nearest_is_furthest  // mutant: line 10 takes the facet with the largest offset
    if (arena_[slot].live && (best < 0 || arena_[slot].offset > arena_[best].offset)) best = slot;
#else
    if (arena_[slot].live && (best < 0 || arena_[slot].offset < arena_[best].offset)) best = slot;
#endif
  }
  return best;
}

// Lemma 2 needs the nearest facet to have no point beyond it, but a QuickHull outside set holds
// only the points assigned to that facet: a point beyond several facets sits in one set. So an
// empty outside set does not make a facet final, and Algorithm 1 as printed can stop early with too
// small a quality (`rbox 1000 D6 t1`: 0.1713 after 7 expansions; the hull's true 0.4877). The
// remaining outside points beyond the candidate therefore move to its outside set; a set whose
// bounding box lies below the candidate's hyperplane is skipped whole. Returns whether any moved.
template <int D>
bool Engine<D>::collect_beyond(std::int32_t slot) {
  FacetRecord<D>& candidate = arena_[slot];
  for (std::int32_t other = 0; other < arena_.slots(); ++other) {
    FacetRecord<D>& source = arena_[other];
    if (!source.live || other == slot || source.outside_set.empty()) continue;
    double reach = -candidate.offset;
    for (int c = 0; c < D; ++c) {
      const double weight = candidate.normal[static_cast<std::size_t>(c)];
      reach += weight > 0.0 ? weight * source.high[c] : weight * source.low[c];
    }
    if (reach <= candidate.thickness) continue;
    bool lost_furthest = false;
    std::vector<std::int32_t>& set = source.outside_set;
    for (std::size_t i = 0; i < set.size();) {
      const std::int32_t index = set[i];
      const double height = distance(candidate, index);
      if (height > candidate.thickness) {
        add_outside(candidate, index, height);
        lost_furthest = lost_furthest || index == source.furthest;
        set[i] = set.back();
        set.pop_back();
      } else {
        ++i;
      }
    }
    if (set.empty()) {
      --outside_facets_;
      source.furthest = -1;
      source.furthest_distance = 0.0;
    } else if (lost_furthest) {
      refresh_furthest(source);
    }
  }
  if (candidate.outside_set.empty()) return false;
  ++outside_facets_;
  queue_.emplace_back(slot, candidate.generation);
  return true;
}

// The rule for coplanar points when the run would end: a point within a facet's thickness but
// above its plane is outside the hull by a hair, in no outside set, so an expansion elsewhere
// does not test it and may build a facet it lies clearly beyond (docs/design.md 5.11). So before
// the run ends, each coplanar point walks from its facet to the neighbour it lies highest above while its
// height rises (qhull's qh_findbest); beyond some facet's thickness on the way it joins that
// facet's outside set and the run goes on. A point found so twice is set aside (skip_apex's rule), so this ends. Returns
// whether a point moved.
template <int D>
bool Engine<D>::rescue_coplanar() {
  bool moved = false;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
    if (!arena_[slot].live) continue;
    std::vector<std::int32_t>& set = arena_[slot].coplanar_set;
    for (std::size_t i = 0; i < set.size();) {
      const std::int32_t index = set[i];
      std::int32_t at = slot;
      double height = distance(arena_[slot], index);
      bool beyond = height > arena_[at].thickness;
      while (!beyond) {
        std::int32_t next = -1;
        double next_height = height;
        for (const std::int32_t neighbour : arena_[at].neighbours) {
          const double above = distance(arena_[neighbour], index);
          if (above > arena_[neighbour].thickness) {
            next = neighbour, next_height = above, beyond = true;
            break;
          }
          if (above > next_height) next = neighbour, next_height = above;
        }
        if (next < 0) break;
        at = next;
        height = next_height;
      }
      if (!beyond) {
        ++i;
        continue;
      }
      set[i] = set.back();
      set.pop_back();
      moved = true;
      if (rescued_.empty()) rescued_.assign(static_cast<std::size_t>(n_), false);
      if (rescued_[static_cast<std::size_t>(index)]) {
        skipped_.push_back(index);
        continue;
      }
      rescued_[static_cast<std::size_t>(index)] = true;
      FacetRecord<D>& target = arena_[at];
      if (target.outside_set.empty()) {
        ++outside_facets_;
        queue_.emplace_back(at, target.generation);
      }
      add_outside(target, index, height);
    }
  }
  return moved;
}

// The furthest point of a facet's outside set, after points left it (0 and -1 when it is empty).
template <int D>
void Engine<D>::refresh_furthest(FacetRecord<D>& facet) {
  facet.furthest = -1;
  facet.furthest_distance = facet.outside_set.empty() ? 0.0 : -INFINITY;
  for (std::int32_t index : facet.outside_set) {
    const double height = distance(facet, index);
    if (height > facet.furthest_distance) {
      facet.furthest_distance = height;
      facet.furthest = index;
    }
  }
}

// pqh-heap: entries of released (or recycled) slots are stale and skipped.
template <int D>
std::int32_t Engine<D>::nearest_by_heap() {
  const auto later = [](const HeapEntry& a, const HeapEntry& b) {
    return a.offset > b.offset || (a.offset == b.offset && a.slot > b.slot);
  };
  while (!heap_.empty()) {
    const HeapEntry& top = heap_.front();
#if PQH_MUTANT_heap_keeps_stale  // mutant: a stale heap entry (its slot recycled) is trusted
    if (arena_[top.slot].live) return top.slot;
#else
    if (arena_[top.slot].live && arena_[top.slot].generation == top.generation) return top.slot;
#endif
    std::pop_heap(heap_.begin(), heap_.end(), later);
    heap_.pop_back();
  }
  return nearest_by_scan();
}

template <int D>
void Engine<D>::add_facet_counts(std::int32_t slot) {
  const FacetRecord<D>& facet = arena_[slot];
  // Lemma 1 in floating point: an offset within the facet's thickness may be <= 0 exactly.
  if (facet.offset <= facet.thickness) ++nonpositive_facets_;
  if (!facet.outside_set.empty()) {
    ++outside_facets_;
    queue_.emplace_back(slot, facet.generation);
  }
  if (heap_active_) {
    heap_.push_back({facet.offset, slot, facet.generation});
    std::push_heap(heap_.begin(), heap_.end(), [](const HeapEntry& a, const HeapEntry& b) {
      return a.offset > b.offset || (a.offset == b.offset && a.slot > b.slot);
    });
  }
  // Keep the queue's dead prefix from growing without bound.
  if (queue_head_ > 4096 && queue_head_ * 2 > queue_.size()) {
    queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(queue_head_));
    queue_head_ = 0;
  }
}

template <int D>
void Engine<D>::remove_facet_counts(std::int32_t slot) {
  const FacetRecord<D>& facet = arena_[slot];
  if (facet.offset <= facet.thickness) --nonpositive_facets_;
  if (!facet.outside_set.empty()) --outside_facets_;
}

template <int D>
double Engine<D>::unscale(double value) const {
  return std::ldexp(value, input_.exponent);
}

template <int D>
Facet Engine<D>::export_facet(std::int32_t slot) const {
  const FacetRecord<D>& record = arena_[slot];
  Facet facet;
  facet.vertices.assign(record.vertices.begin(), record.vertices.end());
  facet.normal = Eigen::Map<const Eigen::VectorXd>(record.normal.data(), D);
  facet.offset = unscale(record.offset);
  facet.outside_set = record.outside_set;
  return facet;
}

template <int D>
std::vector<Facet> Engine<D>::export_hull(bool with_links) const {
  std::vector<std::int32_t> index(static_cast<std::size_t>(arena_.slots()), -1);
  std::vector<Facet> hull;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
    if (!arena_[slot].live) continue;
    index[static_cast<std::size_t>(slot)] = static_cast<std::int32_t>(hull.size());
    hull.push_back(export_facet(slot));
  }
  if (with_links) {
    std::size_t k = 0;
    for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
      if (!arena_[slot].live) continue;
      for (std::int32_t next : arena_[slot].neighbours) {
        hull[k].neighbours.push_back(next >= 0 ? index[static_cast<std::size_t>(next)] : -1);
      }
      ++k;
    }
  }
  return hull;
}

// The live facets as certify() reads them (pqh/certify.h): vertices, neighbours by index in the
// list, and for each facet a direction that its vertices lie far along: its normal, or, where
// that normal is rounding (a sliver: some vertex lies below its plane beyond eps), the direction
// of Wolfe's certificate for the facet's own simplex, which is then its distance from the origin;
// so does a facet whose vertices do not lie clearly beyond the origin along it.
template <int D>
void Engine<D>::export_surface(Surface& surface) const {
  std::vector<std::int32_t> index(static_cast<std::size_t>(arena_.slots()), -1);
  std::int32_t count = 0;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
    if (arena_[slot].live) index[static_cast<std::size_t>(slot)] = count++;
  }
  const auto size = static_cast<std::size_t>(count) * D;
  surface.vertices.resize(size);
  surface.neighbours.resize(size);
  surface.normals.resize(size);
  std::size_t at = 0;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
    const FacetRecord<D>& facet = arena_[slot];
    if (!facet.live) continue;
    for (int i = 0; i < D; ++i, ++at) {
      surface.vertices[at] = facet.vertices[static_cast<std::size_t>(i)];
      const std::int32_t next = facet.neighbours[static_cast<std::size_t>(i)];
      surface.neighbours[at] = next >= 0 ? index[static_cast<std::size_t>(next)] : -1;
      surface.normals[at] = facet.normal[static_cast<std::size_t>(i)];
    }
    double lowest = INFINITY;
    for (const std::int32_t v : facet.vertices) lowest = std::min(lowest, dot<D>(facet.normal.data(), point(v)));
    if (lowest >= facet.offset - eps_ && lowest > eps_) continue;
    Points simplex(D, D);
    for (int i = 0; i < D; ++i) simplex.col(i) = Eigen::Map<const Eigen::VectorXd>(point(facet.vertices[static_cast<std::size_t>(i)]), D);
    const MinNormResult nearest = min_norm_point(simplex);
    if (nearest.status != Status::ok || nearest.separating.size() != D) continue;
    for (int i = 0; i < D; ++i) surface.normals[at - D + static_cast<std::size_t>(i)] = nearest.separating(i);
  }
}

template <int D>
std::vector<Facet> Engine<D>::facets() const {
  return export_hull(true);
}

// Rounding in a facet's offset. Its normal is the last column of a backward-stable QR of edges
// that carry about eps of rounding, so it tilts by at most about eps / min_height (min_height: the
// thinnest height of the facet's simplex, from the same QR). The hyperplane still passes through
// its vertices, so the tilt moves the origin's offset by tilt * |vertex - foot|, where the foot
// (offset * normal) is the origin's projection and |vertex - foot|^2 = |vertex|^2 - offset^2.
// It is the error of the plane the facet holds, so it rebuilds that plane's own QR, in the order
// set_plane() recorded (apex last): the order the facet lists its vertices in gave another QR
// (see thinnest_height in geometry.h). `tight` false takes Plane::height_floor instead, an upper
// bound on the same error at no cost.
template <int D>
double Engine<D>::nearest_error(std::int32_t slot, bool tight) const {
  const FacetRecord<D>& facet = arena_[slot];
  double lever2 = 0.0;
  for (const std::int32_t vertex : facet.vertices) {
    const double* p = point(vertex);
    lever2 = std::max(lever2, dot<D>(p, p) - facet.offset * facet.offset);
  }
  const double lever = std::sqrt(std::max(lever2, 0.0));
  // A refined normal: the tilt moves the offset by tilt * |vertex - foot|, plus tilt^2 |offset|.
  if (facet.tilt > 0.0) return eps_ + facet.tilt * (lever + facet.tilt * std::fabs(facet.offset));
  double height = facet.height_floor;
  if (tight) {
    std::array<const double*, D> corners{};
    int m = 0;
    for (int i = 0; i < D; ++i) {
      if (i != facet.apex_slot) corners[static_cast<std::size_t>(m++)] = point(facet.vertices[static_cast<std::size_t>(i)]);
    }
    corners[D - 1] = point(facet.vertices[static_cast<std::size_t>(facet.apex_slot)]);
    height = plane_through<D>(corners, interior_.data(), true).min_height;
  }
  if (!(height > 0.0)) return std::numeric_limits<double>::infinity();
  return eps_ * (1.0 + lever / height);
}

// How far the hull of all points reaches beyond a facet's hyperplane. Points dropped as coplanar
// (within a thick facet's thickness), facets absorbed by the degenerate-facet rule and the small
// non-convexities those rules leave all move the true hull outward past the facets built; bounding
// each rule's loss a priori misses how a thin new facet amplifies them (thin-shell-001 of the
// corpus in quickhull mode: a vertex 4.5e-10 above the nearest facet, a fifth of the bound the
// rules gave). One pass over the points measures the loss instead, at the cost of n dot products
// (a few microseconds at n = 10k, against the milliseconds of the run).
template <int D>
double Engine<D>::reach(std::int32_t slot, double stop) {
  const FacetRecord<D>& facet = arena_[slot];
  double highest = 0.0;
  for (std::int32_t index = 0; index < n_ && !(highest > stop); ++index) highest = std::max(highest, distance(facet, index));
  return highest;
}

// How far the exact Q may fall below nearest's offset. The partial hull's facets enclose the ball
// of radius min_F offset_F, but each offset carries its own rounding (nearest_error), so the
// exact facets enclose the ball of radius min_F (offset_F - nearest_error(F)), which a thin facet
// other than the nearest can undercut (needle facets whose offsets are uncertain by far more than
// the nearest facet's).
// lowest_offset() skips a facet whose offset less its error by Plane::height_floor cannot undercut
// the lowest so far. The skip once took the smallest |R_kk| of the listed order as the height,
// which did not bound the error (geometry.h, thinnest_height).
template <int D>
double Engine<D>::shortfall(std::int32_t nearest) const {
  return arena_[nearest].offset - lowest_offset(nearest, distance_floor(nearest));
}

// A lower bound on the distance from the origin to a facet's simplex (distance_floor). offset
// - nearest_error bounds the exact hyperplane's offset. And for any unit n, |x| >= n . x >= min over
// the vertices of n . v on the simplex (a linear function is least at a vertex), with eps for the
// rounding of those dot products, which needs no bound on the tilt: with the facet's own normal
// it is the offset less the vertices' spread about the plane, which the QR keeps at rounding.
// That one counts only where its hyperplane also separates the simplex from the segment from the
// interior point c to the origin (n . x <= max(n . c, 0) on it; separated_low): then the segment
// meets no facet, so the origin lies inside the closed surface of facets as c does. That needs c
// inside it, which the initial simplex's inradius certifies (interior_certain_); without that, the
// separations alone can claim a distance the origin does not have. Where a sliver's plane is
// rounding (two pairs of vertices nearly parallel), its tilt bound (with the true thinnest height)
// is far wider than that spread.
template <int D>
double Engine<D>::separated_low(std::int32_t slot, const double* normal) const {
  if (!interior_certain_) return -std::numeric_limits<double>::infinity();
  double low = std::numeric_limits<double>::infinity();
  for (const std::int32_t vertex : arena_[slot].vertices) low = std::min(low, dot<D>(normal, point(vertex)));
  low -= eps_;
  return low > std::max(dot<D>(normal, interior_.data()), 0.0) + eps_ ? low : -std::numeric_limits<double>::infinity();
}

// The facet's own normal first, then its neighbours': a sliver lies within rounding of the
// hyperplanes of the facets across its long ridges.
template <int D>
double Engine<D>::distance_floor(std::int32_t slot) const {
  const FacetRecord<D>& facet = arena_[slot];
  double best = std::max(facet.offset - nearest_error(slot), separated_low(slot, facet.normal.data()));
  if (best > 0.0 && best >= facet.offset - 2.0 * eps_) return best;
  for (const std::int32_t next : facet.neighbours) {
    if (next >= 0 && arena_[next].live) best = std::max(best, separated_low(slot, arena_[next].normal.data()));
  }
  return best;
}

// Definition 4 over the facets with negative offset: |o(P, 0)| when the origin's projection lies in
// the facet, else the nearest vertex's distance. Both are >= |offset|, so facets taken in order of
// |offset| stop as soon as |offset| exceeds the best value found.
template <int D>
double Engine<D>::definition4(std::int32_t& best_facet) const {
  std::vector<std::pair<double, std::int32_t>> candidates;
  for (std::int32_t slot = 0; slot < arena_.slots(); ++slot) {
    if (arena_[slot].live && arena_[slot].offset < 0.0) candidates.emplace_back(-arena_[slot].offset, slot);
  }
  std::sort(candidates.begin(), candidates.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [magnitude, slot] : candidates) {
    if (magnitude >= best) break;
    const FacetRecord<D>& facet = arena_[slot];
    // Barycentric coordinates of the foot offset * normal, from the normal equations of its edge
    // expansion (the foot lies in the facet's hyperplane): a diagnostic, so their squared
    // conditioning is acceptable.
    double edges[D - 1][D];
    double foot[D];
    const double* base = point(facet.vertices[0]);
    for (int r = 0; r < D; ++r) {
      foot[r] = facet.offset * facet.normal[static_cast<std::size_t>(r)] - base[r];
      for (int c = 1; c < D; ++c) edges[c - 1][r] = point(facet.vertices[static_cast<std::size_t>(c)])[r] - base[r];
    }
    double gram[D - 1][D - 1];
    double lambda[D - 1];
    for (int i = 0; i < D - 1; ++i) {
      lambda[i] = dot<D>(edges[i], foot);
      for (int j = 0; j < D - 1; ++j) gram[i][j] = dot<D>(edges[i], edges[j]);
    }
    bool inside = solve_in_place<D - 1>(gram, lambda);
    double lambda0 = 1.0;
    for (int i = 0; i < D - 1; ++i) {
      lambda0 -= lambda[i];
      inside = inside && lambda[i] >= -kBarycentricTolerance;
    }
    inside = inside && lambda0 >= -kBarycentricTolerance;
    double value;
    if (inside) {
      value = magnitude;
    } else {
      value = std::numeric_limits<double>::infinity();
      for (std::int32_t vertex : facet.vertices) {
        const double* p = point(vertex);
        value = std::min(value, std::sqrt(dot<D>(p, p)));
      }
    }
    if (value < best) {
      best = value;
      best_facet = slot;
    }
  }
  return best;
}

template class Engine<2>;
template class Engine<3>;
template class Engine<4>;
template class Engine<5>;
template class Engine<6>;
template class Engine<7>;
template class Engine<8>;

}  // namespace pqh::hull
