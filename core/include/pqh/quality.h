#pragma once
/// @file quality.h
/// The Ferrari-Canny quality of a point set, computed by QuickHull or Partial QuickHull (PQH).
///
/// Sign convention (DESIGN.md): origin strictly inside conv(P): +distance to the boundary;
/// outside: -(Euclidean distance from the origin to conv(P)); on the boundary, or conv(P) flat
/// while containing the origin: 0 and not force closure.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pqh/certify.h"
#include "pqh/points.h"
#include "pqh/status.h"

namespace pqh {

/// Which expansion policy the engine uses (DESIGN.md, "Algorithms").
enum class Algorithm {
  quickhull,  ///< the full hull, furthest-point expansion (the paper's baseline)
  pqh,        ///< Algorithm 1 as printed: brute-force scan for the facet nearest the origin
  pqh_heap,   ///< Algorithm 1 with a priority queue on offset (the paper's future work, Sec. IV-B)
  /// The fast outside path: Wolfe's min-norm point first. When its certified bracket excludes 0
  /// the origin is outside and the answer is its distance, with no hull at all; otherwise the
  /// run continues as pqh_heap (definition4_distance is NaN on the hull-free path).
  pqh_fast,
  qhull,      ///< the real qhull peer: run by qhull_quality() in tools/peer, not by quality()
};

/// "quickhull", "pqh", "pqh-heap", "pqh-fast" or "qhull".
std::string_view to_string(Algorithm algorithm);
/// Parses the DESIGN.md algorithm names. @return false for any other text.
bool parse_algorithm(std::string_view name, Algorithm& algorithm);

/// Tolerances and caps. Every field has a default and the reason for it.
struct Options {
  /// c in the rounding bound eps = c * d * u * s (u = 2^-53, s = max |p_ij|), qhull's qh_distround
  /// in spirit: a distance computed from a hyperplane through d points carries about d rounding
  /// errors of size u*s each; the factor covers the normal's own error. Points within eps of a
  /// hyperplane count as coplanar, never outside.
  double rounding_factor{64.0};
  /// Safety cap on expansions per run: a hull of n points in d <= 8 needs at most n expansions,
  /// so the cap is iteration_factor * n + 1000; reaching it returns Status::iteration_limit.
  std::int64_t iteration_factor{4};
  /// Keep the final (partial) hull's facets in Result::hull, for check_hull() and tests.
  bool keep_hull{false};
  /// A new facet whose apex lies closer than degenerate_height_factor * s to the affine hull of its
  /// horizon ridge gets a QR normal tilted by up to ~u * s / height; unless its plane is refined
  /// (refine_thickness_factor), it is not built: the facet beyond that ridge is absorbed into the
  /// visible set instead, which moves the hull inward by at most the height (the certificate's
  /// upper end counts every point). 1e-7 ~ sqrt(u) balances the two errors, tilt (~u * s^2 / h) and absorption
  /// (~h); the case is `rbox 30 D6 C2,1e-13` (nearly adjacent points).
  double degenerate_height_factor{1e-7};
  /// DESIGN.md's band: a decision is owed when |Q| > decision_band_factor * s, and a result is
  /// certified when its proved bracket puts it within that of the exact Q (quality.cpp, settle).
  double decision_band_factor{1e-9};
  /// A facet whose QR normal would make it thicker than refine_thickness_factor * s (a thin
  /// simplex: the thickness grows with its aspect, longest edge over thinnest height) gets its
  /// hyperplane refined in double-double, with a certified tilt (core/src/hull/refined_plane.h),
  /// and a thickness of about eps. 1e-10 is a tenth of DESIGN.md's 1e-9 s agreement, so no feature
  /// the contract resolves hides within a facet's thickness; below it the QR plane stands, since
  /// refining every facet costs 2.5 times the run on a 10k cube. 0 refines every facet.
  double refine_thickness_factor{1e-10};
  /// A thin facet whose refinement cannot certify its tilt gets the exact plane
  /// (core/src/hull/exact_plane.cpp); false keeps its QR plane and thickness. quality() runs again
  /// with the other choice when the first run's answer is not certified, and keeps the narrower
  /// bracket: each choice has inputs only the other certifies (docs/design.md, section 5.2).
  bool exact_thin_planes{true};
  /// An apex whose cone the dent rule cannot make convex is coned anyway (true) instead of set
  /// aside (false, skip_apex). The certificate needs no convexity (docs/design.md, section 6), so
  /// an essential point set aside is what costs the answer: quality() runs again with true when
  /// the first run set points aside and its answer is not certified, and keeps the narrower
  /// bracket (docs/design.md, section 5.9). Result::coned_dents lists the apexes coned so.
  bool cone_dents{false};
  /// Flatness is the contract's affine_rank() < d; it is asked only when the greedy initial simplex
  /// has a height below flat_check_factor * max(n, d) * u * s, since a simplex of heights h bounds
  /// the centred matrix's smallest singular value from below by ~h / d and affine_rank's threshold
  /// is 16 * max(n, d) * u * s: 1e6 leaves a margin far beyond that factor.
  double flat_check_factor{1e6};
  /// Every facet the run makes is oriented by the initial simplex's centroid, which in exact
  /// arithmetic lies at least the simplex's inradius r (its thinnest height over d + 1) inside
  /// every later hull. When r <= orientation_factor * eps those signs are rounding, since a
  /// facet's hyperplane carries about eps (its thickness) at the centroid: the run then ends as a
  /// flat set's (the min-norm point), provided the points lie in a slab that thin too: every point
  /// within (d + 1) * orientation_factor * eps of a hyperplane (the greedy simplex's least height),
  /// which the error bound then adds. Such a set has |Q| of that order, far inside the band. 0
  /// turns the rule off.
  double orientation_factor{4.0};
  /// Before stopping on Lemma 2, test the remaining outside points against the nearest facet: a
  /// QuickHull outside set holds each point once, so an empty one does not prove the facet final
  /// (Algorithm 1 as printed stops early on `rbox 1000 D6 t1`). false reproduces the paper's
  /// loop literally, for study only: its answers can be wrong.
  bool verify_lemma2{true};
  /// Threshold query (DESIGN.md, "Threshold queries and anytime bounds"): when finite, the run
  /// asks "is Q > threshold?" and stops as soon as a bracket that certify() proves on the partial
  /// hull excludes it (Result::above). NaN: no threshold, Q to DESIGN.md's agreement.
  double threshold{std::numeric_limits<double>::quiet_NaN()};
  /// Stop after this many expansions and report the bracket certify() proves on the partial hull
  /// (Result::stopped_by "max_expansions"); negative: no limit but iteration_factor's cap.
  std::int64_t max_expansions{-1};
};

/// One facet of a (partial) hull: its d vertices (input indices) and oriented hyperplane
/// normal . x = offset, with unit outward normal, so offset is the signed distance of the origin
/// (positive when the origin is on the inner side: the paper's o(P(F), 0), Definition 3).
struct Facet {
  std::vector<std::int32_t> vertices;
  Eigen::VectorXd normal;
  double offset{0.0};
  /// In a hull (Result::hull, PartialHull::facets()): neighbours[i] is the index, in the same list,
  /// of the facet sharing the ridge opposite vertices[i]. Empty for a lone facet.
  std::vector<std::int32_t> neighbours;
  /// Input indices of the points beyond this facet still waiting for expansion (QuickHull's outside
  /// set); empty for every facet of a complete hull and for the Lemma 2 facet.
  std::vector<std::int32_t> outside_set;
};

/// Effort counters (the paper's two measures first).
struct Stats {
  std::int64_t points_added{0};         ///< points that became hull vertices, initial simplex included
  std::int64_t hyperplanes_created{0};  ///< facets created, initial simplex included
  std::int64_t distance_tests{0};       ///< point-to-hyperplane distance evaluations
  std::int64_t iterations{0};           ///< expansions
  bool terminated_early{false};         ///< PQH stopped by Lemma 2 before the hull was complete
  double seconds{0.0};                  ///< compute time, excluding I/O
};

/// The result of quality(). A plain value.
struct Result {
  Status status{Status::ok};
  std::string message;            ///< why, when status != ok
  Algorithm algorithm{Algorithm::pqh};
  int dimension{0};
  std::int64_t points{0};

  double quality{0.0};            ///< signed, per the convention above
  bool force_closure{false};      ///< origin strictly inside a full-dimensional hull
  /// The certificate's verdict (DESIGN.md, "Certificates"): certify() proved
  /// lower_bound <= exact Q <= upper_bound from the input points and this result's witnesses, and
  /// that bracket puts the answer within DESIGN.md's agreement (error_bound <= 1e-9 s) with the
  /// decision (force_closure) right. false: the bracket still holds, but is wider than that.
  bool certified{false};
  double lower_bound{-std::numeric_limits<double>::infinity()};  ///< proved: exact Q >= lower_bound
  double upper_bound{std::numeric_limits<double>::infinity()};   ///< proved: exact Q <= upper_bound
  /// max(quality - lower_bound, upper_bound - quality): a proved bound on |quality - exact Q|.
  double error_bound{0.0};
  /// Inside: input indices of the d vertices of the facet nearest the origin (Lemma 2). A merged
  /// facet has more than d: a final facet that a point lay beyond, refitted (core/src/hull/refit.h),
  /// lists the run's d vertices first, then the other points it was refitted to; its hyperplane is
  /// nearest_normal . x = nearest_offset (outside too, where it bounds Q from above).
  std::vector<std::int32_t> nearest_facet;
  /// That facet's unit outward normal; for not_full_dimensional, the unit normal of the hyperplane
  /// the points lie nearest (their least-spread direction), with nearest_facet empty.
  Eigen::VectorXd nearest_normal;
  double nearest_offset{0.0};      ///< its offset (== quality when inside)
  /// Outside and not_full_dimensional: the min-norm point x* = sum witness_weights[i] *
  /// p[witness_indices[i]].
  std::vector<std::int32_t> witness_indices;
  std::vector<double> witness_weights;
  /// With a witness: the outward normal u of a half-space u . x <= h that holds every point, from
  /// Wolfe's certificate, so that Q <= h / |u| (certify() tries it); on a stopped run, the nearest
  /// facet normal of least support so far.
  Eigen::VectorXd witness_normal;
  /// The paper's Definition 4 distance: min over facets visible from the origin of the facet
  /// offset |o(F, 0)| (nearest vertex when the projection misses the facet); equals |quality| inside.
  /// NaN when no hull was built (pqh_fast's outside path).
  double definition4_distance{0.0};
  Stats stats;
  std::vector<Facet> hull;        ///< filled when Options::keep_hull
  /// The final (partial) hull as certify() reads it; empty when the run built none (outside and
  /// flat endings prove their bracket from the witness and nearest_normal instead).
  Surface surface;
  /// Outside points the engine set aside because adding them would pinch the hull (see
  /// core/src/hull/expand.h, skip_apex); usually empty. The hull is that of the other points; the
  /// certificate counts every point, so the bracket covers what the skipped ones could change.
  std::vector<std::int32_t> skipped_points;
  /// Apexes coned over a dent the rule could not repair (Options::cone_dents); usually empty. The
  /// hull may be concave at their cones, which check_hull() reports when the dent exceeds its
  /// tolerance.
  std::vector<std::int32_t> coned_dents;
  /// Options::threshold as asked (NaN: none).
  double threshold{std::numeric_limits<double>::quiet_NaN()};
  /// With a threshold: true when the proved bracket puts Q above it (lower_bound > threshold),
  /// false when at or below it (upper_bound <= threshold); empty when the bracket still holds it,
  /// which for a certified result means |quality - threshold| <= 1e-9 s.
  std::optional<bool> above;
  /// Why the run stopped before the answer was certified to DESIGN.md's agreement: "threshold"
  /// (its bracket excluded Options::threshold) or "max_expansions"; empty when it ran to the end.
  /// A stopped result's bracket is proved but wider: `certified` says whether it is also tight.
  std::string stopped_by;
};

/// A read-only view of the partial hull under construction, handed to an Observer.
class PartialHull {
 public:
  virtual ~PartialHull() = default;
  [[nodiscard]] virtual const Points& points() const = 0;
  /// The live facets of the current partial hull.
  [[nodiscard]] virtual std::vector<Facet> facets() const = 0;
};

/// Callbacks into a run, for fuzzers and tests that check the lemmas while the run is under way.
/// Default implementations do nothing; an absent observer costs nothing.
class Observer {
 public:
  virtual ~Observer() = default;
  /// Lemma 1 (Sec. IV-B): every facet of the partial hull has a positive offset from the origin.
  virtual void on_lemma1_switch(const PartialHull& /*hull*/) {}
  /// An expansion of `facet` to the apex point `apex` (input index) is about to happen.
  virtual void on_expand(const PartialHull& /*hull*/, const Facet& /*facet*/, std::int32_t /*apex*/) {}
  /// The run ends; `nearest` is the Lemma 2 stopping facet (or the nearest facet of the full hull).
  virtual void on_terminate(const PartialHull& /*hull*/, const Facet* /*nearest*/) {}
  /// Return true to receive on_bounds(); each call costs the run one certify() of its partial hull.
  [[nodiscard]] virtual bool wants_bounds() const { return false; }
  /// After each expansion: lower <= exact Q <= upper, proved by certify() from the input points and
  /// the partial hull's witnesses (its surface once every facet faces the origin positively, the
  /// nearest facet's normal, the input point nearest the origin); +-inf where nothing bounds Q yet.
  virtual void on_bounds(double /*lower*/, double /*upper*/) {}
};

/// Computes the quality of conv(points).
/// @param points d x n, 2 <= d <= 8, n >= 1, every coordinate finite.
/// @return status ok; invalid_input (bad matrix); not_full_dimensional (affine rank < d; quality 0 when
///         the origin lies in the flat hull, else -distance); iteration_limit; numerical_failure.
/// @pre none: never throws or aborts on input.
/// The default algorithm is DESIGN.md's: the fastest whose answers are certified on the whole
/// corpus (pqh_fast).
Result quality(const Points& points, Algorithm algorithm = Algorithm::pqh_fast, const Options& options = {},
               Observer* observer = nullptr);

}  // namespace pqh
