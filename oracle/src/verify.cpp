// verify(): an exact check of a float claim, in the spirit of Mehlhorn et al.'s program checkers.
// It needs no hull: it checks the claim's own certificate (a facet, a witness) in O(n d) exact
// operations, plus exact Wolfe runs for the interior certificate.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>

#include "exact_number.h"
#include "hyperplane.h"
#include "min_norm_exact.h"
#include "pqh/oracle.h"

namespace pqh::oracle {
namespace {

using detail::IntegerPoints;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// The exponent of the interior certificate's step e = 2^k is kept within the double range's span
// (and beyond): a centroid 2^2200 times smaller than the claimed quality is not a realistic input.
constexpr int kMaxStepExponent = 2200;

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

double scale_of(const Points& points) { return points.size() == 0 ? 0.0 : points.cwiseAbs().maxCoeff(); }

class Checker {
 public:
  Checker(const Points& points, const Result& claim, const VerifyOptions& options)
      : points_(points), claim_(claim), options_(options) {}

  Verdict run() {
    verdict_.lower_bound = -kInfinity;
    verdict_.upper_bound = kInfinity;
    verdict_.certificate = "none";
    const Outcome valid = validate_points(points_);
    if (!valid.is_ok()) {
      verdict_.certificate = "invalid_input";
      if (claim_.status != Status::invalid_input) {
        fail(Failure::status_mismatch, "the points are invalid (" + valid.message + ") but the core returned " +
                                           std::string(to_string(claim_.status)));
      }
      return verdict_;
    }
    if (claim_.status == Status::invalid_input) {
      fail(Failure::status_mismatch, "the core rejected valid points: " + claim_.message);
      return verdict_;
    }
    if (claim_.status == Status::iteration_limit || claim_.status == Status::numerical_failure) {
      fail(Failure::core_failed, std::string(to_string(claim_.status)) + ": " + claim_.message);
      return verdict_;
    }
    d_ = static_cast<int>(points_.rows());
    verdict_.tolerance = options_.agreement_factor * scale_of(points_);
    // At least one subnormal spacing, as in compare(): below s ~ 5e-315 the product is 0, finer
    // than any double answer can be.
    if (scale_of(points_) > 0.0) verdict_.tolerance = std::max(verdict_.tolerance, std::numeric_limits<double>::denorm_min());
    tolerance_ = detail::to_rational(verdict_.tolerance);
    if (!std::isfinite(claim_.quality) || !(claim_.error_bound >= 0.0)) {
      fail(Failure::invalid_claim, "quality " + number(claim_.quality) + " or error_bound " +
                                       number(claim_.error_bound) + " is not a finite, non-negative bound");
      return verdict_;
    }
    error_bound_ = detail::to_rational(std::isfinite(claim_.error_bound) ? claim_.error_bound : 0.0);
    if (claim_.force_closure != (claim_.quality > 0.0) ||
        (claim_.force_closure && claim_.status == Status::not_full_dimensional)) {
      fail(Failure::force_closure_mismatch, "force_closure " + std::string(claim_.force_closure ? "true" : "false") +
                                                " with quality " + number(claim_.quality) + " and status " +
                                                std::string(to_string(claim_.status)));
    }
    integers_ = detail::to_integers(points_);
    if (claim_.quality > 0.0) {
      check_inside();
    } else if (claim_.quality < 0.0) {
      check_outside(detail::to_rational(-claim_.quality));
    } else {
      check_zero();
    }
    return verdict_;
  }

 private:
  // The claim facet's plane g = a.x + a0 (integer units), oriented so that the points lie on g >= 0
  // up to `violation`; every squared quantity in input units.
  struct ClaimPlane {
    bool valid{false};
    int offset_sign{0};    // sign of g(0): + when the origin is on the points' side
    mpq_class offset2;     // (a0 / |a|)^2
    mpq_class violation2;  // (max_j -g(p_j) / |a|)^2, the farthest point beyond the plane
  };

  void fail(Failure failure, std::string message) {
    verdict_.ok = false;
    verdict_.findings.push_back({failure, std::move(message)});
  }

  [[nodiscard]] bool beyond(const mpq_class& squared, const mpq_class& limit) const {
    return squared > limit * limit;
  }

  // The claim facet's plane in integer units: through its d vertices; for a merged facet (more
  // than d vertices, as qhull reports them) the claim's own hyperplane nearest_normal . x =
  // nearest_offset when given, since d of its vertices may span a badly tilted plane.
  bool facet_plane(detail::ExactPlane& plane) {
    const std::vector<std::int32_t>& vertices = claim_.nearest_facet;
    if (vertices.size() < static_cast<std::size_t>(d_)) {
      fail(Failure::invalid_claim, "nearest_facet has " + std::to_string(vertices.size()) + " indices, need " +
                                       std::to_string(d_));
      return false;
    }
    for (const std::int32_t v : vertices) {
      if (v < 0 || v >= points_.cols()) {
        fail(Failure::invalid_claim, "nearest_facet index " + std::to_string(v) + " is out of range");
        return false;
      }
    }
    if (vertices.size() > static_cast<std::size_t>(d_) && claim_.nearest_normal.size() == d_ &&
        claim_.nearest_normal.allFinite() && claim_.nearest_normal.squaredNorm() > 0.0 &&
        std::isfinite(claim_.nearest_offset)) {
      plane = plane_from_normal();
      return true;
    }
    std::vector<const mpz_class*> chosen;
    for (const std::int32_t v : spread_vertices(vertices)) {
      if (chosen.size() == static_cast<std::size_t>(d_)) break;
      chosen.push_back(integers_.column(v));
      if (detail::affine_rank(chosen, d_) + 1 != static_cast<int>(chosen.size())) chosen.pop_back();
    }
    if (chosen.size() != static_cast<std::size_t>(d_)) {
      fail(Failure::facet_degenerate, "nearest_facet (" + std::to_string(vertices.size()) + " indices) has only " +
                                          std::to_string(chosen.size()) + " affinely independent vertices, need " +
                                          std::to_string(d_));
      return false;
    }
    detail::ExactPlaneEngine engine(d_);
    engine.compute(chosen.data(), plane);
    return true;
  }

  // The facet's vertices, the best-spread ones first (each the farthest, in doubles, from the flat
  // of those before it), so that the first d independent ones span the facet well.
  [[nodiscard]] std::vector<std::int32_t> spread_vertices(const std::vector<std::int32_t>& vertices) const {
    if (vertices.size() <= static_cast<std::size_t>(d_)) return vertices;
    const Points unit = detail::to_unit_scale(points_).points;
    Eigen::MatrixXd residual(d_, static_cast<Eigen::Index>(vertices.size()));
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      residual.col(static_cast<Eigen::Index>(i)) = unit.col(vertices[i]) - unit.col(vertices[0]);
    }
    std::vector<std::int32_t> order{vertices[0]};
    std::vector<bool> used(vertices.size(), false);
    used[0] = true;
    for (int step = 1; step < d_; ++step) {
      Eigen::Index best = -1;
      double height = 0.0;
      for (Eigen::Index i = 0; i < residual.cols(); ++i) {
        if (!used[static_cast<std::size_t>(i)] && residual.col(i).squaredNorm() > height) {
          height = residual.col(i).squaredNorm();
          best = i;
        }
      }
      if (best < 0) break;
      const Eigen::VectorXd direction = residual.col(best) / std::sqrt(height);
      residual -= direction * (direction.transpose() * residual);
      used[static_cast<std::size_t>(best)] = true;
      order.push_back(vertices[static_cast<std::size_t>(best)]);
    }
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      if (!used[i]) order.push_back(vertices[i]);
    }
    return order;
  }

  // g(q) = nearest_offset - nearest_normal . p for p = q 2^e, times the power of two that makes
  // every coefficient an integer.
  [[nodiscard]] detail::ExactPlane plane_from_normal() const {
    std::vector<detail::Dyadic> coefficients;
    for (Eigen::Index k = 0; k < d_; ++k) {
      detail::Dyadic a = detail::decompose(claim_.nearest_normal(k));
      a.exponent += integers_.exponent;
      coefficients.push_back(a);
    }
    const detail::Dyadic offset = detail::decompose(claim_.nearest_offset);
    long lowest = offset.mantissa != 0 ? offset.exponent : std::numeric_limits<long>::max();
    for (const detail::Dyadic& a : coefficients) {
      if (a.mantissa != 0) lowest = std::min(lowest, a.exponent);
    }
    auto integer = [lowest](const detail::Dyadic& x) {
      mpz_class value;
      mpz_set_si(value.get_mpz_t(), static_cast<long>(x.mantissa));
      if (x.mantissa != 0) mpz_mul_2exp(value.get_mpz_t(), value.get_mpz_t(), static_cast<mp_bitcnt_t>(x.exponent - lowest));
      return value;
    };
    detail::ExactPlane plane;
    for (const detail::Dyadic& a : coefficients) plane.normal.push_back(-integer(a));
    plane.a0 = integer(offset);
    return plane;
  }

  // `require_support`: a violation beyond the tolerance fails (facet_not_supporting); a zero claim
  // asks false, since it uses offset + violation as an upper bound only.
  ClaimPlane claim_plane(bool require_support = true) {
    ClaimPlane result;
    detail::ExactPlane plane;
    if (!facet_plane(plane)) return result;
    mpz_class lowest;
    mpz_class highest;
    for (std::int64_t j = 0; j < integers_.n; ++j) {
      const mpz_class value = detail::evaluate(plane, integers_.column(j));
      if (j == 0 || value < lowest) lowest = value;
      if (j == 0 || value > highest) highest = value;
    }
    // Orient towards the side with the smaller excursion: the points' side of a supporting plane.
    const bool positive = -lowest <= highest;
    const mpz_class violation = positive ? (sgn(lowest) < 0 ? mpz_class(-lowest) : mpz_class(0))
                                         : (sgn(highest) > 0 ? highest : mpz_class(0));
    mpz_class norm = 0;
    for (const mpz_class& a : plane.normal) mpz_addmul(norm.get_mpz_t(), a.get_mpz_t(), a.get_mpz_t());
    result.valid = true;
    result.offset_sign = positive ? sgn(plane.a0) : -sgn(plane.a0);
    result.offset2 = detail::scale_squared(mpq_class(plane.a0 * plane.a0, norm), integers_.exponent);
    result.violation2 = detail::scale_squared(mpq_class(violation * violation, norm), integers_.exponent);
    result.offset2.canonicalize();
    result.violation2.canonicalize();
    if (require_support && beyond(result.violation2, tolerance_)) {
      fail(Failure::facet_not_supporting, "a point lies " + number(detail::sqrt_nearest(result.violation2)) +
                                              " beyond the nearest facet's hyperplane (tolerance " +
                                              number(verdict_.tolerance) + ")");
    }
    return result;
  }

  // |claimed - signed offset| against the tolerance and the core's own bound.
  void compare_distance(double claimed, int sign, const mpq_class& squared, const char* what) {
    const double error = sign == 0 ? std::fabs(claimed) : detail::distance_to_sqrt(sign * claimed, squared);
    const std::string text = std::string(what) + " " + number(sign * detail::sqrt_nearest(squared)) +
                             " vs claimed " + number(claimed) + ": error " + number(error);
    if (error > verdict_.tolerance) {
      fail(Failure::distance_mismatch, text + " > tolerance " + number(verdict_.tolerance));
    } else if (error > claim_.error_bound) {
      fail(Failure::bound_exceeded, text + " > error_bound " + number(claim_.error_bound));
    }
  }

  void check_inside() {
    const ClaimPlane plane = claim_plane();
    if (plane.valid) {
      if (plane.offset_sign < 0 && beyond(plane.offset2, tolerance_)) {
        fail(Failure::wrong_side, "the origin lies " + number(detail::sqrt_nearest(plane.offset2)) +
                                      " outside the nearest facet's supporting hyperplane");
      }
      compare_distance(claim_.quality, plane.offset_sign, plane.offset2, "facet offset");
      // Q <= offset + violation: the plane shifted by the violation supports every point.
      const double offset = plane.offset_sign >= 0 ? detail::sqrt_directed(plane.offset2, true)
                                                   : -detail::sqrt_directed(plane.offset2, false);
      const double violation = detail::sqrt_directed(plane.violation2, true);
      verdict_.upper_bound = detail::sum_up(offset, violation);
    }
    const std::string interior = interior_certificate();
    if (interior.empty()) {
      fail(Failure::no_interior_certificate, "no exact certificate that the origin is interior: " + interior_reason_);
      verdict_.certificate = plane.valid ? "facet" : "none";
    } else {
      verdict_.lower_bound = 0.0;
      verdict_.certificate = (plane.valid ? "facet+" : "") + interior;
    }
  }

  // A proof that 0 is in the interior of conv(P): "simplex", "positive_combination", or "" (see
  // oracle.h). Both rest on exact Wolfe and the exact rank.
  std::string interior_certificate() {
    std::vector<const mpz_class*> all;
    for (std::int64_t j = 0; j < integers_.n; ++j) all.push_back(integers_.column(j));
    if (detail::affine_rank(all, d_) < d_) {
      interior_reason_ = "the points are not full-dimensional";
      return "";
    }
    const std::int64_t cap = options_.wolfe_cycle_factor * (integers_.n + d_) + 1000;
    const detail::ScaledPoints unit = detail::to_unit_scale(points_);
    const detail::ExactMinNorm direct = detail::exact_min_norm(integers_, detail::float_corral(unit.points), cap);
    if (direct.status == Status::ok && sgn(direct.squared_norm) == 0 &&
        direct.corral.size() == static_cast<std::size_t>(d_) + 1) {
      return "simplex";  // d + 1 affinely independent points, all weights positive
    }
    if (direct.status == Status::ok && sgn(direct.squared_norm) > 0) {
      interior_reason_ = "the origin is outside conv(P) (exact min-norm distance " +
                         number(detail::sqrt_nearest(detail::scale_squared(direct.squared_norm, integers_.exponent))) + ")";
      return "";
    }
    std::vector<mpz_class> sum(static_cast<std::size_t>(d_), mpz_class(0));
    for (std::int64_t j = 0; j < integers_.n; ++j) {
      for (int k = 0; k < d_; ++k) sum[static_cast<std::size_t>(k)] += integers_.column(j)[k];
    }
    if (std::all_of(sum.begin(), sum.end(), [](const mpz_class& c) { return sgn(c) == 0; })) {
      return "positive_combination";  // the centroid is the origin: uniform weights
    }
    // The centroid from the exact sum, as c = direction * 2^top with direction normal: the mean in
    // doubles can cancel to 0 while the exact centroid is not (a cube with one vertex 1 ulp in:
    // corpus/quality_diff/regression-centroid-cancels.bin), its norm can square to 0 (a
    // cross-polytope with a vertex nudged by 2e-289: regression-tiny-centroid-norm.bin), and
    // the centroid itself can be below the least subnormal (a nudge of 4.9e-324 over 6 points:
    // regression-subnormal-centroid.bin). Each aimed y = -2^k c far outside conv(P).
    long top = std::numeric_limits<long>::min();
    std::vector<long> powers(static_cast<std::size_t>(d_), 0);
    std::vector<double> mantissas(static_cast<std::size_t>(d_), 0.0);
    for (int k = 0; k < d_; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      mantissas[kk] = mpz_get_d_2exp(&powers[kk], sum[kk].get_mpz_t());
      if (mantissas[kk] != 0.0) top = std::max(top, powers[kk] + integers_.exponent);
    }
    Eigen::VectorXd direction(d_);  // c / 2^top
    for (int k = 0; k < d_; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      direction(k) = std::ldexp(mantissas[kk], static_cast<int>(powers[kk] + integers_.exponent - top)) /
                static_cast<double>(integers_.n);
    }
    const double log2_norm = std::log2(direction.norm()) + static_cast<double>(top);
    double radius = claim_.quality / 2;
    for (int attempt = 0; attempt < options_.interior_attempts; ++attempt, radius /= 16) {
      // y = -e c with e = 2^k and |y| <= radius; y in conv(P) gives 0 = (y + e c) / (1 + e), a
      // combination with weight at least e / ((1 + e) n) on every point. One power of two less
      // than log2(radius / |c|) keeps |y| <= radius whatever the rounding of the logarithms.
      const double step = std::clamp(std::floor(std::log2(radius) - log2_norm) - 1.0,
                                     static_cast<double>(-kMaxStepExponent), static_cast<double>(kMaxStepExponent));
      const int k = static_cast<int>(step);
      const auto n = static_cast<unsigned long>(integers_.n);
      IntegerPoints translated;
      translated.d = d_;
      translated.n = integers_.n;
      translated.coordinates.resize(integers_.coordinates.size());
      const auto low = static_cast<mp_bitcnt_t>(k < 0 ? -k : 0);
      const auto high = static_cast<mp_bitcnt_t>(k > 0 ? k : 0);
      for (std::int64_t j = 0; j < integers_.n; ++j) {
        for (int k2 = 0; k2 < d_; ++k2) {
          mpz_class& target = translated.coordinates[static_cast<std::size_t>(j * d_ + k2)];
          mpz_mul_ui(target.get_mpz_t(), integers_.column(j)[k2].get_mpz_t(), n);
          mpz_mul_2exp(target.get_mpz_t(), target.get_mpz_t(), low);
          mpz_class shift;
          mpz_mul_2exp(shift.get_mpz_t(), sum[static_cast<std::size_t>(k2)].get_mpz_t(), high);
          target += shift;
        }
      }
      const Eigen::VectorXd shift = direction.unaryExpr([&](double u) { return std::ldexp(u, static_cast<int>(k + top)); });
      const Points guess = points_.colwise() + shift;
      const std::vector<std::int32_t> warm =
          guess.allFinite() ? detail::float_corral(detail::to_unit_scale(guess).points) : std::vector<std::int32_t>{};
      const detail::ExactMinNorm shifted = detail::exact_min_norm(translated, warm, cap);
      if (shifted.status == Status::ok && sgn(shifted.squared_norm) == 0) return "positive_combination";
    }
    interior_reason_ = "no point -2^k c (c the centroid) with |.| <= quality/2 was found in conv(P) after " +
                       std::to_string(options_.interior_attempts) + " tries";
    return "";
  }

  // An outside claim certified by a facet (qhull gives no witness): the supporting plane must have
  // the origin beyond it, and then dist >= its offset - the violation, a lower bound the claimed
  // distance may not undercut.
  void check_separating_facet(const mpq_class& claimed) {
    verdict_.certificate = "facet";
    const ClaimPlane plane = claim_plane();
    if (!plane.valid) return;
    if (plane.offset_sign >= 0) {
      if (beyond(plane.offset2, tolerance_)) {
        fail(Failure::wrong_side, "the origin lies " + number(detail::sqrt_nearest(plane.offset2)) +
                                      " inside the claimed separating facet");
      }
      return;
    }
    const double lower = detail::sqrt_directed(plane.offset2, false) - detail::sqrt_directed(plane.violation2, true);
    if (lower <= 0.0) return;
    verdict_.upper_bound = -lower;
    const double shortfall = lower - detail::to_nearest_double(claimed);
    if (shortfall > verdict_.tolerance) {
      fail(Failure::distance_mismatch, "claimed distance " + number(-claim_.quality) + " is below the separating facet's " +
                                           number(lower) + " by more than tolerance " + number(verdict_.tolerance));
    } else if (shortfall > claim_.error_bound) {
      fail(Failure::bound_exceeded, "claimed distance " + number(-claim_.quality) + " is below the separating facet's " +
                                        number(lower) + " by more than error_bound " + number(claim_.error_bound));
    }
  }

  // The claim's witness x* = sum w_i p_i / sum w_i, exactly, in integer units x* = X / D:
  // |X|^2, D and m = min_j X.q_j. Reports a malformed witness through `report` (a no-op when the
  // caller only tries the witness).
  struct ExactWitness {
    std::vector<mpz_class> numerator;
    mpz_class denominator;
    mpz_class squared;
    mpz_class lowest;
  };
  template <typename Report>
  bool exact_witness(ExactWitness& witness, const Report& report) {
    const auto& indices = claim_.witness_indices;
    const auto& weights = claim_.witness_weights;
    if (indices.empty() || indices.size() != weights.size()) {
      report(Failure::invalid_claim, "the witness has " + std::to_string(indices.size()) + " indices and " +
                                       std::to_string(weights.size()) + " weights");
      return false;
    }
    mpq_class total = 0;
    std::vector<mpq_class> lambda;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] < 0 || indices[i] >= points_.cols() || !std::isfinite(weights[i])) {
        report(Failure::invalid_claim, "witness entry " + std::to_string(i) + " (index " + std::to_string(indices[i]) +
                                         ", weight " + number(weights[i]) + ") is invalid");
        return false;
      }
      if (weights[i] < 0.0) {
        report(Failure::witness_not_in_hull, "witness weight " + number(weights[i]) + " is negative");
        return false;
      }
      lambda.push_back(detail::to_rational(weights[i]));
      total += lambda.back();
    }
    if (sgn(total) == 0) {
      report(Failure::witness_not_in_hull, "the witness weights sum to zero");
      return false;
    }
    for (mpq_class& l : lambda) l /= total;  // x* = sum w_i p_i / sum w_i exactly
    std::vector<mpz_class>& numerator = witness.numerator;
    detail::common_denominator(integers_, indices, lambda, numerator, witness.denominator);
    witness.squared = 0;
    for (const mpz_class& c : numerator) mpz_addmul(witness.squared.get_mpz_t(), c.get_mpz_t(), c.get_mpz_t());
    for (std::int64_t j = 0; j < integers_.n; ++j) {
      mpz_class dot = 0;
      for (int k = 0; k < d_; ++k) {
        mpz_addmul(dot.get_mpz_t(), numerator[static_cast<std::size_t>(k)].get_mpz_t(),
                   integers_.column(j)[k].get_mpz_t());
      }
      if (j == 0 || dot < witness.lowest) witness.lowest = dot;
    }
    return true;
  }

  // `zero_claim`: the claim is 0 and the witness need only show the origin within tolerance of
  // conv(P) (|x*| <= t). Wolfe's criterion is not asked then: a min-norm point computed in doubles
  // whose length is at the rounding level has a meaningless direction.
  void check_outside(const mpq_class& claimed, bool zero_claim = false) {
    verdict_.certificate = "witness";
    if (claim_.witness_indices.empty() && !claim_.nearest_facet.empty() && sgn(claimed) > 0) {
      check_separating_facet(claimed);
      return;
    }
    ExactWitness witness;
    if (!exact_witness(witness, [this](Failure failure, const std::string& text) { fail(failure, text); })) return;
    const mpz_class& squared = witness.squared;
    const mpz_class& denominator = witness.denominator;
    const mpz_class& lowest = witness.lowest;
    // In integer units x = X / D: U = |x| >= dist, L = min_j x.q_j / |x| = m / |X| <= dist when m > 0,
    // and U - L = (|X|^2 / D - m) / |X| is Wolfe's optimality gap.
    mpq_class upper2 = detail::scale_squared(mpq_class(squared, denominator * denominator), integers_.exponent);
    verdict_.lower_bound = -detail::sqrt_directed(upper2, true);
    if (sgn(squared) == 0) {
      if (claimed > tolerance_) {
        fail(Failure::distance_mismatch, "the witness is the origin, but the claimed distance is " +
                                             number(-claim_.quality));
      }
      return;
    }
    if (zero_claim && beyond(upper2, tolerance_)) {
      fail(Failure::distance_mismatch, "quality 0 claimed, but the witness lies " + number(detail::sqrt_nearest(upper2)) +
                                           " from the origin (tolerance " + number(verdict_.tolerance) + ")");
    }
    const mpq_class gap_numerator = mpq_class(squared, denominator) - lowest;
    const mpq_class gap2 = detail::scale_squared(gap_numerator * gap_numerator / squared, integers_.exponent);
    mpq_class lower2 = 0;
    bool refined = false;
    if (!zero_claim && beyond(gap2, tolerance_)) {
      // A witness with |x*| << s carries a direction error of about d u s / |x*| from its
      // rounding, so its own plane falls short by that times the points' lever, up to 2 sqrt(d) s
      // (a 3-D disc 4e-12 from the origin: 2.9e-7, corpus/quality_diff/regression-witness-direction.bin)
      // although its support is the exact one. A gap that rounding explains is settled by exact
      // Wolfe from that support, which makes the bracket the exact distance; a larger gap is the
      // witness's own fault and reported.
      const double scale = scale_of(points_);
      const double explained = 16.0 * d_ * std::sqrt(static_cast<double>(d_)) * (kUnitRoundoff * scale) * scale;
      if (detail::sqrt_nearest(gap2) * detail::sqrt_nearest(upper2) <= explained) {
        const detail::ExactMinNorm exact = detail::exact_min_norm(
            integers_, claim_.witness_indices, options_.wolfe_cycle_factor * (integers_.n + d_) + 1000);
        refined = exact.status == Status::ok && sgn(exact.squared_norm) > 0;
        if (refined) {
          upper2 = detail::scale_squared(exact.squared_norm, integers_.exponent);
          lower2 = upper2;
          verdict_.certificate = "witness+exact-wolfe";
          verdict_.lower_bound = -detail::sqrt_directed(upper2, true);
          verdict_.upper_bound = -detail::sqrt_directed(lower2, false);
        }
      }
      // A distance within the tolerance owes no decision, and its witness need only show the
      // origin within the tolerance of conv(P), as for a zero claim.
      if (!refined && claimed > tolerance_) {
        fail(Failure::witness_not_optimal, "Wolfe's criterion fails: the witness is " +
                                               number(detail::sqrt_nearest(gap2)) + " from optimal (tolerance " +
                                               number(verdict_.tolerance) + ")");
      }
    }
    if (!refined && sgn(lowest) > 0) {
      lower2 = detail::scale_squared(mpq_class(lowest * lowest, squared), integers_.exponent);
      verdict_.upper_bound = -detail::sqrt_directed(lower2, false);
    }
    // dist in [L, U] exactly; the claim must lie within tolerance (then error_bound) of the bracket.
    for (const bool own_bound : {false, true}) {
      const mpq_class& slack = own_bound ? error_bound_ : tolerance_;
      const mpq_class above = claimed - slack;
      const mpq_class below = claimed + slack;
      const bool too_far = sgn(above) > 0 && above * above > upper2;
      const bool too_near = (refined || sgn(lowest) > 0) && lower2 > below * below;
      if (too_far || too_near) {
        fail(own_bound ? Failure::bound_exceeded : Failure::distance_mismatch,
             "claimed distance " + number(-claim_.quality) + " is outside the witness bracket [" +
                 number(-verdict_.upper_bound) + ", " + number(-verdict_.lower_bound) + "] by more than " +
                 (own_bound ? "error_bound " + number(claim_.error_bound) : "tolerance " + number(verdict_.tolerance)));
        return;
      }
    }
  }

  void check_zero() {
    std::vector<const mpz_class*> all;
    for (std::int64_t j = 0; j < integers_.n; ++j) all.push_back(integers_.column(j));
    if (detail::affine_rank(all, d_) < d_) {
      verdict_.certificate = "flat";
      verdict_.upper_bound = 0.0;
      if (!claim_.witness_indices.empty()) check_outside(mpq_class(0), true);
      verdict_.certificate = "flat";
      return;
    }
    if (claim_.nearest_facet.empty()) {
      check_flat_claim();
      return;
    }
    if (witness_plane_supports_zero()) return;
    // Any unit normal n gives Q <= max_j n.p_j, supporting or not (a ball of radius Q in conv(P)
    // reaches that far along n; outside, the nearest point z* has n.z* >= -|z*|): a facet with
    // points 3.8e-7 s beyond it still bounds a zero claim (Verify.ZeroClaimFacetNeedNotSupportThePoints).
    const ClaimPlane plane = claim_plane(false);
    if (!plane.valid) return;
    verdict_.certificate = "facet";
    // The plane moved out by its violation supports every point, so Q <= U = offset + violation
    // (signed). That bounds the claim 0 from above only: comparing the claim with the offset alone
    // failed a right answer whose thick facet is 0.53 outside the origin and 0.93 from supporting
    // (corpus/lemmas/regression-zero-claim-facet-bracket.bin).
    const double offset = plane.offset_sign >= 0 ? detail::sqrt_directed(plane.offset2, true)
                                                 : -detail::sqrt_directed(plane.offset2, false);
    const double upper = detail::sum_up(offset, detail::sqrt_directed(plane.violation2, true));
    verdict_.upper_bound = upper;
    const std::string text = "the nearest facet's plane, moved out to support every point, puts Q <= " + number(upper);
    if (upper > verdict_.tolerance) {
      if (direction_supports_zero()) return;
      fail(Failure::distance_mismatch, text + ", more than tolerance " + number(verdict_.tolerance) + " above the claimed 0");
    } else if (upper < -verdict_.tolerance) {
      fail(Failure::distance_mismatch, text + ", more than tolerance " + number(verdict_.tolerance) + " below the claimed 0");
    } else if (upper < -claim_.error_bound) {
      fail(Failure::bound_exceeded, text + ", more than error_bound " + number(claim_.error_bound) + " below the claimed 0");
    }
  }

  // A zero claim proved by its witness alone ("witness-plane"): |x*| <= t gives dist <= t, and when
  // every point lies within t beyond the plane x*.z = 0 through the origin (min_j x*.p_j / |x*|
  // >= -t), that plane supports P within t, so Q <= t. It serves where the nearest facet cannot: 9
  // points at 1.2e103 whose features are 1e-6 of that, 3 at 1e-3, the exact Q -1.3e-3; the hull's
  // thick facets there are 1e-7 s from supporting, while the witness's plane is within 7e-3
  // (corpus/lemmas/regression-zero-claim-witness-plane.bin). False sends the caller to the facet.
  bool witness_plane_supports_zero() {
    if (claim_.witness_indices.empty()) return false;
    ExactWitness witness;
    if (!exact_witness(witness, [](Failure, const std::string&) {})) return false;
    if (sgn(witness.squared) == 0) return false;  // x* = 0: no direction, and Q >= 0 only
    const mpq_class length2 = detail::scale_squared(
        mpq_class(witness.squared, witness.denominator * witness.denominator), integers_.exponent);
    if (beyond(length2, tolerance_)) return false;
    double depth = 0.0;  // the points' deepest excursion behind the plane: Q <= depth
    if (sgn(witness.lowest) < 0) {
      const mpq_class depth2 = detail::scale_squared(mpq_class(witness.lowest * witness.lowest, witness.squared), integers_.exponent);
      if (beyond(depth2, tolerance_)) return false;
      depth = detail::sqrt_directed(depth2, true);
    }
    verdict_.certificate = "witness-plane";
    verdict_.lower_bound = -detail::sqrt_directed(length2, true);
    verdict_.upper_bound = depth;
    return true;
  }

  // The directions the result hands certify() (nearest_normal both ways, witness_normal): any
  // direction u gives Q <= max_j u.p_j / |u| (a ball of radius Q in conv(P) reaches that far along
  // u; outside, max_j u.p_j >= u.x* >= -|x*| = Q). Decided exactly; a zero claim whose facet
  // bounds Q too loosely stands on the first that keeps Q within the tolerance, as certify()'s
  // upper end does.
  bool direction_supports_zero() {
    std::vector<Eigen::VectorXd> directions;
    if (claim_.nearest_normal.size() == d_) directions.push_back(claim_.nearest_normal), directions.push_back(-claim_.nearest_normal);
    if (claim_.witness_normal.size() == d_) directions.push_back(claim_.witness_normal);
    for (const Eigen::VectorXd& u : directions) {
      if (!u.allFinite() || u.squaredNorm() == 0.0) continue;
      std::vector<mpq_class> exact_u;
      mpq_class norm2 = 0;
      for (Eigen::Index c = 0; c < d_; ++c) exact_u.push_back(detail::to_rational(u(c))), norm2 += exact_u.back() * exact_u.back();
      mpq_class highest;  // in the integer units of integers_
      for (std::int64_t j = 0; j < integers_.n; ++j) {
        const mpz_class* p = integers_.column(j);
        mpq_class value = 0;
        for (int c = 0; c < d_; ++c) value += exact_u[static_cast<std::size_t>(c)] * p[c];
        if (j == 0 || value > highest) highest = value;
      }
      const mpq_class reach2 = detail::scale_squared(highest * highest / norm2, integers_.exponent);
      if (sgn(highest) > 0 && beyond(reach2, tolerance_)) continue;
      verdict_.certificate = "direction";
      verdict_.upper_bound = sgn(highest) > 0 ? detail::sqrt_directed(reach2, true) : -detail::sqrt_directed(reach2, false);
      return true;
    }
    return false;
  }

  // The core called exactly full-dimensional points flat (rounding hides a tiny extent): its
  // certificate is the flat's hyperplane. Every point within w of it puts conv(P) in a slab of
  // half-width w, which holds no ball wider than w, so the exact Q <= w; "not force closure" stands
  // when w is within the tolerance. The min-norm witness bounds Q from below.
  void check_flat_claim() {
    const bool has_plane = claim_.nearest_normal.size() == d_ && claim_.nearest_normal.allFinite() &&
                           claim_.nearest_normal.squaredNorm() > 0.0 && std::isfinite(claim_.nearest_offset);
    if (claim_.status != Status::not_full_dimensional || !has_plane) {
      fail(Failure::no_separating_hyperplane,
           "quality 0 for full-dimensional points, but no nearest_facet and no flat hyperplane");
      return;
    }
    verdict_.certificate = "slab";
    const detail::ExactPlane plane = plane_from_normal();
    mpz_class widest = 0;
    for (std::int64_t j = 0; j < integers_.n; ++j) {
      mpz_class value = detail::evaluate(plane, integers_.column(j));
      if (sgn(value) < 0) value = -value;
      if (value > widest) widest = value;
    }
    mpz_class norm = 0;
    for (const mpz_class& a : plane.normal) mpz_addmul(norm.get_mpz_t(), a.get_mpz_t(), a.get_mpz_t());
    mpq_class width2 = detail::scale_squared(mpq_class(widest * widest, norm), integers_.exponent);
    width2.canonicalize();
    verdict_.upper_bound = detail::sqrt_directed(width2, true);
    if (beyond(width2, tolerance_)) {
      fail(Failure::no_separating_hyperplane, "the points lie up to " + number(detail::sqrt_nearest(width2)) +
                                                  " from the claimed flat's hyperplane (tolerance " +
                                                  number(verdict_.tolerance) + ")");
    }
    if (!claim_.witness_indices.empty()) check_outside(mpq_class(0), true);
    verdict_.certificate = "slab";
  }

  const Points& points_;
  const Result& claim_;
  const VerifyOptions& options_;
  Verdict verdict_;
  int d_{0};
  IntegerPoints integers_;
  mpq_class tolerance_;
  mpq_class error_bound_;
  std::string interior_reason_;
};

}  // namespace

std::string_view to_string(Failure failure) {
  switch (failure) {
    case Failure::status_mismatch: return "status_mismatch";
    case Failure::core_failed: return "core_failed";
    case Failure::invalid_claim: return "invalid_claim";
    case Failure::force_closure_mismatch: return "force_closure_mismatch";
    case Failure::facet_degenerate: return "facet_degenerate";
    case Failure::facet_not_supporting: return "facet_not_supporting";
    case Failure::wrong_side: return "wrong_side";
    case Failure::distance_mismatch: return "distance_mismatch";
    case Failure::bound_exceeded: return "bound_exceeded";
    case Failure::witness_not_in_hull: return "witness_not_in_hull";
    case Failure::witness_not_optimal: return "witness_not_optimal";
    case Failure::no_interior_certificate: return "no_interior_certificate";
    case Failure::no_separating_hyperplane: return "no_separating_hyperplane";
    case Failure::quality_mismatch: return "quality_mismatch";
    case Failure::decision_mismatch: return "decision_mismatch";
    case Failure::bracket_excludes_exact: return "bracket_excludes_exact";
  }
  return "unknown";
}

Verdict verify(const Points& points, const Result& claim, const VerifyOptions& options) {
  try {
    return Checker(points, claim, options).run();
  } catch (const std::exception& error) {
    Verdict verdict;
    verdict.ok = false;
    verdict.findings.push_back({Failure::invalid_claim, std::string("oracle: internal error: ") + error.what()});
    return verdict;
  }
}

}  // namespace pqh::oracle
