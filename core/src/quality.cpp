// quality(): validation, scaling, the hull engine, and the sign convention of DESIGN.md.
#include "pqh/quality.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "certify/rounding.h"
#include "dimension.h"
#include "flat.h"
#include "hull/engine.h"
#include "pqh/certify.h"
#include "pqh/min_norm.h"

namespace pqh {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;

hull::EngineOutput run_engine(int d, const hull::EngineInput& input) {
  return with_dimension(d, [&]<int D>() { return hull::Engine<D>(input).run(); });
}

void take_witness(const MinNormResult& nearest, Result& result) {
  result.witness_indices = nearest.indices;
  result.witness_weights = nearest.weights;
  result.witness_normal = -nearest.separating;
}

// A flat set (affine rank < d, or too thin to orient a hull): the min-norm point is the answer,
// and its witness with the flat's hyperplane (nearest_normal: every point lies near it, so both
// of its half-spaces bound Q from above) is the certificate.
void flat_result(const Points& points, double flat_width, Result& result) {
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
  result.quality = -nearest.distance;
  take_witness(nearest, result);
  const FlatPlane flat = least_spread_plane(points);
  if (flat.valid) {
    result.nearest_normal = flat.normal;
    result.nearest_offset = flat.offset;
  }
  result.definition4_distance = nearest.distance;
  result.stats.distance_tests += nearest.distance_tests;
}

// The certificate (DESIGN.md, "Certificates"): certify() proves [lower, upper] from the points and
// the result's witnesses alone. The answer is the engine's estimate kept within that bracket, and 0
// when the bracket holds 0; error_bound is the bracket's reach from the answer. A bracket that
// leaves force closure unproved gets Wolfe's min-norm witness if it has none (it bounds Q from
// below near 0, and from above when the origin is outside), and is proved again.
// A run stopped early hands the bracket its partial hull proved (`proved`), certified already.
void settle(const Points& points, double s, const Options& options, const MinNormResult* decided,
            Result& result, const Bracket* proved = nullptr) {
  if (result.status != Status::ok && result.status != Status::not_full_dimensional) return;
  Bracket bracket = proved != nullptr ? *proved : certify(points, result);
  if (proved == nullptr && !(bracket.lower > 0.0) && result.witness_indices.empty()) {
    const MinNormResult nearest = decided != nullptr ? *decided : min_norm_point(points);
    if (decided == nullptr) result.stats.distance_tests += nearest.distance_tests;
    if (nearest.status == Status::ok) {
      Surface surface = std::move(result.surface);  // moved, not copied, with the rest
      Result with = result;
      take_witness(nearest, with);
      with.surface = std::move(surface);
      const Bracket narrower = certify(points, with);
      // Kept when it narrows the bracket: otherwise it would be a witness that proves nothing.
      if (narrower.lower > bracket.lower || narrower.upper < bracket.upper) {
        bracket = narrower;
        if (bracket.upper < 0.0) with.quality = -nearest.distance;
        result = std::move(with);
      } else {
        result.surface = std::move(with.surface);
      }
    }
  }
  result.lower_bound = bracket.lower;
  result.upper_bound = bracket.upper;
  double quality = std::clamp(result.quality, bracket.lower, std::max(bracket.lower, bracket.upper));
  if (bracket.lower <= 0.0 && bracket.upper >= 0.0) quality = 0.0;  // the sign is not proved
  result.quality = quality;
  result.force_closure = quality > 0.0;
  // Rounded up, and exact where the difference is: at subnormal scales a spacing added for a rounding
  // that did not happen would leave every answer uncertified against a band of one spacing.
  result.error_bound = std::max(certify_detail::difference_up(quality, bracket.lower),
                                certify_detail::difference_up(bracket.upper, quality));
  const double tolerance = std::max(options.decision_band_factor * s, std::numeric_limits<double>::denorm_min());
  result.certified = bracket.lower <= bracket.upper && result.error_bound <= tolerance;
}

}  // namespace

namespace {

Result run_once(const Points& points, Algorithm algorithm, const Options& options, Observer* observer) {
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.algorithm = algorithm;
  result.dimension = static_cast<int>(points.rows());
  result.points = points.cols();
  double s = 0.0;
  MinNormResult decided;
  bool have_min_norm = false;
  // `proved`: the bracket a stopped run's partial hull proved, kept as it is.
  const auto finish = [&](const Bracket* proved = nullptr) -> Result {
    settle(points, s, options, have_min_norm ? &decided : nullptr, result, proved);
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
  if (std::isinf(options.threshold)) {
    result.status = Status::invalid_input;
    result.message = "the threshold must be a finite number";
    return finish();
  }
  const int d = result.dimension;
  s = points.cwiseAbs().maxCoeff();
  if (s == 0.0) {
    // Q = 0 exactly: the witness (any point) and any direction certify it.
    result.status = Status::not_full_dimensional;
    result.message = "every point is the origin: the hull is the single point 0";
    result.witness_indices = {0};
    result.witness_weights = {1.0};
    result.nearest_normal = Eigen::VectorXd::Unit(d, 0);
    return finish();
  }
  // Scaling by a power of two is exact and puts s in [1, 2), so no squared norm or hyperplane
  // product over- or underflows at 1e+-150; every tolerance is relative to s.
  const int exponent = std::ilogb(s);
  const Points scaled = points.unaryExpr([exponent](double v) { return std::ldexp(v, -exponent); });
  const double scale = std::ldexp(s, -exponent);
  const double n_or_d = static_cast<double>(std::max<std::int64_t>(points.cols(), d));

  // pqh-fast: decide inside/outside before any hull. Wolfe's run ends with x* in conv(P) and a
  // bracket [|x*| - error_bound, |x*|] on the distance; when that excludes 0 the origin is outside,
  // and -|x*| is the DESIGN.md quality itself, so a non-force-closure grasp costs one Wolfe run
  // instead of a full hull. Otherwise the origin may be inside: pqh-heap takes over.
  if (algorithm == Algorithm::pqh_fast) {
    decided = min_norm_point(points);
    have_min_norm = decided.status == Status::ok;
    result.stats.distance_tests += decided.distance_tests;
    // Wolfe's own bound first: a filter that spares an inside origin a certify() that cannot prove
    // it outside. The proof below decides; this test only saves its cost.
    if (have_min_norm && decided.distance > decided.error_bound) {
      // Flat sets keep their status (and their plane certificate); affine_rank is one small QR.
      if (affine_rank(points) < d) {
        flat_result(points, 0.0, result);
        return finish();
      }
      // The hull-free answer stands when the certificate proves it from the witness alone;
      // otherwise (Wolfe's own bound and the proved bracket can differ by rounding at the margin)
      // the hull decides, as pqh-heap.
      Result hull_free = result;
      hull_free.quality = -decided.distance;
      hull_free.definition4_distance = std::numeric_limits<double>::quiet_NaN();
      take_witness(decided, hull_free);
      settle(points, s, options, &decided, hull_free);
      // It stands only as what it is meant to be, a proof that the origin is outside: a certified
      // bracket that still holds 0 (the origin within the band, where 0 is an agreeing answer) has
      // no facet to show for its 0, and the hull answers instead (a 4-D set 7.6e-10 outside at
      // s = 36, corpus/lemmas/regression-hull-free-zero-within-the-band.bin). A threshold query
      // is answered as soon as the bracket excludes the threshold.
#if PQH_MUTANT_hull_free_zero  // mutant: a certified hull-free bracket that holds 0 stands
      const bool outside = hull_free.certified;
#else
      const bool outside = hull_free.certified && hull_free.upper_bound < 0.0;
#endif
      const bool excluded = hull::answers_threshold(hull_free.lower_bound, hull_free.upper_bound, options.threshold);
      if (!outside && excluded) hull_free.stopped_by = "threshold";
      if (outside || excluded) {
        result = std::move(hull_free);
        result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
      }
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
  input.scaled_threshold = std::ldexp(options.threshold, -exponent);
  hull::EngineOutput run = run_engine(d, input);
  run.stats.distance_tests += result.stats.distance_tests;
  result.stats = run.stats;

  using Ending = hull::EngineOutput::Ending;
  switch (run.ending) {
    case Ending::failure:
      result.status = run.status;
      result.message = run.message;
      return finish();
    case Ending::flat:
      flat_result(points, run.flat_width, result);
      return finish();
    case Ending::stopped:
      // The partial hull's estimate, inside the bracket it proved; finish() keeps that bracket.
      result.quality = run.nearest.offset;
      result.definition4_distance = run.definition4_distance;
      result.surface = std::move(run.surface);
      result.witness_indices = {run.nearest_point};
      result.witness_weights = {1.0};
      result.witness_normal = std::move(run.witness_normal);
      result.stopped_by = run.stopped_by;
      break;
    case Ending::inside:
      result.quality = run.nearest.offset;
      result.definition4_distance = run.nearest.offset;
      result.surface = std::move(run.surface);
      break;
    case Ending::outside: {
      // The true outside distance is the min-norm point's (DESIGN.md), not a facet offset.
      MinNormResult nearest = have_min_norm ? decided : min_norm_point(points);
      if (!have_min_norm) result.stats.distance_tests += nearest.distance_tests;
      if (nearest.status != Status::ok) {
        result.status = nearest.status;
        result.message = "min-norm point: " + nearest.message;
        return finish();
      }
      // Wolfe's steps from the nearest point shrink |x|^2 by about gap^2 / s^2, which rounding
      // hides when the origin lies within about sqrt(u) s of conv(P): the run can stall on a face
      // far from the answer. Started on the hull's facet nearest the origin instead, it begins on
      // the face that holds the answer; the narrower of the two certificates is kept.
      if (nearest.error_bound > options.decision_band_factor * s && !run.nearest.vertices.empty()) {
        const MinNormResult from_facet = min_norm_point(points, {}, run.nearest.vertices);
        result.stats.distance_tests += from_facet.distance_tests;
        if (from_facet.status == Status::ok && from_facet.error_bound < nearest.error_bound) nearest = from_facet;
      }
#if PQH_MUTANT_outside_sign  // mutant: the outside quality with the inside sign
      result.quality = nearest.distance;
#else
      result.quality = -nearest.distance;
#endif
      result.definition4_distance = run.definition4_distance;
      take_witness(nearest, result);
      break;
    }
  }
  result.skipped_points = std::move(run.skipped);
  result.coned_dents = std::move(run.coned_dents);
  result.nearest_facet = run.nearest.vertices;
  result.nearest_normal = run.nearest.normal;
  result.nearest_offset = run.nearest.offset;
  if (options.keep_hull) result.hull = std::move(run.hull);
  return finish(run.ending == Ending::stopped ? &run.bracket : nullptr);
}

}  // namespace

// Three choices of the engine the certificate can arbitrate, tried only for an answer built on a
// hull that is not certified, keeping the narrowest bracket:
// - the plane construction: exact planes for thin facets beyond refinement (the default) certify
//   sets whose QR planes tilt into folds, and QR planes certify a few whose exact slivers the dent
//   rules cannot repair (4 x 32 grasps on flat mesh faces, pqh bench --only meshes);
// - the partial hull: a PQH run that set points aside and cannot prove its facet nearest gets the
//   full hull (quickhull) instead, as pqh-fast falls through to the hull when Wolfe cannot decide
//   (a 4 x 32 grasp on comments.off, pqh bench --only meshes, seed 1805002714758846451);
// - the set-aside apexes: a run that set points aside cones the dents instead (Options::cone_dents),
//   since an essential point set aside leaves the origin outside the hull of the others, and the
//   certificate needs no convexity (docs/design.md, section 5.9).
// Options::verify_lemma2 false (the paper's loop as printed, for study) is never run again.
Result quality(const Points& points, Algorithm algorithm, const Options& options, Observer* observer) {
  Result result = run_once(points, algorithm, options, observer);
  const auto answers_threshold = [&options](const Result& r) {
    return hull::answers_threshold(r.lower_bound, r.upper_bound, options.threshold);
  };
  const auto try_instead = [&](Algorithm other_algorithm, const Options& other_options) {
    if (result.status != Status::ok || result.certified || result.stats.hyperplanes_created == 0) return;
    if (!options.verify_lemma2) return;  // Algorithm 1 as printed keeps its literal answer
    if (!result.stopped_by.empty()) return;  // stopped on purpose: its bracket is the answer
    Result again = run_once(points, other_algorithm, other_options, nullptr);
    const double seconds = result.stats.seconds + again.stats.seconds;
    const std::int64_t tests = result.stats.distance_tests + again.stats.distance_tests;
    if (again.status == Status::ok &&
        (again.certified || again.error_bound < result.error_bound ||
         (answers_threshold(again) && !answers_threshold(result)))) {
      again.algorithm = algorithm;
      result = std::move(again);
    }
    result.stats.seconds = seconds;
    result.stats.distance_tests = tests;
  };
  Options other = options;
  other.exact_thin_planes = !options.exact_thin_planes;
  try_instead(algorithm, other);
  if (algorithm != Algorithm::quickhull) {
    try_instead(Algorithm::quickhull, options);
    try_instead(Algorithm::quickhull, other);
  }
  if (!result.skipped_points.empty() && !options.cone_dents) {
    Options coned = options;
    coned.cone_dents = true;
    try_instead(algorithm, coned);
  }
  result.threshold = options.threshold;
  if (!std::isnan(options.threshold) && (result.status == Status::ok || result.status == Status::not_full_dimensional)) {
    if (result.lower_bound > options.threshold) result.above = true;
    if (result.upper_bound <= options.threshold) result.above = false;
  }
  return result;
}

}  // namespace pqh
