// summary.md: the tables, the commands and the targets as measured.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "qhull_peer.h"
#include "report.h"

namespace pqh::bench {
namespace {

// Shown in full; a longer list is cut with a count of the rest (the JSON has them all).
constexpr std::size_t kListedFailures = 20;
constexpr std::size_t kListedNotes = 10;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string seconds_text(double seconds) {
  if (!std::isfinite(seconds)) return "-";
  if (seconds >= 1.0) return format("%.3g s", seconds);
  if (seconds >= 1e-3) return format("%.3g ms", seconds * 1e3);
  return format("%.3g us", seconds * 1e6);
}

std::string times_text(double ratio) { return std::isfinite(ratio) ? format("%.3g", ratio) + "x" : "-"; }

std::string count_text(double value) { return std::isfinite(value) ? format("%.0f", value) : "-"; }

std::string rate_text(double rate) { return std::isfinite(rate) ? format("%.4g", rate) + "/s" : "-"; }

const Summary* find_summary(const Experiment& e, const std::string& group, const std::string& closure,
                            Algorithm algorithm) {
  for (const Summary& s : e.summaries) {
    if (s.group == group && s.closure == closure && s.algorithm == algorithm) return &s;
  }
  return nullptr;
}

const Experiment* find_experiment(const std::vector<Experiment>& experiments, std::string_view name) {
  for (const Experiment& e : experiments) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void list(std::ostringstream& out, const std::vector<std::string>& items, std::size_t shown) {
  for (std::size_t i = 0; i < items.size() && i < shown; ++i) out << "- " << items[i] << '\n';
  if (items.size() > shown) out << "- ... and " << items.size() - shown << " more (see the JSON)\n";
}

// A target line: the measured value against the bound, or why it could not be measured.
std::string target(const std::string& what, double value, double bound, bool at_least, const std::string& unit) {
  if (!std::isfinite(value)) return what + ": not measured";
  const bool met = at_least ? value >= bound : value <= bound;
  return what + ": " + format("%.3g", value) + unit + " (target " + (at_least ? ">= " : "<= ") +
         format("%.3g", bound) + unit + "): " + (met ? "met" : "NOT met");
}

double ratio_median(const std::vector<Experiment>& experiments, std::string_view name, const std::string& group,
                    const std::string& closure, Algorithm algorithm) {
  const Experiment* e = find_experiment(experiments, name);
  const Summary* s = e ? find_summary(*e, group, closure, algorithm) : nullptr;
  return s ? s->ratio_seconds.median : NAN;
}

}  // namespace

std::string experiment_command(const Experiment& experiment, const RunInfo& info) {
  std::string command = "pqh bench --only " + experiment.name + " --seed " + std::to_string(info.seed) +
                        " --sets " + std::to_string(info.sets);
  if (info.quick) command += " --quick";
  if (experiment.name == "batch" || experiment.name == "table1") command += " --threads " + std::to_string(info.threads);
  return command;
}

std::vector<std::string> target_lines(const std::vector<Experiment>& experiments) {
  std::vector<std::string> lines;
  lines.push_back(target("10k cube (fig3), pqh-heap, median qhull/ours time",
                         ratio_median(experiments, "fig3", "n=10000", "all", Algorithm::pqh_heap), 200.0, true, "x"));
  const double at_10k = ratio_median(experiments, "fig4", "n=10000", "all", Algorithm::pqh_heap);
  const double at_40k = ratio_median(experiments, "fig4", "n=40000", "all", Algorithm::pqh_heap);
  lines.push_back(target("fig4, pqh-heap, median ratio at 40k / median ratio at 10k", at_40k / at_10k, 1.5, true, "x"));
  lines.push_back(target("force-closure 4 x 32 grasps (fig6 fc), pqh-heap, median qhull/ours time",
                         ratio_median(experiments, "fig6", "k=32", "fc", Algorithm::pqh_heap), 1000.0, true, "x"));
  // quickhull at most qhull's time is a ratio qhull/quickhull of at least 1.
  const double quickhull = ratio_median(experiments, "fig3", "n=10000", "all", Algorithm::quickhull);
  lines.push_back(target("full quickhull (fig3), median quickhull time / qhull time", 1.0 / quickhull, 1.0, false, "x"));
  double best = NAN;
  std::string best_name = "any";
  if (const Experiment* fig6 = find_experiment(experiments, "fig6")) {
    for (const Algorithm algorithm : fig6->algorithms) {
      if (algorithm == kPeer || algorithm == Algorithm::quickhull) continue;
      const double value = ratio_median(experiments, "fig6", "k=32", "nfc", algorithm);
      if (std::isfinite(value) && !(value <= best)) {
        best = value;
        best_name = std::string(to_string(algorithm));
      }
    }
  }
  lines.push_back(target("non-force-closure 4 x 32 grasps (fig6 nfc), best algorithm (" + best_name +
                             "), median qhull/ours time", best, 1000.0, true, "x"));
  return lines;
}

std::string certified_text(const Experiment& e) {
  std::string text;
  for (const Algorithm algorithm : e.algorithms) {
    if (algorithm == kPeer) continue;
    int answers = 0;
    int certified = 0;
    for (const Case& c : e.cases) {
      for (const Run& run : c.runs) {
        if (run.algorithm != algorithm || !is_usable(run.result.status)) continue;
        ++answers;
        certified += run.result.certified ? 1 : 0;
      }
    }
    text += (text.empty() ? "" : ", ") + std::string(to_string(algorithm)) + " " + std::to_string(certified) + "/" +
            std::to_string(answers);
  }
  return text;
}

std::string markdown_section(const Experiment& e, const RunInfo& info) {
  std::ostringstream out;
  int peer_checked = 0;
  int oracle_checked = 0;
  for (const Case& c : e.cases) {
    oracle_checked += c.oracle_checked ? 1 : 0;
    for (const Run& run : c.runs) peer_checked += run.algorithm == kPeer && is_usable(run.result.status) ? 1 : 0;
  }
  out << "## " << e.name << ": " << e.title << "\n\n";
  out << "`" << experiment_command(e, info) << "`: " << e.cases.size() << " inputs in " << format("%.1f", e.seconds)
      << " s; qhull succeeded on " << peer_checked << ", the exact oracle checked " << oracle_checked << "; "
      << (e.failures.empty() ? std::string("no failed check")
                             : std::to_string(e.failures.size()) + " FAILED CHECKS (wrong answers or failed runs)")
      << ". Certified (the proved bracket within 1e-9 s): " << certified_text(e) << ".\n\n";
  if (e.tabulate_cases && !e.summaries.empty()) {
    out << "| group | class | inputs | algorithm | time: median [min, max] | points added | hyperplanes "
           "| qhull/ours time: median (IQR) [min, max] | qhull/ours hyperplanes |\n"
           "|---|---|---:|---|---|---:|---:|---|---:|\n";
    for (const Summary& s : e.summaries) {
      out << "| " << s.group << " | " << s.closure << " | " << s.cases << " | " << to_string(s.algorithm) << " | "
          << seconds_text(s.seconds.median) << " [" << seconds_text(s.seconds.min) << ", "
          << seconds_text(s.seconds.max) << "] | " << count_text(s.points_added.median) << " | "
          << count_text(s.hyperplanes_created.median) << " | ";
      if (s.algorithm == kPeer) {
        out << "(peer) | |\n";
        continue;
      }
      out << "**" << times_text(s.ratio_seconds.median) << "** (" << times_text(s.ratio_seconds.q1) << "-"
          << times_text(s.ratio_seconds.q3) << ") [" << times_text(s.ratio_seconds.min) << ", "
          << times_text(s.ratio_seconds.max) << "] | " << times_text(s.ratio_hyperplanes.median) << " |\n";
    }
    out << '\n';
  }
  if (e.name == "meshes" && !e.cases.empty()) out << mesh_objects_markdown(e) << '\n';
  if (!e.throughput.empty()) {
    out << "| loop | algorithm | threads | evaluations | evaluations/s: median [min, max] "
           "| qhull/ours time: median [min, max] | cores used | speedup: median rate over |\n"
           "|---|---|---:|---:|---|---|---:|---:|\n";
    for (const Throughput& t : e.throughput) {
      out << "| " << t.label << " | " << to_string(t.algorithm) << " | " << t.threads << " | " << t.evaluations
          << " | " << rate_text(t.rate.median) << " [" << rate_text(t.rate.min) << ", " << rate_text(t.rate.max)
          << "] | ";
      if (t.algorithm == kPeer) {
        out << "(peer)";
      } else {
        out << "**" << times_text(t.ratio.median) << "** [" << times_text(t.ratio.min) << ", "
            << times_text(t.ratio.max) << "]";
      }
      out << " | " << (std::isfinite(t.cores_used) ? format("%.2f", t.cores_used) : std::string("-")) << " | "
          << (std::isfinite(t.speedup) ? times_text(t.speedup) + " over " + t.speedup_over : std::string("-"))
          << " |\n";
    }
    out << '\n';
  }
  if (!e.failures.empty()) {
    out << "Failed checks (each fails the run):\n\n";
    list(out, e.failures, kListedFailures);
    out << '\n';
  }
  if (!e.notes.empty()) {
    out << "Notes:\n\n";
    list(out, e.notes, kListedNotes);
    out << '\n';
  }
  return out.str();
}

std::string summary_markdown(const std::vector<Experiment>& experiments, const RunInfo& info) {
  std::ostringstream out;
  std::size_t failures = 0;
  for (const Experiment& e : experiments) failures += e.failures.size();
  out << "# pqh bench\n\n";
  out << "- command: `" << info.command << "`\n";
  out << "- machine: " << info.machine << "; load average at the start " << info.load << "\n";
  out << "- qhull " << info.qhull_version << " (options `" << kQhullOptions << "`), CGAL " << info.cgal_version << "\n";
  out << "- seed " << info.seed << ", S = " << info.sets << (info.quick ? " (quick)" : "") << ", threads "
      << info.threads << ", " << format("%.1f", info.seconds) << " s in all\n";
  out << "- ratio = qhull's compute seconds / ours, per input; the tables give the median of those ratios\n";
  out << "- plots: " << (info.gnuplot.empty() ? std::string("drawn with gnuplot") : info.gnuplot) << "\n";
  out << "- verdict: " << (failures == 0 ? std::string("every answer checked, none wrong")
                                         : std::to_string(failures) + " FAILED CHECKS (wrong answers or failed runs)")
      << "\n\n";
  out << "## Targets\n\n";
  for (const std::string& line : target_lines(experiments)) out << "- " << line << '\n';
  out << '\n';
  for (const Experiment& e : experiments) {
    out << markdown_section(e, info);
    if (info.gnuplot.empty() && (e.name.rfind("fig", 0) == 0 || e.name == "meshes")) out << "![" << e.name << "](" << e.name << ".png)\n\n";
  }
  return out.str();
}

}  // namespace pqh::bench
