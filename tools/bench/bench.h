#pragma once
// pqh bench: the paper's experiments (Sec. V) against qhull, every answer checked.
//
// An experiment is a list of inputs (cases). Each case runs every algorithm on the same points in
// one process, in an order rotated from case to case so that no algorithm always runs first (warm
// caches) or last. Each answer is checked against qhull, against the other core algorithms and,
// on sets small enough, against the exact oracle. A wrong answer is a failure, never a result.

#include <cstdint>
#include <iosfwd>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch.h"
#include "pqh/oracle.h"
#include "pqh/quality.h"
#include "stats.h"

namespace pqh::bench {

/// Every algorithm the experiments run, in this order (rotated per case). A new algorithm of the
/// core's enum is one more line here; qhull is the peer every ratio is taken against.
inline constexpr Algorithm kAlgorithms[] = {
    Algorithm::quickhull,
    Algorithm::pqh,
    Algorithm::pqh_heap,
    Algorithm::pqh_fast,
    Algorithm::qhull,
};
inline constexpr Algorithm kPeer = Algorithm::qhull;

// ---- inputs -------------------------------------------------------------------------------------

/// A case's seed, a pure function of the run's seed, the experiment and the case index.
std::uint64_t case_seed(std::uint64_t base, std::string_view experiment, std::int64_t index);

/// n points uniform in [-0.5, 0.5]^d (the paper's cube; the origin is inside their hull).
Points cube_points(int d, int n, std::uint64_t seed);

/// The cube's points plus one random shift, each coordinate uniform in [-shift_half_width,
/// shift_half_width], so that the origin may be outside the hull (Fig. 5).
Points shifted_cube_points(int d, int n, double shift_half_width, std::uint64_t seed);

/// The union wrench set W2 of sample_grasp(Object::bar, contacts, edges, friction, seed): the
/// same points `pqh grasp --object bar ... --seed seed` prints. Empty when the grasp is refused.
Points bar_grasp_points(int contacts, int edges, double friction, std::uint64_t seed);

/// One input of an experiment.
struct CaseInput {
  std::string group;        ///< the x parameter as text, e.g. "n=10000" or "k=8"
  double group_value{0.0};  ///< the same as a number, for the plots
  int index{0};             ///< position in the experiment
  std::uint64_t seed{0};
  std::string recipe;       ///< how to rebuild the points, e.g. a `pqh grasp` command
  Points points;
  std::optional<oracle::ExactResult> exact;  ///< already known (e.g. from pre-classification)
};

// ---- runs and checks ----------------------------------------------------------------------------

/// Repetitions of one timed run: fast runs repeat until min_seconds of compute time, so that a
/// 20-microsecond run is not measured by one noisy clock reading.
struct Timing {
  double min_seconds{0.005};  ///< 5 ms: about 100 clock-noise periods of a loaded 2-core machine
  int max_repeats{100};       ///< caps a 1-microsecond run at 0.1 ms per case
};

/// The checking rules.
struct Tolerance {
  /// DESIGN.md's agreement rule: |a - b| <= agreement_factor * s, s = max |p_ij|.
  double agreement_factor{1e-9};
  /// Sets with at most this many points are checked against the exact oracle: 4 x 8 grasps, the
  /// 4- and 8-edge points of Fig. 7 and Table I's mix, at a few milliseconds of CGAL each.
  std::int64_t oracle_max_points{32};
};

/// One algorithm's run on one case.
struct Run {
  Algorithm algorithm{Algorithm::pqh};
  Result result;             ///< the first repetition's result (every repetition is the same)
  int repeats{0};
  double seconds{0.0};       ///< median over repetitions of Result::stats.seconds (compute time)
  double wall_seconds{0.0};  ///< median wall time around the call, for comparison
  double cpu_seconds{0.0};   ///< median thread CPU time around the call: immune to other processes' load
  int position{0};           ///< when it ran within the case: 0 = first
};

/// One case: its runs (in the plan's algorithm order, not the run order) and their checks.
struct Case {
  std::string group;
  double group_value{0.0};
  int index{0};
  std::uint64_t seed{0};
  std::string recipe;
  std::int64_t points{0};
  double scale{0.0};  ///< s = max |p_ij|
  std::vector<Run> runs;
  bool oracle_checked{false};
  double exact_quality{0.0};
  int exact_sign{0};
  std::string closure;                ///< "fc" or "nfc", the checked decision
  std::vector<std::string> failures;  ///< wrong answers: each one fails the benchmark
  std::vector<std::string> notes;     ///< peer trouble: qhull failed, or disagrees with the oracle
};

/// A double with 17 significant digits, as the failure messages quote numbers.
std::string number_text(double value);

/// True for the statuses that carry a quality: ok and not_full_dimensional.
bool is_usable(Status status);

/// Runs every algorithm of `algorithms` on the input, starting at algorithms[rotation % size] and
/// wrapping around. Fills the case's metadata and runs; checks nothing.
Case run_case(const CaseInput& input, std::span<const Algorithm> algorithms, const Options& options,
              const Timing& timing, int rotation);

/// The float checks: each core run's status and force_closure flag; the core algorithms against
/// each other (within tolerance); against qhull where it succeeded (inside: within tolerance;
/// outside: our quality <= qhull's min facet offset + tolerance, since the Euclidean distance is at
/// least any facet's violation, and strictly negative when qhull's is below -tolerance). Appends
/// to c.failures and c.notes. When the oracle has checked the case, the oracle decides and qhull's
/// disagreements are notes.
void check_against_peer(Case& c, const Tolerance& tolerance);

/// The exact checks: oracle::compare() of every core run with the exact result (quality, decision,
/// error bound); a failed oracle run is a failure too. Records the exact quality in the case.
void check_against_oracle(Case& c, const Points& points, const oracle::ExactResult& exact,
                          const Tolerance& tolerance);

/// The checked decision: the oracle's sign if known, else qhull's when clearly away from zero,
/// else the first core algorithm's force_closure.
std::string closure_of(const Case& c, const Tolerance& tolerance);

// ---- summaries ----------------------------------------------------------------------------------

/// Per group, closure class ("all", "fc", "nfc") and algorithm: spreads of the measures and of
/// the per-case ratios qhull / ours.
struct Summary {
  std::string group;
  double group_value{0.0};
  std::string closure;
  Algorithm algorithm{Algorithm::pqh};
  int cases{0};
  Spread seconds;
  Spread points_added;
  Spread hyperplanes_created;
  Spread ratio_seconds;
  Spread ratio_points_added;
  Spread ratio_hyperplanes;
};

/// Summaries of the cases by group (in first-seen order), each as "all" and, when
/// split_by_closure, also "fc" and "nfc" (classes with no case are left out).
std::vector<Summary> summarize(const std::vector<Case>& cases, std::span<const Algorithm> algorithms,
                               bool split_by_closure);

/// A throughput measurement: rounds of one loop over a fixed list of inputs.
struct Throughput {
  std::string label;  ///< what was looped over, e.g. "80/20 mix of 4 x 8 bar grasps"
  Algorithm algorithm{Algorithm::pqh};
  int threads{1};
  std::int64_t evaluations{0};  ///< per round
  Spread rate;                  ///< evaluations per second, over rounds
  Spread ratio;                 ///< per round: qhull's seconds / ours (same threads)
  /// Median over rounds of process CPU time / wall time: the cores the loop really had (other jobs
  /// on the machine can leave fewer than `threads`).
  double cores_used{std::numeric_limits<double>::quiet_NaN()};
  /// Median rate / median rate of the loop named by speedup_over (NaN when there is none).
  double speedup{std::numeric_limits<double>::quiet_NaN()};
  std::string speedup_over;  ///< "1 thread" (batch), "full evaluation" (threshold)
};

// ---- experiments --------------------------------------------------------------------------------

/// Input counts of the experiments.
struct Sizes {
  int cube_points{0};  ///< points per set of Figs. 3 and 5 (the paper's 10,000)
  int fig3_sets{0};
  std::vector<int> fig4_points;
  int fig4_sets{0};
  int fig5_sets{0};
  int fig6_grasps{0};
  std::vector<int> fig7_edges;
  int fig7_per_class{0};  ///< force-closure grasps, and as many others, per k
  int table1_mix{0};
  int table1_rounds{0};
  int batch_inputs{0};
  int batch_rounds{0};
  int mesh_grasps{0};  ///< grasps per object and k of the meshes experiment
  std::vector<int> mesh_edges;
};

/// The whole run's settings.
struct Plan {
  std::uint64_t seed{1};
  int sets{10};  ///< S: cube sets of Figs. 3 and 5; the other counts follow from it (sizes_for)
  bool quick{false};
  int threads{2};  ///< the batch experiment scales 1..threads; oracle checks run on this many
  std::vector<Algorithm> algorithms{std::begin(kAlgorithms), std::end(kAlgorithms)};
  Options options;
  Timing timing;
  Tolerance tolerance;
  std::string failure_dir;  ///< where a failing case's points are written (empty: nowhere)
  std::optional<Sizes> sizes;  ///< input counts other than those sizes_for() derives (tests)
  /// The meshes experiment's objects: files of this folder, by name (kMeshObjects).
  std::string mesh_dir{PQH_MESH_DIR};
  std::ostream* log{nullptr};  ///< progress lines (stderr in the CLI)
};

/// plan.sizes when given, else the counts derived from plan.sets and plan.quick.
Sizes sizes_for(const Plan& plan);

/// One experiment's cases, summaries, throughput and verdict.
struct Experiment {
  std::string name;   ///< "fig3", ..., "table1", "batch"
  std::string title;
  std::string x_label;       ///< "input", "n (points)", "k (cone edges)"
  bool per_input{true};      ///< plot per case (fig3/5/6) or per group (fig4/7)
  bool split_by_closure{false};
  bool tabulate_cases{true};  ///< summary.md shows the per-case summary table (batch shows throughput only)
  std::vector<Algorithm> algorithms;
  nlohmann::json parameters;  ///< sizes and constants, as run
  std::vector<Case> cases;
  std::vector<Summary> summaries;
  std::vector<Throughput> throughput;
  std::vector<std::string> failures;  ///< every wrong answer, with its seed
  std::vector<std::string> notes;
  double seconds{0.0};  ///< wall time of the whole experiment
};

/// "fig3", "fig4", "fig5", "fig6", "fig7", "table1", "threshold", "batch", "meshes".
std::span<const std::string_view> experiment_names();

/// Runs one experiment. @throws std::invalid_argument for an unknown name.
Experiment run_experiment(std::string_view name, const Plan& plan);

/// Table I's inputs: an 80/20 force-closure mix of 4 x 8 bar grasps, pre-sorted by Wolfe's min-norm
/// point and shuffled, from the run's seed; sets experiment.parameters. Empty (and a failure
/// recorded) when the candidates do not fill it.
std::vector<CaseInput> table1_mix(const Plan& plan, Experiment& experiment);

/// Table I: evaluations per second on an 80/20 force-closure mix of 4 x 8 bar grasps, pre-sorted
/// by Wolfe's min-norm point and checked by the oracle; every answer of every round is checked.
Experiment run_table1(const Plan& plan, ThreadPool& pool);

/// Threshold queries "is Q > q?" (Options::threshold) on Table I's mix, q at the 20th, 50th and
/// 80th percentile of the exact Q: evaluations per second against the full evaluation and qhull.
/// Every answer is checked against the exact oracle: a wrong `above`, a bracket that excludes the
/// exact Q, or an undecided answer with q farther than DESIGN.md's 1e-9 s from Q fails the run.
Experiment run_threshold(const Plan& plan, ThreadPool& pool);

/// The batch API's scaling: evaluate_batch() on 4 x 8 bar grasps with 1..plan.threads threads;
/// every thread count must give the same bits as the checked sequential runs.
Experiment run_batch(const Plan& plan);

/// The good objects of corpus/meshes/ that the meshes experiment grasps (one of each shape: the
/// copies of the cube in other formats are left out).
inline constexpr std::string_view kMeshObjects[] = {
    "20mm-xyz-cube.stl", "angle_block.STL", "box.obj",   "busted.STL", "comments.off",
    "cylinder.stl",      "featuretype.STL", "idler_riser.STL", "tube.obj",
};

/// The meshes experiment: per object of kMeshObjects and k of sizes.mesh_edges, mesh_grasps
/// 4-contact grasps sampled uniformly by area (the same contacts for every k), torques about the
/// centre of mass; each case's recipe is the `pqh grasp --mesh` command that prints its points.
Experiment run_meshes(const Plan& plan, ThreadPool& pool);

/// One row of the meshes experiment's per-object table.
struct MeshObjectRow {
  std::string object;
  int edges{0};
  int cases{0};
  int force_closure{0};        ///< checked decisions "fc"
  int qhull_failures{0};       ///< qhull returned no usable answer
  int qhull_disagreements{0};  ///< qhull's answer contradicted the oracle or the core beyond tolerance
  int oracle_checked{0};
  std::vector<double> median_ratio_seconds;  ///< per core algorithm of the experiment: qhull / ours
};

/// The per-object rows of a meshes experiment, in case order.
std::vector<MeshObjectRow> mesh_object_rows(const Experiment& experiment);

/// Runs, checks and summarizes a list of inputs as an experiment's cases (the shared part of
/// fig3-fig7): timed runs one after another, then oracle checks on `pool`.
void run_cases(Experiment& experiment, std::vector<CaseInput>& inputs, const Plan& plan, ThreadPool& pool);

}  // namespace pqh::bench
