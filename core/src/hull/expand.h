#pragma once
// One QuickHull expansion (Algorithm 1, line 15): the facets visible from the apex, their horizon,
// the cone of new facets from the apex over the horizon ridges, and the partition of the visible
// facets' outside sets among the new facets. Included by engine.cpp only.

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine.h"

namespace pqh::hull {

template <int D>
bool Engine<D>::expand(std::int32_t facet, EngineOutput& output) {
  const std::int32_t apex = arena_[facet].furthest;
  // The dent rule absorbs at eps first; when that ends in a set-aside apex (or no horizon), the
  // expansion is found again with the rule at the thickness alone (see absorb_for_convexity).
  for (strict_dents_ = true;; strict_dents_ = false) {
    ++stamp_;
    visible_.clear();
    visible_head_ = 0;
    belt_.clear();
    eps_absorbed_ = false;
    FacetRecord<D>& start = arena_[facet];
    start.mark = stamp_;
    start.visible = true;
    start.apex_distance = start.furthest_distance;
    visible_.push_back(facet);
    // Each round either settles the horizon or absorbs at least one more facet, so at most
    // live_count rounds run.
    do {
      grow_visible(apex);
    } while (build_horizon(apex));
    const bool loses = !horizon_.empty() && !pinched_ && loses_a_vertex();
    const bool skip = !horizon_.empty() && (pinched_ || dented_ || loses);
    if (strict_dents_ && eps_absorbed_ && (skip || horizon_.empty())) {
      for (const std::int32_t slot : visible_) arena_[slot].visible = false;
      continue;
    }
    // Options::cone_dents: a dent alone (the horizon closed, no vertex lost) is coned as it is.
    const bool cone_the_dent = skip && input_.options.cone_dents && !pinched_ && !loses;
    if (skip && !cone_the_dent) {
      skip_apex(facet, apex);
      return true;
    }
    if (cone_the_dent) coned_dents_.push_back(apex);
    break;
  }
  if (horizon_.empty() || !build_cone(apex, output)) {
    output.ending = EngineOutput::Ending::failure;
    output.status = Status::numerical_failure;
    if (output.message.empty()) {
      output.message = "the facets visible from point " + std::to_string(apex) +
                       " have no horizon: the hull is numerically inconsistent";
    }
    return false;
  }
  partition_visible(apex);
  for (std::int32_t slot : visible_) {
    remove_facet_counts(slot);
    arena_.release(slot);
  }
  for (std::int32_t slot : cone_) add_facet_counts(slot);
  ++stats_.points_added;
  ++stats_.iterations;
  return true;
}

// Breadth-first search from the facets found visible so far. A facet is visible when the apex lies
// beyond it by more than its thickness: a coplanar neighbour stays, and the new facet through the
// shared ridge lies within that thickness of its hyperplane.
template <int D>
void Engine<D>::grow_visible(std::int32_t apex) {
  do {
    while (visible_head_ < visible_.size()) {
      const std::int32_t slot = visible_[visible_head_++];
      for (int i = 0; i < D; ++i) {
        const std::int32_t next = arena_[slot].neighbours[static_cast<std::size_t>(i)];
        FacetRecord<D>& neighbour = arena_[next];
        if (neighbour.mark == stamp_) continue;
        neighbour.mark = stamp_;
        neighbour.apex_distance = distance(neighbour, apex);
        neighbour.visible = neighbour.apex_distance > neighbour.thickness || bridges(next, apex);
        if (neighbour.visible) {
          visible_.push_back(next);
        } else if (neighbour.apex_distance >= -neighbour.thickness && !(neighbour.apex_distance > eps_)) {
          belt_.push_back(next);
        }
      }
    }
  } while (beyond_the_belt(apex));
}

// The facets an apex lies on (within their thickness, not above eps) can form a belt that cuts the
// facets it sees into parts; a grasp's contacts give exact coplanarities, and the apex then lies
// exactly on the belt's planes. Exactly, every facet the apex lies beyond is visible, so a facet
// beyond its thickness reached across the belt joins the visible set as a second seed, and the
// belt itself stays: coning from a point on a facet's hyperplane over the ridge it shares with a
// visible facet gives a new facet in that hyperplane. The visible set may then have several
// parts, each with its own closed horizon; removing them from the surface and coning each keeps a
// closed surface (docs/design.md 5.7). The search runs only when the expansion met such a facet,
// walks only facets the apex does not lie clearly below, crosses at most kBeltDepth of them, and
// takes a facet only beyond its thickness and degenerate_height: nearer, coning it from the
// belt's own hyperplane folds the hull instead.
template <int D>
bool Engine<D>::beyond_the_belt(std::int32_t apex) {
  if (belt_.empty()) return false;
  ++bridge_stamp_;
  bridge_path_.clear();
  for (const std::int32_t slot : belt_) {
    FacetRecord<D>& facet = arena_[slot];
    if (facet.visible || facet.bridge_mark == bridge_stamp_) continue;
    facet.bridge_mark = bridge_stamp_;
    bridge_path_.push_back(slot);
  }
  belt_.clear();
  std::size_t layer_end = bridge_path_.size();
  int depth = 0;
  for (std::size_t head = 0; head < bridge_path_.size(); ++head) {
    if (head == layer_end) {
      if (++depth == kBeltDepth) break;
      layer_end = bridge_path_.size();
    }
    const FacetRecord<D>& from = arena_[bridge_path_[head]];
    for (int i = 0; i < D; ++i) {
      const std::int32_t next = from.neighbours[static_cast<std::size_t>(i)];
      FacetRecord<D>& far = arena_[next];
      if ((far.visible && far.mark == stamp_) || far.bridge_mark == bridge_stamp_) continue;
      far.bridge_mark = bridge_stamp_;
      const double height = far.mark == stamp_ ? far.apex_distance : distance(far, apex);
      if (height > std::max(far.thickness, input_.tolerances.degenerate_height) && far.mark != stamp_) {
        if (static_cast<std::int64_t>(visible_.size()) + 1 >= arena_.live_count()) return false;
        far.mark = stamp_;
        far.apex_distance = height;
        far.visible = true;
        visible_.push_back(next);
        return true;
      }
      if (height >= -far.thickness) bridge_path_.push_back(next);
    }
  }
  return false;
}

// Bridges (docs/design.md 5.7): a facet the apex lies above, but within its thickness, is not
// visible by itself, yet a facet across its other ridges may be, and the search reaches that one
// only through it. Exactly, the facets an apex lies above are connected; the thickness can cut
// them apart. So such a facet is made visible when the apex lies above it by more than eps (the
// sign is not rounding: exact QuickHull sees it too) and a chain of such facets, none tested yet
// this expansion, leads from it to a facet the apex lies beyond by more than that facet's
// thickness. A search that finds none marks every facet it reached (bridge_dead): facets only get
// tested, never untested, as the expansion goes on, so no later search from them can succeed.
template <int D>
bool Engine<D>::bridges(std::int32_t slot, std::int32_t apex) {
  FacetRecord<D>& facet = arena_[slot];
  if (!(facet.apex_distance > eps_) || facet.bridge_dead == stamp_) return false;
  if (static_cast<std::int64_t>(visible_.size()) + 1 >= arena_.live_count()) return false;
  ++bridge_stamp_;
  bridge_path_.clear();
  bridge_path_.push_back(slot);
  facet.bridge_mark = bridge_stamp_;
  for (std::size_t head = 0; head < bridge_path_.size(); ++head) {
    const FacetRecord<D>& from = arena_[bridge_path_[head]];
    for (int i = 0; i < D; ++i) {
      const std::int32_t next = from.neighbours[static_cast<std::size_t>(i)];
      FacetRecord<D>& far = arena_[next];
      if (far.mark == stamp_ || far.bridge_mark == bridge_stamp_ || far.bridge_dead == stamp_) continue;
      far.bridge_mark = bridge_stamp_;
      const double height = distance(far, apex);
      if (height > far.thickness) return true;
      if (height > eps_) bridge_path_.push_back(next);
    }
  }
  for (const std::int32_t seen : bridge_path_) arena_[seen].bridge_dead = stamp_;
  return false;
}

// Collects the horizon ridges and the hyperplane of each new facet. Returns true when it absorbed
// a facet, so the caller grows the visible set again.
//
// Ill-conditioned new facets (docs/design.md 5.3): a new facet whose apex lies within
// degenerate_height of its ridge's affine hull, with an unrefined plane, gets a normal tilted by
// rounding (~ eps * edge / height). When the apex is also coplanar with the facet N beyond that
// ridge (within N's thickness), N is absorbed, like qhull's merge of a coplanar horizon facet, and
// the bad facet is never built: coning over N's region from a point in N's hyperplane keeps N's
// vertices on the hull, and Engine::reach measures the hull that results. An apex clearly below N
// is not absorbed (coning over N's ridges from below its hyperplane would leave N's far vertices
// outside); nor is N when absorbing it would leave no facet outside the visible region. A refined
// plane (tilt > 0) has a certified normal whatever its aspect: that facet is built, and the dent
// rule below judges its convexity.
template <int D>
bool Engine<D>::build_horizon(std::int32_t apex) {
  horizon_.clear();
  planes_.clear();
  ridge_begin_.clear();
  for (std::int32_t slot : visible_) {
    ridge_begin_.push_back(static_cast<std::uint32_t>(horizon_.size()));
#if PQH_MUTANT_horizon_off_by_one  // mutant: the ridge opposite each facet's last vertex is missed
    for (int i = 0; i < D - 1; ++i) {
#else
    for (int i = 0; i < D; ++i) {
#endif
      const std::int32_t next = arena_[slot].neighbours[static_cast<std::size_t>(i)];
      if (!arena_[next].visible) horizon_.push_back({slot, i, next});
    }
  }
  ridge_begin_.push_back(static_cast<std::uint32_t>(horizon_.size()));
  const double degenerate = input_.tolerances.degenerate_height;
  bool absorbed = false;
  const auto absorb = [&](std::int32_t slot) {
    FacetRecord<D>& beyond = arena_[slot];
    if (beyond.visible || beyond.apex_distance < -beyond.thickness) return false;
    if (static_cast<std::int64_t>(visible_.size()) + 1 >= arena_.live_count()) return false;
    beyond.visible = true;
    visible_.push_back(slot);
    absorbed = true;
    return true;
  };
  for (const HorizonRidge& ridge : horizon_) {
    const FacetRecord<D>& visible = arena_[ridge.visible];
    std::array<const double*, D> corners{};
    int m = 0;
    for (int j = 0; j < D; ++j) {
      if (j != ridge.slot) corners[static_cast<std::size_t>(m++)] = point(visible.vertices[static_cast<std::size_t>(j)]);
    }
    corners[D - 1] = point(apex);
    planes_.push_back(facet_plane<D>(corners, interior_.data(), refine_aspect_, input_.options.exact_thin_planes));
    // A refined plane (tilt > 0) has a certified normal however thin its simplex: it is built.
    if (planes_.back().apex_height < degenerate && !(planes_.back().tilt > 0.0)) absorb(ridge.beyond);
  }
  if (absorbed) return true;
  // The cone's sub-ridges (each new facet's ridges through the apex), keyed on their other
  // vertices: on a closed horizon each occurs exactly twice. More means the visible region is
  // pinched there, which happens when the apex is coplanar with facets beyond the horizon (a
  // grasp's ellipse of wrenches, e.g. bar grasp 170 with k = 32): absorbing the coplanar ones
  // removes the pinch.
  sub_ridges_.clear();
  for (std::size_t k = 0; k < horizon_.size(); ++k) {
    const HorizonRidge& ridge = horizon_[k];
    const FacetRecord<D>& visible = arena_[ridge.visible];
    // The ridge's vertices, sorted once: each sub-ridge's key leaves one of them out.
    std::array<std::int32_t, D - 1> sorted{};
    for (int v = 0, m = 0; v < D && m < D - 1; ++v) {
      if (v != ridge.slot) sorted[static_cast<std::size_t>(m++)] = visible.vertices[static_cast<std::size_t>(v)];
    }
    std::sort(sorted.begin(), sorted.end());
    for (int j = 0; j < D; ++j) {
      if (j == ridge.slot) continue;
      SubRidge sub{};
      const std::int32_t left_out = visible.vertices[static_cast<std::size_t>(j)];
      int m = 0;
      for (const std::int32_t v : sorted) {  // a facet's vertices are distinct: D - 2 keys
        if (v != left_out && m < static_cast<int>(sub.key.size())) sub.key[static_cast<std::size_t>(m++)] = v;
      }
      sub.facet = static_cast<std::int32_t>(k);
      sub.slot = j;
      sub_ridges_.push_back(sub);
    }
  }
  pinched_ = false;
  dented_ = false;
  if (pair_by_hash()) return absorb_for_convexity(absorb);
  // A key seen other than twice: sort to find the groups, and absorb what can be absorbed.
  std::sort(sub_ridges_.begin(), sub_ridges_.end());
  for (std::size_t i = 0; i < sub_ridges_.size();) {
    std::size_t end = i + 1;
    while (end < sub_ridges_.size() && sub_ridges_[end].key == sub_ridges_[i].key) ++end;
    if (end - i != 2) {
      bool repaired = false;
      for (std::size_t j = i; j < end; ++j) {
        repaired = absorb(horizon_[static_cast<std::size_t>(sub_ridges_[j].facet)].beyond) || repaired;
      }
      pinched_ = pinched_ || !repaired;
    }
    i = end;
  }
  if (!absorbed) pinched_ = true;  // a bad key that absorbed nothing cannot be coned
  return absorbed;
}

// Dents (docs/design.md 5.5 and 5.6): two new facets sharing a sub-ridge through the apex must be
// convex there, as must a new facet and the facet beyond its ridge, to within the new facet's
// thickness. A facet beyond a dent that the apex lies above is absorbed, as qhull merges a coplanar
// horizon facet, and the horizon is built again; that is what exact QuickHull does (the facet is
// visible), so it is done for any dent beyond eps (strict_dents_), not only beyond the thickness.
// One the apex lies on or below stays, since coning over it from below would leave its far vertices
// outside. When nothing can be absorbed, dented_ makes expand() set the apex aside (skip_apex), and
// when an absorption at eps leads to a set-aside apex anyway, expand() finds the expansion again
// with absorption at the thickness alone.
// - A horizon ridge of an absorbed facet is tested even when the apex lies below the facet beyond.
// - A ridge's test is skipped only when the apex lies below the beyond facet by more than eps and
//   the visible facet is truly visible: exact convexity holds there (height exactly 0 is not below).
// - A dent beyond the thickness that no facet the apex lies above can repair is tried once more
//   with the facets the apex lies within eps of, above or below, for an apex beyond the decision
//   band above its facet: the sign of such a height is rounding, and the dent is the evidence that
//   the apex sees the facet.
// - Rounding can also fold a cone two ridges away, where no test next to a ridge sees it: a new
//   facet whose ridge the apex sees within thickness is also tested against its mates' mates and
//   the far vertex beyond each mate, across flat sub-ridges only (a mate counts when its far vertex
//   lies within the facet's thickness of the facet's hyperplane). That restriction is a judgement,
//   not a proof; design.md 5.6 measures its cost. A dent found so is repaired like one next to a
//   ridge.
template <int D>
template <typename Absorb>
bool Engine<D>::absorb_for_convexity(const Absorb& absorb) {
  const auto height = [&](const Plane<D>& plane, std::int32_t index) {
    return dot<D>(plane.normal.data(), point(index)) - plane.offset;
  };
  const auto absorb_above = [&](std::int32_t slot) {
    return arena_[slot].apex_distance > 0.0 && absorb(slot);
  };
  const double band = input_.options.decision_band_factor * input_.tolerances.scale;
  const auto absorb_coplanar = [&](std::int32_t slot) {
    return arena_[visible_.front()].apex_distance > band && !(std::fabs(arena_[slot].apex_distance) > eps_) &&
           absorb(slot);
  };
  // The beyond facet's vertex off a horizon ridge (-1 once that facet is absorbed).
  const auto off_ridge = [&](const HorizonRidge& ridge) -> std::int32_t {
    const FacetRecord<D>& beyond = arena_[ridge.beyond];
    if (beyond.visible) return -1;
    for (int j = 0; j < D; ++j) {
      if (beyond.neighbours[static_cast<std::size_t>(j)] == ridge.visible) return beyond.vertices[static_cast<std::size_t>(j)];
    }
    return -1;
  };
  bool absorbed = false;
  // mates_[D k + j]: the new facet across k's sub-ridge without visible.vertices[j], when that
  // one's far vertex lies within k's thickness of k's hyperplane (a flat sub-ridge); else -1.
  mates_.assign(horizon_.size() * D, -1);
  for (const auto& [a, b] : pairs_) {
    const HorizonRidge& ridge_a = horizon_[static_cast<std::size_t>(a.facet)];
    const HorizonRidge& ridge_b = horizon_[static_cast<std::size_t>(b.facet)];
    const Plane<D>& plane_a = planes_[static_cast<std::size_t>(a.facet)];
    const Plane<D>& plane_b = planes_[static_cast<std::size_t>(b.facet)];
    // Each new facet's vertex opposite the shared sub-ridge is the one the other lacks.
    const std::int32_t far_a = arena_[ridge_a.visible].vertices[static_cast<std::size_t>(a.slot)];
    const std::int32_t far_b = arena_[ridge_b.visible].vertices[static_cast<std::size_t>(b.slot)];
    stats_.distance_tests += 2;
    const double height_a = height(plane_a, far_b);
    const double height_b = height(plane_b, far_a);
    const bool beyond_thickness = height_a > thickness(plane_a) || height_b > thickness(plane_b);
    if (height_a > -thickness(plane_a)) mates_[static_cast<std::size_t>(a.facet) * D + static_cast<std::size_t>(a.slot)] = b.facet;
    if (height_b > -thickness(plane_b)) mates_[static_cast<std::size_t>(b.facet) * D + static_cast<std::size_t>(b.slot)] = a.facet;
    if (beyond_thickness || (strict_dents_ && (height_a > eps_ || height_b > eps_))) {
      bool first = absorb_above(ridge_a.beyond);
      bool second = absorb_above(ridge_b.beyond);
      if (beyond_thickness && !(first || second)) {
        first = absorb_coplanar(ridge_a.beyond);
        second = absorb_coplanar(ridge_b.beyond);
      }
      absorbed = absorbed || first || second;
      if (beyond_thickness) {
        dented_ = dented_ || !(first || second);
      } else {
        eps_absorbed_ = eps_absorbed_ || first || second;
      }
    }
  }
  for (std::size_t k = 0; k < horizon_.size(); ++k) {
    const HorizonRidge& ridge = horizon_[k];
    const FacetRecord<D>& beyond = arena_[ridge.beyond];
    if (beyond.visible) continue;
    // Below the beyond facet, exact convexity holds at the ridge only when the visible facet is
    // truly visible; across an absorbed one (the apex within its thickness) it must be tested.
    const FacetRecord<D>& seen = arena_[ridge.visible];
    if (beyond.apex_distance < -eps_ && seen.apex_distance > seen.thickness) continue;
    // The beyond facet's vertex off the ridge: the one the visible facet lacks.
    const auto& own = arena_[ridge.visible].vertices;
    for (std::int32_t vertex : beyond.vertices) {
      if (std::find(own.begin(), own.end(), vertex) != own.end()) continue;
      ++stats_.distance_tests;
      const double dent = height(planes_[k], vertex);
      const bool beyond_thickness = dent > thickness(planes_[k]);
      if (beyond_thickness || (strict_dents_ && dent > eps_)) {
        const bool repaired = absorb_above(ridge.beyond) || (beyond_thickness && absorb_coplanar(ridge.beyond));
        absorbed = absorbed || repaired;
        if (beyond_thickness) {
          dented_ = dented_ || !repaired;
        } else {
          eps_absorbed_ = eps_absorbed_ || repaired;
        }
      }
      break;
    }
  }
  // Two ridges away (see the comment above). After an absorption the horizon is built again first.
  if (absorbed) return true;
  for (std::size_t k = 0; k < horizon_.size(); ++k) {
    const HorizonRidge& ridge = horizon_[k];
    const FacetRecord<D>& seen = arena_[ridge.visible];
    const FacetRecord<D>& beyond = arena_[ridge.beyond];
    if (beyond.visible || (seen.apex_distance > seen.thickness && beyond.apex_distance < -beyond.thickness)) continue;
    // Each vertex once: the new facet's own are marked first.
    if (++near_stamp_ == 0) std::fill(near_mark_.begin(), near_mark_.end(), 0u), near_stamp_ = 1;
    if (near_mark_.empty()) near_mark_.assign(static_cast<std::size_t>(n_), 0u);
    for (int j = 0; j < D; ++j) {
      if (j != ridge.slot) near_mark_[static_cast<std::size_t>(seen.vertices[static_cast<std::size_t>(j)])] = near_stamp_;
    }
    const double limit = thickness(planes_[k]);
    const auto dents = [&](std::int32_t vertex) {
      if (vertex < 0 || near_mark_[static_cast<std::size_t>(vertex)] == near_stamp_) return false;
      near_mark_[static_cast<std::size_t>(vertex)] = near_stamp_;
      ++stats_.distance_tests;
      return height(planes_[k], vertex) > limit;
    };
    bool dent = false;
    for (int i = 0; i < D && !dent; ++i) {
      const std::int32_t mate = mates_[k * D + static_cast<std::size_t>(i)];
      if (mate < 0) continue;
      dent = dents(off_ridge(horizon_[static_cast<std::size_t>(mate)]));
      for (int j = 0; j < D && !dent; ++j) {
        const std::int32_t next = mates_[static_cast<std::size_t>(mate) * D + static_cast<std::size_t>(j)];
        if (next < 0) continue;
        const HorizonRidge& far = horizon_[static_cast<std::size_t>(next)];
        for (int m = 0; m < D && !dent; ++m) {
          if (m != far.slot) dent = dents(arena_[far.visible].vertices[static_cast<std::size_t>(m)]);
        }
      }
    }
    if (dent) {
      const bool repaired = absorb_above(ridge.beyond) || absorb_coplanar(ridge.beyond);
      absorbed = absorbed || repaired;
      dented_ = dented_ || !repaired;
    }
  }
  return absorbed;
}

// Lost vertices (docs/design.md 5.8): a vertex of the visible region that no horizon ridge keeps
// leaves the hull, which in exact arithmetic is right only for a region the apex sees. An absorbed
// facet (the apex within its thickness, perhaps below it) breaks that; placing such a vertex again
// can cycle, so when one would lie beyond a new facet by more than its thickness the apex is set
// aside instead. Only expansions with an absorbed facet are tested.
template <int D>
bool Engine<D>::loses_a_vertex() {
  const bool absorbed = std::any_of(visible_.begin(), visible_.end(), [this](std::int32_t slot) {
    return !(arena_[slot].apex_distance > arena_[slot].thickness);
  });
  if (!absorbed) return false;
  std::vector<std::int32_t> kept;
  for (const HorizonRidge& ridge : horizon_) {
    for (int j = 0; j < D; ++j) {
      if (j != ridge.slot) kept.push_back(arena_[ridge.visible].vertices[static_cast<std::size_t>(j)]);
    }
  }
  std::sort(kept.begin(), kept.end());
  for (const std::int32_t slot : visible_) {
    for (const std::int32_t vertex : arena_[slot].vertices) {
      if (std::binary_search(kept.begin(), kept.end(), vertex)) continue;
      for (const Plane<D>& plane : planes_) {
        ++stats_.distance_tests;
        if (dot<D>(plane.normal.data(), point(vertex)) - plane.offset > thickness(plane)) return true;
      }
    }
  }
  return false;
}

// Set-aside apexes (docs/design.md 5.9): for a pinch or a dent that absorption cannot repair, or
// a lost vertex, the apex is set aside, as qhull sets aside a point it cannot add without a merge.
// It leaves every outside set, so each skip ends one point's part in the run and the loop still
// terminates; the hull built is that of the other points, and the certificate counts every input
// point all the same.
template <int D>
void Engine<D>::skip_apex(std::int32_t facet, std::int32_t apex) {
  for (std::int32_t slot : visible_) arena_[slot].visible = false;
  remove_facet_counts(facet);
  FacetRecord<D>& record = arena_[facet];
  std::vector<std::int32_t>& set = record.outside_set;
  set.erase(std::find(set.begin(), set.end(), apex));
  refresh_furthest(record);
  add_facet_counts(facet);
  skipped_.push_back(apex);
  ++stats_.iterations;
}

// Pairs the sub-ridges through a hash table on their keys (stamped slots, so nothing is cleared
// between expansions). Returns false when some key occurs other than exactly twice.
template <int D>
bool Engine<D>::pair_by_hash() {
  std::size_t capacity = 16;
  while (capacity < 2 * sub_ridges_.size()) capacity *= 2;
  if (table_.size() < capacity) {
    table_.assign(capacity, HashSlot{});
    table_stamp_ = 0;
  }
  capacity = table_.size();
  ++table_stamp_;
  const std::size_t mask = capacity - 1;
  pairs_.clear();
  std::size_t open = 0;
  for (std::size_t i = 0; i < sub_ridges_.size(); ++i) {
    const SubRidge& sub = sub_ridges_[i];
    std::uint64_t hash = 0x9e3779b97f4a7c15ULL;
    for (std::int32_t v : sub.key) hash = (hash ^ static_cast<std::uint32_t>(v)) * 0xff51afd7ed558ccdULL;
    std::size_t at = static_cast<std::size_t>(hash ^ (hash >> 29)) & mask;
    for (;; at = (at + 1) & mask) {
      HashSlot& slot = table_[at];
      if (slot.stamp != table_stamp_) {
        slot = {table_stamp_, 1, static_cast<std::uint32_t>(i)};
        ++open;
        break;
      }
      if (sub_ridges_[slot.entry].key == sub.key) {
        if (++slot.count != 2) return false;
        pairs_.emplace_back(sub_ridges_[slot.entry], sub);
        --open;
        break;
      }
    }
  }
  return open == 0;
}

// The cone: one new facet per horizon ridge, linked across the ridge to the facet beyond it and,
// across each sub-ridge through the apex, to the other new facet sharing it (paired in
// build_horizon).
template <int D>
bool Engine<D>::build_cone(std::int32_t apex, EngineOutput& output) {
  if (pinched_) {
    output.message = "the horizon of point " + std::to_string(apex) +
                     " is not a closed ridge cycle (a pinched visible region)";
    return false;
  }
  arena_.reserve_for(horizon_.size());
  cone_.clear();
  for (std::size_t k = 0; k < horizon_.size(); ++k) {
    const HorizonRidge& ridge = horizon_[k];
    const std::int32_t slot = arena_.allocate();
    FacetRecord<D>& facet = arena_[slot];
    const FacetRecord<D>& visible = arena_[ridge.visible];
    const auto ridge_slot = static_cast<std::size_t>(ridge.slot);
    facet.vertices = visible.vertices;
    facet.vertices[ridge_slot] = apex;
    facet.neighbours.fill(-1);
    facet.neighbours[ridge_slot] = ridge.beyond;
    set_plane(facet, planes_[k], static_cast<int>(ridge_slot));
    facet.mark = stamp_;
    facet.visible = false;
    FacetRecord<D>& beyond = arena_[ridge.beyond];
    bool linked = false;
    for (std::int32_t& link : beyond.neighbours) {
      if (link == ridge.visible) {
        link = slot;
        linked = true;
        break;
      }
    }
    if (!linked) {
      output.message = "facet " + std::to_string(ridge.beyond) + " lost its link across a horizon ridge";
      return false;
    }
    cone_.push_back(slot);
  }
  stats_.hyperplanes_created += static_cast<std::int64_t>(cone_.size());
  for (const auto& [a, b] : pairs_) {
    const std::int32_t facet_a = cone_[static_cast<std::size_t>(a.facet)];
    const std::int32_t facet_b = cone_[static_cast<std::size_t>(b.facet)];
    arena_[facet_a].neighbours[static_cast<std::size_t>(a.slot)] = facet_b;
    arena_[facet_b].neighbours[static_cast<std::size_t>(b.slot)] = facet_a;
  }
  return true;
}

// Only the points of the visible facets' outside sets can lie beyond a new facet (a point beyond
// the new hull and beyond a visible facet is beyond one of the new facets: the segment from just
// inside that facet to the point leaves the new hull through the cone). Each goes to the first new
// facet it is beyond; the others are now inside and dropped for good. In floating point two rules
// keep that argument honest (docs/design.md 5.10; qhull's qh_partitionvisible with its coplanar
// points and qh_findbesthorizon):
// - a point within a facet's thickness is kept in its coplanar set, and the visible facets'
//   coplanar points are placed again with their outside points, since a facet that replaces a
//   thick one may tilt;
// - a point beyond no new facet is tested against the facets across the horizon where the exact
//   argument fails (below).
// A point of a visible facet's set most likely lies beyond a new facet built on one of that facet's
// own horizon ridges (a contiguous run of the cone), so those are tried first.
template <int D>
void Engine<D>::partition_visible(std::int32_t apex) {
  // The cone's hyperplanes, copied side by side: the loop below is the engine's hottest.
  cone_planes_.clear();
  for (std::int32_t slot : cone_) {
    const FacetRecord<D>& facet = arena_[slot];
    ConePlane plane;
    for (int c = 0; c < D; ++c) plane.normal[static_cast<std::size_t>(c)] = facet.normal[static_cast<std::size_t>(c)];
    plane.offset = facet.offset;
    plane.thickness = facet.thickness;
    cone_planes_.push_back(plane);
  }
  // The facets across the horizon that every point beyond no new facet is tested against.
  // Exactly, a facet N the apex lies below is rotated past, about their ridge, by the new facet F
  // on it, so the wedge beyond N and the visible facet V lies beyond F: only a point within F's
  // thickness of it can then lie beyond N, and only such points are tested against the whole
  // horizon. The argument fails for an N the apex lies within the thickness of, and for every N
  // when an absorbed facet (the apex within its thickness, possibly below it) is visible; those
  // N are tested for every point. Both are rare.
  bool absorbed = false;
  for (std::int32_t slot : visible_) absorbed = absorbed || !(arena_[slot].apex_distance > arena_[slot].thickness);
  beyond_.clear();
  for (const HorizonRidge& ridge : horizon_) {
    const FacetRecord<D>& facet = arena_[ridge.beyond];
    if (absorbed || facet.apex_distance >= -facet.thickness) beyond_.push_back(ridge.beyond);
  }
  std::sort(beyond_.begin(), beyond_.end());
  beyond_.erase(std::unique(beyond_.begin(), beyond_.end()), beyond_.end());
  const auto cone_size = static_cast<std::uint32_t>(cone_.size());
  std::int64_t tests = 0;
  for (std::size_t v = 0; v < visible_.size(); ++v) {
    const std::uint32_t begin = ridge_begin_[v];
    const std::uint32_t end = ridge_begin_[v + 1];
    const auto place = [&](std::int32_t index) {
      const double* p = point(index);
      std::uint32_t hit = cone_size;
      double hit_height = 0.0;
      bool coplanar = false;  // within some new facet's thickness
      const auto scan = [&](std::uint32_t from, std::uint32_t to) {
        for (std::uint32_t k = from; k < to; ++k) {
          const ConePlane& plane = cone_planes_[k];
          const double height = dot<D>(plane.normal.data(), p) - plane.offset;
          ++tests;
          // One comparison for the usual point, far below the plane.
          if (height >= -plane.thickness) {
            if (height > plane.thickness) {
              hit = k;
              hit_height = height;
              return true;
            }
            coplanar = true;
          }
        }
        return false;
      };
      // This facet's own cone facets first, then the rest of the cone.
      if (!scan(begin, end) && !scan(0, begin)) scan(end, cone_size);
      if (hit < cone_size) {
        add_outside(arena_[cone_[hit]], index, hit_height);
        return;
      }
      const auto beyond = [&](std::int32_t slot) {
        FacetRecord<D>& facet = arena_[slot];
        const double height = distance(facet, index);
        if (!(height > facet.thickness)) return false;
        if (facet.outside_set.empty()) {
          ++outside_facets_;
          queue_.emplace_back(slot, facet.generation);
        }
        add_outside(facet, index, height);
        return true;
      };
      for (const std::int32_t slot : beyond_) {
        if (beyond(slot)) return;
      }
      if (!coplanar) return;
      for (const HorizonRidge& ridge : horizon_) {
        if (beyond(ridge.beyond)) return;
      }
      // The new facet the point lies highest above keeps it (a second pass, for the few).
      std::uint32_t highest = 0;
      double highest_height = -std::numeric_limits<double>::infinity();
      for (std::uint32_t k = 0; k < cone_size; ++k) {
        const double height = dot<D>(cone_planes_[k].normal.data(), p) - cone_planes_[k].offset;
        if (height > highest_height) highest_height = height, highest = k;
      }
      tests += cone_size;
      keep_if_coplanar(index, cone_[highest], highest_height);
    };
    const FacetRecord<D>& facet = arena_[visible_[v]];
    for (std::int32_t index : facet.outside_set) {
      if (index == apex) continue;
#if PQH_MUTANT_drop_redistribution  // mutant: the visible facets' points are dropped, not reassigned
      continue;
#endif
      place(index);
    }
    for (std::int32_t index : facet.coplanar_set) place(index);
  }
  stats_.distance_tests += tests;
}

}  // namespace pqh::hull
