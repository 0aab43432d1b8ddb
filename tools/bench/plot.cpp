// gnuplot scripts in the paper's layout: the measures per algorithm on top, the ratios below.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "report.h"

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

void header(std::ostringstream& out, const Experiment& e) {
  out << "# Draws " << e.name << ".png from the CSV files beside it: gnuplot " << e.name << ".gp\n"
      << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
      << "  set terminal pngcairo size 1500,850 font ',10'\n"
      << "} else {\n"
      << "  set terminal png size 1500,850\n"
      << "}\n"
      << "set output '" << e.name << ".png'\n"
      << "set datafile separator comma\n"
      << "set datafile columnheaders\n"
      << "set termoption noenhanced\n"
      << "set grid\n"
      << "set key top left opaque font ',9'\n"
      << "set logscale y\n"
      << "set format y '%g'\n"
      << "set multiplot layout 2,3 title '" << e.name << ": " << e.title << " (ratio = qhull / ours)'\n"
      << "set xlabel '" << e.x_label << "'\n";
}

// Per input (Figs. 3, 5, 6): one line per algorithm across the cases.
void per_input(std::ostringstream& out, const Experiment& e) {
  const std::string file = "'" + e.name + ".csv'";
  for (const Measure& m : kMeasures) {
    out << "set title '" << m.title << "'\nplot ";
    for (std::size_t a = 0; a < e.algorithms.size(); ++a) {
      const std::string name(to_string(e.algorithms[a]));
      out << (a ? ", \\\n     " : "") << file << " using 'index':'" << name << '_' << m.column
          << "' with linespoints pt 7 ps 0.5 lc rgb '" << colour(e.algorithms[a]) << "' title '" << name << "'";
    }
    out << '\n';
  }
  for (std::size_t r = 0; r < 3; ++r) {
    out << "set title 'qhull / ours: " << kMeasures[r].title << "'\nplot ";
    bool first = true;
    for (const Algorithm algorithm : e.algorithms) {
      if (algorithm == kPeer) continue;
      const std::string name(to_string(algorithm));
      out << (first ? "" : ", \\\n     ") << file << " using 'index':'" << name << '_' << kRatioColumns[r]
          << "' with linespoints pt 7 ps 0.5 lc rgb '" << colour(algorithm) << "' title '" << name << "'";
      first = false;
    }
    out << '\n';
  }
}

// Per group (Figs. 4, 7): medians against n or k, the ratios with their interquartile range.
void per_group(std::ostringstream& out, const Experiment& e) {
  const std::string file = "'" + e.name + "_summary.csv'";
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
  header(out, e);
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
