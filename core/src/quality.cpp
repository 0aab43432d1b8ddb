// quality(): validation, scaling, the hull engine, and the sign convention of DESIGN.md.
#include "pqh/quality.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "flat.h"
#include "hull/engine.h"
#include "pqh/min_norm.h"

namespace pqh {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;

hull::EngineOutput run_engine(int d, const hull::EngineInput& input) {
  switch (d) {
    case 2: return hull::Engine<2>(input).run();
    case 3: return hull::Engine<3>(input).run();
    case 4: return hull::Engine<4>(input).run();
    case 5: return hull::Engine<5>(input).run();
    case 6: return hull::Engine<6>(input).run();
    case 7: return hull::Engine<7>(input).run();
    default: return hull::Engine<8>(input).run();
  }
}

void take_witness(const MinNormResult& nearest, Result& result) {
  result.witness_indices = nearest.indices;
  result.witness_weights = nearest.weights;
}

// The origin lies in the flat hull when its distance is within the min-norm error bound plus the
// flatness threshold (the points may stick out of their flat by that much). The certificate is the
// flat's hyperplane (nearest_normal, nearest_offset: every point lies near it, so the exact Q is at
// most that slab's half-width, even when the exact points are full-dimensional) and the min-norm
// witness (the exact distance is at most its length).
// A set the engine found too thin to orient (flat_width > 0, EngineOutput::flat_width) may be full
// rank for affine_rank(): its points lie within flat_width of a hyperplane, which the bound adds.
void flat_result(const Points& points, double flat_thickness, double flat_width, Result& result) {
  const int rank = affine_rank(points);
  const MinNormResult nearest = min_norm_point(points);
  result.status = Status::not_full_dimensional;
  result.message = "the points span an affine flat of rank " + std::to_string(rank) + " < d = " +
                   std::to_string(points.rows());
  if (flat_width > 0.0) {
    char width[32];
    std::snprintf(width, sizeof width, "%.3g", flat_width);
    result.message = "the points lie within " + std::string(width) +
                     " of a hyperplane, too thin to orient a hull (affine rank " + std::to_string(rank) +
                     ", d = " + std::to_string(points.rows()) + ")";
  }
  if (nearest.status != Status::ok) {
    result.status = nearest.status;
    result.message = "min-norm point of a flat set: " + nearest.message;
    return;
  }
  // (The greedy height carries a few roundings of s; flat_thickness, at least eps, covers them.)
  result.error_bound = nearest.error_bound + flat_thickness + flat_width;
  result.quality = nearest.distance <= result.error_bound ? 0.0 : -nearest.distance;
  take_witness(nearest, result);
  const FlatPlane flat = least_spread_plane(points);
  if (flat.valid) {
    result.nearest_normal = flat.normal;
    result.nearest_offset = flat.offset;
  }
  result.definition4_distance = nearest.distance;
  result.stats.distance_tests += nearest.distance_tests;
}

}  // namespace

Result quality(const Points& points, Algorithm algorithm, const Options& options, Observer* observer) {
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.algorithm = algorithm;
  result.dimension = static_cast<int>(points.rows());
  result.points = points.cols();
  const auto finish = [&result, start]() -> Result {
    result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(result);
  };
  if (algorithm == Algorithm::qhull) {
    result.status = Status::invalid_input;
    result.message = "algorithm qhull is the peer, not the core: call pqh::qhull_quality() "
                     "(tools/peer/qhull_peer.h) or `pqh quality --algorithm qhull`";
    return finish();
  }
  const Outcome valid = validate_points(points);
  if (!valid.is_ok()) {
    result.status = valid.status;
    result.message = valid.message;
    return finish();
  }
  const int d = result.dimension;
  const double s = points.cwiseAbs().maxCoeff();
  if (s == 0.0) {
    result.status = Status::not_full_dimensional;
    result.message = "every point is the origin: the hull is the single point 0";
    return finish();
  }
  // Scaling by a power of two is exact and puts s in [1, 2), so no squared norm or hyperplane
  // product over- or underflows at 1e+-150; every tolerance is relative to s.
  const int exponent = std::ilogb(s);
  const Points scaled = points.unaryExpr([exponent](double v) { return std::ldexp(v, -exponent); });
  const double scale = std::ldexp(s, -exponent);
  const double n_or_d = static_cast<double>(std::max<std::int64_t>(points.cols(), d));

  const double flat_thickness = std::max(options.rounding_factor * d * kUnitRoundoff * s,
                                         AffineRankOptions{}.rounding_factor * n_or_d * kUnitRoundoff * s);

  // pqh-fast: decide inside/outside before any hull. Wolfe's run ends with x* in conv(P) and a
  // certified bracket [|x*| - error_bound, |x*|] on the distance; when that excludes 0 the origin
  // is outside, and -|x*| is the DESIGN.md quality itself (the outside case needs the min-norm
  // point anyway, so a hull would add nothing). A non-force-closure grasp therefore costs one
  // Wolfe run instead of a full hull. Otherwise the origin may be inside: pqh-heap takes over.
  MinNormResult decided;
  bool have_min_norm = false;
  if (algorithm == Algorithm::pqh_fast) {
    decided = min_norm_point(points);
    have_min_norm = decided.status == Status::ok;
    result.stats.distance_tests += decided.distance_tests;
#if PQH_MUTANT_fast_ignores_bound  // mutant: any positive Wolfe distance taken as outside
    if (have_min_norm && decided.distance > 0.0) {
#else
    if (have_min_norm && decided.distance > decided.error_bound) {
#endif
      // Flat sets keep their status (and their plane certificate); affine_rank is one small QR.
      if (affine_rank(points) < d) {
        flat_result(points, flat_thickness, 0.0, result);
        return finish();
      }
      result.quality = -decided.distance;
      result.error_bound = decided.error_bound;
      result.definition4_distance = std::numeric_limits<double>::quiet_NaN();
      take_witness(decided, result);
      return finish();
    }
  }

  hull::EngineInput input;
  input.scaled = &scaled;
  input.original = &points;
  input.exponent = exponent;
  input.tolerances.scale = scale;
  input.tolerances.coplanar = options.rounding_factor * d * kUnitRoundoff * scale;
  input.tolerances.degenerate_height = options.degenerate_height_factor * scale;
  input.tolerances.flat_check = options.flat_check_factor * n_or_d * kUnitRoundoff * scale;
  input.options = options;
  input.algorithm = algorithm == Algorithm::pqh_fast ? Algorithm::pqh_heap : algorithm;
  input.observer = observer;
  hull::EngineOutput run = run_engine(d, input);
  run.stats.distance_tests += result.stats.distance_tests;
  result.stats = run.stats;
  const double coplanar = std::ldexp(input.tolerances.coplanar, exponent);

  using Ending = hull::EngineOutput::Ending;
  switch (run.ending) {
    case Ending::failure:
      result.status = run.status;
      result.message = run.message;
      return finish();
    case Ending::flat:
      flat_result(points, flat_thickness, run.flat_width, result);
      return finish();
    case Ending::inside:
      // Above: every point lies within nearest_reach of the Lemma 2 facet's hyperplane (measured,
      // with eps for the rounding of those heights), so the exact Q is at most offset + reach + eps.
      // Below: the partial hull's facets enclose the ball of radius offset and span input points,
      // so the exact Q is at least offset less the rounding of the facets' offsets
      // (nearest_shortfall, which counts every facet's, not only the nearest's).
      result.quality = run.nearest.offset;
      // (Plus one subnormal spacing below 2^-1022, where scaling back rounds the offset.)
      result.error_bound = std::max(run.nearest_reach + coplanar + run.nearest_error, run.nearest_shortfall);
      // A facet that did not support the points, refitted (hull/refit.h): its own bracket.
      if (run.nearest.vertices.size() > static_cast<std::size_t>(d)) result.error_bound = run.refit_bound;
      if (std::abs(run.nearest.offset) < std::numeric_limits<double>::min() ||
          result.error_bound < std::numeric_limits<double>::min()) {
        result.error_bound += std::numeric_limits<double>::denorm_min();
      }
      result.definition4_distance = run.nearest.offset;
      // A bound this wide (features below degenerate_height, where facets are absorbed) leaves
      // the sign open, while Wolfe's min-norm point may still certify that the origin is
      // outside: 6 points within 1e-7 s and one at s ended inside at 1.8e-7 s with a bound of
      // 3e-4 s, against the exact -2e-7 s (corpus/lemmas/regression-wide-inside-bound.bin).
      if (result.quality <= result.error_bound) {
        const MinNormResult nearest = have_min_norm ? decided : min_norm_point(points);
        if (!have_min_norm) result.stats.distance_tests += nearest.distance_tests;
        if (nearest.status == Status::ok && nearest.distance > nearest.error_bound) {
          result.quality = -nearest.distance;
          result.error_bound = nearest.error_bound;
          take_witness(nearest, result);
        }
      }
      break;
    case Ending::outside: {
      // The true outside distance is the min-norm point's (DESIGN.md), not a facet offset.
      const MinNormResult nearest = have_min_norm ? decided : min_norm_point(points);
      if (!have_min_norm) result.stats.distance_tests += nearest.distance_tests;
      if (nearest.status != Status::ok) {
        result.status = nearest.status;
        result.message = "min-norm point: " + nearest.message;
        return finish();
      }
#if PQH_MUTANT_outside_sign  // mutant: the outside quality with the inside sign
      result.quality = nearest.distance;
#else
      result.quality = -nearest.distance;
#endif
      result.error_bound = nearest.error_bound;
      // The hull's own certificate: nearest's hyperplane separates the origin from every point by
      // run.separation, a lower end of the bracket that may beat Wolfe's. A cube nudged by 5e-9 s
      // with the origin 1.24e-9 s outside a face: Wolfe's bracket was twice the distance wide, so
      // the answer became 0 against the exact -2.4e-12 (s = 2e-3), where the face's hyperplane
      // certifies the distance to 3e-14 s (corpus/lemmas/regression-separating-facet-bound.bin).
      // Only where DESIGN.md owes the decision: below it, 0 is within the contract, while a Wolfe
      // witness 1.6e-13 s long can point so poorly that verify() cannot certify an outside claim
      // from it (its plane 1.35 from supporting the points: lemmas -seed=26012,
      // corpus/lemmas/regression-separation-below-the-band.bin).
      // And only when Wolfe's bracket leaves the sign open: at s ~ 1e-315 a narrowed bound of 0
      // undercut the one-spacing error of the rescaled answer (lemmas, session 9's campaign:
      // corpus/lemmas/regression-separation-subnormal.bin).
      if (run.separation > 0.0 && run.separation <= nearest.distance && nearest.distance <= nearest.error_bound &&
          nearest.distance > options.decision_band_factor * s) {
        result.error_bound = std::min(result.error_bound, nearest.distance - run.separation);
        if (result.error_bound < std::numeric_limits<double>::min()) result.error_bound += std::numeric_limits<double>::denorm_min();
      }
      // Unless the min-norm point separates the origin from conv(P), the exact Q may be up to
      // outside_reach: the hull may lack set-aside points, and a thick facet may be up to its
      // thickness from supporting (9 points at 1.2e103 with features 1e-6 of that: 1e-7 s,
      // corpus/lemmas/regression-zero-claim-witness-plane.bin).
      if (nearest.distance <= nearest.error_bound) result.error_bound += run.outside_reach;
      result.definition4_distance = run.definition4_distance;
      take_witness(nearest, result);
      break;
    }
  }
  result.skipped_points = std::move(run.skipped);
  result.nearest_facet = run.nearest.vertices;
  result.nearest_normal = run.nearest.normal;
  result.nearest_offset = run.nearest.offset;
  // On the boundary within the error bound: report 0, not force closure (DESIGN.md). The 0 is
  // within |quality| + error_bound <= 2 * error_bound of the exact value.
  if (std::abs(result.quality) <= result.error_bound) {
    result.quality = 0.0;
    result.error_bound *= 2.0;
  }
  result.force_closure = result.quality > 0.0;
  if (options.keep_hull) result.hull = std::move(run.hull);
  return finish();
}

}  // namespace pqh
