// Wolfe's algorithm for the min-norm point of conv(P) (Math. Programming 11, 1976), in the
// notation of the paper: a corral S with convex weights w, the current point x = P_S w, major
// cycles that add the point most opposed to x, and minor cycles that move x to the affine
// minimiser of S and drop points whose weight would turn negative. The stopping test and the
// error bound use a certificate (see scan()) that stays sharp when |x| << s.
#include "pqh/min_norm.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace pqh {
namespace {

constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;

// m * 2^exponent entry by entry: exact unless a result leaves the normal range.
template <typename Matrix>
Matrix times_power_of_two(const Matrix& m, int exponent) {
  return m.unaryExpr([exponent](double value) { return std::ldexp(value, exponent); });
}

// The corral and its point. squared_norm and kkt_bound describe `point`; kkt_bound is the
// certified distance bound |x| - max(0, min_j n.p_j / |n|), filled by the scan of a major cycle.
struct Corral {
  std::vector<std::int32_t> indices;
  std::vector<double> weights;
  Eigen::VectorXd point;
  double squared_norm{0.0};
  double kkt_bound{std::numeric_limits<double>::infinity()};
};

// x = P_S w. Computed from the weights, not from the affine solve, so x is a convex combination
// of input points up to the rounding of this sum, which the error bound accounts for.
void update_point(const Points& q, Corral& corral) {
  corral.point.setZero(q.rows());
  for (std::size_t i = 0; i < corral.indices.size(); ++i) {
    corral.point += corral.weights[i] * q.col(corral.indices[i]);
  }
  corral.squared_norm = corral.point.squaredNorm();
}

// Affine weights v (sum 1) of the point of aff(S) nearest the origin: min |q0 + D a| with
// D = [q_i - q0], solved by column-pivoting QR of D rather than by Wolfe's normal equations,
// whose Gram matrix would square the condition number of a near-dependent corral.
// @return false when S is numerically affinely dependent (rank of D below |S| - 1).
bool affine_minimizer(const Points& q, const Corral& corral, std::vector<double>& v) {
  const std::size_t size = corral.indices.size();
  v.assign(size, 0.0);
  // The base is the point of largest weight: its affine weight 1 - sum a is then the largest,
  // so the cancellation in it costs the least relative accuracy.
  const std::size_t base = static_cast<std::size_t>(
      std::max_element(corral.weights.begin(), corral.weights.end()) - corral.weights.begin());
  if (size == 1) {
    v[0] = 1.0;
    return true;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(size - 1);
  if (m > q.rows()) return false;
  const Eigen::VectorXd q0 = q.col(corral.indices[base]);
  Eigen::MatrixXd differences(q.rows(), m);
  for (std::size_t i = 0, column = 0; i < size; ++i) {
    if (i == base) continue;
    differences.col(static_cast<Eigen::Index>(column++)) = q.col(corral.indices[i]) - q0;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(differences);
  if (qr.rank() < m) return false;
  Eigen::VectorXd a = qr.solve(-q0);
  // One step of refinement on the residual recovers digits lost to a poorly conditioned D.
  a += qr.solve(-(q0 + differences * a));
  double sum = 0.0;
  for (std::size_t i = 0, column = 0; i < size; ++i) {
    if (i == base) continue;
    v[i] = a(static_cast<Eigen::Index>(column++));
    sum += v[i];
  }
  v[base] = 1.0 - sum;
  return std::all_of(v.begin(), v.end(), [](double value) { return std::isfinite(value); });
}

// Minor cycles: move x towards the affine minimiser y of S until y lies in conv(S).
// Each pass removes at least one point, so at most |S| passes run.
// @return false when S turns out affinely dependent (a numerical stall).
bool minor_cycles(const Points& q, const MinNormOptions& options, Corral& corral) {
  std::vector<double> v;
  const std::size_t passes = corral.indices.size() + 1;
  for (std::size_t pass = 0; pass < passes; ++pass) {
    if (!affine_minimizer(q, corral, v)) return false;
    if (std::all_of(v.begin(), v.end(),
                    [&](double value) { return value > options.weight_tolerance; })) {
      corral.weights = v;
      update_point(q, corral);
      return true;
    }
    // Wolfe's step: the largest theta in [0, 1] keeping (1 - theta) w + theta v >= 0, limited by
    // the weights that the affine minimiser would make (nearly) non-positive.
    double theta = 1.0;
    std::size_t blocking = corral.indices.size();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double w = corral.weights[i];
      if (v[i] <= options.weight_tolerance && w > v[i]) {
        const double t = w / (w - v[i]);
        if (t < theta) {
          theta = t;
          blocking = i;
        }
      }
    }
    theta = std::clamp(theta, 0.0, 1.0);
    Corral next;
    double sum = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double w = (1.0 - theta) * corral.weights[i] + theta * v[i];
      if (i == blocking || w <= options.weight_tolerance) continue;
      next.indices.push_back(corral.indices[i]);
      next.weights.push_back(w);
      sum += w;
    }
    // The weights summed to 1 before the drop, so some weight >= 1 / |S| survives unless every
    // weight is rounding noise, which only a corrupted state could produce.
    if (next.indices.empty() || !(sum > 0.0)) return false;
    for (double& w : next.weights) w /= sum;
    corral.indices = std::move(next.indices);
    corral.weights = std::move(next.weights);
  }
  return false;
}

// The separating direction of the current corral: x minus its projection on the corral's
// tangent space span{q_i - q_0}. In exact arithmetic it is x itself (x is the affine minimiser,
// orthogonal to that space); in floating point x carries an error of about u * s in every
// direction, which tilts x by u * s / |x| when |x| << s, while this residual is accurate to
// about u * |x|. Any direction gives a valid bound, so the choice only sharpens it.
Eigen::VectorXd separating_direction(const Points& q, const Corral& corral) {
  const std::size_t size = corral.indices.size();
  if (size == 1) return corral.point;
  const Eigen::VectorXd q0 = q.col(corral.indices[0]);
  Eigen::MatrixXd tangents(q.rows(), static_cast<Eigen::Index>(size - 1));
  for (std::size_t i = 1; i < size; ++i) {
    tangents.col(static_cast<Eigen::Index>(i - 1)) = q.col(corral.indices[i]) - q0;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(tangents);
  return corral.point - tangents * qr.solve(corral.point);
}

// A major cycle's scan: the point most opposed to the separating direction n, and the distance
// bound it certifies: every z in conv(P) has |z| >= min_j n.p_j / |n|, and |x| is attained, so
// the distance lies in [max(0, min_j n.p_j / |n|), |x|]. With n = x this is Wolfe's gap test
// (min_j x.p_j / |x| = |x| - gap / |x|). The bound takes every point; the returned point skips
// those in `refused` (points whose step left the corral unchanged, see min_norm_point()).
std::int32_t scan(const Points& q, Corral& corral, const std::vector<std::int32_t>& refused = {}) {
  const Eigen::VectorXd direction = separating_direction(q, corral);
  Eigen::RowVectorXd dots = direction.transpose() * q;
  const double min_dot = dots.minCoeff();
  for (const std::int32_t j : refused) dots(j) = std::numeric_limits<double>::infinity();
  Eigen::Index most_opposed = 0;
  dots.minCoeff(&most_opposed);
  const double norm = std::sqrt(corral.squared_norm);
  const double direction_norm = direction.norm();
  const double lower = direction_norm > 0.0 ? std::max(0.0, min_dot / direction_norm) : 0.0;
  corral.kkt_bound = std::max(0.0, norm - lower);
  return static_cast<std::int32_t>(most_opposed);
}

// A run that ends short of the target (a stall) may have dropped a weight that matters only to
// the certificate: 3 points, one at 6e147 and two at 3.8e154 nearly orthogonal to it, whose
// min-norm point moves the first by a weight of 2.6e-14 (below weight_tolerance) towards the
// others; the corral stays the first point, whose own direction certifies nothing, and the bound
// equalled the distance (corpus/lemmas/regression-wolfe-dropped-weight.bin). Any direction gives
// a valid lower bound, so the direction of the affine minimiser of the corral plus one of its most
// opposed points, weights undropped, is tried too, and the narrower certificate kept; when that
// minimiser lies in conv(P) (no negative weight) it replaces the corral, so the witness is sharp too.
void probe_opposed_points(const Points& q, Corral& corral) {
  // The d + 1 most opposed points are each tried, not only the first: on 8 points in 3-D whose
  // min-norm point gives a third point a weight of 9e-13, the most opposed to the edge's direction
  // was another point, and its face certified 2.4e-7 against the exact face's 1e-15
  // (corpus/lemmas/regression-wolfe-tiny-weight.bin).
  const Eigen::RowVectorXd dots = separating_direction(q, corral).transpose() * q;
  std::vector<std::int32_t> order;
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    if (std::find(corral.indices.begin(), corral.indices.end(), j) == corral.indices.end()) {
      order.push_back(static_cast<std::int32_t>(j));
    }
  }
  const std::size_t tries = std::min<std::size_t>(order.size(), static_cast<std::size_t>(q.rows()) + 1);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(tries), order.end(),
                    [&dots](std::int32_t a, std::int32_t b) { return dots(a) < dots(b); });
  const Corral original = corral;
  // A point that makes the corral affinely dependent replaces each member in turn instead: a
  // cluster pair 2.3e-13 s apart and a point 500 s away on (within 1e-19 s of) their line left
  // {pair, point} rank-deficient, while the exact min-norm point lies on the edge from one of the
  // pair to the far point, at a weight of 2.3e-13; the pair's own direction certified nothing
  // (corpus/lemmas/regression-wolfe-far-point*.bin).
  // Each probe holds its affine weights once solved (the dependent ones' replacements are solved
  // in the second loop), so no corral is solved twice.
  std::vector<Corral> probes;
  std::vector<bool> solved;
  std::vector<double> v;
  for (std::size_t t = 0; t < tries; ++t) {
    Corral probe = original;
    probe.indices.push_back(order[t]);
    probe.weights.push_back(0.0);
    if (affine_minimizer(q, probe, v)) {
      probe.weights = v;
      probes.push_back(std::move(probe));
      solved.push_back(true);
      continue;
    }
    for (std::size_t drop = 0; drop + 1 < probe.indices.size(); ++drop) {
      Corral replaced = probe;
      replaced.indices.erase(replaced.indices.begin() + static_cast<std::ptrdiff_t>(drop));
      replaced.weights.erase(replaced.weights.begin() + static_cast<std::ptrdiff_t>(drop));
      probes.push_back(std::move(replaced));
      solved.push_back(false);
    }
  }
  for (std::size_t p = 0; p < probes.size(); ++p) {
    Corral& probe = probes[p];
    if (!solved[p]) {
      if (!affine_minimizer(q, probe, v)) continue;
      probe.weights = v;
    }
    update_point(q, probe);  // the affine minimiser y, perhaps outside conv(P)
    if (std::all_of(probe.weights.begin(), probe.weights.end(), [](double w) { return w >= 0.0; })) {
      // y is in conv(P): it becomes the result (witness and distance) when its certificate is narrower.
      scan(q, probe);
      if (probe.kkt_bound < corral.kkt_bound) {
        corral = std::move(probe);
        continue;
      }
    }
    const Eigen::VectorXd direction = separating_direction(q, probe);
    const double direction_norm = direction.norm();
    if (!(direction_norm > 0.0) || !direction.allFinite()) continue;
    const double lower = std::max(0.0, (direction.transpose() * q).minCoeff() / direction_norm);
    corral.kkt_bound = std::min(corral.kkt_bound, std::max(0.0, std::sqrt(corral.squared_norm) - lower));
  }
}

// Wolfe's major cycles again from the corral, now keeping weights below weight_tolerance, for
// up to 2d + 3 steps, then probe_opposed_points(). Each corral's certificate is honest, so the
// narrowest seen is kept. A min-norm point 1e-13 from a vertex lies on a triangle whose two other
// weights are about 2e-13; the main loop, which drops such weights, ended at the vertex, and one
// probe from it certified 4.6e-7 against verify()'s 2e-9
// (corpus/lemmas/regression-wolfe-two-tiny-weights.bin). On a 4-D set at s = 32 the main loop
// stalled on a corral 3.7e-7 from the true one, and the answer was twice the distance
// (corpus/lemmas/regression-wolfe-stalled-far-from-the-answer.bin). Both end exact here.
void sharpen_certificate(const Points& q, Corral& corral) {
  MinNormOptions every_weight;  // minor_cycles() reads only the weight tolerance
  every_weight.weight_tolerance = 0.0;
  Corral walk = corral;
  const Eigen::Index steps = 2 * q.rows() + 3;
  for (Eigen::Index step = 0; step < steps; ++step) {
    const std::int32_t most_opposed = scan(q, walk);
    if (walk.kkt_bound < corral.kkt_bound) corral = walk;
    if (std::find(walk.indices.begin(), walk.indices.end(), most_opposed) != walk.indices.end()) break;
    walk.indices.push_back(most_opposed);
    walk.weights.push_back(0.0);
    if (!minor_cycles(q, every_weight, walk)) break;
  }
  probe_opposed_points(q, corral);
}

// A start names at least one point, each at most once.
bool valid_start(const std::vector<std::int32_t>& start, Eigen::Index n) {
  if (start.empty()) return false;
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (start[i] < 0 || start[i] >= n) return false;
    if (std::find(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(i), start[i]) !=
        start.begin() + static_cast<std::ptrdiff_t>(i)) {
      return false;
    }
  }
  return true;
}

}  // namespace

MinNormResult min_norm_point(const Points& points, const MinNormOptions& options,
                             const std::vector<std::int32_t>& start) {
  MinNormResult result;
  if (const Outcome valid = validate_points(points); !valid.is_ok()) {
    result.status = valid.status;
    result.message = valid.message;
    return result;
  }
  const Eigen::Index d = points.rows();
  const Eigen::Index n = points.cols();
  const double s = points.cwiseAbs().maxCoeff();
  if (s == 0.0) {
    result.point = Eigen::VectorXd::Zero(d);
    result.indices = {0};
    result.weights = {1.0};
    return result;
  }
  // Scaling by a power of two is exact (bar entries pushed below the normal range, which lose
  // at most 2^-1074 * 2^e, far below u * s), and keeps squares of the scaled data in [1, 4).
  const int exponent = std::ilogb(s);
  const Points q = times_power_of_two(points, -exponent);
  const double scaled_s = std::ldexp(s, -exponent);

  Corral corral;
  if (valid_start(start, n)) {
    corral.indices = start;
    corral.weights.assign(start.size(), 1.0 / static_cast<double>(start.size()));
    update_point(q, corral);  // the barycentre, inside the start's hull, where minor cycles begin
    if (!minor_cycles(q, options, corral)) corral = Corral{};
  }
  if (corral.indices.empty()) {
    Eigen::Index nearest = 0;
    q.colwise().squaredNorm().minCoeff(&nearest);
    result.distance_tests += n;
    corral.indices = {static_cast<std::int32_t>(nearest)};
    corral.weights = {1.0};
    update_point(q, corral);
  }
  const std::int64_t cap = options.iteration_factor * (n + d) + 1000;
  const double target = options.optimality_tolerance * scaled_s;
  // Wolfe's norm decreases strictly every major cycle, but by only about gap^2 / |p - x|^2,
  // which rounding hides once the gap nears sqrt(u) * s: 8 points whose nearest face holds five
  // points, two more within 1e-9 of it, stalled with a certified width of 2.8e-9 s
  // (corpus/lemmas/regression-wolfe-stall-certificate.bin). So up to d + 1 steps in a row that
  // keep |x|^2 are still taken (a step that raises it ends the run), and the run returns the
  // corral with the narrowest certificate seen since the stall began. Any corral's certificate
  // is honest, so the choice only sharpens the bound.
  //
  // A step can also leave the corral as it was: a point at s nearly orthogonal to x, tied with
  // a near one as most opposed, enters with a weight below weight_tolerance and is dropped again
  // (5 points at 1e-7 s and one at s: the tie went to the far point every time, and the bound
  // stayed the whole distance; corpus/quality_diff/regression-wolfe-refused-point.bin). Such a
  // point is refused until the corral changes, so the next step tries the next most opposed.
  std::optional<Corral> best;
  std::vector<std::int32_t> refused;
  const double rounding_slack = 8.0 * static_cast<double>(d) * kUnitRoundoff * scaled_s;
  Eigen::Index stalls = 0;
  double lowest = corral.squared_norm;
  while (true) {
    const std::int32_t most_opposed = scan(q, corral, refused);
    result.distance_tests += n;
    if (best && corral.kkt_bound < best->kkt_bound) best = corral;
#if PQH_MUTANT_wolfe_stops_early  // mutant: Wolfe stops after its first major cycle
    if (corral.kkt_bound <= target || result.iterations >= 1) break;
#else
    if (corral.kkt_bound <= target) break;
#endif
    // In exact arithmetic n . p_j = n . x on the corral, so a corral member here is rounding.
    if (std::find(corral.indices.begin(), corral.indices.end(), most_opposed) !=
        corral.indices.end()) {
      break;
    }
    if (result.iterations >= cap) {
      result.status = Status::iteration_limit;
      result.message = "Wolfe's algorithm hit its cap of " + std::to_string(cap) + " major cycles";
      break;
    }
    ++result.iterations;
    Corral candidate = corral;
    candidate.indices.push_back(most_opposed);
    candidate.weights.push_back(0.0);
    if (!minor_cycles(q, options, candidate)) break;
    // |x|^2 carries the rounding of x = P_S w, about sqrt(d) u s |x| per coordinate sum, so a
    // rise within that is a stall too: 8 points in 3-D (point-symmetric, collinear triples) rose
    // by one ulp on the step that would have sharpened a 1.8e-9 certificate
    // (corpus/lemmas/regression-wolfe-rounding-rise.bin).
    //
    // Progress is a new lowest |x|^2, not a fall from the last corral: a 4-D set at s = 4.8e148
    // with many 1-ulp copies of one point went round five corrals, one fall and one rise within
    // the slack each time, until the cap of 2400 major cycles
    // (corpus/quality_diff/regression-wolfe-cycle-within-rounding.bin).
    const double slack = rounding_slack * std::sqrt(corral.squared_norm);
    if (candidate.squared_norm < lowest) {
      lowest = candidate.squared_norm;
      stalls = 0;
    } else {
      if (candidate.squared_norm > corral.squared_norm + slack || ++stalls > d + 1) break;
      if (!best) best = corral;
    }
    if (candidate.indices != corral.indices) {
      refused.clear();
    } else if (stalls > 0) {
      refused.push_back(most_opposed);
    }
    corral = std::move(candidate);
  }
  if (best && best->kkt_bound < corral.kkt_bound) corral = std::move(*best);
  if (corral.kkt_bound > target) sharpen_certificate(q, corral);

  const double rounding =
      options.rounding_factor * static_cast<double>(d) * kUnitRoundoff * scaled_s;
  result.distance = std::ldexp(std::sqrt(corral.squared_norm), exponent);
  result.point = times_power_of_two(corral.point, exponent);
  result.separating = separating_direction(q, corral);
  // Support listed by input index, so equal inputs give equal, readable results.
  std::vector<std::size_t> order(corral.indices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return corral.indices[a] < corral.indices[b]; });
  for (std::size_t i : order) {
    result.indices.push_back(corral.indices[i]);
    result.weights.push_back(corral.weights[i]);
  }
  // Plus one subnormal spacing when below 2^-1022: scaling back there rounds the distance to a multiple of
  // 2^-1074 and can flush the bound itself to 0 (the lemmas fuzzer: points at 5e-315, error
  // 4.9e-324 against a bound of 0; corpus/lemmas/regression-subnormal-error-bound.bin).
  result.error_bound = std::ldexp(corral.kkt_bound + rounding, exponent);
  if (result.distance < std::numeric_limits<double>::min() || result.error_bound < std::numeric_limits<double>::min()) {
    result.error_bound += std::numeric_limits<double>::denorm_min();
  }
  if (!std::isfinite(result.distance) || !std::isfinite(result.error_bound)) {
    result.status = Status::numerical_failure;
    char scale[32];
    std::snprintf(scale, sizeof scale, "%.17g", s);
    result.message = "the distance from the origin exceeds the largest double (s = " + std::string(scale) + ")";
  }
  return result;
}

}  // namespace pqh
