#pragma once
// The d-dimensional QuickHull engine behind quality(), with the three expansion policies of
// DESIGN.md. One Engine<D> per run; D (2..8) is a template parameter so distance tests unroll.
// The member functions live in initial_simplex.h, expand.h and engine.cpp (which instantiates
// Engine<2> .. Engine<8>).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "arena.h"
#include "refined_plane.h"
#include "pqh/quality.h"

namespace pqh::hull {

/// Engine::interior_certain_: the initial simplex's inradius over eps above which c's sign against
/// every facet is not rounding (as Options::orientation_factor's default).
constexpr double kInteriorMargin = 4.0;

/// Tolerances of one run, in the units of the scaled points (s in [1, 2)).
struct Tolerances {
  double scale{1.0};              ///< s = max |p_ij| of the scaled points
  double coplanar{0.0};           ///< eps = rounding_factor * d * u * s
  double degenerate_height{0.0};  ///< Options::degenerate_height_factor * s
  double flat_check{0.0};         ///< simplex height under which affine_rank() decides flatness
};

struct EngineInput {
  const Points* scaled{nullptr};    ///< the points times 2^-exponent
  const Points* original{nullptr};  ///< as given, for the observer
  int exponent{0};
  Tolerances tolerances;
  Options options;
  Algorithm algorithm{Algorithm::pqh};
  Observer* observer{nullptr};
  /// Options::threshold in the units of the scaled points (NaN: none); the proof uses the original.
  double scaled_threshold{std::numeric_limits<double>::quiet_NaN()};
};

/// Whether a proved bracket [lower, upper] answers "is Q > q?": Q > q when lower > q, Q <= q when
/// upper <= q. False for q NaN (no threshold).
inline bool answers_threshold(double lower, double upper, double q) { return lower > q || upper <= q; }

/// How a run ended. Facets and distances are in the caller's units (scaled back).
struct EngineOutput {
  /// stopped: a threshold query or Options::max_expansions ended the run early (anytime.h).
  enum class Ending { inside, outside, flat, failure, stopped };
  Ending ending{Ending::failure};
  Status status{Status::ok};
  std::string message;
  int simplex_rank{0};       ///< flat: the rank the initial simplex reached
  /// flat: every point lies within this of a hyperplane (the greedy simplex's smallest height),
  /// when the run ended because the simplex was too thin to orient (Options::orientation_factor);
  /// 0 when affine_rank() or a height within eps ended it.
  double flat_width{0.0};
  Facet nearest;             ///< inside: the Lemma 2 facet; outside: the most negative offset
  std::vector<std::int32_t> skipped;  ///< the skipped apexes
  std::vector<std::int32_t> coned_dents;  ///< apexes coned over a dent (Options::cone_dents)
  double definition4_distance{0.0};
  Stats stats;
  std::vector<Facet> hull;   ///< filled when Options::keep_hull
  Surface surface;           ///< inside: the final (partial) hull, for certify(); stopped: if it proved the lower end
  /// stopped: what certify() proved on the partial hull, why it stopped ("threshold" or
  /// "max_expansions"), and the input point nearest the origin (the lower end's witness).
  Bracket bracket;
  std::string stopped_by;
  std::int32_t nearest_point{-1};
  Eigen::VectorXd witness_normal;  ///< stopped: the direction of the least support found
};

template <int D>
class Engine final : public PartialHull {
 public:
  explicit Engine(const EngineInput& input);
  EngineOutput run();

  [[nodiscard]] const Points& points() const override { return *input_.original; }
  [[nodiscard]] std::vector<Facet> facets() const override;

 private:
  struct HorizonRidge {
    std::int32_t visible;  ///< the visible facet
    int slot;              ///< the ridge is opposite visible.vertices[slot]
    std::int32_t beyond;   ///< the facet across it, not visible
  };
  struct SubRidge {
    std::array<std::int32_t, (D > 2 ? D - 2 : 1)> key;  ///< sorted vertices, the apex left out
    std::int32_t facet;  ///< the horizon ridge's index in horizon_
    int slot;
    bool operator<(const SubRidge& other) const { return key < other.key; }
  };

  // initial_simplex.h
  bool build_initial_simplex(EngineOutput& output);
  void partition_all();
  // expand.h
  bool expand(std::int32_t facet, EngineOutput& output);
  void grow_visible(std::int32_t apex);
  /// A facet the apex lies above within its thickness, across which it sees a facet beyond thickness.
  bool bridges(std::int32_t slot, std::int32_t apex);
  /// A facet the apex lies beyond thickness, reached only across facets it lies on (belt_).
  bool beyond_the_belt(std::int32_t apex);
  static constexpr int kBeltDepth = 4;  ///< beyond_the_belt() crosses at most this many belt facets
  bool build_horizon(std::int32_t apex);
  bool pair_by_hash();
  template <typename Absorb>
  bool absorb_for_convexity(const Absorb& absorb);
  bool build_cone(std::int32_t apex, EngineOutput& output);
  bool loses_a_vertex();
  void skip_apex(std::int32_t facet, std::int32_t apex);
  void partition_visible(std::int32_t apex);
  // anytime.h
  /// A threshold query's decision, Options::max_expansions and Observer::on_bounds, at the top of
  /// an iteration. Returns true when the run stops there (output filled, Ending::stopped).
  bool probe(EngineOutput& output);
  /// certify() of the partial hull as it stands, in the original units: its surface when
  /// `with_surface`, the normal of `nearest`, and the input point nearest the origin.
  Bracket prove_partial(std::int32_t nearest, bool with_surface, Surface& surface);
  // engine.cpp
  std::int32_t quickhull_select();
  std::int32_t nearest_by_scan() const;
  std::int32_t nearest_by_heap();
  bool collect_beyond(std::int32_t slot);
  bool rescue_coplanar();
  void refresh_furthest(FacetRecord<D>& facet);
  void add_facet_counts(std::int32_t slot);
  void remove_facet_counts(std::int32_t slot);
  void queue_if_outside(std::int32_t slot);
  [[nodiscard]] Facet export_facet(std::int32_t slot) const;
  [[nodiscard]] std::vector<Facet> export_hull(bool with_links) const;
  void export_surface(Surface& surface) const;
  /// The rounding in a facet's offset (engine.cpp); `tight` false: a cheap upper bound on it.
  [[nodiscard]] double nearest_error(std::int32_t slot, bool tight = true) const;
  /// How far the points reach beyond a facet's hyperplane (at least 0); the scan stops once that
  /// exceeds `stop`, so a result above `stop` may be short of the reach.
  [[nodiscard]] double reach(std::int32_t slot, double stop = std::numeric_limits<double>::infinity());
  [[nodiscard]] double shortfall(std::int32_t nearest) const;
  /// A lower bound on the origin's distance from a facet's simplex (engine.cpp).
  [[nodiscard]] double distance_floor(std::int32_t slot) const;
  /// min over the facet's vertices of normal . v, less eps, when the hyperplane it gives also
  /// separates the facet from the segment from the interior point to the origin; else -inf.
  [[nodiscard]] double separated_low(std::int32_t slot, const double* normal) const;
  /// min(start, min over live facets but `skip` of distance_floor).
  [[nodiscard]] double lowest_offset(std::int32_t skip, double start) const;
  // refit.h
  /// `open`: also when the facet supports the points, because its bracket leaves the sign open.
  /// `crossed`: an outside ending whose facets all have floors above 0, refitted as an inside one.
  bool refit_nearest(std::int32_t nearest, double nearest_reach, EngineOutput& output, bool open = false,
                     bool crossed = false);
  [[nodiscard]] double definition4(std::int32_t& facet) const;

  [[nodiscard]] const double* point(std::int32_t index) const {
    return points_ + static_cast<std::ptrdiff_t>(D) * index;
  }
  void add_outside(FacetRecord<D>& facet, std::int32_t index, double height) {
    facet.outside_set.push_back(index);
    if (height > facet.furthest_distance) {
      facet.furthest_distance = height;
      facet.furthest = index;
    }
    const double* p = point(index);
    for (int c = 0; c < D; ++c) {
      facet.low[c] = p[c] < facet.low[c] ? p[c] : facet.low[c];
      facet.high[c] = p[c] > facet.high[c] ? p[c] : facet.high[c];
    }
  }
  double distance(const FacetRecord<D>& facet, std::int32_t index) {
    ++stats_.distance_tests;
    return dot<D>(facet.normal.data(), point(index)) - facet.offset;
  }
  /// A point beyond no facet: kept in `facet`'s coplanar set when it lies within its thickness
  /// (height >= -thickness), so that the facets replacing it test it again; else dropped.
  void keep_if_coplanar(std::int32_t index, std::int32_t facet, double height) {
    if (facet >= 0 && height >= -arena_[facet].thickness) arena_[facet].coplanar_set.push_back(index);
  }
  [[nodiscard]] double unscale(double value) const;
  void set_plane(FacetRecord<D>& facet, const Plane<D>& plane, int apex_slot) const;
  /// A facet's thickness from its plane's conditioning (see set_plane).
  [[nodiscard]] double thickness(const Plane<D>& plane) const;
  /// Assigns a point to the first facet of `targets` it lies beyond (by more than that facet's
  /// thickness), else keeps it as coplanar with the highest (keep_if_coplanar) or drops it.
  template <typename Targets>
  void assign(std::int32_t index, const Targets& targets);

  EngineInput input_;
  const double* points_;
  std::int32_t n_;
  double eps_;
  FacetArena<D> arena_;
  Vector<D> interior_{};  ///< the initial simplex's centroid: inside every later hull
  /// The initial simplex's inradius exceeds kInteriorMargin eps: the sign of c against each of
  /// its facets is not rounding, so c lies inside the surface every later hull's facets make.
  bool interior_certain_{false};
  Stats stats_;
  double lever_factor_{0.0};  ///< 2 sqrt(d): the longest distance between points, in units of s
  /// The aspect (longest edge / thinnest height) above which a facet's QR thickness would exceed
  /// Options::refine_thickness_factor * s, so facet_plane() refines its plane (refined_plane.h).
  double refine_aspect_{0.0};
  std::uint32_t stamp_{0};
  std::uint32_t bridge_stamp_{0};
  std::vector<std::int32_t> bridge_path_;  ///< bridges(): the coplanar facets one search reached
  std::vector<std::int32_t> belt_;  ///< this expansion's facets the apex lies on, within thickness and eps
  std::int64_t nonpositive_facets_{0};  ///< live facets with offset <= 0 (Lemma 1's loop, lines 4-8)
  std::int64_t outside_facets_{0};      ///< live facets with a non-empty outside set
  // QuickHull's selection: facets with outside points in creation order (slot, generation).
  std::vector<std::pair<std::int32_t, std::uint32_t>> queue_;
  std::size_t queue_head_{0};
  // pqh-heap: (offset, slot, generation), a min-heap on (offset, slot), built at the first switch.
  struct HeapEntry {
    double offset;
    std::int32_t slot;
    std::uint32_t generation;
  };
  std::vector<HeapEntry> heap_;
  bool heap_active_{false};
  // Scratch of one expansion, kept between expansions so they allocate nothing once warm.
  std::vector<std::int32_t> visible_;
  std::size_t visible_head_{0};
  std::vector<HorizonRidge> horizon_;
  std::vector<std::uint32_t> ridge_begin_;  ///< horizon_ range of each visible_ entry, plus the end
  std::vector<Plane<D>> planes_;
  std::vector<std::int32_t> cone_;
  struct ConePlane {
    Vector<D> normal;
    double offset;
    double thickness;
  };
  std::vector<ConePlane> cone_planes_;
  std::vector<std::int32_t> beyond_;  ///< the facets across the horizon, once each
  std::vector<SubRidge> sub_ridges_;
  std::vector<std::pair<SubRidge, SubRidge>> pairs_;  ///< sub-ridges shared by two new facets
  std::vector<std::int32_t> mates_;  ///< absorb_for_convexity: each new facet's cone mates, D per facet
  std::vector<std::uint32_t> near_mark_;  ///< absorb_for_convexity: per point, the stamp it was tested at
  std::uint32_t near_stamp_{0};
  struct HashSlot {
    std::uint32_t stamp;
    std::uint32_t count;
    std::uint32_t entry;  ///< index into sub_ridges_
  };
  std::vector<HashSlot> table_;
  std::uint32_t table_stamp_{0};
  bool pinched_{false};
  bool dented_{false};  ///< the cone would be concave beyond thickness, and absorbing cannot help
  bool strict_dents_{true};   ///< this attempt of expand() absorbs at a dent beyond eps
  bool eps_absorbed_{false};  ///< it absorbed a facet for a dent within the thickness
  std::vector<std::int32_t> skipped_;  ///< apexes skip_apex set aside, and points rescue_coplanar did
  std::vector<std::int32_t> coned_dents_;  ///< apexes coned over a dent (Options::cone_dents)
  std::vector<bool> rescued_;          ///< points rescue_coplanar moved once (sized on first use)
  // anytime.h
  bool anytime_{false};            ///< a threshold, max_expansions or an observer that wants bounds
  std::int32_t nearest_point_{-1};  ///< the input point nearest the origin, found on first use
  std::int64_t bounds_reported_{0};  ///< the iteration count on_bounds() was last called at
  std::int64_t next_proof_{0};     ///< a threshold proof that failed is tried again from this iteration
  /// The least support max_j u.p_j among the nearest facets' normals u so far, and that u.
  double best_support_{std::numeric_limits<double>::infinity()};
  Vector<D> best_direction_{};
};

}  // namespace pqh::hull
