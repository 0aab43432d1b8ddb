#pragma once
// The facet arena (STYLE.md, after Bullet's EPA face store): facets live in one std::vector indexed
// by int32_t, with neighbour indices, tombstones and a free list. A released slot keeps its
// outside-set capacity, so once the arena is warm an expansion allocates nothing.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry.h"

namespace pqh::hull {

template <int D>
struct FacetRecord {
  Vector<D> normal{};  ///< unit, outward
  double offset{0.0};  ///< normal . x = offset on the facet: the paper's o(P(F), 0)
  /// Points within this distance count as coplanar: eps widened by the facet's own normal tilt.
  double thickness{0.0};
  double height_floor{0.0};  ///< Plane::height_floor: at most its vertex simplex's thinnest height
  double tilt{0.0};          ///< Plane::tilt: a refined normal's certified tilt, else 0
  /// vertices[apex_slot] was the apex when the plane was built (last in plane_through's order,
  /// the others as listed), so Engine::nearest_error can rebuild the very same QR.
  std::int8_t apex_slot{0};
  std::array<std::int32_t, D> vertices{};
  /// neighbours[i] shares the ridge opposite vertices[i].
  std::array<std::int32_t, D> neighbours{};
  std::vector<std::int32_t> outside_set;  ///< points beyond the coplanar tolerance, contiguous
  /// Points of no outside set within the thickness of this facet (qhull's coplanar points): the
  /// facets that replace it test them again.
  std::vector<std::int32_t> coplanar_set;
  std::int32_t furthest{-1};              ///< the outside point furthest above the facet
  double furthest_distance{0.0};
  Vector<D> low{};   ///< bounding box of the outside set (kept while points are added)
  Vector<D> high{};
  double apex_distance{0.0};  ///< distance of the current apex, valid when mark == stamp
  std::uint32_t generation{0};  ///< bumped on release, so queue and heap entries can go stale
  std::uint32_t mark{0};        ///< expansion stamp of the last visibility test
  std::uint32_t bridge_mark{0};  ///< Engine::bridges: the search that last reached this facet
  std::uint32_t bridge_dead{0};  ///< Engine::bridges: the expansion stamp at which no search from here found a bridge
  bool visible{false};
  bool live{false};
};

template <int D>
class FacetArena {
 public:
  void clear() {
    facets_.clear();
    free_.clear();
    live_count_ = 0;
  }

  /// Makes room for `count` allocations without reallocating, so references stay valid meanwhile.
  void reserve_for(std::size_t count) {
    const std::size_t needed = facets_.size() + (count > free_.size() ? count - free_.size() : 0);
    if (needed > facets_.capacity()) facets_.reserve(needed * 2);
  }

  std::int32_t allocate() {
    std::int32_t slot;
    if (free_.empty()) {
      slot = static_cast<std::int32_t>(facets_.size());
      facets_.emplace_back();
    } else {
      slot = free_.back();
      free_.pop_back();
    }
    FacetRecord<D>& facet = facets_[static_cast<std::size_t>(slot)];
    facet.live = true;
    facet.visible = false;
    facet.furthest = -1;
    facet.furthest_distance = 0.0;
    facet.outside_set.clear();
    facet.coplanar_set.clear();
    facet.low.fill(INFINITY);
    facet.high.fill(-INFINITY);
    ++live_count_;
    return slot;
  }

  void release(std::int32_t slot) {
    FacetRecord<D>& facet = facets_[static_cast<std::size_t>(slot)];
    facet.live = false;
    ++facet.generation;
    facet.outside_set.clear();
    facet.coplanar_set.clear();
    free_.push_back(slot);
    --live_count_;
  }

  FacetRecord<D>& operator[](std::int32_t slot) { return facets_[static_cast<std::size_t>(slot)]; }
  const FacetRecord<D>& operator[](std::int32_t slot) const {
    return facets_[static_cast<std::size_t>(slot)];
  }
  [[nodiscard]] std::int32_t slots() const { return static_cast<std::int32_t>(facets_.size()); }
  [[nodiscard]] std::int64_t live_count() const { return live_count_; }

 private:
  std::vector<FacetRecord<D>> facets_;
  std::vector<std::int32_t> free_;
  std::int64_t live_count_{0};
};

}  // namespace pqh::hull
