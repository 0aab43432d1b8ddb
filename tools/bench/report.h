#pragma once
// What pqh bench writes to --out DIR: per experiment a CSV (one row per case), a summary CSV,
// a JSON document and a gnuplot PNG; for the whole run summary.md and run.json.

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench.h"

namespace pqh::bench {

/// About the whole run, for summary.md and run.json.
struct RunInfo {
  std::string command;        ///< the command line as typed
  std::string machine;        ///< e.g. "2 x AMD EPYC"
  std::string qhull_version;
  std::string cgal_version;
  std::string load;           ///< /proc/loadavg at the start: other jobs' share of the machine
  std::uint64_t seed{1};
  int sets{10};
  bool quick{false};
  int threads{2};
  double seconds{0.0};        ///< wall time of all experiments
  std::string gnuplot;        ///< "" when plots were drawn, else why not
};

/// One row per case: index, group, closure, seed, points, scale, exact quality (if checked), then
/// per algorithm <name>_quality, _status, _points_added, _hyperplanes_created, _seconds,
/// _cpu_seconds, _repeats and, against qhull, _ratio_seconds, _ratio_points_added, _ratio_hyperplanes.
void write_cases_csv(const Experiment& experiment, std::ostream& out);

/// One row per summary: group, group_value, closure, algorithm, cases, and for each measure
/// (seconds, points_added, hyperplanes_created, ratio_seconds, ratio_points_added,
/// ratio_hyperplanes) _min, _q1, _median, _q3, _max.
void write_summary_csv(const Experiment& experiment, std::ostream& out);

/// One row per throughput entry: label, algorithm, threads, evaluations, rate_* and ratio_*
/// spreads, cores_used, speedup.
void write_throughput_csv(const Experiment& experiment, std::ostream& out);

/// The whole experiment: parameters, cases (with every run's counters), summaries, throughput,
/// failures and notes. Non-finite numbers are written as null.
nlohmann::json to_json(const Experiment& experiment);

/// The experiment's Markdown section: title, the command that reruns it, the summary table
/// (median [min, max] of seconds; medians of the counters; ratio median with IQR and range),
/// the throughput table, and the failed checks.
std::string markdown_section(const Experiment& experiment, const RunInfo& info);
/// Per algorithm, the answers whose proved bracket is within the band: "pqh 50/50, ...".
std::string certified_text(const Experiment& experiment);

/// summary.md: the run's settings, the targets as measured, and each experiment's section.
std::string summary_markdown(const std::vector<Experiment>& experiments, const RunInfo& info);

/// Checks the speed targets on whatever experiments ran: one line each, with the measured
/// value, and "met" or "NOT met".
std::vector<std::string> target_lines(const std::vector<Experiment>& experiments);

/// The command that reruns one experiment with the run's seed and sizes.
std::string experiment_command(const Experiment& experiment, const RunInfo& info);

/// Writes every file of the run into `dir` (created if needed) and draws the plots when gnuplot
/// works (info.gnuplot says why not otherwise). @throws std::runtime_error when a file cannot be written.
void write_outputs(const std::vector<Experiment>& experiments, RunInfo& info, const std::string& dir);

/// The gnuplot script that draws `<name>.png`: the three measures on top and the ratios qhull / ours
/// below. Per-input experiments (Figs. 3, 5, 6) show a box plot of each measure per algorithm (and
/// class) and each algorithm's per-input ratios sorted, with the data inline; per-group ones
/// (Figs. 4, 7) plot the medians of `<name>_summary.csv` beside it against n or k. Empty for the
/// experiments without a figure (table1, batch).
std::string gnuplot_script(const Experiment& experiment);

/// The meshes experiment's per-object table (meshes_objects.csv): object, edges, cases,
/// force_closure, force_closure_share, qhull_failures, qhull_disagreements, oracle_checked, and
/// per core algorithm <name>_median_ratio_seconds.
void write_mesh_objects_csv(const Experiment& experiment, std::ostream& out);

/// The same table in Markdown, for summary.md.
std::string mesh_objects_markdown(const Experiment& experiment);

/// The meshes experiment's plot (meshes.png from meshes_objects.csv): force-closure share, qhull
/// failures and the median time ratio of the fastest core algorithm, per object and k.
std::string meshes_gnuplot_script(const Experiment& experiment);

/// True when a gnuplot program runs.
bool gnuplot_available();

/// Runs `gnuplot <name>.gp` in `dir`. @return "" when `<name>.png` was drawn, else the reason.
std::string draw_plot(const std::string& dir, const std::string& name);

}  // namespace pqh::bench
