#pragma once
// Anytime bounds and threshold queries (DESIGN.md, "Threshold queries and anytime bounds"). At the
// top of each iteration the partial hull already proves a bracket on Q, by the certificate's own
// arguments (core/include/pqh/certify.h):
// - lower end: once every facet faces the origin positively (Lemma 1), the partial hull is a
//   closed surface of input points around the origin, and Q is at least its nearest facet's
//   offset; before that, the input point nearest the origin lies in conv(P), so Q >= -|p|;
// - upper end: any direction u bounds Q by max_j u.p_j / |u|; the nearest facet's normal is the
//   one PQH drives towards the answer.
// A threshold query asks certify() only when the same bounds in floating point, with a margin of
// the facet's thickness, already exclude the threshold, so a run whose bracket still holds it pays
// one dot product per point and iteration. Included by engine.cpp only.

#include <cmath>
#include <limits>

#include "engine.h"

namespace pqh::hull {

template <int D>
Bracket Engine<D>::prove_partial(std::int32_t nearest, bool with_surface, Surface& surface) {
  if (nearest_point_ < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (std::int32_t j = 0; j < n_; ++j) {
      const double norm = dot<D>(point(j), point(j));
      if (norm < best) best = norm, nearest_point_ = j;
    }
  }
  Result partial;
  partial.dimension = D;
  partial.points = n_;
  partial.witness_indices = {nearest_point_};
  partial.witness_weights = {1.0};
  partial.nearest_normal = Eigen::Map<const Eigen::VectorXd>(arena_[nearest].normal.data(), D);
  if (std::isfinite(best_support_)) partial.witness_normal = Eigen::Map<const Eigen::VectorXd>(best_direction_.data(), D);
  if (with_surface) export_surface(partial.surface);
  Bracket bracket = certify(*input_.original, partial);
  surface = std::move(partial.surface);
  return bracket;
}

template <int D>
bool Engine<D>::probe(EngineOutput& output) {
  Observer* observer = input_.observer;
  const Options& options = input_.options;
  // Once per expansion: the loop comes back to its top without one when a point is rescued.
  const bool report = observer != nullptr && stats_.iterations > bounds_reported_ && observer->wants_bounds();
  if (report) bounds_reported_ = stats_.iterations;
  const bool capped = options.max_expansions >= 0 && stats_.iterations >= options.max_expansions;
  const bool query = !std::isnan(options.threshold);
  // The facet nearest the origin: the one PQH expands next once Lemma 1 holds; before, the facet
  // the origin lies furthest beyond.
  const bool closed = nonpositive_facets_ == 0;
  const std::int32_t nearest = closed && heap_active_ ? nearest_by_heap() : nearest_by_scan();
  // The upper end: the least support of the nearest facets' normals so far, kept as a witness.
  const FacetRecord<D>& facet = arena_[nearest];
  const double support = facet.offset + reach(nearest);
  if (!(support >= best_support_)) best_support_ = support, best_direction_ = facet.normal;
  // A threshold above the answer is proved by the final facet itself, as soon as it is built: so
  // each facet of the last expansion that lies nearer than q has its support measured, stopping
  // at the first point that reaches q.
  if (query) {
    const double q = input_.scaled_threshold - eps_;
    for (const std::int32_t slot : cone_) {
      const FacetRecord<D>& made = arena_[slot];
      if (!made.live || !(made.offset < q) || !(made.offset + made.furthest_distance < q)) continue;
      const double limit = q - made.offset;
      const double beyond = reach(slot, limit);
      // Within the limit, every point was measured: offset + beyond is the support.
      if (beyond <= limit && made.offset + beyond < best_support_) {
        best_support_ = made.offset + beyond, best_direction_ = made.normal;
      }
    }
  }
  bool decides = false;
  if (query && stats_.iterations >= next_proof_) {
    const double q = input_.scaled_threshold;
    decides = (closed && facet.offset - facet.thickness - eps_ > q) || best_support_ + eps_ < q;
  }
  if (!report && !capped && !decides) return false;
  Surface surface;
  const Bracket bracket = prove_partial(nearest, closed, surface);
  if (report) observer->on_bounds(bracket.lower, bracket.upper);
  const bool excluded = answers_threshold(bracket.lower, bracket.upper, options.threshold);
  // The floating-point bounds said yes and the proof said no: try again once the run has grown.
  if (decides && !excluded) next_proof_ = 2 * stats_.iterations + 1;
  if (!excluded && !capped) return false;
  output.ending = EngineOutput::Ending::stopped;
  output.stopped_by = excluded ? "threshold" : "max_expansions";
  output.bracket = bracket;
  output.nearest = export_facet(nearest);
  output.nearest_point = nearest_point_;
  output.witness_normal = Eigen::Map<const Eigen::VectorXd>(best_direction_.data(), D);
  if (bracket.lower_source == "surface") output.surface = std::move(surface);
  output.skipped = skipped_;
  output.coned_dents = coned_dents_;
  output.definition4_distance = std::numeric_limits<double>::quiet_NaN();
  if (input_.options.keep_hull) output.hull = export_hull(true);
  stats_.terminated_early = true;
  return true;
}

}  // namespace pqh::hull
