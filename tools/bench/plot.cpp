// gnuplot scripts in the paper's layout: the measures per algorithm on top, the ratios qhull / ours
// below. Per-input experiments draw box plots and sorted ratios; per-group ones draw medians.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "report.h"
#include "stats.h"

namespace pqh::bench {
namespace {

// The paper draws QuickHull blue and PQH green; the peer is black, others get their own colour.
std::string colour(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::quickhull: return "#1f4fd1";
    case Algorithm::pqh: return "#1a9a3a";
    case Algorithm::pqh_heap: return "#e07b00";
    case Algorithm::pqh_fast: return "#c0392b";
    case Algorithm::qhull: return "#000000";
  }
  return "#8e44ad";
}

struct Measure {
  const char* column;  // the CSV column stem
  const char* title;
};
constexpr Measure kMeasures[] = {
    {"points_added", "points added"},
    {"hyperplanes_created", "hyperplanes created"},
    {"seconds", "compute seconds"},
};
constexpr const char* kRatioColumns[] = {"ratio_points_added", "ratio_hyperplanes", "ratio_seconds"};

std::string quoted(const std::string& text) {
  std::string result = "'";
  for (const char c : text) result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return result + "'";
}

void preamble(std::ostringstream& out, const Experiment& e) {
  out << "# Draws " << e.name << ".png: gnuplot " << e.name << ".gp\n"
      << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
      << "  set terminal pngcairo size 1500,850 font ',10'\n"
      << "} else {\n"
      << "  set terminal png size 1500,850\n"
      << "}\n"
      << "set output '" << e.name << ".png'\n"
      << "set termoption noenhanced\n";
}

// `legend`, when not empty, is a second line of the title.
void begin_multiplot(std::ostringstream& out, const Experiment& e, const std::string& legend = "") {
  out << "set grid\n"
      << "set key top left opaque font ',9'\n"
      << "set logscale y\n"
      << "set format y '%g'\n"
      << "set multiplot layout 2,3 title '" << e.name << ": " << e.title << " (ratio = qhull / ours)'";
  if (!legend.empty()) out << " . \"\\n\" . '" << legend << "'";
  out << '\n';
}

// The classes a per-input plot draws apart: "fc" and "nfc" where the experiment splits them and
// has cases of that class (an empty series would stop gnuplot), else "all".
std::vector<std::string> classes_of(const Experiment& e) {
  if (!e.split_by_closure) return {"all"};
  std::vector<std::string> classes;
  for (const char* closure : {"fc", "nfc"}) {
    for (const Case& c : e.cases) {
      if (c.closure == closure) {
        classes.emplace_back(closure);
        break;
      }
    }
  }
  return classes;
}

const Run* run_of(const Case& c, Algorithm algorithm) {
  for (const Run& run : c.runs) {
    if (run.algorithm == algorithm) return &run;
  }
  return nullptr;
}

// A run's measure m (0: points added, 1: hyperplanes created, 2: compute seconds); NaN when the
// run failed.
double measure_of(const Run& run, std::size_t m) {
  if (!is_usable(run.result.status)) return std::numeric_limits<double>::quiet_NaN();
  if (m == 0) return static_cast<double>(run.result.stats.points_added);
  if (m == 1) return static_cast<double>(run.result.stats.hyperplanes_created);
  return run.seconds;
}

// One series of a per-input plot: an algorithm's values over the cases of one class.
struct Series {
  Algorithm algorithm{kPeer};
  std::string closure;
  std::vector<double> values;  // positive and finite: what a log axis can show
  int zeros{0};                // measured as 0 (pqh-fast builds no hull outside), left out
};

Series series_of(const Experiment& e, Algorithm algorithm, const std::string& closure, std::size_t m, bool as_ratio) {
  Series series;
  series.algorithm = algorithm;
  series.closure = closure;
  for (const Case& c : e.cases) {
    if (closure != "all" && c.closure != closure) continue;
    const Run* run = run_of(c, algorithm);
    if (run == nullptr) continue;
    double value = measure_of(*run, m);
    if (as_ratio) {
      const Run* peer = run_of(c, kPeer);
      value = peer == nullptr ? std::numeric_limits<double>::quiet_NaN() : ratio(measure_of(*peer, m), value);
    }
    if (std::isfinite(value) && value > 0.0) {
      series.values.push_back(value);
    } else if (value == 0.0) {
      ++series.zeros;
    }
  }
  std::sort(series.values.begin(), series.values.end());
  return series;
}

std::string series_title(const Series& series) {
  return std::string(to_string(series.algorithm)) + (series.closure == "all" ? "" : " " + series.closure);
}

// A panel with nothing to draw still gets its frame, so the layout keeps its place.
void empty_panel(std::ostringstream& out) {
  out << "set label 1 'no data' at graph 0.5, graph 0.5 center\n"
      << "plot [0:1] [1:10] 2 with lines lc rgb '#ffffff' notitle\n"
      << "unset label 1\n";
}

// Per input (Figs. 3, 5, 6). Top: a box plot of each measure per algorithm (and class), so the
// spread over the inputs reads at a glance; below: each algorithm's per-input ratios qhull / ours,
// sorted, against the fraction of inputs at or below that ratio. The data are written into the
// script, so it draws without the CSV, and a series with no value is left out.
void per_input(std::ostringstream& out, const Experiment& e) {
  const std::vector<std::string> classes = classes_of(e);
  const bool split = classes.size() > 1;
  const auto offset = [&](std::size_t c) { return split ? (c == 0 ? -0.18 : 0.18) : 0.0; };
  std::vector<std::vector<std::pair<Series, int>>> boxes(3), curves(3);  // the series and its datablock
  int blocks = 0;
  const auto block = [&](const std::vector<std::pair<double, double>>& rows) {
    out << "$d" << blocks << " << EOD\n";
    for (const auto& [x, y] : rows) out << x << ' ' << y << '\n';
    out << "EOD\n";
    return blocks++;
  };
  out << std::setprecision(10);
  for (std::size_t m = 0; m < 3; ++m) {
    for (std::size_t a = 0; a < e.algorithms.size(); ++a) {
      for (std::size_t c = 0; c < classes.size(); ++c) {
        Series box = series_of(e, e.algorithms[a], classes[c], m, false);
        std::vector<std::pair<double, double>> rows;
        for (const double v : box.values) rows.emplace_back(static_cast<double>(a + 1) + offset(c), v);
        if (!rows.empty() || box.zeros > 0) boxes[m].emplace_back(box, rows.empty() ? -1 : block(rows));
        if (e.algorithms[a] == kPeer) continue;
        Series curve = series_of(e, e.algorithms[a], classes[c], m, true);
        rows.clear();
        const double n = static_cast<double>(curve.values.size());
        for (std::size_t i = 0; i < curve.values.size(); ++i) {
          rows.emplace_back((static_cast<double>(i) + 0.5) / n, curve.values[i]);
        }
        if (!rows.empty()) curves[m].emplace_back(curve, block(rows));
      }
    }
  }
  out << "set style boxplot outliers pointtype 7\n"
      << "set pointsize 0.5\n"
      << "set boxwidth " << (split ? 0.3 : 0.5) << '\n';
  begin_multiplot(out, e, split ? "filled boxes and solid lines: force closure (fc); open boxes and dashed lines: not (nfc)" : "");
  out << "unset key\n"
      << "set xlabel 'algorithm'\n"
      << "set xrange [0.4:" << static_cast<double>(e.algorithms.size()) + 0.6 << "]\n"
      << "set xtics (";
  for (std::size_t a = 0; a < e.algorithms.size(); ++a) {
    out << (a ? ", " : "") << "'" << to_string(e.algorithms[a]) << "' " << a + 1;
  }
  out << ")\n";
  for (std::size_t m = 0; m < 3; ++m) {
    std::string note;
    for (const auto& [series, id] : boxes[m]) {
      if (series.zeros == 0) continue;
      note += (note.empty() ? "; not on the log scale: " : ", ") + std::to_string(series.zeros) + " zero" +
              (series.zeros == 1 ? "" : "s") + " (" + series_title(series) + ")";
    }
    out << "set title '" << kMeasures[m].title << " per input" << note << "'\n";
    bool first = true;
    for (const auto& [series, id] : boxes[m]) {
      if (id < 0) continue;
      const bool open = split && series.closure == "nfc";
      out << (first ? "plot " : ", \\\n     ") << "$d" << id << " using 1:2 with boxplot lc rgb '"
          << colour(series.algorithm) << "' fs " << (open ? "empty" : "solid 0.35") << " border notitle";
      first = false;
    }
    if (first) {
      empty_panel(out);
    } else {
      out << '\n';
    }
  }
  out << "set key top left opaque font ',9'\n"
      << "set xlabel 'fraction of inputs, sorted by ratio'\n"
      << "set xrange [0:1]\n"
      << "set xtics autofreq\n";
  for (std::size_t m = 0; m < 3; ++m) {
    out << "set title 'qhull / ours: " << kMeasures[m].title << ", per input, sorted'\n";
    bool first = true;
    std::vector<Algorithm> titled;  // one key entry per algorithm; the line style tells the class
    for (const auto& [series, id] : curves[m]) {
      const bool open = split && series.closure == "nfc";
      const bool title = std::find(titled.begin(), titled.end(), series.algorithm) == titled.end();
      if (title) titled.push_back(series.algorithm);
      out << (first ? "plot " : ", \\\n     ") << "$d" << id << " using 1:2 with linespoints pt 7 ps 0.4 dt "
          << (open ? 2 : 1) << " lc rgb '" << colour(series.algorithm) << "' "
          << (title ? "title '" + std::string(to_string(series.algorithm)) + "'" : std::string("notitle"));
      first = false;
    }
    if (first) {
      empty_panel(out);
    } else {
      out << ", \\\n     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'\n";
    }
  }
}

// Per group (Figs. 4, 7): medians against n or k, the ratios with their interquartile range.
void per_group(std::ostringstream& out, const Experiment& e) {
  const std::string file = "'" + e.name + "_summary.csv'";
  out << "set datafile separator comma\n"
      << "set datafile columnheaders\n";
  begin_multiplot(out, e);
  out << "set xlabel '" << e.x_label << "'\n";
  std::vector<std::string> closures{"all"};
  if (e.split_by_closure) closures = {"fc", "nfc"};
  if (e.name == "fig7") out << "set logscale x 2\n";
  const auto series = [&](const std::string& closure, Algorithm algorithm) {
    return "(strcol('algorithm') eq '" + std::string(to_string(algorithm)) + "' && strcol('closure') eq '" + closure +
           "' ? column('group_value') : NaN)";
  };
  const auto title = [&](const std::string& closure, Algorithm algorithm) {
    return std::string(to_string(algorithm)) + (closure == "all" ? "" : " " + closure);
  };
  for (const Measure& m : kMeasures) {
    out << "set title 'median " << m.title << "'\nplot ";
    bool first = true;
    for (std::size_t c = 0; c < closures.size(); ++c) {
      for (const Algorithm algorithm : e.algorithms) {
        out << (first ? "" : ", \\\n     ") << file << " using " << series(closures[c], algorithm) << ":'" << m.column
            << "_median' with linespoints pt 7 dt " << c + 1 << " lc rgb '" << colour(algorithm) << "' title '"
            << title(closures[c], algorithm) << "'";
        first = false;
      }
    }
    out << '\n';
  }
  for (std::size_t r = 0; r < 3; ++r) {
    const char* ratio = kRatioColumns[r];
    out << "set title 'qhull / ours: " << kMeasures[r].title << " (median and interquartile range)'\nplot ";
    bool first = true;
    for (std::size_t c = 0; c < closures.size(); ++c) {
      for (const Algorithm algorithm : e.algorithms) {
        if (algorithm == kPeer) continue;
        const std::string stem = std::string("'") + ratio;
        out << (first ? "" : ", \\\n     ") << file << " using " << series(closures[c], algorithm) << ':' << stem
            << "_median':" << stem << "_q1':" << stem << "_q3' with yerrorlines pt 7 dt " << c + 1 << " lc rgb '"
            << colour(algorithm) << "' title '" << title(closures[c], algorithm) << "'";
        first = false;
      }
    }
    out << '\n';
  }
}

}  // namespace

std::string gnuplot_script(const Experiment& e) {
  if (e.name.rfind("fig", 0) != 0 || e.cases.empty()) return "";
  std::ostringstream out;
  preamble(out, e);
  if (e.per_input) {
    per_input(out, e);
  } else {
    per_group(out, e);
  }
  out << "unset multiplot\n";
  return out.str();
}

bool gnuplot_available() { return std::system("gnuplot --version >/dev/null 2>&1") == 0; }

std::string draw_plot(const std::string& dir, const std::string& name) {
  const std::string log = name + ".gp.log";
  const std::string command = "cd " + quoted(dir) + " && gnuplot " + quoted(name + ".gp") + " 2>" + quoted(log);
  const int code = std::system(command.c_str());
  std::error_code error;
  const auto png = std::filesystem::path(dir) / (name + ".png");
  if (code == 0 && std::filesystem::exists(png, error) && std::filesystem::file_size(png, error) > 0) {
    std::filesystem::remove(std::filesystem::path(dir) / log, error);
    return "";
  }
  std::ifstream in(std::filesystem::path(dir) / log);
  std::string first;
  std::getline(in, first);
  return "gnuplot failed on " + name + ".gp: " + first;
}

}  // namespace pqh::bench
