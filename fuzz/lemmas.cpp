// Fuzz target `lemmas`: watches PQH's run through the observer hook and checks the paper's lemmas
// exactly while it is under way (Sec. IV-B):
// - Lemma 1, at the switch: the origin is strictly inside the partial hull, i.e. every partial
//   facet's exact offset is positive (exact orientation signs, no rounding);
// - Lemma 2, at termination: the stopping facet supports every input point and sits at the exact
//   nearest distance (the oracle's verify() and compare());
// - the partial hull's inscribed-ball bound (its smallest facet offset) never decreases after the
//   switch and never exceeds the exact Q;
// - every anytime bracket (Observer::on_bounds, pqh-heap's run) holds the exact Q, or meets the
//   final certified bracket where the exact Q is not computed;
// - a threshold query (Options::threshold, pqh-fast, q at or near the answer, chosen by a hash of
//   the input bytes) answers `above` on the exact Q's side of q, with a bracket that holds it.
// Every execution checks Lemma 1 exactly, verify()'s exact check of the stopping facet, and the
// bound against the upper bound verify() proves. The exact Q itself (oracle::exact_quality(), a
// CGAL triangulation, then compare()) is computed on sets of n <= 8 and on one execution in 16
// chosen by a hash of the input bytes (differential.h, sampled_checks(); always in the ctest replay).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "codec.h"
#include "differential.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"

namespace {

using namespace pqh;

// The exact side of `point` relative to the hyperplane through the facet's vertices:
// orientation(v_1, ..., v_d, point), +1/-1, or 0 on the hyperplane.
int exact_side(const Points& points, const Facet& facet, const Eigen::VectorXd& point) {
  const auto d = points.rows();
  Points simplex(d, d + 1);
  for (Eigen::Index i = 0; i < d; ++i) simplex.col(i) = points.col(facet.vertices[static_cast<std::size_t>(i)]);
  simplex.col(d) = point;
  return oracle::exact_orientation(simplex);
}

class LemmaWatcher : public Observer {
 public:
  explicit LemmaWatcher(const Points& points) : points_(points) {}

  void on_lemma1_switch(const PartialHull& hull) override {
    switched_ = true;
    const std::vector<Facet> facets = hull.facets();
    const Eigen::VectorXd origin = Eigen::VectorXd::Zero(points_.rows());
    for (const Facet& facet : facets) {
      if (facet.vertices.size() != static_cast<std::size_t>(points_.rows())) {
        fuzz::finding("lemmas", "a partial facet without d vertices", points_);
      }
      // The inner side is where the partial hull lies: the exact side of its deepest vertex below
      // the facet. (Any vertex off the plane was taken before; on a 4-D cube with a vertex nudged
      // 3e-16 from another, corpus/lemmas/regression-lemma1-inner-reference.bin, a vertex of a
      // neighbouring facet lay 1e-16 on the outer side, and the origin, 0.5 inside, was reported
      // outside.)
      std::int32_t deepest = -1;
      double depth = 0.0;
      for (const Facet& other : facets) {
        for (std::int32_t v : other.vertices) {
          const double height = facet.normal.dot(points_.col(v)) - facet.offset;
          if (height < depth) depth = height, deepest = v;
        }
      }
      int inner = deepest < 0 ? 0 : exact_side(points_, facet, points_.col(deepest));
      // No vertex measurably below (heights at subnormal scale underflow to 0: a 2-D set at
      // s = 8.5e-313, corpus/lemmas/regression-lemma1-subnormal-inner-reference.bin, whose origin
      // is exactly inside): the side most vertices take exactly.
      if (inner == 0) inner = majority_side(facets, facet);
      const int origin_side = exact_side(points_, facet, origin);
      if (inner == 0 || origin_side != inner) {
        fuzz::finding("lemmas", "Lemma 1 switch with the origin not strictly inside the partial hull (facet offset " +
                                    std::to_string(facet.offset) + ")",
                      points_);
      }
    }
    record(facets);
  }

  void on_expand(const PartialHull& hull, const Facet&, std::int32_t) override {
    if (switched_) record(hull.facets());
  }

  [[nodiscard]] bool wants_bounds() const override { return watch_brackets; }
  void on_bounds(double lower, double upper) override { brackets.emplace_back(lower, upper); }

  std::vector<double> bounds;
  bool watch_brackets{false};
  std::vector<std::pair<double, double>> brackets;

 private:
  int majority_side(const std::vector<Facet>& facets, const Facet& facet) const {
    std::vector<bool> seen(static_cast<std::size_t>(points_.cols()), false);
    int balance = 0;
    for (const Facet& other : facets) {
      for (std::int32_t v : other.vertices) {
        if (seen[static_cast<std::size_t>(v)]) continue;
        seen[static_cast<std::size_t>(v)] = true;
        balance += exact_side(points_, facet, points_.col(v));
      }
    }
    return (balance > 0) - (balance < 0);
  }

  void record(const std::vector<Facet>& facets) {
    double smallest = INFINITY;
    for (const Facet& facet : facets) smallest = std::min(smallest, facet.offset);
    bounds.push_back(smallest);
  }
  const Points& points_;
  bool switched_{false};
};

// The threshold an execution asks: the answer itself, or the answer moved by 1e-12 s to 0.1 s either
// way, chosen by the input's hash so that a finding replays.
double threshold_for(const std::uint8_t* data, std::size_t size, double quality, double s) {
  constexpr double kMoves[] = {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3, -1e-3, 0.1, -0.1};
  return quality + kMoves[fuzz::input_hash(data, size) % std::size(kMoves)] * s;
}

// A proved bracket against the exact Q (ulp slack: exact.quality is the exact value rounded), or,
// without it, against the final certified bracket: two proofs of the same number must meet.
bool holds(double lower, double upper, bool exact_check, double exact, const Result& final_result, double s) {
  const double slack = 4.0 * std::numeric_limits<double>::epsilon() * s;
  if (exact_check) return lower <= exact + slack && exact - slack <= upper;
  return lower <= final_result.upper_bound + slack && final_result.lower_bound - slack <= upper;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Points points = fuzz::decode_points(data, size);
  if (points.cols() < 1 || !validate_points(points).is_ok()) return 0;
  // The exact Q (a CGAL triangulation) on a sample (differential.h, sampled_checks()); on every
  // execution the bounds are held against the exact upper bound that verify() proves instead.
  const bool exact_check = fuzz::sampled_checks(data, size, points).exact;
  oracle::ExactResult exact;
  if (exact_check) {
    exact = oracle::exact_quality(points);
    if (exact.status != Status::ok && exact.status != Status::not_full_dimensional) return 0;
  }
  const double tolerance = fuzz::decision_band(points);  // one spacing at least, as the core's band
  // pqh-fast runs the same engine when Wolfe cannot rule the origin outside.
  for (Algorithm algorithm : {Algorithm::pqh, Algorithm::pqh_heap, Algorithm::pqh_fast}) {
    LemmaWatcher watcher(points);
    watcher.watch_brackets = algorithm == Algorithm::pqh_heap;  // a certify() per expansion: one algorithm
    const Result result = quality(points, algorithm, {}, &watcher);
    const std::string name(to_string(algorithm));
    if (result.status == Status::numerical_failure && fuzz::quality_overflows(points)) continue;
    if (result.status == Status::iteration_limit || result.status == Status::numerical_failure) {
      fuzz::finding("lemmas", name + " returned " + std::string(to_string(result.status)), points);
    }
    if (exact_check) {
      const oracle::Agreement agreement = oracle::compare(points, result, exact);
      if (!agreement.agree) fuzz::finding("lemmas", name + " Lemma 2 answer is not the exact Q: " + agreement.findings[0].message, points);
    }
    const oracle::Verdict verdict = oracle::verify(points, result);
    if (!verdict.ok) fuzz::finding("lemmas", name + " Lemma 2 facet: " + verdict.findings[0].message, points);
    // exact Q <= ceiling: the exact Q itself when computed, else the certificate's proved upper bound.
    const double ceiling = exact_check ? exact.quality : verdict.upper_bound;
    for (std::size_t i = 0; i < watcher.bounds.size(); ++i) {
      if (i > 0 && watcher.bounds[i] < watcher.bounds[i - 1] - result.error_bound) {
        fuzz::finding("lemmas", name + " inscribed-ball bound decreased", points);
      }
      if (watcher.bounds[i] > ceiling + tolerance + result.error_bound) {
        fuzz::finding("lemmas", name + " inscribed-ball bound exceeds the exact Q" +
                                    std::string(exact_check ? "" : " (its proved upper bound)"),
                      points);
      }
    }
    const double s = points.cwiseAbs().maxCoeff();
    for (const auto& [lower, upper] : watcher.brackets) {
      if (!holds(lower, upper, exact_check, exact.quality, result, s)) {
        fuzz::finding("lemmas", name + " anytime bracket [" + std::to_string(lower) + ", " + std::to_string(upper) +
                                    "] excludes the exact Q" + std::string(exact_check ? "" : " (the final bracket)"),
                      points);
      }
    }
    if (algorithm != Algorithm::pqh_fast || !result.certified) continue;
    Options asked;
    asked.threshold = threshold_for(data, size, result.quality, s);
    const Result query = quality(points, algorithm, asked);
    if (!holds(query.lower_bound, query.upper_bound, exact_check, exact.quality, result, s)) {
      fuzz::finding("lemmas", "threshold query's bracket excludes the exact Q" +
                                  std::string(exact_check ? "" : " (the final bracket)"), points);
    }
    // Without the exact Q the certified answer's bracket stands for it: it decides where it excludes
    // q. The exact Q rounded may equal q from either side: only a side beyond an ulp is judged.
    const double q = asked.threshold;
    const double ulps = 4.0 * std::numeric_limits<double>::epsilon() * s;
    const bool exact_above = exact_check ? exact.quality > q + ulps : result.lower_bound > q;
    const bool exact_below = exact_check ? exact.quality < q - ulps : result.upper_bound <= q;
    if (query.above.has_value() && ((*query.above && exact_below) || (!*query.above && exact_above))) {
      fuzz::finding("lemmas", std::string("threshold query answered above = ") + (*query.above ? "true" : "false") +
                                  " on the wrong side of q", points);
    }
    if (!query.above.has_value() && std::abs(query.quality - q) > tolerance) {
      fuzz::finding("lemmas", "threshold query undecided with q farther than 1e-9 s from its answer", points);
    }
  }
  return 0;
}
